#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace augmap::ros {

// One rosbridge v2 operation as received. For a JSON "publish", the numbers of msg.data are
// pulled out while parsing into `data` (an OccupancyGrid's cells would otherwise cost a DOM node
// each); msg.data is then left as an empty array.
struct Frame {
    nlohmann::json doc;
    std::optional<std::vector<std::int8_t>> data;
    std::string data_error;  // set when msg.data held a value that is not an int8
};

// A frame that is not valid JSON / CBOR, or not an object. what() says where.
class FrameError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Parses a text frame. Throws FrameError.
Frame parseJsonFrame(std::string_view text);
// Parses a binary frame (CBOR; typed arrays kept as binary values with their tag as subtype).
// Throws FrameError.
Frame parseCborFrame(std::string_view bytes);

// A string member of the frame, or nullopt when absent. Throws FrameError when not a string.
std::optional<std::string> stringField(const nlohmann::json& doc, const char* key);
// A whole-number member within lo..hi, or `fallback` when absent or null. Throws FrameError.
std::int64_t integerField(const nlohmann::json& doc, const char* key, std::int64_t fallback,
                          std::int64_t lo, std::int64_t hi);

}  // namespace augmap::ros
