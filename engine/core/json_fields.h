#pragma once

// The one typed JSON reader of the engine: fields of a parsed JSON document read with errors that
// name the file and the field, as a JSON pointer (RFC 6901: "/info/width", "/actions/2/radius";
// "" is the document itself). Every format read from JSON uses it: session files, OccupancyGrid
// JSON, edit scripts, scenarios, source specs. A bad value (missing, wrong type, out of range, a
// number no double holds) throws the format's InputError subclass, what() reading
// "<file>: <pointer>: <problem>", e.g. "edits.json: /actions/2/radius: must be >= 0".

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace augmap::json_fields {

// Throws the format's error (an InputError subclass) for `detail` about `field` (a JSON pointer,
// empty for the whole file) of `file`, at 1-based `line` (0: none). Must not return.
using Raise = void (*)(const std::string& file, const std::string& field, const std::string& detail,
                       int line);

// The Raise of an InputError subclass constructed as Error(file, field, detail, line).
template <class Error>
[[noreturn]] void raiseAs(const std::string& file, const std::string& field,
                          const std::string& detail, int line) {
    throw Error(file, field, detail, line);
}

// The document being read: its file (for messages) and how its errors are thrown.
struct Source {
    std::string file;
    Raise raise = nullptr;  // nullptr: a plain InputError
};

// Where a JSON value is: its document and its JSON pointer inside it.
struct Where {
    const Source& source;
    std::string pointer;  // "/info/origin"; empty for the document itself
    // The pointer of member `key` of this object ('~' and '/' escaped as RFC 6901 says).
    Where operator/(std::string_view key) const;
    // The pointer of element `index` of this array.
    Where operator[](std::size_t index) const;
};

// Throws the source's error: field = where.pointer, detail = problem ("the document <problem>"
// for the document itself).
[[noreturn]] void fail(const Where& where, const std::string& problem);
// Throws the source's error about the whole file (no field), at `line` (0: none).
[[noreturn]] void failFile(const Source& source, const std::string& problem, int line = 0);

// The object at `where` (throws unless it is an object).
const nlohmann::json& object(const nlohmann::json& v, const Where& where);
// The object at `where`, whose members must all be among `allowed` ("unknown field" for a typo).
const nlohmann::json& object(const nlohmann::json& v, const Where& where,
                             std::initializer_list<std::string_view> allowed);
// The array at `where` (throws unless it is an array).
const nlohmann::json& array(const nlohmann::json& v, const Where& where);
// Member `key` of object `obj` (at `where`); throws "<where>/<key>: is missing".
const nlohmann::json& member(const nlohmann::json& obj, const Where& where, std::string_view key);
// Member `key` of object `obj` (at `where`), or nullptr when it has none (an optional field).
const nlohmann::json* find(const nlohmann::json& obj, const Where& where, std::string_view key);
// A finite number.
double number(const nlohmann::json& v, const Where& where);
// A finite number within [lo, hi] (either bound may be infinite).
double number(const nlohmann::json& v, const Where& where, double lo, double hi);
// A whole number within [lo, hi] (a float with an integral value counts).
std::int64_t integer(const nlohmann::json& v, const Where& where, std::int64_t lo, std::int64_t hi);
// A whole number 0..2^64-1 (seeds).
std::uint64_t unsignedInteger(const nlohmann::json& v, const Where& where);
// A positive finite number (e.g. a resolution).
double positive(const nlohmann::json& v, const Where& where);
// A string.
const std::string& string(const nlohmann::json& v, const Where& where);
// true or false.
bool boolean(const nlohmann::json& v, const Where& where);

// Parses text; a syntax error throws the source's error with the byte offset, line and column of
// nlohmann's report (line set on the error); any other nlohmann exception (out_of_range for
// 1e400, ...) an error naming the file. Nothing nlohmann throws escapes.
nlohmann::json parse(std::string_view text, const Source& source);
// Throws the source's error for nlohmann's parse_error at byte `position` of text.
[[noreturn]] void failParse(std::string_view text, const Source& source, std::size_t position,
                            const std::string& nlohmann_message);

}  // namespace augmap::json_fields
