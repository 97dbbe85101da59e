#include "json_fields.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/io_error.h"

namespace augmap::json_fields {

using nlohmann::json;

Where Where::operator/(std::string_view key) const {
    return {source, path.empty() ? std::string(key) : path + "." + std::string(key)};
}

Where Where::operator[](std::size_t index) const {
    return {source, path + "[" + std::to_string(index) + "]"};
}

std::string Where::name() const {
    return path.empty() ? std::string("the document") : path;
}

void fail(const Where& where, const std::string& problem) {
    throw IoError(where.source, where.name() + " " + problem, 0, where.path);
}

const json& object(const json& v, const Where& where) {
    if (!v.is_object()) fail(where, std::string("must be an object, not ") + v.type_name());
    return v;
}

const json& array(const json& v, const Where& where) {
    if (!v.is_array()) fail(where, std::string("must be an array, not ") + v.type_name());
    return v;
}

const json& member(const json& obj, const Where& where, std::string_view key) {
    object(obj, where);
    const auto it = obj.find(key);
    if (it == obj.end()) fail(where / key, "is missing");
    return *it;
}

double number(const json& v, const Where& where) {
    if (!v.is_number()) fail(where, std::string("must be a number, not ") + v.type_name());
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(where, "must be a finite number");
    return d;
}

std::int64_t integer(const json& v, const Where& where, std::int64_t lo, std::int64_t hi) {
    const auto range = [&] {
        return "must be a whole number in " + std::to_string(lo) + ".." + std::to_string(hi);
    };
    if (v.is_number_unsigned()) {
        const auto u = v.get<std::uint64_t>();
        if (u > static_cast<std::uint64_t>(std::max<std::int64_t>(hi, 0)) ||
            static_cast<std::int64_t>(u) < lo)
            fail(where, range() + ", not " + std::to_string(u));
        return static_cast<std::int64_t>(u);
    }
    if (v.is_number_integer()) {
        const auto i = v.get<std::int64_t>();
        if (i < lo || i > hi) fail(where, range() + ", not " + std::to_string(i));
        return i;
    }
    if (v.is_number_float()) {
        const double d = v.get<double>();
        if (!std::isfinite(d) || d != std::floor(d) || d < static_cast<double>(lo) ||
            d > static_cast<double>(hi))
            fail(where, range() + ", not " + v.dump());
        return static_cast<std::int64_t>(d);
    }
    fail(where, range() + ", not " + v.type_name());
}

double positive(const json& v, const Where& where) {
    const double d = number(v, where);
    if (!(d > 0.0)) fail(where, "must be a positive number, not " + v.dump());
    return d;
}

void gridSize(const json& obj, const Where& where, int& width, int& height) {
    const std::int64_t w = integer(member(obj, where, "width"), where / "width", 0, kMaxGridSide);
    const std::int64_t h = integer(member(obj, where, "height"), where / "height", 0, kMaxGridSide);
    // Both are below 2^31, so the product cannot overflow 64 bits.
    const auto cells = static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h);
    if (cells > kMaxIoCells)
        fail(where, "width x height = " + std::to_string(w) + " x " + std::to_string(h) + " = " +
                        std::to_string(cells) + " cells exceeds the limit of " +
                        std::to_string(kMaxIoCells));
    width = static_cast<int>(w);
    height = static_cast<int>(h);
}

void geometry(const GridInfo& g, const Where& where) {
    const std::string error = g.geometryError();
    if (!error.empty()) fail(where, error);
}

const std::string& string(const json& v, const Where& where) {
    if (!v.is_string()) fail(where, std::string("must be a string, not ") + v.type_name());
    return v.get_ref<const std::string&>();
}

void failParse(std::string_view text, const std::filesystem::path& source, std::size_t position,
               const std::string& nlohmann_message) {
    // nlohmann reports the byte count read so far (1-based position of the offending byte).
    const std::size_t end = std::min(position > 0 ? position - 1 : 0, text.size());
    const auto before = text.substr(0, end);
    const int line = 1 + static_cast<int>(std::count(before.begin(), before.end(), '\n'));
    const std::size_t last_nl = before.rfind('\n');
    const std::size_t column = last_nl == std::string_view::npos ? end + 1 : end - last_nl;
    // Keep nlohmann's reason, without its "[json.exception...] parse error at ...: " prefix.
    std::string reason = nlohmann_message;
    const std::size_t col = reason.find("column");
    if (col != std::string::npos) {
        const std::size_t colon = reason.find(": ", col);
        if (colon != std::string::npos) reason = reason.substr(colon + 2);
    }
    if (!reason.empty() && reason[0] == '[') {
        const std::size_t close = reason.find("] ");
        if (close != std::string::npos) reason = reason.substr(close + 2);
    }
    throw IoError(source,
                  "invalid JSON at byte " + std::to_string(end) + " (column " +
                      std::to_string(column) + "): " + reason,
                  line);
}

json parse(std::string_view text, const std::filesystem::path& source) {
    try {
        return json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        failParse(text, source, e.byte, e.what());
    } catch (const json::exception& e) {
        // out_of_range (a number such as 1e400 that no double holds) and anything else nlohmann
        // throws while parsing: still an error naming the file.
        throw IoError(source, std::string("invalid JSON: ") + e.what());
    }
}

}  // namespace augmap::json_fields
