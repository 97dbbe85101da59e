#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace augmap {

// A seeded random stream of the simulator. Built on std::mt19937_64 (fully specified by the
// standard) with its own uniform and Gaussian transforms, so a seed gives bit-identical
// readings on every platform and standard library.
class SimRandom {
public:
    // Stream `stream` of the simulation seeded with `seed`; distinct streams are independent.
    SimRandom(std::uint64_t seed, std::uint64_t stream) : m_engine(mix(seed, stream)) {}

    // Uniform in [0, 1).
    double uniform() { return static_cast<double>(m_engine() >> 11) * 0x1.0p-53; }
    // Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    // Standard normal deviate (Box-Muller, one value per call).
    double gaussian() {
        const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
        const double u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    }
    // Normal deviate with the given standard deviation (0 draws nothing and returns 0).
    double gaussian(double sigma) { return sigma > 0.0 ? sigma * gaussian() : 0.0; }
    // True with probability p.
    bool chance(double p) { return p > 0.0 && uniform() < p; }

private:
    // SplitMix64 of (seed, stream): well-spread engine seeds for neighbouring inputs.
    static std::uint64_t mix(std::uint64_t seed, std::uint64_t stream) {
        std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }

    std::mt19937_64 m_engine;
};

}  // namespace augmap
