#include "sources/no_return_detector.h"

#include <cmath>
#include <cstdio>

namespace augmap {

namespace {
// A value is the no-return marker when it holds at least this share of all readings, recurs
// this many times more often than the most frequent other range, has at most this share of
// readings beyond it, and the log shows at least this many distinct ranges besides it (a
// synthetic log of constant ranges is not a laser that saw nothing).
constexpr double kMinShare = 0.01;
constexpr double kDominance = 20.0;
constexpr double kMaxBeyond = 0.005;
constexpr std::size_t kMinDistinct = 20;

std::int32_t toMillimetres(float r) {
    return static_cast<std::int32_t>(std::lround(static_cast<double>(r) * 1000.0));
}
}  // namespace

bool NoReturnDetector::observe(std::span<const float> ranges, float range_max) {
    if (m_value) return false;
    for (const float r : ranges) {
        if (!(r > 0.0f) || !(r < range_max)) continue;  // NaN, zero and cut readings
        ++m_counts[toMillimetres(r)];
        ++m_readings;
    }
    ++m_scans;
    if (m_scans < m_first || (m_scans - m_first) % m_every != 0) return false;
    return check();
}

bool NoReturnDetector::check() {
    if (m_readings == 0 || m_counts.size() < kMinDistinct + 1) return false;
    std::int32_t top = 0;
    std::uint64_t top_count = 0, second = 0;
    for (const auto& [mm, c] : m_counts) {
        if (c > top_count) {
            second = top_count;
            top_count = c;
            top = mm;
        } else if (c > second) {
            second = c;
        }
    }
    std::uint64_t beyond = 0;
    for (const auto& [mm, c] : m_counts)
        if (mm > top) beyond += c;
    const double n = static_cast<double>(m_readings);
    if (static_cast<double>(top_count) < kMinShare * n ||
        static_cast<double>(top_count) < kDominance * static_cast<double>(second) ||
        static_cast<double>(beyond) > kMaxBeyond * n)
        return false;
    m_value = static_cast<float>(top) / 1000.0f;
    m_value_mm = top;
    m_value_count = top_count;
    m_runner_up = second;
    m_beyond = beyond;
    m_seen_at = m_readings;
    m_scans_at = m_scans;
    m_counts.clear();
    return true;
}

std::size_t NoReturnDetector::apply(std::span<float> ranges, float range_max) const {
    if (!m_value) return 0;
    std::size_t n = 0;
    for (float& r : ranges) {
        if (r > 0.0f && r < range_max && toMillimetres(r) == m_value_mm) {
            r = range_max;
            ++n;
        }
    }
    return n;
}

std::string NoReturnDetector::description() const {
    if (!m_value) return {};
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "no-return value %.3f m: %llu of %llu readings in the first %zu scans (the most "
                  "frequent other range %llu times, %llu readings beyond it); read as no return",
                  static_cast<double>(*m_value), static_cast<unsigned long long>(m_value_count),
                  static_cast<unsigned long long>(m_seen_at), m_scans_at,
                  static_cast<unsigned long long>(m_runner_up),
                  static_cast<unsigned long long>(m_beyond));
    return buf;
}

}  // namespace augmap
