#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>

namespace augmap {

// Finds a log's "no return" value when it is a fixed range below the range cut (some lasers
// log 50 m or 51.15 m for a beam that saw nothing): a range that recurs far more often than
// any real distance, with (almost) nothing beyond it. Ranges are compared to the millimetre.
class NoReturnDetector {
public:
    // Scans to see before the first verdict; later scans are checked every `check_every`.
    explicit NoReturnDetector(std::size_t first_verdict = 100, std::size_t check_every = 100)
        : m_first(first_verdict), m_every(check_every) {}

    // Counts a scan's ranges below `range_max` (the cut). Returns true when this scan made the
    // detector find the value (once per detector).
    bool observe(std::span<const float> ranges, float range_max);
    // True once enough scans were seen for a first verdict (or the value was found).
    bool settled() const { return m_value.has_value() || m_scans >= m_first; }
    // The detected no-return range, metres.
    std::optional<float> value() const { return m_value; }
    // Sets every range equal to the detected value to `range_max` (no return); returns how many.
    std::size_t apply(std::span<float> ranges, float range_max) const;
    // "no-return value 50.000 m: ..." with the evidence, once a value was found.
    std::string description() const;

private:
    bool check();

    std::size_t m_first, m_every;
    std::size_t m_scans = 0;
    std::uint64_t m_readings = 0;
    std::unordered_map<std::int32_t, std::uint32_t> m_counts;  // by range in millimetres
    std::optional<float> m_value;
    std::int32_t m_value_mm = 0;
    std::uint64_t m_value_count = 0, m_runner_up = 0, m_beyond = 0, m_seen_at = 0;
    std::size_t m_scans_at = 0;
};

}  // namespace augmap
