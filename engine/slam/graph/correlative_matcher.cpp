#include "slam/graph/correlative_matcher.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace augmap {

namespace {

struct Candidate {
    int angle = 0;
    int ix = 0, iy = 0;
    double score = 0.0;
};

struct Rotated {
    std::vector<int> cx, cy;
};

double scoreCells(const LikelihoodField& f, const Rotated& r, int h, int ix, int iy) {
    double s = 0.0;
    const std::size_t n = r.cx.size();
    for (std::size_t k = 0; k < n; ++k) s += f.atLevel(h, r.cx[k] + ix, r.cy[k] + iy);
    return s / static_cast<double>(n);
}

}  // namespace

int levelsFor(double xy, double resolution) {
    const int cells = 2 * static_cast<int>(std::ceil(xy / resolution)) + 1;
    int levels = 1;
    while (levels < 8 && (1 << (levels - 1)) < cells / 2) ++levels;
    return levels;
}

double scoreAt(const LikelihoodField& field, std::span<const Point2> points, const Pose2D& pose) {
    if (points.empty()) return 0.0;
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    double sum = 0.0;
    for (const Point2& p : points)
        sum += field.interpolated(pose.x + c * p.x - s * p.y, pose.y + s * p.x + c * p.y);
    return sum / static_cast<double>(points.size());
}

Curvature translationCurvature(const LikelihoodField& field, std::span<const Point2> points,
                               const Pose2D& pose, double h) {
    auto f = [&](double dx, double dy) {
        return scoreAt(field, points, {pose.x + dx, pose.y + dy, pose.theta});
    };
    const double c = f(0, 0);
    Curvature k;
    k.xx = -(f(h, 0) - 2 * c + f(-h, 0)) / (h * h);
    k.yy = -(f(0, h) - 2 * c + f(0, -h)) / (h * h);
    k.xy = -(f(h, h) - f(h, -h) - f(-h, h) + f(-h, -h)) / (4 * h * h);
    return k;
}

CorrelativeResult matchCorrelative(const LikelihoodField& field, std::span<const Point2> points,
                                   const Pose2D& init, const MatchWindow& window,
                                   double min_score) {
    CorrelativeResult out;
    if (points.empty() || field.empty()) return out;
    const double res = field.resolution(), inv = 1.0 / res;
    // Angular step: the farthest point moves about one cell (Cartographer's rule).
    double dmax = 0.0;
    for (const Point2& p : points) dmax = std::max(dmax, std::hypot(p.x, p.y));
    dmax = std::max(dmax, 2.0 * res);
    const double astep =
        std::max(1e-4, std::acos(std::clamp(1.0 - res * res / (2.0 * dmax * dmax), -1.0, 1.0)));
    const int na = static_cast<int>(std::ceil(window.theta / astep));
    const int wc = static_cast<int>(std::ceil(window.xy / res));
    const int top = std::min(field.levels(), levelsFor(window.xy, res)) - 1;

    std::vector<Rotated> rot(static_cast<std::size_t>(2 * na + 1));
    for (int a = -na; a <= na; ++a) {
        const double th = init.theta + a * astep;
        const double c = std::cos(th), s = std::sin(th);
        Rotated& r = rot[static_cast<std::size_t>(a + na)];
        r.cx.reserve(points.size());
        r.cy.reserve(points.size());
        for (const Point2& p : points) {
            r.cx.push_back(static_cast<int>(std::floor((init.x + c * p.x - s * p.y) * inv)));
            r.cy.push_back(static_cast<int>(std::floor((init.y + s * p.x + c * p.y) * inv)));
        }
    }
    // The prior's factor of a block of offsets: its largest value, at the block's offset nearest
    // to zero (so that bounds stay bounds).
    const double tcost = window.translation_cost * res * res, rcost = window.rotation_cost;
    auto nearest = [](int lo, int size) {
        return lo > 0 ? lo : (lo + size - 1 < 0 ? lo + size - 1 : 0);
    };
    auto prior = [&](int a, int ix, int iy, int size) {
        if (tcost == 0.0 && rcost == 0.0) return 1.0;
        const double nx = nearest(ix, size), ny = nearest(iy, size), th = (a - na) * astep;
        return std::exp(-(tcost * (nx * nx + ny * ny) + rcost * th * th));
    };
    // Depth-first branch and bound: children in descending score, pruned by the best leaf.
    double best = min_score;
    Candidate best_c;
    bool found = false;
    const int block = 1 << top;
    std::vector<Candidate> roots;
    for (int a = 0; a < 2 * na + 1; ++a)
        for (int ix = -wc; ix <= wc; ix += block)
            for (int iy = -wc; iy <= wc; iy += block)
                roots.push_back({a, ix, iy,
                                 scoreCells(field, rot[static_cast<std::size_t>(a)], top, ix, iy) *
                                     prior(a, ix, iy, block)});
    auto byScore = [](const Candidate& l, const Candidate& r) {
        if (l.score != r.score) return l.score > r.score;
        if (l.angle != r.angle) return l.angle < r.angle;
        if (l.ix != r.ix) return l.ix < r.ix;
        return l.iy < r.iy;
    };
    std::sort(roots.begin(), roots.end(), byScore);
    auto search = [&](auto&& self, const std::vector<Candidate>& cands, int h) -> void {
        for (const Candidate& c : cands) {
            if (c.score <= best) return;  // sorted: the rest are no better
            if (h == 0) {
                best = c.score;
                best_c = c;
                found = true;
                continue;
            }
            const int s = 1 << (h - 1);
            std::vector<Candidate> kids;
            for (int dx = 0; dx < 2; ++dx)
                for (int dy = 0; dy < 2; ++dy) {
                    const int ix = c.ix + dx * s, iy = c.iy + dy * s;
                    if (ix > wc || iy > wc) continue;
                    kids.push_back(
                        {c.angle, ix, iy,
                         scoreCells(field, rot[static_cast<std::size_t>(c.angle)], h - 1, ix, iy) *
                             prior(c.angle, ix, iy, s)});
                }
            std::sort(kids.begin(), kids.end(), byScore);
            self(self, kids, h - 1);
        }
    };
    search(search, roots, top);
    if (!found) return out;
    Pose2D p{init.x + best_c.ix * res, init.y + best_c.iy * res,
             normalizeAngle(init.theta + (best_c.angle - na) * astep)};
    // Refinement below the cell size and the angular step on the interpolated field.
    auto total = [&](const Pose2D& q) {
        const double dx = q.x - init.x, dy = q.y - init.y,
                     dt = normalizeAngle(q.theta - init.theta);
        return scoreAt(field, points, q) *
               std::exp(-(window.translation_cost * (dx * dx + dy * dy) +
                          window.rotation_cost * dt * dt));
    };
    double score = total(p);
    double lstep = res / 2, tstep = astep / 2;
    for (int it = 0; it < 4; ++it) {
        bool moved = true;
        for (int guard = 0; moved && guard < 20; ++guard) {
            moved = false;
            const Pose2D steps[6] = {{lstep, 0, 0},  {-lstep, 0, 0}, {0, lstep, 0},
                                     {0, -lstep, 0}, {0, 0, tstep},  {0, 0, -tstep}};
            for (const Pose2D& d : steps) {
                const Pose2D q{p.x + d.x, p.y + d.y, normalizeAngle(p.theta + d.theta)};
                const double sq = total(q);
                if (sq > score) {
                    score = sq;
                    p = q;
                    moved = true;
                }
            }
        }
        lstep /= 2;
        tstep /= 2;
    }
    out.found = true;
    out.pose = p;
    out.score = score;
    return out;
}

}  // namespace augmap
