#include "edit/edit_script.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <sstream>

#include "core/json_fields.h"

namespace augmap {

EditScriptError::EditScriptError(std::string file, std::string field, const std::string& message,
                                 int line)
    : InputError(file.empty() ? std::string("edit script") : std::move(file), message, line,
                 std::move(field)) {}

namespace {

using nlohmann::json;

// Edit-script geometry beyond these is refused (tools clip to the map in any case).
constexpr double kMaxScriptCoordinate = 1e6;     // metres from the frame's origin
constexpr double kMaxScriptSize = 1e4;           // radius or width, metres
constexpr std::size_t kMaxPolygonPoints = 1000;  // every cell is tested against every edge

namespace jf = json_fields;

// The fields of one object of the script (the document, an action), read with the typed JSON
// reader; remembers which keys were read so that any other key is refused.
class Reader {
public:
    Reader(const json& obj, jf::Where where)
        : m_obj(jf::object(obj, where)), m_where(std::move(where)) {}

    [[noreturn]] void fail(const std::string& key, const std::string& message) const {
        jf::fail(key.empty() ? m_where : m_where / key, message);
    }
    bool has(const std::string& key) const { return m_obj.contains(key); }
    jf::Where at(const std::string& key) const { return m_where / key; }
    const json& get(const std::string& key) const {
        m_used.insert(key);
        return jf::member(m_obj, m_where, key);
    }
    double number(const std::string& key) const { return jf::number(get(key), at(key)); }
    double positive(const std::string& key) const { return jf::positive(get(key), at(key)); }
    const std::string& string(const std::string& key) const {
        return jf::string(get(key), at(key));
    }
    bool boolean(const std::string& key, bool fallback) const {
        return has(key) ? jf::boolean(get(key), at(key)) : fallback;
    }
    // [x, y] in metres, each within +-kMaxScriptCoordinate.
    static WorldPoint pointAt(const json& v, const jf::Where& where) {
        if (!v.is_array() || v.size() != 2) jf::fail(where, "expected [x, y] in metres");
        return {jf::number(v[0], where[0], -kMaxScriptCoordinate, kMaxScriptCoordinate),
                jf::number(v[1], where[1], -kMaxScriptCoordinate, kMaxScriptCoordinate)};
    }
    WorldPoint point(const std::string& key) const { return pointAt(get(key), at(key)); }
    // A size (radius, width) in metres: 0..kMaxScriptSize.
    double size(const std::string& key) const {
        return jf::number(get(key), at(key), 0.0, kMaxScriptSize);
    }
    std::vector<WorldPoint> polygon(const std::string& key) const {
        const json& v = jf::array(get(key), at(key));
        if (v.size() < 3) fail(key, "expected at least 3 points [[x, y], ...]");
        if (v.size() > kMaxPolygonPoints)
            fail(key, "has " + std::to_string(v.size()) + " points, more than " +
                          std::to_string(kMaxPolygonPoints));
        std::vector<WorldPoint> out(v.size());
        for (std::size_t i = 0; i < v.size(); ++i) out[i] = pointAt(v[i], at(key)[i]);
        return out;
    }
    int value(const std::string& key, bool allow_none) const {
        if (!has(key)) return kEditOccupied;
        const std::string& s = string(key);
        if (s == "occupied") return kEditOccupied;
        if (s == "free") return kEditFree;
        if (s == "none" && allow_none) return kEditNone;
        fail(key, allow_none ? "expected \"occupied\", \"free\" or \"none\", got \"" + s + "\""
                             : "expected \"occupied\" or \"free\", got \"" + s + "\"");
    }
    // Throws for a key that no read asked for.
    void rejectUnknown() const {
        for (auto it = m_obj.begin(); it != m_obj.end(); ++it)
            if (!m_used.count(it.key())) fail(it.key(), "unknown field");
    }

private:
    const json& m_obj;
    jf::Where m_where;
    mutable std::set<std::string> m_used;
};

EditTool toolNamed(const Reader& r, const std::string& name) {
    static const std::pair<const char*, EditTool> kTools[] = {
        {"line", EditTool::Line},   {"rect", EditTool::Rect},     {"brush", EditTool::Brush},
        {"erase", EditTool::Erase}, {"revert", EditTool::Revert}, {"tile", EditTool::Tile},
        {"pose", EditTool::Pose},   {"closure", EditTool::Closure}};
    for (const auto& [n, t] : kTools)
        if (name == n) return t;
    r.fail("tool", "unknown tool \"" + name +
                       "\" (expected line, rect, brush, erase, revert, tile, pose or closure)");
}

void readRegion(const Reader& r, EditAction& a) {
    const int shapes = (r.has("min") || r.has("max") ? 1 : 0) + (r.has("polygon") ? 1 : 0) +
                       (r.has("at") || r.has("radius") ? 1 : 0);
    if (shapes != 1)
        r.fail("", "give exactly one region: \"min\"/\"max\", \"polygon\" or \"at\"/\"radius\"");
    if (r.has("polygon")) {
        a.region = EditAction::Region::Polygon;
        a.points = r.polygon("polygon");
    } else if (r.has("at") || r.has("radius")) {
        a.region = EditAction::Region::Disc;
        a.at = r.point("at");
        a.radius = r.positive("radius");
        if (a.radius > kMaxScriptSize)
            r.fail("radius", "must be a number in (0, " + std::to_string(int(kMaxScriptSize)) +
                                 "], not " + r.get("radius").dump());
    } else {
        a.region = EditAction::Region::Rect;
        a.points = {r.point("min"), r.point("max")};
    }
}

EditAction parseAction(const json& v, const jf::Where& where, std::size_t index) {
    const Reader r(v, where);
    EditAction a;
    a.index = index;
    a.t = r.number("t");
    if (a.t < 0.0)
        r.fail("t", "must be >= 0 (seconds since the first scan), not " + r.get("t").dump());
    a.tool = toolNamed(r, r.string("tool"));
    switch (a.tool) {
        case EditTool::Line:
            a.points = {r.point("from"), r.point("to")};
            a.width = r.has("width") ? r.size("width") : 0.0;
            a.value = r.value("value", true);
            break;
        case EditTool::Rect:
            a.points = {r.point("min"), r.point("max")};
            a.filled = r.boolean("filled", true);
            a.value = r.value("value", true);
            break;
        case EditTool::Brush:
            a.at = r.point("at");
            a.radius = r.size("radius");
            a.value = r.value("value", true);
            break;
        case EditTool::Erase:
            readRegion(r, a);
            a.value = kEditFree;
            break;
        case EditTool::Revert:
            readRegion(r, a);
            a.value = kEditNone;
            break;
        case EditTool::Tile:
            a.at = r.point("at");
            a.value = r.value("value", false);
            break;
        case EditTool::Pose:
        case EditTool::Closure: {
            const json& p = r.get("pose");
            const jf::Where w = r.at("pose");
            if (!p.is_array() || p.size() != 3) r.fail("pose", "expected [x, y, theta_deg]");
            a.pose = {jf::number(p[0], w[0], -kMaxScriptCoordinate, kMaxScriptCoordinate),
                      jf::number(p[1], w[1], -kMaxScriptCoordinate, kMaxScriptCoordinate),
                      normalizeAngle(jf::number(p[2], w[2]) * std::numbers::pi / 180.0)};
            break;
        }
    }
    r.rejectUnknown();
    return a;
}

}  // namespace

EditScript parseEditScript(const json& doc, const std::string& file) {
    const jf::Source source{file.empty() ? std::string("edit script") : file,
                            &jf::raiseAs<EditScriptError>};
    const jf::Where root{source, ""};
    EditScript s;
    s.file = file;
    const Reader r(doc, root);
    if (r.has("frame")) {
        const std::string& f = r.string("frame");
        if (f != "world" && f != "map")
            r.fail("frame", "expected \"world\" or \"map\", got \"" + f + "\"");
        s.map_frame = f == "map";
    }
    if (r.has("description")) r.string("description");
    const json& actions = jf::array(r.get("actions"), r.at("actions"));
    r.rejectUnknown();
    for (std::size_t i = 0; i < actions.size(); ++i)
        s.actions.push_back(parseAction(actions[i], r.at("actions")[i], i));
    std::stable_sort(s.actions.begin(), s.actions.end(),
                     [](const EditAction& a, const EditAction& b) { return a.t < b.t; });
    return s;
}

EditScript loadEditScript(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw EditScriptError(path, "", "cannot open the file");
    std::ostringstream text;
    text << in.rdbuf();
    // Syntax errors (with their line) and numbers out of range (1e400) name the file.
    return parseEditScript(jf::parse(text.str(), {path, &jf::raiseAs<EditScriptError>}), path);
}

}  // namespace augmap
