#include "slam/particle_weights.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace augmap {

std::vector<double> normalizeLogWeights(std::span<const double> log_weights, double gain) {
    std::vector<double> w(log_weights.size(), 0.0);
    if (w.empty()) return w;
    double lmax = -std::numeric_limits<double>::infinity();
    for (double l : log_weights)
        if (l > lmax) lmax = l;
    double sum = 0.0;
    if (std::isfinite(lmax)) {
        for (std::size_t i = 0; i < w.size(); ++i) {
            const double l = log_weights[i];
            w[i] = std::isnan(l) ? 0.0 : std::exp(gain * (l - lmax));
            sum += w[i];
        }
    }
    if (!(sum > 0.0)) {
        std::fill(w.begin(), w.end(), 1.0 / static_cast<double>(w.size()));
        return w;
    }
    for (double& x : w) x /= sum;
    return w;
}

double effectiveSampleSize(std::span<const double> weights) {
    double s = 0.0;
    for (double x : weights) s += x * x;
    return s > 0.0 ? 1.0 / s : 0.0;
}

std::vector<std::size_t> systematicResample(std::span<const double> weights, double u) {
    const std::size_t n = weights.size();
    std::vector<std::size_t> out;
    out.reserve(n);
    if (n == 0) return out;
    double total = 0.0;
    for (double x : weights) total += x;
    const double step = total / static_cast<double>(n);
    double target = u * step;
    double cum = weights[0];
    std::size_t i = 0;
    for (std::size_t k = 0; k < n; ++k) {
        while (target >= cum && i + 1 < n) cum += weights[++i];
        out.push_back(i);
        target += step;
    }
    return out;
}

}  // namespace augmap
