#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "grid/grid_info.h"

namespace augmap {

// A point in the plane (world or robot frame, metres).
struct Point2 {
    double x = 0.0, y = 0.0;
};

// A likelihood field on the world cell lattice (cell (i, j) = [i res, (i+1) res) x ...): each cell
// holds exp(-d^2 / 2 sigma^2) for d the distance to the nearest reference point, so a scan
// scores by how close its points fall to the reference. With precomputed levels (max over
// 2^h x 2^h blocks) it bounds whole blocks of translations for branch and bound.
class LikelihoodField {
public:
    LikelihoodField() = default;
    // Field of `points` (world) over their bounding box plus `margin` metres.
    LikelihoodField(double resolution, double sigma, std::span<const Point2> points, double margin);

    double resolution() const { return m_res; }
    bool empty() const { return m_w == 0 || m_h == 0; }
    // Value of world cell (cx, cy), 0 outside.
    float at(int cx, int cy) const {
        const int x = cx - m_x0, y = cy - m_y0;
        if (x < 0 || y < 0 || x >= m_w || y >= m_h) return 0.0f;
        return m_v[static_cast<std::size_t>(y) * m_w + x];
    }
    // Bilinear interpolation between cell centres at world point (x, y).
    double interpolated(double x, double y) const;
    // Builds levels 1..levels-1 (level 0 is the field itself).
    void buildLevels(int levels);
    int levels() const { return 1 + static_cast<int>(m_levels.size()); }
    // Max of the field over cells [cx, cx + 2^h) x [cy, cy + 2^h), 0 outside.
    float atLevel(int h, int cx, int cy) const {
        if (h == 0) return at(cx, cy);
        const int x = cx - m_x0 + m_pad, y = cy - m_y0 + m_pad;
        if (x < 0 || y < 0 || x >= m_pw || y >= m_ph) return 0.0f;
        return m_levels[static_cast<std::size_t>(h - 1)][static_cast<std::size_t>(y) * m_pw + x];
    }

private:
    double m_res = kDefaultResolution;
    int m_x0 = 0, m_y0 = 0, m_w = 0, m_h = 0;
    std::vector<float> m_v;
    int m_pad = 0, m_pw = 0, m_ph = 0;  // levels cover [x0 - pad, x0 + w) x [y0 - pad, y0 + h)
    std::vector<std::vector<float>> m_levels;
};

}  // namespace augmap
