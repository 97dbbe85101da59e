#include "slam/graph/likelihood_field.h"

#include <algorithm>
#include <cmath>

namespace augmap {

LikelihoodField::LikelihoodField(double resolution, double sigma, std::span<const Point2> points,
                                 double margin)
    : m_res(resolution) {
    if (points.empty()) return;
    double min_x = points[0].x, max_x = points[0].x, min_y = points[0].y, max_y = points[0].y;
    for (const Point2& p : points) {
        min_x = std::min(min_x, p.x);
        max_x = std::max(max_x, p.x);
        min_y = std::min(min_y, p.y);
        max_y = std::max(max_y, p.y);
    }
    const double inv = 1.0 / resolution;
    m_x0 = static_cast<int>(std::floor((min_x - margin) * inv));
    m_y0 = static_cast<int>(std::floor((min_y - margin) * inv));
    m_w = static_cast<int>(std::floor((max_x + margin) * inv)) - m_x0 + 1;
    m_h = static_cast<int>(std::floor((max_y + margin) * inv)) - m_y0 + 1;
    m_v.assign(static_cast<std::size_t>(m_w) * m_h, 0.0f);
    // Kernel of the Gaussian on cell offsets, cut at 3 sigma.
    const int r = std::max(1, static_cast<int>(std::ceil(3.0 * sigma * inv)));
    const int k = 2 * r + 1;
    std::vector<float> kernel(static_cast<std::size_t>(k) * k);
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
            const double d2 = (dx * dx + dy * dy) * resolution * resolution;
            kernel[static_cast<std::size_t>(dy + r) * k + (dx + r)] =
                static_cast<float>(std::exp(-d2 / (2.0 * sigma * sigma)));
        }
    for (const Point2& p : points) {
        const int cx = static_cast<int>(std::floor(p.x * inv)) - m_x0;
        const int cy = static_cast<int>(std::floor(p.y * inv)) - m_y0;
        const int ylo = std::max(0, cy - r), yhi = std::min(m_h - 1, cy + r);
        const int xlo = std::max(0, cx - r), xhi = std::min(m_w - 1, cx + r);
        for (int y = ylo; y <= yhi; ++y) {
            float* row = &m_v[static_cast<std::size_t>(y) * m_w];
            // The kernel row of y; column x - cx + r is within 0..k-1 for every x of the span
            // (an offset row pointer, krow[x] with krow = row start - (cx - r), points outside
            // the kernel: undefined behaviour UBSan reports).
            const float* krow = kernel.data() + static_cast<std::size_t>(y - cy + r) * k;
            for (int x = xlo; x <= xhi; ++x) row[x] = std::max(row[x], krow[x - cx + r]);
        }
    }
}

double LikelihoodField::interpolated(double x, double y) const {
    const double fx = x / m_res - 0.5, fy = y / m_res - 0.5;
    const int ix = static_cast<int>(std::floor(fx)), iy = static_cast<int>(std::floor(fy));
    const double ax = fx - ix, ay = fy - iy;
    return (1 - ay) * ((1 - ax) * at(ix, iy) + ax * at(ix + 1, iy)) +
           ay * ((1 - ax) * at(ix, iy + 1) + ax * at(ix + 1, iy + 1));
}

void LikelihoodField::buildLevels(int levels) {
    m_levels.clear();
    if (levels <= 1 || empty()) return;
    m_pad = 1 << (levels - 1);
    m_pw = m_w + m_pad;
    m_ph = m_h + m_pad;
    // Level h-1 padded on the low side; level h = max of four level h-1 values s apart.
    std::vector<float> prev(static_cast<std::size_t>(m_pw) * m_ph, 0.0f);
    for (int y = 0; y < m_h; ++y)
        std::copy_n(&m_v[static_cast<std::size_t>(y) * m_w], m_w,
                    &prev[static_cast<std::size_t>(y + m_pad) * m_pw + m_pad]);
    for (int h = 1; h < levels; ++h) {
        const int s = 1 << (h - 1);
        std::vector<float> cur(prev.size(), 0.0f);
        for (int y = 0; y < m_ph; ++y) {
            const float* r0 = &prev[static_cast<std::size_t>(y) * m_pw];
            const float* r1 =
                y + s < m_ph ? &prev[static_cast<std::size_t>(y + s) * m_pw] : nullptr;
            float* out = &cur[static_cast<std::size_t>(y) * m_pw];
            for (int x = 0; x < m_pw; ++x) {
                float v = r0[x];
                if (x + s < m_pw) v = std::max(v, r0[x + s]);
                if (r1) {
                    v = std::max(v, r1[x]);
                    if (x + s < m_pw) v = std::max(v, r1[x + s]);
                }
                out[x] = v;
            }
        }
        m_levels.push_back(cur);
        prev = std::move(cur);
    }
}

}  // namespace augmap
