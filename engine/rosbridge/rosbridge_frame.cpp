#include "rosbridge/rosbridge_frame.h"

#include <cmath>

namespace augmap::ros {

using nlohmann::json;

Frame parseJsonFrame(std::string_view text) {
    Frame f;
    std::vector<std::int8_t> data;
    bool in_data = false, saw_data = false;
    std::string top_key, msg_key;
    std::size_t index = 0;
    const json::parser_callback_t cb = [&](int depth, json::parse_event_t event, json& parsed) {
        using E = json::parse_event_t;
        switch (event) {
            case E::key:
                if (depth == 1) top_key = parsed.get<std::string>();
                if (depth == 2) msg_key = parsed.get<std::string>();
                return true;
            case E::array_start:
                if (depth == 2 && top_key == "msg" && msg_key == "data" && !saw_data) {
                    in_data = saw_data = true;
                    index = 0;
                }
                return true;
            case E::array_end:
                if (depth == 2 && in_data) in_data = false;
                return true;
            case E::object_start:
                if (depth == 1) msg_key.clear();
                return true;
            case E::value:
                if (!in_data || depth != 3) return true;
                if (f.data_error.empty()) {
                    const bool whole = parsed.is_number_integer() ||
                                       (parsed.is_number_float() &&
                                        std::floor(parsed.get<double>()) == parsed.get<double>());
                    const double v = parsed.is_number() ? parsed.get<double>() : 1e9;
                    if (!whole || v < -128 || v > 127)
                        f.data_error = "msg.data[" + std::to_string(index) +
                                       "] = " + parsed.dump() + " is not an int8";
                    else
                        data.push_back(static_cast<std::int8_t>(v));
                }
                ++index;
                return false;  // not kept in the DOM
            default:
                return true;
        }
    };
    try {
        f.doc = json::parse(text.begin(), text.end(), cb);
    } catch (const json::exception& e) {  // syntax errors, and numbers out of range (1e400)
        throw FrameError(std::string("malformed JSON: ") + e.what());
    }
    if (!f.doc.is_object()) throw FrameError("the frame is not a JSON object");
    if (saw_data) f.data = std::move(data);
    return f;
}

Frame parseCborFrame(std::string_view bytes) {
    Frame f;
    try {
        f.doc = json::from_cbor(bytes.begin(), bytes.end(), true, true,
                                json::cbor_tag_handler_t::store);
    } catch (const json::exception& e) {
        throw FrameError(std::string("malformed CBOR: ") + e.what());
    }
    if (!f.doc.is_object()) throw FrameError("the frame is not a CBOR map");
    return f;
}

std::optional<std::string> stringField(const json& doc, const char* key) {
    auto it = doc.find(key);
    if (it == doc.end() || it->is_null()) return std::nullopt;
    if (!it->is_string()) throw FrameError(std::string("\"") + key + "\" is not a string");
    return it->get<std::string>();
}

std::int64_t integerField(const json& doc, const char* key, std::int64_t fallback, std::int64_t lo,
                          std::int64_t hi) {
    auto it = doc.find(key);
    if (it == doc.end() || it->is_null()) return fallback;
    if (!it->is_number()) throw FrameError(std::string("\"") + key + "\" is not a number");
    const double v = it->get<double>();
    if (!(v >= static_cast<double>(lo) && v <= static_cast<double>(hi)) || std::floor(v) != v)
        throw FrameError(std::string("\"") + key + "\" must be a whole number in " +
                         std::to_string(lo) + ".." + std::to_string(hi));
    return static_cast<std::int64_t>(v);
}

std::optional<std::string> FragmentAssembler::add(const json& doc) {
    const std::string id = stringField(doc, "id").value_or("");
    const std::int64_t total = integerField(doc, "total", -1, 1, kMaxParts);
    const std::int64_t num = integerField(doc, "num", -1, 0, kMaxParts);
    std::optional<std::string> data = stringField(doc, "data");
    if (total < 1 || num < 0 || !data) throw FrameError("a fragment needs id, data, num and total");
    if (num >= total) throw FrameError("fragment num is not below total");
    auto it = m_sets.find(id);
    if (it == m_sets.end()) {
        if (m_sets.size() >= m_max_sets) throw FrameError("too many unfinished fragment sets");
        it = m_sets.emplace(id, Set{}).first;
        it->second.total = total;
    }
    Set& set = it->second;
    if (set.total != total) {
        m_sets.erase(it);
        throw FrameError("fragment " + id + ": total changed");
    }
    if (!set.parts.count(num)) {
        set.bytes += data->size() + kPartOverhead;
        if (set.bytes > m_max_bytes) {
            const std::size_t n = set.bytes;
            m_sets.erase(it);
            throw FrameError("fragments " + id + ": message of " + std::to_string(n) +
                             " bytes is larger than the limit of " +
                             std::to_string(m_max_bytes) + " bytes");
        }
        set.parts.emplace(num, std::move(*data));
    }
    if (static_cast<std::int64_t>(set.parts.size()) < set.total) return std::nullopt;
    std::string whole;
    whole.reserve(set.bytes);
    for (const auto& [n, part] : set.parts) whole += part;
    m_sets.erase(it);
    return whole;
}

std::size_t FragmentAssembler::heldBytes() const {
    std::size_t n = 0;
    for (const auto& [id, set] : m_sets) n += set.bytes;
    return n;
}

}  // namespace augmap::ros
