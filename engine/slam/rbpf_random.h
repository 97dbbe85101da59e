#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

namespace augmap {

// A small deterministic generator (xoshiro256**, seeded by SplitMix64) with portable uniform
// and Gaussian draws, so that runs repeat bit for bit across platforms and thread counts.
class RbpfRng {
public:
    // A stream determined by (seed, a, b) only, e.g. (seed, scan index, particle index).
    static RbpfRng stream(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
        RbpfRng r;
        std::uint64_t x = seed ^ (a * 0x9E3779B97F4A7C15ULL) ^ (b * 0xC2B2AE3D27D4EB4FULL);
        for (auto& s : r.m_s) s = splitmix(x);
        return r;
    }
    std::uint64_t next() {
        const std::uint64_t result = rotl(m_s[1] * 5, 7) * 9;
        const std::uint64_t t = m_s[1] << 17;
        m_s[2] ^= m_s[0];
        m_s[3] ^= m_s[1];
        m_s[1] ^= m_s[2];
        m_s[0] ^= m_s[3];
        m_s[2] ^= t;
        m_s[3] = rotl(m_s[3], 45);
        return result;
    }
    // Uniform in [0, 1).
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    // Normal with mean 0 and standard deviation sigma (Box-Muller).
    double gaussian(double sigma) {
        if (sigma <= 0.0) return 0.0;
        double u1 = uniform();
        if (u1 < 1e-300) u1 = 1e-300;
        const double u2 = uniform();
        return sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    }

private:
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    static std::uint64_t splitmix(std::uint64_t& x) {
        std::uint64_t z = (x += 0x9E3779B97F4A7C15ULL);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }
    std::uint64_t m_s[4] = {};
};

}  // namespace augmap
