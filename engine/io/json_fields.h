#pragma once

// Internal to engine/io: typed access to fields of a parsed JSON document with errors that name
// the source and the field's path (e.g. "info.width is missing").

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "grid/grid_info.h"

namespace augmap::json_fields {

// Where a JSON value came from, for error messages: the source and the dotted path inside it.
struct Where {
    const std::filesystem::path& source;
    std::string path;  // e.g. "info.origin"; empty for the document itself
    // The path of a member of this object.
    Where operator/(std::string_view key) const;
    // The path of an element of this array.
    Where operator[](std::size_t index) const;
    // "info.width" or "the document".
    std::string name() const;
};

// Throws IoError "<where> <problem>".
[[noreturn]] void fail(const Where& where, const std::string& problem);

// The object at `where` (throws unless it is an object).
const nlohmann::json& object(const nlohmann::json& v, const Where& where);
// The array at `where` (throws unless it is an array).
const nlohmann::json& array(const nlohmann::json& v, const Where& where);
// Member `key` of object `obj` (at `where`); throws "<where>.<key> is missing".
const nlohmann::json& member(const nlohmann::json& obj, const Where& where, std::string_view key);
// A finite number.
double number(const nlohmann::json& v, const Where& where);
// A whole number within [lo, hi] (a float with an integral value counts).
std::int64_t integer(const nlohmann::json& v, const Where& where, std::int64_t lo, std::int64_t hi);
// A positive finite number (e.g. a resolution).
double positive(const nlohmann::json& v, const Where& where);
// Members "width" and "height" of obj: whole numbers 0..kMaxGridSide (even when the other is
// 0) whose product is at most kMaxIoCells (checked without overflow). Sets width and height.
void gridSize(const nlohmann::json& obj, const Where& where, int& width, int& height);
// Throws "<where> <GridInfo::geometryError()>" for a geometry no grid may have (a resolution of
// 1e-300, an origin of 1e300, ...).
void geometry(const GridInfo& g, const Where& where);
// A string.
const std::string& string(const nlohmann::json& v, const Where& where);

// Parses text; a syntax error throws IoError with the byte offset, line and column of
// nlohmann's report (line set on the IoError); any other nlohmann exception (out_of_range for
// 1e400, ...) an IoError naming the source. Nothing nlohmann throws escapes.
nlohmann::json parse(std::string_view text, const std::filesystem::path& source);
// Throws IoError for nlohmann's parse_error at byte `position` of text.
[[noreturn]] void failParse(std::string_view text, const std::filesystem::path& source,
                            std::size_t position, const std::string& nlohmann_message);

}  // namespace augmap::json_fields
