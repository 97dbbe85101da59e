#include "slam/scan_matcher.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "grid/line_raster.h"

namespace augmap {

namespace {
// GMapping's freeCellRatio: the free-side point lies sqrt(2) cells short of the end point, so
// that it leaves the end cell's 8-neighbourhood even on oblique beams.
constexpr double kFreeCellRatio = std::numbers::sqrt2;

inline int cellIndex(double v, double inv_res) {
    return static_cast<int>(std::floor(v * inv_res));
}
}  // namespace

PreparedScan prepareScan(const LaserScan& scan, const GMappingParams& p) {
    PreparedScan out;
    out.stamp = scan.stamp;
    const Pose2D& lo = scan.laser_offset;
    out.laser_x = lo.x;
    out.laser_y = lo.y;
    out.min_x = out.max_x = lo.x;
    out.min_y = out.max_y = lo.y;
    double max_range = static_cast<double>(scan.range_max);
    if (p.maxRange > 0.0) max_range = std::min(max_range, p.maxRange);
    const double urange = p.maxUrange;
    const double c0 = std::cos(lo.theta), s0 = std::sin(lo.theta);
    auto toBase = [&](double lx, double ly, double* bx, double* by) {
        *bx = lo.x + c0 * lx - s0 * ly;
        *by = lo.y + s0 * lx + c0 * ly;
    };
    int skip = 0;
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
        const double r = static_cast<double>(scan.ranges[i]);
        const bool use_for_match = skip == 0;
        skip = skip >= p.lskip ? 0 : skip + 1;
        if (!std::isfinite(r) || r <= static_cast<double>(scan.range_min) || r <= 0.0 ||
            r >= max_range)
            continue;
        const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
        const double ca = std::cos(a), sa = std::sin(a);
        const bool cropped = r > urange;
        const double d = cropped ? urange : r;
        double ex, ey;
        toBase(d * ca, d * sa, &ex, &ey);
        out.end_x.push_back(ex);
        out.end_y.push_back(ey);
        out.end_hit.push_back(cropped ? 0 : 1);
        out.min_x = std::min(out.min_x, ex);
        out.max_x = std::max(out.max_x, ex);
        out.min_y = std::min(out.min_y, ey);
        out.max_y = std::max(out.max_y, ey);
        if (!cropped && use_for_match) {
            out.hit_x.push_back(ex);
            out.hit_y.push_back(ey);
            double fx, fy;
            const double rf = r - p.delta * kFreeCellRatio;
            toBase(rf * ca, rf * sa, &fx, &fy);
            out.free_x.push_back(fx);
            out.free_y.push_back(fy);
        }
    }
    return out;
}

ScanMatcher::ScanMatcher(const GMappingParams& p)
    : m_res(p.delta),
      m_inv_res(1.0 / p.delta),
      m_kernel(p.kernelSize),
      m_sigma(p.sigma),
      m_lsigma(p.lsigma),
      m_null_likelihood(-0.5 / p.lsigma),
      m_lstep(p.lstep),
      m_astep(p.astep),
      m_iterations(p.iterations) {}

template <bool kScore, bool kLikelihood>
MatchResult ScanMatcher::evaluateImpl(const SharedTileMap& map, const PreparedScan& s,
                                      const Pose2D& pose) const {
    MatchResult out;
    const double c = std::cos(pose.theta), sn = std::sin(pose.theta);
    const std::size_t n = s.hit_x.size();
    const int k = m_kernel;
    for (std::size_t b = 0; b < n; ++b) {
        const double hx = pose.x + c * s.hit_x[b] - sn * s.hit_y[b];
        const double hy = pose.y + sn * s.hit_x[b] + c * s.hit_y[b];
        const double fx = pose.x + c * s.free_x[b] - sn * s.free_y[b];
        const double fy = pose.y + sn * s.free_x[b] + c * s.free_y[b];
        const int ihx = cellIndex(hx, m_inv_res), ihy = cellIndex(hy, m_inv_res);
        const int ifx = cellIndex(fx, m_inv_res), ify = cellIndex(fy, m_inv_res);
        double best = std::numeric_limits<double>::max();
        bool found = false;
        // A window cell (hit side) and its free-side partner both inside one tile each: index
        // the tiles directly (the common case); otherwise look every cell up.
        const int lhx = ihx & kMapTileMask, lhy = ihy & kMapTileMask;
        const int lfx = ifx & kMapTileMask, lfy = ify & kMapTileMask;
        const bool inside = lhx >= k && lhx < kMapTileSize - k && lhy >= k &&
                            lhy < kMapTileSize - k && lfx >= k && lfx < kMapTileSize - k &&
                            lfy >= k && lfy < kMapTileSize - k;
        if (inside) {
            const MapTile* th = map.tileAt(tileOf(ihx), tileOf(ihy));
            if (th) {
                const MapTile* tf = map.tileAt(tileOf(ifx), tileOf(ify));
                for (int dy = -k; dy <= k; ++dy) {
                    for (int dx = -k; dx <= k; ++dx) {
                        const MapCell& cell = th->cells[static_cast<std::size_t>(
                            ((lhy + dy) << kMapTileBits) + lhx + dx)];
                        if (!cell.matchable()) continue;
                        if (tf && !tf->cells[static_cast<std::size_t>(((lfy + dy) << kMapTileBits) +
                                                                      lfx + dx)]
                                       .freeForMatch())
                            continue;
                        const double mx = (ihx + dx + 0.5) * m_res + static_cast<double>(cell.mx);
                        const double my = (ihy + dy + 0.5) * m_res + static_cast<double>(cell.my);
                        const double d2 = (hx - mx) * (hx - mx) + (hy - my) * (hy - my);
                        if (d2 < best) {
                            best = d2;
                            found = true;
                        }
                    }
                }
            }
        } else {
            for (int dy = -k; dy <= k; ++dy) {
                for (int dx = -k; dx <= k; ++dx) {
                    const MapCell* cell = map.cell(ihx + dx, ihy + dy);
                    if (!cell || !cell->matchable()) continue;
                    const MapCell* fcell = map.cell(ifx + dx, ify + dy);
                    if (fcell && !fcell->freeForMatch()) continue;
                    const double mx = (ihx + dx + 0.5) * m_res + static_cast<double>(cell->mx);
                    const double my = (ihy + dy + 0.5) * m_res + static_cast<double>(cell->my);
                    const double d2 = (hx - mx) * (hx - mx) + (hy - my) * (hy - my);
                    if (d2 < best) {
                        best = d2;
                        found = true;
                    }
                }
            }
        }
        if (found) {
            if constexpr (kScore) out.score += std::exp(-best / m_sigma);
            if constexpr (kLikelihood) out.likelihood += -best / m_lsigma;
        } else {
            if constexpr (kLikelihood) out.likelihood += m_null_likelihood;
        }
    }
    return out;
}

