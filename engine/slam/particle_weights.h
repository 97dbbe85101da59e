#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace augmap {

// Normalised weights from log weights: w_i = exp(gain * (l_i - max l)) / sum (GMapping's
// smoothing gain = 1 / (ogain * particles)). Uniform if every weight is -inf or NaN.
std::vector<double> normalizeLogWeights(std::span<const double> log_weights, double gain);

// Effective sample size 1 / sum w_i^2 of normalised weights.
double effectiveSampleSize(std::span<const double> weights);

// Low-variance (systematic) resampling: n = weights.size() picks at (u + k) / n, k = 0..n-1,
// over the cumulative weights; u in [0, 1). Returns the chosen indices in ascending order.
std::vector<std::size_t> systematicResample(std::span<const double> weights, double u);

}  // namespace augmap
