#include "edit/edit_script.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <sstream>

namespace augmap {

EditScriptError::EditScriptError(std::string file, std::string field, const std::string& message)
    : InputError(file.empty() ? std::string("edit script") : std::move(file), message, 0,
                 std::move(field)) {}

namespace {

using nlohmann::json;

// Edit-script geometry beyond these is refused (tools clip to the map in any case).
constexpr double kMaxScriptCoordinate = 1e6;     // metres from the frame's origin
constexpr double kMaxScriptSize = 1e4;           // radius or width, metres
constexpr std::size_t kMaxPolygonPoints = 1000;  // every cell is tested against every edge

// Typed reads of one action's fields, with errors that name the file and the field.
class Reader {
public:
    Reader(const std::string& file, const json& obj, std::string path)
        : m_file(file), m_obj(obj), m_path(std::move(path)) {}

    [[noreturn]] void fail(const std::string& key, const std::string& message) const {
        throw EditScriptError(m_file, key.empty() ? m_path : m_path + "/" + key, message);
    }
    bool has(const std::string& key) const { return m_obj.contains(key); }
    const json& get(const std::string& key) const {
        m_used.insert(key);
        const auto it = m_obj.find(key);
        if (it == m_obj.end()) fail(key, "is missing");
        return *it;
    }
    double number(const std::string& key) const {
        const json& v = get(key);
        if (!v.is_number() || !std::isfinite(v.get<double>())) fail(key, "expected a number");
        return v.get<double>();
    }
    double number(const std::string& key, double fallback) const {
        return has(key) ? number(key) : fallback;
    }
    double positive(const std::string& key) const {
        const double v = number(key);
        if (!(v > 0.0)) fail(key, "must be greater than 0");
        return v;
    }
    std::string string(const std::string& key) const {
        const json& v = get(key);
        if (!v.is_string()) fail(key, "expected a string");
        return v.get<std::string>();
    }
    bool boolean(const std::string& key, bool fallback) const {
        if (!has(key)) return fallback;
        const json& v = get(key);
        if (!v.is_boolean()) fail(key, "expected true or false");
        return v.get<bool>();
    }
    static bool readPoint(const json& v, WorldPoint& out) {
        if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) return false;
        out = {v[0].get<double>(), v[1].get<double>()};
        return std::isfinite(out.x) && std::isfinite(out.y) &&
               std::abs(out.x) <= kMaxScriptCoordinate && std::abs(out.y) <= kMaxScriptCoordinate;
    }
    WorldPoint point(const std::string& key) const {
        WorldPoint p;
        if (!readPoint(get(key), p))
            fail(key,
                 "expected [x, y] in metres, each within +-" + limitText(kMaxScriptCoordinate));
        return p;
    }
    // A size (radius, width) in metres: 0..kMaxScriptSize.
    double size(const std::string& key) const {
        const double v = number(key);
        if (v < 0.0) fail(key, "must be >= 0");
        if (v > kMaxScriptSize) fail(key, "must be at most " + limitText(kMaxScriptSize) + " m");
        return v;
    }
    static std::string limitText(double v) { return std::to_string(static_cast<long long>(v)); }
    std::vector<WorldPoint> polygon(const std::string& key) const {
        const json& v = get(key);
        if (!v.is_array() || v.size() < 3) fail(key, "expected at least 3 points [[x, y], ...]");
        if (v.size() > kMaxPolygonPoints)
            fail(key, "has " + std::to_string(v.size()) + " points, more than " +
                          std::to_string(kMaxPolygonPoints));
        std::vector<WorldPoint> out(v.size());
        for (std::size_t i = 0; i < v.size(); ++i)
            if (!readPoint(v[i], out[i])) fail(key + "/" + std::to_string(i), "expected [x, y]");
        return out;
    }
    int value(const std::string& key, bool allow_none) const {
        if (!has(key)) return kEditOccupied;
        const std::string s = string(key);
        if (s == "occupied") return kEditOccupied;
        if (s == "free") return kEditFree;
        if (s == "none" && allow_none) return kEditNone;
        fail(key, allow_none ? "expected \"occupied\", \"free\" or \"none\", got \"" + s + "\""
                             : "expected \"occupied\" or \"free\", got \"" + s + "\"");
    }
    // Throws for a key that no read asked for.
    void rejectUnknown() const {
        for (auto it = m_obj.begin(); it != m_obj.end(); ++it)
            if (!m_used.count(it.key())) fail(it.key(), "unknown key");
    }

private:
    const std::string& m_file;
    const json& m_obj;
    std::string m_path;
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
            r.fail("radius", "must be at most " + Reader::limitText(kMaxScriptSize) + " m");
    } else {
        a.region = EditAction::Region::Rect;
        a.points = {r.point("min"), r.point("max")};
    }
}

EditAction parseAction(const json& v, const std::string& file, std::size_t index) {
    const std::string path = "/actions/" + std::to_string(index);
    if (!v.is_object()) throw EditScriptError(file, path, "expected an object");
    const Reader r(file, v, path);
    EditAction a;
    a.index = index;
    a.t = r.number("t");
    if (a.t < 0.0) r.fail("t", "must be >= 0 (seconds since the first scan)");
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
            if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() ||
                !p[2].is_number())
                r.fail("pose", "expected [x, y, theta_deg]");
            a.pose = {p[0].get<double>(), p[1].get<double>(),
                      normalizeAngle(p[2].get<double>() * std::numbers::pi / 180.0)};
            if (!std::isfinite(a.pose.x) || !std::isfinite(a.pose.y) ||
                !std::isfinite(a.pose.theta) || std::abs(a.pose.x) > kMaxScriptCoordinate ||
                std::abs(a.pose.y) > kMaxScriptCoordinate)
                r.fail("pose", "expected finite numbers, x and y within +-" +
                                   Reader::limitText(kMaxScriptCoordinate) + " m");
            break;
        }
    }
    r.rejectUnknown();
    return a;
}

}  // namespace

EditScript parseEditScript(const json& doc, const std::string& file) {
    if (!doc.is_object()) throw EditScriptError(file, "", "expected a JSON object");
    EditScript s;
    s.file = file;
    const Reader r(file, doc, "");
    if (r.has("frame")) {
        const std::string f = r.string("frame");
        if (f != "world" && f != "map")
            throw EditScriptError(file, "/frame",
                                  "expected \"world\" or \"map\", got \"" + f + "\"");
        s.map_frame = f == "map";
    }
    if (r.has("description")) r.string("description");
    const json& actions = r.get("actions");
    if (!actions.is_array()) throw EditScriptError(file, "/actions", "expected an array");
    r.rejectUnknown();
    for (std::size_t i = 0; i < actions.size(); ++i)
        s.actions.push_back(parseAction(actions[i], file, i));
    std::stable_sort(s.actions.begin(), s.actions.end(),
                     [](const EditAction& a, const EditAction& b) { return a.t < b.t; });
    return s;
}

EditScript loadEditScript(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw EditScriptError(path, "", "cannot open the file");
    std::ostringstream text;
    text << in.rdbuf();
    json doc;
    try {
        doc = json::parse(text.str());
    } catch (const json::exception& e) {  // syntax errors and numbers out of range (1e400)
        throw EditScriptError(path, "", std::string("not valid JSON: ") + e.what());
    }
    return parseEditScript(doc, path);
}

}  // namespace augmap
