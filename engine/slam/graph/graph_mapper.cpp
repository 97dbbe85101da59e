#include "slam/graph/graph_mapper.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "slam/graph/correlative_matcher.h"
#include "slam/scan_matcher.h"

namespace augmap {

namespace {

double dist(const Pose2D& a, const Pose2D& b) {
    return std::hypot(a.x - b.x, a.y - b.y);
}

Point2 apply(const Pose2D& p, const Point2& q) {
    const double c = std::cos(p.theta), s = std::sin(p.theta);
    return {p.x + c * q.x - s * q.y, p.y + s * q.x + c * q.y};
}

}  // namespace

GraphMapper::GraphMapper(const GraphParams& params)
    : m_params(params), m_map(params.resolution, params.occ_thresh) {
    if (params.local_min_score > 1.0 || params.loop_min_score > 1.0 || params.resolution <= 0.0)
        throw std::invalid_argument("GraphMapper: scores must be <= 1, resolution > 0");
    m_graph.setHuberWidth(params.loop_huber);
}

NodeScan GraphMapper::prepare(const LaserScan& scan) const {
    GMappingParams g;
    g.maxRange = m_params.max_range;
    g.maxUrange = m_params.map_range;
    g.lskip = 0;
    g.delta = m_params.resolution;
    const PreparedScan ps = prepareScan(scan, g);
    NodeScan n;
    n.laser = {ps.laser_x, ps.laser_y};
    n.ends.reserve(ps.end_x.size());
    for (std::size_t i = 0; i < ps.end_x.size(); ++i) n.ends.push_back({ps.end_x[i], ps.end_y[i]});
    n.hit = ps.end_hit;
    // Matching points: hits within match_range, and short of the sensor's range by a margin (a
    // hit at the edge of the range has no map to fall on yet: scoring it would pull the match
    // back along a corridor), thinned to one per half cell of arc.
    const double min_gap = 0.5 * m_params.resolution;
    const double reach =
        std::min(m_params.match_range, static_cast<double>(scan.range_max) - m_params.match_margin);
    for (std::size_t i = 0; i < ps.hit_x.size(); ++i) {
        const Point2 p{ps.hit_x[i], ps.hit_y[i]};
        if (std::hypot(p.x - ps.laser_x, p.y - ps.laser_y) > reach) continue;
        if (!n.match.empty() &&
            std::hypot(p.x - n.match.back().x, p.y - n.match.back().y) < min_gap)
            continue;
        n.match.push_back(p);
    }
    return n;
}

double GraphMapper::pathBetween(std::size_t a, std::size_t b) const {
    return std::abs(m_path[b] - m_path[a]);
}

std::vector<Point2> GraphMapper::worldPoints(std::size_t first, std::size_t last,
                                             std::size_t skip_from, const Pose2D& around,
                                             double range) const {
    std::vector<Point2> pts;
    const double inv = 1.0 / m_params.resolution;
    const auto& forced = m_map.forced();
    for (std::size_t i = first; i <= last && i < m_scans.size(); ++i) {
        if (i >= skip_from) break;
        const Pose2D& p = m_graph.pose(i);
        // Every hit of the node (to the full drawing range) is a reference point, and so is
        // the surface between two neighbouring hits close enough to be one surface: far from
        // the sensor the beams hit a wall sparsely, and a dotted wall would pull matches
        // towards where the reference is dense.
        const NodeScan& ns = m_scans[i];
        auto keep = [&](const Point2& w) {
            if (std::hypot(w.x - around.x, w.y - around.y) > range) return;
            if (!forced.empty()) {
                // The operator forced this cell free (a chair erased): not a reference point.
                auto f = forced.find({static_cast<std::int64_t>(std::floor(w.x * inv)),
                                      static_cast<std::int64_t>(std::floor(w.y * inv))});
                if (f != forced.end() && f->second < kOccupiedThreshold) return;
            }
            pts.push_back(w);
        };
        const double step = m_params.resolution;
        for (std::size_t b = 0; b < ns.ends.size(); ++b) {
            if (!ns.hit[b]) continue;
            const Point2 w = apply(p, ns.ends[b]);
            keep(w);
            if (b + 1 < ns.ends.size() && ns.hit[b + 1]) {
                const Point2 q = apply(p, ns.ends[b + 1]);
                const double d = std::hypot(q.x - w.x, q.y - w.y);
                if (d > step && d < m_params.fill_gap) {
                    const int n = static_cast<int>(d / step);
                    for (int k = 1; k < n; ++k) {
                        const double t = static_cast<double>(k) / n;
                        keep({w.x + t * (q.x - w.x), w.y + t * (q.y - w.y)});
                    }
                }
            }
        }
    }
    return pts;
}

void GraphMapper::addForcedPoints(std::vector<Point2>& pts, const Pose2D& around,
                                  double range) const {
    const double res = m_params.resolution;
    // Forced cells in a fixed order (the hash map's order is not part of the result).
    std::vector<Point2> add;
    for (const auto& [cell, v] : m_map.forced()) {
        if (v < kOccupiedThreshold) continue;
        const Point2 w{(static_cast<double>(cell.x) + 0.5) * res,
                       (static_cast<double>(cell.y) + 0.5) * res};
        if (std::hypot(w.x - around.x, w.y - around.y) <= range) add.push_back(w);
    }
    for (const Point2& w : m_prior_points)
        if (std::hypot(w.x - around.x, w.y - around.y) <= range) add.push_back(w);
    std::sort(add.begin(), add.end(),
              [](const Point2& a, const Point2& b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
    pts.insert(pts.end(), add.begin(), add.end());
}

std::array<double, 3> GraphMapper::matchWeight(const LikelihoodField& field, const NodeScan& ns,
                                               const Pose2D& pose) const {
    // The score's curvature in the node's frame: the direction it pins down best gets
    // seq_sigma_xy, the weakest one up to seq_anisotropy times that (a bare corridor's length).
    const Curvature w = translationCurvature(field, ns.match, pose, m_params.resolution);
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    // H_node = R^T H_world R.
    const double a = c * c * w.xx + 2 * c * s * w.xy + s * s * w.yy;
    const double b = -c * s * w.xx + (c * c - s * s) * w.xy + c * s * w.yy;
    const double d = s * s * w.xx - 2 * c * s * w.xy + c * c * w.yy;
    const double mean = 0.5 * (a + d), dev = std::hypot(0.5 * (a - d), b);
    const double lmax = mean + dev, lmin = mean - dev;
    if (!(lmax > 0.0)) return {0.0, 0.0, 0.0};  // no curvature: isotropic sigma
    const double floor = lmax / (m_params.seq_anisotropy * m_params.seq_anisotropy);
    // Eigenvectors of [a b; b d]; information = (1/sigma^2) (H clamped) / lmax.
    const double ang = 0.5 * std::atan2(2 * b, a - d);
    const double ca = std::cos(ang), sa = std::sin(ang);
    const double l1 = lmax / lmax, l2 = std::max(lmin, floor) / lmax;
    const double k = 1.0 / (m_params.seq_sigma_xy * m_params.seq_sigma_xy);
    const double i00 = k * (l1 * ca * ca + l2 * sa * sa), i01 = k * (l1 - l2) * ca * sa,
                 i11 = k * (l1 * sa * sa + l2 * ca * ca);
    // Upper Cholesky: I = L^T L with L = [l00 l01; 0 l11].
    const double l00 = std::sqrt(i00), l01 = i01 / l00;
    return {l00, l01, std::sqrt(std::max(1e-12, i11 - l01 * l01))};
}

std::optional<Pose2D> GraphMapper::matchBetweenNodes(const NodeScan& ns, const Pose2D& odom) const {
    if (m_between_field.empty() || m_graph.nodeCount() == 0) return std::nullopt;
    const std::size_t last = m_graph.nodeCount() - 1;
    const Pose2D rel = m_node_odom[last].between(odom);
    const CorrelativeResult r =
        matchCorrelative(m_between_field, ns.match, m_between_anchor.compose(rel),
                         {m_params.local_window, m_params.local_angle,
                          m_params.local_translation_cost, m_params.local_rotation_cost},
                         m_params.local_min_score);
    if (!r.found) return std::nullopt;
    return m_between_anchor.between(r.pose);
}

bool GraphMapper::addScan(const LaserScan& scan) {
    m_corrected.reset();
    NodeScan ns = prepare(scan);
    if (m_graph.nodeCount() == 0) {
        m_graph.addNode(m_start_pose);
        m_node_stamp.push_back(scan.stamp);
        m_node_odom.push_back(scan.odom);
        m_path.push_back(0.0);
        m_map.draw(ns, m_start_pose, +1);
        m_drawn.push_back(m_start_pose);
        m_scans.push_back(std::move(ns));
        m_records.push_back({scan.stamp, scan.odom, 0, Pose2D{}});
        m_last_odom = scan.odom;
        ++m_updates;
        return true;
    }
    const Pose2D step = m_last_odom.between(scan.odom);
    m_last_odom = scan.odom;
    m_moved += std::hypot(step.x, step.y);
    m_turned += std::abs(step.theta);
    const std::size_t last = m_graph.nodeCount() - 1;
    const bool due =
        m_force_node || m_moved >= m_params.node_distance || m_turned >= m_params.node_angle;
    if (!due) {
        m_records.push_back({scan.stamp, scan.odom, last, matchBetweenNodes(ns, scan.odom)});
        return false;
    }
    m_force_node = false;
    const double moved = m_moved;
    m_moved = m_turned = 0.0;
    const Pose2D predicted = m_graph.pose(last).compose(m_node_odom[last].between(scan.odom));

    // Scan to local map: the recent nodes' points plus the operator's forced cells.
    const std::size_t first = last + 1 >= static_cast<std::size_t>(m_params.local_nodes)
                                  ? last + 1 - static_cast<std::size_t>(m_params.local_nodes)
                                  : 0;
    const double range = m_params.match_range + m_params.local_window * m_params.wide_factor;
    std::vector<Point2> ref = worldPoints(first, last, last + 1, predicted, range);
    addForcedPoints(ref, predicted, range);
    const double wide = m_params.local_window * m_params.wide_factor;
    LikelihoodField field(m_params.resolution, m_params.field_sigma, ref, wide + 0.5);
    field.buildLevels(levelsFor(wide, m_params.resolution));
    CorrelativeResult r =
        matchCorrelative(field, ns.match, predicted,
                         {m_params.local_window, m_params.local_angle,
                          m_params.local_translation_cost, m_params.local_rotation_cost},
                         m_params.local_min_score);
    if (!r.found || r.score < m_params.local_retry_score) {
        const CorrelativeResult w =
            matchCorrelative(field, ns.match, predicted,
                             {wide, std::min(3.1, m_params.local_angle * m_params.wide_factor),
                              m_params.local_translation_cost, m_params.local_rotation_cost},
                             std::max(m_params.local_min_score, r.score));
        if (w.found && w.score > r.score) r = w;
    }
    GraphEdge e;
    e.from = last;
    Pose2D pose = predicted;
    if (r.found) {
        pose = r.pose;
        e.sigma_xy = m_params.seq_sigma_xy;
        e.sigma_theta = m_params.seq_sigma_theta;
        if (m_params.seq_anisotropy > 1.0) e.sqrt_info_xy = matchWeight(field, ns, pose);
        m_last_score = r.score;
    } else {
        e.sigma_xy = m_params.odom_sigma_xy;
        e.sigma_theta = m_params.odom_sigma_theta;
        m_last_score = 0.0;
    }
    // The scans until the next node are matched to the same local map, seen from this node.
    if (m_params.match_between_nodes) {
        m_between_field = std::move(field);
        m_between_anchor = pose;
    }
    const std::size_t k = m_graph.addNode(pose);
    e.to = k;
    e.measured = m_graph.pose(last).between(pose);
    m_graph.addEdge(e);
    m_node_stamp.push_back(scan.stamp);
    m_node_odom.push_back(scan.odom);
    m_path.push_back(m_path[last] + std::max(moved, dist(m_graph.pose(last), pose)));
    m_map.draw(ns, pose, +1);
    m_drawn.push_back(pose);
    m_scans.push_back(std::move(ns));
    m_records.push_back({scan.stamp, scan.odom, k, Pose2D{}});
    ++m_updates;
    if (++m_since_loop >= static_cast<std::size_t>(m_params.loop_every)) {
        m_since_loop = 0;
        searchLoop(k);
    }
    return true;
}

void GraphMapper::searchLoop(std::size_t k) {
    const Pose2D& pk = m_graph.pose(k);
    std::size_t best = k;
    double best_d = m_params.loop_radius;
    for (std::size_t j = 0; j < k; ++j) {
        if (pathBetween(j, k) < m_params.loop_min_path) continue;
        const double d = dist(m_graph.pose(j), pk);
        if (d < best_d) {
            best_d = d;
            best = j;
        }
    }
    if (best == k) return;
    ++m_stats.searches;
    const std::size_t j = best;
    const std::size_t lo = j >= static_cast<std::size_t>(m_params.loop_nodes)
                               ? j - static_cast<std::size_t>(m_params.loop_nodes)
                               : 0;
    const std::size_t hi = j + static_cast<std::size_t>(m_params.loop_nodes);
    // Only nodes old enough to be apart from the current chain.
    std::size_t limit = k;
    for (std::size_t i = lo; i < k; ++i)
        if (pathBetween(i, k) < m_params.loop_min_path) {
            limit = i;
            break;
        }
    const double window = std::min(
        m_params.loop_max_window,
        m_params.loop_window + m_params.loop_window_rate *
                                   std::min(pathBetween(j, k), m_path[k] - m_last_closure_path));
    const double range = m_params.match_range + window;
    std::vector<Point2> ref = worldPoints(lo, hi, limit, pk, range);
    if (ref.size() < 20) return;
    LikelihoodField field(m_params.resolution, m_params.field_sigma, ref, window + 0.5);
    field.buildLevels(levelsFor(window, m_params.resolution));
    const CorrelativeResult r = matchCorrelative(
        field, m_scans[k].match, pk, {window, m_params.loop_angle}, m_params.loop_min_score);
    if (!r.found) return;
    ++m_stats.matched;
    // The closure is tied to the reference node nearest to the matched pose.
    std::size_t from = j;
    double fd = std::numeric_limits<double>::infinity();
    for (std::size_t i = lo; i <= hi && i < limit; ++i) {
        const double d = dist(m_graph.pose(i), r.pose);
        if (d < fd) {
            fd = d;
            from = i;
        }
    }
    verifyAndAdd(from, k, m_graph.pose(from).between(r.pose), r.score, ClosureKind::Automatic);
}

std::optional<int> GraphMapper::verifyAndAdd(std::size_t from, std::size_t to,
                                             const Pose2D& measured, double score,
                                             ClosureKind kind) {
    const bool automatic = kind == ClosureKind::Automatic;
    if (automatic && score < m_params.loop_min_score) return std::nullopt;
    // Gate: the closure may move `to` relative to `from` by what drift over the path between
    // them (since the last closure at most) can explain.
    const Pose2D now = m_graph.pose(from).between(m_graph.pose(to));
    const Pose2D innov = now.between(measured);
    const double path =
        std::min(pathBetween(from, to), std::max(0.0, m_path[to] - m_last_closure_path));
    const double gate_t = m_params.gate_translation + m_params.gate_rate * path;
    const double gate_r = 0.15 + 0.2 * m_params.gate_rate * path;
    const double it = std::hypot(innov.x, innov.y), ir = std::abs(innov.theta);
    if (automatic && (it > gate_t || ir > gate_r)) {
        ++m_stats.rejected_gate;
        return std::nullopt;
    }
    GraphEdge e;
    e.from = from;
    e.to = to;
    e.measured = measured;
    e.sigma_xy = m_params.loop_sigma_xy;
    e.sigma_theta = m_params.loop_sigma_theta;
    e.robust = automatic;
    const std::size_t edge = m_graph.addEdge(e);
    // Already consistent: kept without solving now (solved with the next closure that moves).
    const bool small = it < 0.5 * m_params.check_translation && ir < 0.5 * m_params.check_rotation;
    if (small && automatic && ++m_pending >= m_params.optimize_every) {
        optimize();  // the consistent closures gathered so far, all at once
    } else if (!small || !automatic) {
        m_pending = 0;
        const std::vector<Pose2D> before = m_graph.poses();
        std::vector<double> res_before;
        for (const ClosureEntry& c : m_closures) {
            const Pose2D r = m_graph.residual(c.edge);
            res_before.push_back(std::hypot(r.x, r.y));
        }
        // Chain constraints, in their own sigmas: a closure that only fits by tearing the
        // chain somewhere is not consistent with it.
        auto sigmas = [&](std::size_t ed) { return m_graph.residualSigmas(ed); };
        std::vector<double> chain_before(m_graph.edges().size(), 0.0);
        for (std::size_t ed = 0; ed < edge; ++ed)
            if (m_graph.edge(ed).enabled && !m_graph.edge(ed).robust) chain_before[ed] = sigmas(ed);
        m_graph.optimize();
        ++m_stats.optimizations;
        if (automatic) {
            auto bad = [&](std::size_t ed, double allowed_t) {
                const Pose2D r = m_graph.residual(ed);
                return std::hypot(r.x, r.y) > allowed_t ||
                       std::abs(r.theta) > m_params.check_rotation;
            };
            bool reject = bad(edge, m_params.check_translation);
            for (std::size_t c = 0; !reject && c < m_closures.size(); ++c) {
                if (!m_graph.edge(m_closures[c].edge).enabled) continue;
                reject = bad(m_closures[c].edge,
                             std::max(m_params.check_translation, 2.0 * res_before[c]));
            }
            for (std::size_t ed = 0; !reject && ed < edge; ++ed)
                if (m_graph.edge(ed).enabled && !m_graph.edge(ed).robust)
                    reject = sigmas(ed) > std::max(m_params.check_sigmas, 2.0 * chain_before[ed]);
            if (reject) {
                m_graph.setEdgeEnabled(edge, false);
                m_graph.setPoses(before);
                ++m_stats.rejected_residual;
                return std::nullopt;
            }
        }
        redrawMoved();
    }
    if (automatic) ++m_stats.accepted;
    m_last_closure_path = m_path[to];
    const int id = m_next_id++;
    m_closures.push_back({id, edge, score, kind});
    ++m_updates;
    return id;
}

void GraphMapper::optimize() {
    m_pending = 0;
    m_graph.optimize();
    ++m_stats.optimizations;
    redrawMoved();
    ++m_updates;
}

void GraphMapper::redrawMoved() {
    for (std::size_t i = 0; i < m_drawn.size(); ++i) {
        const Pose2D& p = m_graph.pose(i);
        const Pose2D& d = m_drawn[i];
        if (dist(p, d) <= m_params.redraw_translation &&
            std::abs(normalizeAngle(p.theta - d.theta)) <= m_params.redraw_rotation)
            continue;
        m_map.draw(m_scans[i], d, -1);
        m_map.draw(m_scans[i], p, +1);
        m_drawn[i] = p;
        ++m_stats.redrawn_nodes;
    }
}

std::optional<int> GraphMapper::offerClosure(std::size_t from, std::size_t to,
                                             const Pose2D& measured, double score) {
    if (from >= nodeCount() || to >= nodeCount() || from == to) return std::nullopt;
    if (from > to) return offerClosure(to, from, measured.inverse(), score);
    return verifyAndAdd(from, to, measured, score, ClosureKind::Automatic);
}

std::optional<int> GraphMapper::addManualClosure(std::size_t node, const Pose2D& world,
                                                 bool refine) {
    if (node >= nodeCount()) return std::nullopt;
    // Tie to the nearest node that is not a chain neighbour of `node`.
    const std::size_t gap = static_cast<std::size_t>(m_params.local_nodes);
    std::size_t best = node;
    double bd = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < nodeCount(); ++j) {
        if ((j > node ? j - node : node - j) <= gap) continue;
        const double d = dist(m_graph.pose(j), world);
        if (d < bd) {
            bd = d;
            best = j;
        }
    }
    if (best == node) return std::nullopt;
    Pose2D target = world;
    if (refine) {
        const std::size_t n = static_cast<std::size_t>(m_params.loop_nodes);
        const std::size_t lo = best >= n ? best - n : 0;
        std::vector<Point2> ref;
        for (std::size_t i = lo; i <= best + n && i < nodeCount(); ++i) {
            if ((i > node ? i - node : node - i) <= gap) continue;
            const std::vector<Point2> p =
                worldPoints(i, i, nodeCount(), world, m_params.match_range + 0.5);
            ref.insert(ref.end(), p.begin(), p.end());
        }
        if (ref.size() >= 20) {
            LikelihoodField field(m_params.resolution, m_params.field_sigma, ref, 1.0);
            field.buildLevels(levelsFor(0.5, m_params.resolution));
            const CorrelativeResult r = matchCorrelative(field, m_scans[node].match, world,
                                                         {0.5, 0.2}, m_params.local_min_score);
            if (r.found) target = r.pose;
        }
    }
    const std::size_t from = std::min(best, node), to = std::max(best, node);
    const Pose2D measured =
        from == best ? m_graph.pose(best).between(target) : target.between(m_graph.pose(best));
    return verifyAndAdd(from, to, measured, 1.0, ClosureKind::Manual);
}

bool GraphMapper::setClosureEnabled(int id, bool enabled) {
    for (const ClosureEntry& c : m_closures) {
        if (c.id != id) continue;
        if (m_graph.edge(c.edge).enabled != enabled) {
            m_graph.setEdgeEnabled(c.edge, enabled);
            optimize();
        }
        return true;
    }
    return false;
}

std::vector<LoopClosure> GraphMapper::closures() const {
    std::vector<LoopClosure> out;
    for (const ClosureEntry& c : m_closures) {
        const GraphEdge& e = m_graph.edge(c.edge);
        out.push_back({c.id, e.from, e.to, m_graph.pose(e.from), m_graph.pose(e.to), e.measured,
                       c.score, c.kind, e.enabled});
    }
    return out;
}

std::vector<TimedPose> GraphMapper::nodes() const {
    std::vector<TimedPose> out;
    for (std::size_t i = 0; i < nodeCount(); ++i) out.push_back({m_node_stamp[i], m_graph.pose(i)});
    return out;
}

std::optional<std::size_t> GraphMapper::nodeAt(double stamp) const {
    if (m_node_stamp.empty()) return std::nullopt;
    auto it = std::lower_bound(m_node_stamp.begin(), m_node_stamp.end(), stamp);
    std::size_t i = static_cast<std::size_t>(it - m_node_stamp.begin());
    if (i == m_node_stamp.size()) return i - 1;
    if (i > 0 && stamp - m_node_stamp[i - 1] < m_node_stamp[i] - stamp) return i - 1;
    return i;
}

Pose2D GraphMapper::pose() const {
    if (m_corrected) return *m_corrected;
    if (m_graph.nodeCount() == 0) return m_start_pose;
    const std::size_t last = m_graph.nodeCount() - 1;
    if (!m_records.empty() && m_records.back().node == last && m_records.back().matched)
        return m_graph.pose(last).compose(*m_records.back().matched);
    return m_graph.pose(last).compose(m_node_odom[last].between(m_last_odom));
}

std::vector<TimedPose> GraphMapper::trajectory() const {
    std::vector<TimedPose> out;
    out.reserve(m_records.size());
    // Between nodes a and b the path follows odometry from a, with the mismatch at b spread
    // linearly; after the last node it follows odometry.
    std::size_t i = 0;
    while (i < m_records.size()) {
        const std::size_t a = m_records[i].node;
        std::size_t j = i + 1;
        while (j < m_records.size() && m_records[j].node == a) ++j;
        const Pose2D& pa = m_graph.pose(a);
        const Pose2D& oa = m_node_odom[a];
        Pose2D err;
        if (j < m_records.size()) {
            const std::size_t b = m_records[j].node;
            const Pose2D pred = pa.compose(oa.between(m_node_odom[b]));
            const Pose2D& pb = m_graph.pose(b);
            err = {pb.x - pred.x, pb.y - pred.y, normalizeAngle(pb.theta - pred.theta)};
        }
        for (std::size_t k = i; k < j; ++k) {
            if (m_records[k].matched) {  // matched to the local map: rides with its node
                out.push_back({m_records[k].stamp, pa.compose(*m_records[k].matched)});
                continue;
            }
            const double t = static_cast<double>(k - i) / static_cast<double>(j - i);
            const Pose2D pred = pa.compose(oa.between(m_records[k].odom));
            out.push_back({m_records[k].stamp,
                           {pred.x + t * err.x, pred.y + t * err.y,
                            normalizeAngle(pred.theta + t * err.theta)}});
        }
        i = j;
    }
    return out;
}

OccupancyGrid GraphMapper::map() const {
    if (m_graph.nodeCount() == 0) {
        const double res = m_params.resolution;
        return OccupancyGrid(GridInfo{res, std::floor(m_start_pose.x / res) * res,
                                      std::floor(m_start_pose.y / res) * res, 1, 1},
                             kUnknown);
    }
    return m_map.render();
}

void GraphMapper::mapOver(const OccupancyGrid& m, std::span<const std::size_t> edited) {
    const GridInfo& mi = m.info();
    const double inv = 1.0 / m_params.resolution;
    std::unordered_map<WorldCell, std::int8_t, WorldCellHash> forced;
    for (std::size_t idx : edited) {
        if (idx >= m.data().size()) continue;
        const std::int8_t v = m.data()[idx];
        if (v < 0) continue;
        const CellIndex c = mi.cellAt(idx);
        forced[{static_cast<std::int64_t>(std::floor(mi.cellCenterX(c.x) * inv)),
                static_cast<std::int64_t>(std::floor(mi.cellCenterY(c.y) * inv))}] = v;
    }
    if (nodeCount() <= 1 && m_map.forced().empty() && m_prior_points.empty()) {
        // A resumed session's map (handed over before the second node): its occupied cells stay
        // reference points for matching; G is drawn from the new scans and the forced edits.
        for (const auto& [cell, v] : forced)
            if (v >= kOccupiedThreshold)
                m_prior_points.push_back({(static_cast<double>(cell.x) + 0.5) / inv,
                                          (static_cast<double>(cell.y) + 0.5) / inv});
        std::sort(
            m_prior_points.begin(), m_prior_points.end(),
            [](const Point2& a, const Point2& b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
        return;
    }
    m_map.setForced(std::move(forced));
    m_between_field = {};  // built before the edits: the next node's local map has them
}

void GraphMapper::resetPose(const Pose2D& pose) {
    m_between_field = {};  // the local map around a pose that went wrong
    if (m_graph.nodeCount() == 0) {
        m_start_pose = pose;
        return;
    }
    const std::size_t last = m_graph.nodeCount() - 1;
    // The current node sits where the operator puts the robot, less the odometry since it.
    const Pose2D node_pose = pose.compose(m_node_odom[last].between(m_last_odom).inverse());
    if (last == 0) {
        m_graph.setPose(0, node_pose);
    } else {
        for (std::size_t e = 0; e < m_graph.edges().size(); ++e)
            if (m_graph.edge(e).to == last) m_graph.setEdgeEnabled(e, false);
        m_graph.addPrior({last, node_pose});
        m_graph.setPose(last, node_pose);
        m_graph.optimize();
        ++m_stats.optimizations;
    }
    redrawMoved();
    ++m_updates;
    m_force_node = true;
    m_corrected = pose;
}

MapperHealth GraphMapper::health() const {
    MapperHealth h;
    h.particles = 1;
    h.neff = 1.0;
    h.resamples = m_stats.accepted;
    h.match_score = m_last_score;
    h.map_updates = m_updates;
    return h;
}

std::unique_ptr<Mapper> makeGraphMapper(const GraphParams& params) {
    return std::make_unique<GraphMapper>(params);
}

}  // namespace augmap