MatchResult ScanMatcher::evaluate(const SharedTileMap& map, const PreparedScan& s,
                                  const Pose2D& pose) const {
    return evaluateImpl<true, true>(map, s, pose);
}

double ScanMatcher::score(const SharedTileMap& map, const PreparedScan& s,
                          const Pose2D& pose) const {
    return evaluateImpl<true, false>(map, s, pose).score;
}

double ScanMatcher::likelihood(const SharedTileMap& map, const PreparedScan& s,
                               const Pose2D& pose) const {
    return evaluateImpl<false, true>(map, s, pose).likelihood;
}

double ScanMatcher::optimize(const SharedTileMap& map, const PreparedScan& s, const Pose2D& init,
                             Pose2D* best) const {
    double best_score = -1.0;
    Pose2D current = init;
    double current_score = score(map, s, current);
    double adelta = m_astep, ldelta = m_lstep;
    int refinement = 0;
    do {
        if (best_score >= current_score) {
            ++refinement;
            adelta *= 0.5;
            ldelta *= 0.5;
        }
        best_score = current_score;
        Pose2D best_local = current;
        const Pose2D moves[6] = {
            {current.x + ldelta, current.y, current.theta},
            {current.x - ldelta, current.y, current.theta},
            {current.x, current.y - ldelta, current.theta},
            {current.x, current.y + ldelta, current.theta},
            {current.x, current.y, normalizeAngle(current.theta + adelta)},
            {current.x, current.y, normalizeAngle(current.theta - adelta)},
        };
        for (const Pose2D& m : moves) {
            const double sc = score(map, s, m);
            if (sc > current_score) {
                current_score = sc;
                best_local = m;
            }
        }
        current = best_local;
    } while (current_score > best_score || refinement < m_iterations);
    *best = current;
    return current_score;
}

TileRect ScanMatcher::scanTiles(const PreparedScan& s, const Pose2D& pose) const {
    const double c = std::cos(pose.theta), sn = std::sin(pose.theta);
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (const double bx : {s.min_x, s.max_x}) {
        for (const double by : {s.min_y, s.max_y}) {
            const double wx = pose.x + c * bx - sn * by, wy = pose.y + sn * bx + c * by;
            x0 = std::min(x0, wx);
            x1 = std::max(x1, wx);
            y0 = std::min(y0, wy);
            y1 = std::max(y1, wy);
        }
    }
    return {tileOf(cellIndex(x0, m_inv_res)) - 1, tileOf(cellIndex(y0, m_inv_res)) - 1,
            tileOf(cellIndex(x1, m_inv_res)) + 2, tileOf(cellIndex(y1, m_inv_res)) + 2};
}

void ScanMatcher::registerScan(SharedTileMap& map, const PreparedScan& s,
                               const Pose2D& pose) const {
    const double c = std::cos(pose.theta), sn = std::sin(pose.theta);
    const double lx = pose.x + c * s.laser_x - sn * s.laser_y;
    const double ly = pose.y + sn * s.laser_x + c * s.laser_y;
    const CellIndex origin{cellIndex(lx, m_inv_res), cellIndex(ly, m_inv_res)};
    thread_local std::vector<CellIndex> ray;
    for (std::size_t b = 0; b < s.end_x.size(); ++b) {
        const double ex = pose.x + c * s.end_x[b] - sn * s.end_y[b];
        const double ey = pose.y + sn * s.end_x[b] + c * s.end_y[b];
        const CellIndex end{cellIndex(ex, m_inv_res), cellIndex(ey, m_inv_res)};
        traceRay(origin, end, ray);
        for (const CellIndex& cell : ray) map.writable(cell.x, cell.y).pass();
        if (s.end_hit[b]) {
            const float ox = static_cast<float>(ex - (end.x + 0.5) * m_res);
            const float oy = static_cast<float>(ey - (end.y + 0.5) * m_res);
            map.writable(end.x, end.y).hit(ox, oy);
        }
    }
}

}  // namespace augmap
