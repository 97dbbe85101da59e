#include "io/grid_json.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <vector>

#include <nlohmann/json.hpp>

#include "grid_fields.h"  // internal to engine/io
#include "io/atomic_file.h"

namespace augmap {

namespace fs = std::filesystem;
using nlohmann::json;
namespace jf = json_fields;

namespace {

// Builds a DOM of the document except the top-level "data" array, whose elements go straight
// into an int8 vector (a 4000 x 4000 map would otherwise need a quarter of a gigabyte of DOM).
class GridSax {
public:
    json root;
    std::vector<std::int8_t> data;
    bool has_data = false;
    std::string error;        // set when a handler refuses the document
    std::string error_field;  // the JSON pointer of the value refused ("/data/3")
    bool syntax_error = false;
    std::size_t error_position = 0;
    std::string syntax_message;

    bool null() { return value(nullptr, "null"); }
    bool boolean(bool b) { return value(b, "a boolean"); }
    bool number_integer(json::number_integer_t v) {
        if (m_in_data) return pushData(static_cast<long double>(v), std::to_string(v));
        return value(v, "");
    }
    bool number_unsigned(json::number_unsigned_t v) {
        if (m_in_data) return pushData(static_cast<long double>(v), std::to_string(v));
        return value(v, "");
    }
    bool number_float(json::number_float_t v, const json::string_t& text) {
        if (m_in_data) return pushData(static_cast<long double>(v), text);
        return value(v, "");
    }
    bool string(json::string_t& s) { return value(std::move(s), "a string"); }
    bool binary(json::binary_t& b) { return value(json::binary(std::move(b)), "binary"); }
    bool start_object(std::size_t) {
        if (m_in_data) return refuseData("an object");
        return open(json::object());
    }
    bool key(json::string_t& k) {
        m_key = std::move(k);
        return true;
    }
    bool end_object() {
        m_stack.pop_back();
        return true;
    }
    bool start_array(std::size_t n) {
        if (m_in_data) return refuseData("an array");
        if (m_stack.size() == 1 && m_key == "data" && m_stack.back()->is_object()) {
            if (has_data) {
                error = "data appears twice";
                return false;
            }
            has_data = true;
            m_in_data = true;
            if (n != static_cast<std::size_t>(-1) && n <= kMaxIoCells) data.reserve(n);
            return true;
        }
        return open(json::array());
    }
    bool end_array() {
        if (m_in_data) {
            m_in_data = false;
            return true;
        }
        m_stack.pop_back();
        return true;
    }
    bool parse_error(std::size_t position, const std::string&,
                     const nlohmann::detail::exception& ex) {
        syntax_error = true;
        error_position = position;
        syntax_message = ex.what();
        return false;
    }

private:
    std::vector<json*> m_stack;
    std::string m_key;
    bool m_in_data = false;

