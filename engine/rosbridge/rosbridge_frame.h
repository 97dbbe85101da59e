#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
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

// Reassembles rosbridge "fragment" operations ({"op":"fragment","id","data","num","total"})
// into the text of the frame they carry. Memory is bounded by what was received: parts are kept
// as they arrive (not as a table of `total` slots a tiny frame could claim), each part counts
// kPartOverhead bytes besides its data against `max_bytes`, and at most `max_sets` unfinished
// sets are kept. Not thread-safe: one per client.
class FragmentAssembler {
public:
    static constexpr std::size_t kPartOverhead = 64;
    static constexpr std::int64_t kMaxParts = 1'000'000;

    explicit FragmentAssembler(std::size_t max_bytes, std::size_t max_sets = 16)
        : m_max_bytes(max_bytes), m_max_sets(max_sets) {}

    // Takes one fragment operation. Returns the whole text when it completed its set, nullopt
    // while parts are missing. Throws FrameError for a fragment without id, data, num or total,
    // num not below total, a total that changed, too many unfinished sets, or a set larger than
    // max_bytes (the set is then dropped).
    std::optional<std::string> add(const nlohmann::json& doc);
    // Unfinished sets.
    std::size_t pending() const { return m_sets.size(); }
    // Bytes held by the unfinished sets (data plus kPartOverhead per part).
    std::size_t heldBytes() const;

private:
    struct Set {
        std::int64_t total = 0;
        std::map<std::int64_t, std::string> parts;  // by num
        std::size_t bytes = 0;
    };
    std::size_t m_max_bytes;
    std::size_t m_max_sets;
    std::map<std::string, Set> m_sets;  // by fragment id
};

}  // namespace augmap::ros
