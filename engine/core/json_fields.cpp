#include "core/json_fields.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "core/input_error.h"

namespace augmap::json_fields {

using nlohmann::json;

namespace {

// "1.5", "-3", "1e+06": a bound as short as it reads.
std::string boundText(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
}

}  // namespace

Where Where::operator/(std::string_view key) const {
    std::string escaped;
    for (const char c : key) {
        if (c == '~')
            escaped += "~0";
        else if (c == '/')
            escaped += "~1";
        else
            escaped += c;
    }
    return {source, pointer + "/" + escaped};
}

Where Where::operator[](std::size_t index) const {
    return {source, pointer + "/" + std::to_string(index)};
}

void failFile(const Source& source, const std::string& problem, int line) {
    if (source.raise) source.raise(source.file, {}, problem, line);
    throw InputError(source.file, problem, line);
}

void fail(const Where& where, const std::string& problem) {
    const std::string detail = where.pointer.empty() ? "the document " + problem : problem;
    if (where.source.raise) where.source.raise(where.source.file, where.pointer, detail, 0);
    throw InputError(where.source.file, detail, 0, where.pointer);
}

const json& object(const json& v, const Where& where) {
    if (!v.is_object()) fail(where, std::string("must be an object, not ") + v.type_name());
    return v;
}

const json& object(const json& v, const Where& where,
                   std::initializer_list<std::string_view> allowed) {
    object(v, where);
    for (auto it = v.begin(); it != v.end(); ++it)
        if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end())
            fail(where / it.key(), "unknown field");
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

const json* find(const json& obj, const Where& where, std::string_view key) {
    object(obj, where);
    const auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
}

double number(const json& v, const Where& where) {
    if (!v.is_number()) fail(where, std::string("must be a number, not ") + v.type_name());
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(where, "must be a finite number");
    return d;
}

double number(const json& v, const Where& where, double lo, double hi) {
    const double d = number(v, where);
    if (d < lo || d > hi) {
        const bool low = std::isinf(lo), high = std::isinf(hi);
        const std::string range = low && high ? "finite"
                                  : high      ? ">= " + boundText(lo)
                                  : low       ? "<= " + boundText(hi)
                                              : "in [" + boundText(lo) + ", " + boundText(hi) + "]";
        fail(where, "must be a number " + range + ", not " + v.dump());
    }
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

std::uint64_t unsignedInteger(const json& v, const Where& where) {
    if (v.is_number_unsigned()) return v.get<std::uint64_t>();
    if (v.is_number_integer() && v.get<std::int64_t>() >= 0)
        return static_cast<std::uint64_t>(v.get<std::int64_t>());
    fail(where, std::string("must be a whole number 0..18446744073709551615, not ") +
                    (v.is_number() ? v.dump() : v.type_name()));
}

double positive(const json& v, const Where& where) {
    const double d = number(v, where);
    if (!(d > 0.0)) fail(where, "must be a positive number, not " + v.dump());
    return d;
}

const std::string& string(const json& v, const Where& where) {
    if (!v.is_string()) fail(where, std::string("must be a string, not ") + v.type_name());
    return v.get_ref<const std::string&>();
}

bool boolean(const json& v, const Where& where) {
    if (!v.is_boolean()) fail(where, std::string("must be true or false, not ") + v.type_name());
    return v.get<bool>();
}

namespace {

// The pointer and byte position at which nlohmann's parser stops (a syntax error, a number such as
// 1e400 that no double holds): a second pass over text that only follows the path.
struct PathSax {
    struct Level {
        bool object;
        std::string key;
        std::size_t index = 0;
    };
    std::vector<Level> stack;
    std::string pointer;
    std::size_t position = 0;
    std::string message;

    bool value() {
        if (!stack.empty() && !stack.back().object) ++stack.back().index;
        return true;
    }
    bool null() { return value(); }
    bool boolean(bool) { return value(); }
    bool number_integer(json::number_integer_t) { return value(); }
    bool number_unsigned(json::number_unsigned_t) { return value(); }
    bool number_float(json::number_float_t, const json::string_t&) { return value(); }
    bool string(json::string_t&) { return value(); }
    bool binary(json::binary_t&) { return value(); }
    bool start_object(std::size_t) {
        stack.push_back({true, {}});
        return true;
    }
    bool key(json::string_t& k) {
        stack.back().key = k;
        return true;
    }
    bool end_object() {
        stack.pop_back();
        return value();
    }
    bool start_array(std::size_t) {
        stack.push_back({false, {}});
        return true;
    }
    bool end_array() { return end_object(); }
    bool parse_error(std::size_t pos, const std::string&, const json::exception& e) {
        const Source none;
        Where where{none, ""};
        for (const Level& l : stack)
            where.pointer = (l.object ? where / l.key : where[l.index]).pointer;
        pointer = where.pointer;
        position = pos;
        message = e.what();
        return false;
    }
};

[[noreturn]] void failParseAt(std::string_view text, const Source& source, std::size_t position,
                              const std::string& nlohmann_message, const std::string& pointer) {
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
    const std::string detail = "invalid JSON at byte " + std::to_string(end) + " (column " +
                               std::to_string(column) + "): " + reason;
    if (pointer.empty()) failFile(source, detail, line);
    if (source.raise) source.raise(source.file, pointer, detail, line);
    throw InputError(source.file, detail, line, pointer);
}

}  // namespace

void failParse(std::string_view text, const Source& source, std::size_t position,
               const std::string& nlohmann_message) {
    failParseAt(text, source, position, nlohmann_message, {});
}

json parse(std::string_view text, const Source& source) {
    try {
        return json::parse(text.begin(), text.end());
    } catch (const json::exception& e) {
        // A syntax error, or out_of_range (a number such as 1e400 that no double holds): find
        // where, so that the error names the line and the field.
        PathSax where;
        if (!json::sax_parse(text.begin(), text.end(), &where) && !where.message.empty())
            failParseAt(text, source, where.position, where.message, where.pointer);
        failFile(source, std::string("invalid JSON: ") + e.what());
    }
}

}  // namespace augmap::json_fields