    json* insert(json v) {
        if (m_stack.empty()) {
            root = std::move(v);
            return &root;
        }
        json& top = *m_stack.back();
        if (top.is_array()) {
            top.push_back(std::move(v));
            return &top.back();
        }
        json& slot = top[m_key];
        slot = std::move(v);
        return &slot;
    }
    bool open(json v) {
        m_stack.push_back(insert(std::move(v)));
        return true;
    }
    template <class T>
    bool value(T&& v, const char* kind) {
        if (m_in_data) return refuseData(kind);
        insert(json(std::forward<T>(v)));
        return true;
    }
    bool refuseData(const char* kind) {
        error_field = "/data/" + std::to_string(data.size());
        error = "must be an integer -128..127, not " + std::string(kind);
        return false;
    }
    bool pushData(long double v, const std::string& text) {
        if (data.size() >= kMaxIoCells) {
            error_field = "/data";
            error = "has more than " + std::to_string(kMaxIoCells) + " values";
            return false;
        }
        if (v != std::floor(v)) {
            error_field = "/data/" + std::to_string(data.size());
            error = text + " is not an integer (int8 expected)";
            return false;
        }
        if (v < -128 || v > 127) {
            error_field = "/data/" + std::to_string(data.size());
            error = text + " is outside the int8 range -128..127";
            return false;
        }
        data.push_back(static_cast<std::int8_t>(v));
        return true;
    }
};

RosTime readTime(const json& obj, const jf::Where& where) {
    jf::object(obj, where);
    // ROS 1 rosbridge: secs / nsecs; ROS 2: sec / nanosec.
    const char* s_key = obj.contains("secs") ? "secs" : "sec";
    const char* n_key = obj.contains("nsecs") ? "nsecs" : "nanosec";
    RosTime t;
    t.secs = jf::integer(jf::member(obj, where, s_key), where / s_key,
                         std::numeric_limits<std::int32_t>::min(),
                         std::numeric_limits<std::uint32_t>::max());
    t.nsecs = jf::integer(jf::member(obj, where, n_key), where / n_key, 0, 999'999'999);
    return t;
}

double readYaw(const json& orientation, const jf::Where& where) {
    double q[4];
    const char* names[4] = {"x", "y", "z", "w"};
    for (int i = 0; i < 4; ++i)
        q[i] = jf::number(jf::member(orientation, where, names[i]), where / names[i]);
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (norm == 0.0) return 0.0;  // default-constructed ROS 1 quaternion: identity
    if (std::abs(norm - 1.0) > 1e-3)
        jf::fail(where, "is not a unit quaternion (norm " + std::to_string(norm) + ")");
    if (std::abs(q[0]) / norm > 1e-6 || std::abs(q[1]) / norm > 1e-6)
        jf::fail(where, "is not a rotation about z (roll / pitch are not supported for a 2D map)");
    return 2.0 * std::atan2(q[2], q[3]);
}

GridMessage buildMessage(GridSax& sax, const fs::path& source) {
    const jf::Source src{source.string(), &IoError::raise};
    const jf::Where doc{src, ""};
    const json& root = sax.root;
    jf::object(root, doc);
    GridMessage msg;

    if (const auto h = root.find("header"); h != root.end()) {
        const jf::Where hw = doc / "header";
        jf::object(*h, hw);
        if (h->contains("seq"))
            msg.seq = static_cast<std::uint32_t>(jf::integer(
                h->at("seq"), hw / "seq", 0, std::numeric_limits<std::uint32_t>::max()));
        if (h->contains("stamp")) msg.stamp = readTime(h->at("stamp"), hw / "stamp");
        if (h->contains("frame_id")) msg.frame_id = jf::string(h->at("frame_id"), hw / "frame_id");
    }

    const jf::Where iw = doc / "info";
    const json& info = jf::object(jf::member(root, doc, "info"), iw);
    if (info.contains("map_load_time"))
        msg.map_load_time = readTime(info.at("map_load_time"), iw / "map_load_time");
    GridInfo g;
    g.resolution = jf::positive(jf::member(info, iw, "resolution"), iw / "resolution");
    jf::gridSize(info, iw, g.width, g.height);
    const std::uint64_t cells = g.cellCount();
    const jf::Where ow = iw / "origin";
    const json& origin = jf::member(info, iw, "origin");
    const jf::Where pw = ow / "position";
    const json& position = jf::member(origin, ow, "position");
    g.origin_x = jf::number(jf::member(position, pw, "x"), pw / "x");
    g.origin_y = jf::number(jf::member(position, pw, "y"), pw / "y");
    if (position.contains("z")) msg.origin_z = jf::number(position.at("z"), pw / "z");
    if (origin.contains("orientation"))
        msg.yaw = readYaw(origin.at("orientation"), ow / "orientation");
    jf::geometry(g, iw);

    if (!sax.has_data) {
        if (root.contains("data"))
            jf::fail(doc / "data",
                     std::string("must be an array of int8, not ") + root["data"].type_name());
        jf::fail(doc / "data", "is missing");
    }
    if (sax.data.size() != cells)
        jf::fail(doc / "data", "has " + std::to_string(sax.data.size()) +
                                   " values but width x height = " + std::to_string(g.width) +
                                   " x " + std::to_string(g.height) + " = " +
                                   std::to_string(cells));
    msg.grid = OccupancyGrid(g, kUnknown);
    msg.grid.mutableData() = std::move(sax.data);
    msg.grid.markAllDirty();
    return msg;
}

bool isJsonSpace(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

// The byte range [first, second) of the value of the top-level key "data" if it is an array
// without nested arrays, objects or strings; nullopt otherwise (or if the text looks malformed).
// Only a shortcut: nlohmann's parser still checks the rest of the document.
std::optional<std::pair<std::size_t, std::size_t>> findTopLevelData(std::string_view t) {
    std::vector<char> nesting;
    char prev = 0;  // the last significant character outside strings
    for (std::size_t i = 0; i < t.size(); ++i) {
        const char c = t[i];
        if (c == '"') {
            std::size_t j = i + 1;
            while (j < t.size() && t[j] != '"') j += t[j] == '\\' ? 2 : 1;
            if (j >= t.size()) return std::nullopt;
            const bool is_key =
                nesting.size() == 1 && nesting.back() == '{' && (prev == '{' || prev == ',');
            if (is_key && t.substr(i + 1, j - i - 1) == "data") {
                std::size_t k = j + 1;
                while (k < t.size() && isJsonSpace(t[k])) ++k;
                if (k >= t.size() || t[k] != ':') return std::nullopt;
                ++k;
                while (k < t.size() && isJsonSpace(t[k])) ++k;
                if (k >= t.size() || t[k] != '[') return std::nullopt;
                const std::size_t end = t.find_first_of("[]{}\"", k + 1);
                if (end == std::string_view::npos || t[end] != ']') return std::nullopt;
                return std::pair{k, end + 1};
            }
            prev = '"';
            i = j;
            continue;
        }
        if (isJsonSpace(c)) continue;
        if (c == '{' || c == '[') {
            nesting.push_back(c);
        } else if (c == '}' || c == ']') {
            if (nesting.empty()) return std::nullopt;
            nesting.pop_back();
        }
        prev = c;
    }
    return std::nullopt;
}

// Parses "[i, j, ...]" of plain JSON integers -128..127 into out; false at the first element
// that is anything else (the full parser then reports it), or beyond kMaxIoCells elements.
bool parseIntArray(std::string_view a, std::vector<std::int8_t>& out) {
    const char* p = a.data() + 1;                     // after '['
    const char* const end = a.data() + a.size() - 1;  // at ']'
    const auto skip = [&] {
        while (p < end && isJsonSpace(*p)) ++p;
    };
    skip();
    if (p == end) return true;
    out.reserve(a.size() / 2);
    for (;;) {
        const char* digits = *p == '-' ? p + 1 : p;
        if (digits < end && *digits == '0' && digits + 1 < end && digits[1] >= '0' &&
            digits[1] <= '9')
            return false;  // JSON forbids leading zeros
        int v = 0;
        const auto [next, ec] = std::from_chars(p, end, v);
        if (ec != std::errc() || v < -128 || v > 127) return false;
        if (out.size() >= kMaxIoCells) return false;
        out.push_back(static_cast<std::int8_t>(v));
        p = next;
        skip();
        if (p == end) return true;
        if (*p != ',') return false;
        ++p;
        skip();
        if (p == end) return false;  // trailing comma
    }
}

json timeJson(const RosTime& t) {
    return {{"secs", t.secs}, {"nsecs", t.nsecs}};
}

}  // namespace

GridMessage gridMessageFromJson(std::string_view text, const fs::path& source) {
    GridSax sax;
    // Fast path for the common case; any surprise falls back to the full parse, which finds
    // and reports the problem exactly.
    if (const auto range = findTopLevelData(text)) {
        std::vector<std::int8_t> data;
        if (parseIntArray(text.substr(range->first, range->second - range->first), data)) {
            std::string rest(text.substr(0, range->first));
            rest += "[]";
            rest += text.substr(range->second);
            if (json::sax_parse(rest.begin(), rest.end(), &sax) && sax.data.empty()) {
                sax.data = std::move(data);
                return buildMessage(sax, source);
            }
            sax = GridSax{};
        }
    }
    if (!json::sax_parse(text.begin(), text.end(), &sax)) {
        if (sax.syntax_error)
            jf::failParse(text, {source.string(), &IoError::raise}, sax.error_position,
                          sax.syntax_message);
        throw IoError(source, sax.error.empty() ? "invalid JSON" : sax.error, 0, sax.error_field);
    }
    return buildMessage(sax, source);
}

GridMessage readGridJson(const fs::path& file) {
    const std::string text = readFileBytes(file);
    return gridMessageFromJson(text, file);
}

std::string gridMessageToJson(const GridMessage& msg) {
    const GridInfo& g = msg.grid.info();
    const json header = {
        {"seq", msg.seq}, {"stamp", timeJson(msg.stamp)}, {"frame_id", msg.frame_id}};
    const json info = {{"map_load_time", timeJson(msg.map_load_time)},
                       {"resolution", g.resolution},
                       {"width", g.width},
                       {"height", g.height},
                       {"origin",
                        {{"position", {{"x", g.origin_x}, {"y", g.origin_y}, {"z", msg.origin_z}}},
                         {"orientation",
                          {{"x", 0.0},
                           {"y", 0.0},
                           {"z", std::sin(msg.yaw / 2.0)},
                           {"w", std::cos(msg.yaw / 2.0)}}}}}};
    std::string out = "{\"header\":" + header.dump() + ",\"info\":" + info.dump() + ",\"data\":[";
    const auto& data = msg.grid.data();
    out.reserve(out.size() + data.size() * 3 + 2);
    char buf[8];
    for (std::size_t i = 0; i < data.size(); ++i) {
        if (i) out += ',';
        const auto r = std::to_chars(buf, buf + sizeof buf, static_cast<int>(data[i]));
        out.append(buf, r.ptr);
    }
    out += "]}";
    return out;
}

void writeGridJson(const fs::path& file, const GridMessage& msg) {
    writeFileAtomic(file, gridMessageToJson(msg) + "\n");
}

std::optional<BadCell> findInvalidOccupancy(const OccupancyGrid& grid) {
    const auto& d = grid.data();
    for (std::size_t i = 0; i < d.size(); ++i)
        if (d[i] < -1 || d[i] > 100) return BadCell{i, grid.info().cellAt(i), d[i]};
    return std::nullopt;
}

}  // namespace augmap
