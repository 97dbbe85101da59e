#include "slam/rbpf_mapper.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "slam/particle_weights.h"

namespace augmap {

namespace {

// GMapping's MotionModel::drawFromMotion: noise proportional to the odometry step `d`.
Pose2D sampleMotion(const Pose2D& p, const Pose2D& d, const GMappingParams& q, RbpfRng& rng) {
    const double sxy = 0.3 * q.srr;
    const double ax = std::abs(d.x), ay = std::abs(d.y), at = std::abs(d.theta);
    Pose2D n = d;
    n.x += rng.gaussian(q.srr * ax + q.str * at + sxy * ay);
    n.y += rng.gaussian(q.srr * ay + q.str * at + sxy * ax);
    n.theta = normalizeAngle(n.theta + rng.gaussian(q.stt * at + q.srt * std::hypot(d.x, d.y)));
    return p.compose(n);
}

// Occupancy percentage shown in G: occ_thresh maps to kOccupiedThreshold (60).
std::int8_t cellValue(const MapCell& c, double thr) {
    if (c.visits == 0) return kUnknown;
    const double p = static_cast<double>(c.n) / static_cast<double>(c.visits);
    if (p >= thr) {
        const double span = 1.0 - thr;
        return static_cast<std::int8_t>(60 +
                                        std::lround(span > 0.0 ? (p - thr) / span * 40.0 : 40.0));
    }
    return static_cast<std::int8_t>(std::lround(p / thr * 59.0));
}

TileRect tilesOfExtent(const GMappingParams& p) {
    const auto c = [&](double v) { return static_cast<int>(std::floor(v / p.delta)); };
    return {tileOf(c(p.xmin)), tileOf(c(p.ymin)), tileOf(c(p.xmax)) + 1, tileOf(c(p.ymax)) + 1};
}

constexpr std::uint16_t kEditVisits = 10;  // strength of a saved map's cell in a particle map

// Keys of world tiles and world cells in hash maps.
std::int64_t tileKey(int tx, int ty) {
    return (static_cast<std::int64_t>(tx) << 32) ^ static_cast<std::uint32_t>(ty);
}
std::int64_t cellKey(int cx, int cy) {
    return (static_cast<std::int64_t>(cx) << 32) ^ static_cast<std::uint32_t>(cy);
}
int keyX(std::int64_t k) {
    return static_cast<int>(k >> 32);
}
int keyY(std::int64_t k) {
    return static_cast<int>(static_cast<std::int32_t>(k & 0xFFFFFFFF));
}

}  // namespace

TrajectoryNode::~TrajectoryNode() {
    // Unlink an unshared chain of ancestors one by one instead of recursively.
    std::shared_ptr<const TrajectoryNode> p = std::move(parent);
    while (p && p.use_count() == 1) {
        // Nodes are created non-const (make_shared<TrajectoryNode>), so detaching is defined.
        std::shared_ptr<const TrajectoryNode> up =
            std::move(const_cast<TrajectoryNode&>(*p).parent);
        p = std::move(up);
    }
}

RbpfMapper::RbpfMapper(const GMappingParams& params, RbpfOptions opts)
    : m_params(params), m_opts(opts), m_matcher(params), m_pool(opts.threads) {
    validateGMappingParams(params);
    if (opts.threads < 0) throw std::invalid_argument("RbpfOptions: threads must be >= 0");
}

RbpfMapper::~RbpfMapper() = default;

void RbpfMapper::addImu(const Imu& imu) {
    if (!std::isfinite(imu.yaw_rate) || !std::isfinite(imu.stamp)) return;
    if (!m_imu.empty() && imu.stamp < m_imu.back().stamp) return;  // out of order: dropped
    m_imu.push_back(imu);
    if (m_imu.size() > 100000) m_imu.pop_front();
}

bool RbpfMapper::imuRotation(double t0, double t1, double* dtheta) {
    constexpr double kMaxGap = 0.25;  // seconds the readings may stop short of the interval
    bool ok = !m_imu.empty() && t1 >= t0 && m_imu.front().stamp <= t0 + kMaxGap &&
              m_imu.back().stamp >= t1 - kMaxGap;
    if (ok) {
        // Rate of each reading held until the next one (the first also before itself).
        double sum = 0.0;
        for (std::size_t k = 0; k < m_imu.size(); ++k) {
            const double a = k == 0 ? -std::numeric_limits<double>::infinity() : m_imu[k].stamp;
            const double b =
                k + 1 < m_imu.size() ? m_imu[k + 1].stamp : std::numeric_limits<double>::infinity();
            const double lo = std::max(a, t0), hi = std::min(b, t1);
            if (hi > lo) sum += m_imu[k].yaw_rate * (hi - lo);
        }
        *dtheta = normalizeAngle(sum);
    }
    // Keep the last reading at or before t1 and everything after it.
    while (m_imu.size() >= 2 && m_imu[1].stamp <= t1) m_imu.pop_front();
    return ok;
}

double RbpfMapper::fuseYaw(double gyro, double odometry, double dt) {
    // The gyro gives the short-term yaw (it sees a wheel slip the encoders miss); its drift, a
    // slowly varying bias, is learnt where the odometry is trusted: the encoders report
    // (almost) no turn and the two agree, so the difference is the gyro's own.
    constexpr double kStillRate = 0.05;  // rad/s: the odometry says the robot is not turning
    constexpr double kSlipGate = 0.02;   // rad per step: larger disagreements are slips
    constexpr double kBiasTime = 10.0;   // s: time constant of the bias estimate
    const double corrected = normalizeAngle(gyro - m_gyro_bias * dt);
    if (dt > 0.0 && std::abs(odometry) <= kStillRate * dt &&
        std::abs(normalizeAngle(corrected - odometry)) < kSlipGate) {
        const double a = std::min(1.0, dt / kBiasTime);
        m_gyro_bias += a * (normalizeAngle(gyro - odometry) / dt - m_gyro_bias);
    }
    return corrected;
}

void RbpfMapper::growMaps(const TileRect& r) {
    for (Particle& p : m_particles) p.map.growTo(r);
}

void RbpfMapper::appendNodes(double stamp, bool matched) {
    for (Particle& p : m_particles)
        p.node = std::make_shared<TrajectoryNode>(TimedPose{stamp, p.pose}, m_fused_odom, matched,
                                                  std::move(p.node));
}

void RbpfMapper::initialize(const LaserScan& scan, const PreparedScan& ps) {
    const std::size_t n = static_cast<std::size_t>(m_params.particles);
    m_particles.assign(n, Particle{});
    Particle& first = m_particles[0];
    first.pose = m_start_pose;
    first.map = SharedTileMap(m_params.delta, tilesOfExtent(m_params));
    const TileRect touched = m_matcher.scanTiles(ps, first.pose);
    first.map.growTo(touched);
    first.map.prepareWrite();
    m_matcher.registerScan(first.map, ps, first.pose);
    for (std::size_t i = 1; i < n; ++i) m_particles[i] = m_particles[0];
    m_observed = touched;
    m_weights.assign(n, 1.0 / static_cast<double>(n));
    m_neff = static_cast<double>(n);
    m_best = 0;
    m_fused_odom = scan.odom;
    appendNodes(scan.stamp, true);
    m_last_odom = scan.odom;
    m_last_stamp = m_last_update_stamp = scan.stamp;
    double unused = 0.0;
    imuRotation(scan.stamp, scan.stamp, &unused);  // drops readings older than the first scan
    m_initialized = true;
    ++m_updates;
}

void RbpfMapper::improvePose(Particle& p, const PreparedScan& ps, RbpfRng& rng) const {
    Pose2D best;
    const double score = m_matcher.optimize(p.map, ps, p.pose, &best);
    p.score = score;
    if (!(score > m_params.minimumScore)) {
        // Untrusted match: keep the odometry sample, weight by its likelihood.
        p.log_weight += m_matcher.likelihood(p.map, ps, p.pose);
        return;
    }
    // Improved proposal: a Gaussian fitted to the likelihood sampled around the match.
    const int nl =
        static_cast<int>(std::floor(m_params.llsamplerange / m_params.llsamplestep + 1e-9));
    const int na =
        static_cast<int>(std::floor(m_params.lasamplerange / m_params.lasamplestep + 1e-9));
    std::vector<Eigen::Vector3d> offs;
    std::vector<double> ll;
    offs.reserve(static_cast<std::size_t>((2 * nl + 1) * (2 * nl + 1) * (2 * na + 1)));
    ll.reserve(offs.capacity());
    double lmax = -std::numeric_limits<double>::infinity();
    for (int ix = -nl; ix <= nl; ++ix) {
        for (int iy = -nl; iy <= nl; ++iy) {
            for (int it = -na; it <= na; ++it) {
                const Eigen::Vector3d o(ix * m_params.llsamplestep, iy * m_params.llsamplestep,
                                        it * m_params.lasamplestep);
                const Pose2D q{best.x + o.x(), best.y + o.y(), normalizeAngle(best.theta + o.z())};
                const double l = m_matcher.likelihood(p.map, ps, q);
                offs.push_back(o);
                ll.push_back(l);
                lmax = std::max(lmax, l);
            }
        }
    }
    double wsum = 0.0;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    std::vector<double> w(ll.size());
    for (std::size_t k = 0; k < ll.size(); ++k) {
        w[k] = std::exp(ll[k] - lmax);
        wsum += w[k];
        mean += w[k] * offs[k];
    }
    mean /= wsum;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (std::size_t k = 0; k < ll.size(); ++k) {
        const Eigen::Vector3d d = offs[k] - mean;
        cov += w[k] * d * d.transpose();
    }
    cov /= wsum;
    cov.diagonal() += Eigen::Vector3d(1e-10, 1e-10, 1e-12);
    Eigen::Vector3d draw = mean;
    const Eigen::LLT<Eigen::Matrix3d> llt(cov);
    if (llt.info() == Eigen::Success) {
        const Eigen::Vector3d z(rng.gaussian(1.0), rng.gaussian(1.0), rng.gaussian(1.0));
        draw += llt.matrixL() * z;
    }
    p.pose = {best.x + draw.x(), best.y + draw.y(), normalizeAngle(best.theta + draw.z())};
    // Weight by eta = the proposal's normaliser (mean likelihood over the samples).
    p.log_weight += lmax + std::log(wsum / static_cast<double>(ll.size()));
}

bool RbpfMapper::addScan(const LaserScan& scan) {
    m_corrected_pose.reset();
    const PreparedScan ps = prepareScan(scan, m_params);
    ++m_scan_index;
    if (!m_initialized) {
        initialize(scan, ps);
        return true;
    }
    Pose2D delta = m_last_odom.between(scan.odom);
    if (m_opts.use_imu) {
        double dtheta = 0.0;
        if (imuRotation(m_last_stamp, scan.stamp, &dtheta))
            delta.theta = m_opts.fuse_odometry
                              ? fuseYaw(dtheta, delta.theta, scan.stamp - m_last_stamp)
                              : dtheta;
    }
    m_last_odom = scan.odom;
    m_fused_odom = m_fused_odom.compose(delta);
    m_last_stamp = scan.stamp;
    m_moved += std::hypot(delta.x, delta.y);
    m_turned += std::abs(delta.theta);

    const std::size_t n = m_particles.size();
    std::vector<RbpfRng> rngs;
    rngs.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        rngs.push_back(RbpfRng::stream(m_opts.seed, m_scan_index, i));
        m_particles[i].pose = sampleMotion(m_particles[i].pose, delta, m_params, rngs[i]);
    }
    const bool due = m_force_update || m_moved >= m_params.linearUpdate ||
                     m_turned >= m_params.angularUpdate ||
                     (m_params.temporalUpdate >= 0.0 &&
                      scan.stamp - m_last_update_stamp > m_params.temporalUpdate);
    if (!due) {
        appendNodes(scan.stamp, false);
        return false;
    }
    m_force_update = false;
    m_moved = m_turned = 0.0;
    m_last_update_stamp = scan.stamp;

    // Improved proposal and weight, per particle in parallel (each on its own RNG stream).
    m_pool.parallelFor(n, [&](std::size_t i) { improvePose(m_particles[i], ps, rngs[i]); });

    std::vector<double> lw(n);
    for (std::size_t i = 0; i < n; ++i) lw[i] = m_particles[i].log_weight;
    m_weights = normalizeLogWeights(lw, 1.0 / (m_params.ogain * static_cast<double>(n)));
    m_neff = effectiveSampleSize(m_weights);
    m_best = static_cast<std::size_t>(std::max_element(m_weights.begin(), m_weights.end()) -
                                      m_weights.begin());
    const double lmax = *std::max_element(lw.begin(), lw.end());
    for (Particle& p : m_particles) p.log_weight -= lmax;  // keeps the numbers small
    appendNodes(scan.stamp, true);

    TileRect touched;
    for (const Particle& p : m_particles) touched = touched.united(m_matcher.scanTiles(ps, p.pose));
    m_observed = m_observed.united(touched);
    growMaps(touched);

    if (n > 1 && m_neff < m_params.resampleThreshold * static_cast<double>(n)) {
        const double u = RbpfRng::stream(m_opts.seed, m_scan_index, n).uniform();
        const std::vector<std::size_t> sel = systematicResample(m_weights, u);
        // Integrate the scan once per surviving particle, then copy (copies share tiles).
        std::vector<std::size_t> slot_of(n, 0);
        std::vector<Particle> survivors;
        for (std::size_t k = 0; k < n; ++k) {
            if (k == 0 || sel[k] != sel[k - 1]) {
                slot_of[sel[k]] = survivors.size();
                survivors.push_back(std::move(m_particles[sel[k]]));
            }
        }
        m_particles.clear();
        for (Particle& s : survivors) s.map.prepareWrite();
        m_pool.parallelFor(survivors.size(), [&](std::size_t k) {
            m_matcher.registerScan(survivors[k].map, ps, survivors[k].pose);
        });
        const std::size_t best_old = m_best;
        m_best = n;
        for (std::size_t k = 0; k < n; ++k) {
            m_particles.push_back(survivors[slot_of[sel[k]]]);
            m_particles.back().log_weight = 0.0;
            if (m_best == n && sel[k] == best_old) m_best = k;
        }
        if (m_best == n) m_best = 0;
        m_weights.assign(n, 1.0 / static_cast<double>(n));
        ++m_resamples;
    } else {
        for (Particle& p : m_particles) p.map.prepareWrite();
        m_pool.parallelFor(n, [&](std::size_t i) {
            m_matcher.registerScan(m_particles[i].map, ps, m_particles[i].pose);
        });
    }
    ++m_updates;
    return true;
}

Pose2D RbpfMapper::pose() const {
    if (m_particles.empty()) return m_start_pose;
    if (m_corrected_pose) return *m_corrected_pose;  // shown at once, before the next scan
    // The last matched pose carried on by odometry (the particle itself carries motion noise).
    const TrajectoryNode* n = m_particles[m_best].node.get();
    const TrajectoryNode* last = n;
    while (n && !n->matched) n = n->parent.get();
    if (!n) return m_particles[m_best].pose;
    return n->pose.pose.compose(n->odom.between(last->odom));
}

std::vector<TimedPose> RbpfMapper::trajectory() const {
    std::vector<const TrajectoryNode*> nodes;
    if (m_particles.empty()) return {};
    for (const TrajectoryNode* n = m_particles[m_best].node.get(); n; n = n->parent.get())
        nodes.push_back(n);
    std::reverse(nodes.begin(), nodes.end());
    // Between two matched poses a and b, the path follows odometry from a, with the mismatch at b
    // spread linearly; after the last matched pose it follows odometry.
    std::vector<TimedPose> out(nodes.size());
    std::size_t a = 0;
    while (a < nodes.size()) {
        out[a] = nodes[a]->pose;
        std::size_t b = a + 1;
        while (b < nodes.size() && !nodes[b]->matched) ++b;
        const Pose2D& pa = nodes[a]->pose.pose;
        const Pose2D& oa = nodes[a]->odom;
        double ex = 0.0, ey = 0.0, et = 0.0;
        if (b < nodes.size()) {
            const Pose2D pred = pa.compose(oa.between(nodes[b]->odom));
            const Pose2D& pb = nodes[b]->pose.pose;
            ex = pb.x - pred.x;
            ey = pb.y - pred.y;
            et = normalizeAngle(pb.theta - pred.theta);
        }
        for (std::size_t k = a + 1; k < b; ++k) {
            const double t = static_cast<double>(k - a) / static_cast<double>(b - a);
            const Pose2D pred = pa.compose(oa.between(nodes[k]->odom));
            out[k] = {nodes[k]->pose.stamp,
                      {pred.x + t * ex, pred.y + t * ey, normalizeAngle(pred.theta + t * et)}};
        }
        a = b;
    }
    return out;
}

std::vector<std::uint8_t> RbpfMapper::trajectoryMatched() const {
    std::vector<std::uint8_t> out;
    if (m_particles.empty()) return out;
    for (const TrajectoryNode* n = m_particles[m_best].node.get(); n; n = n->parent.get())
        out.push_back(n->matched ? 1 : 0);
    std::reverse(out.begin(), out.end());
    return out;
}

std::vector<Pose2D> RbpfMapper::particlePoses() const {
    std::vector<Pose2D> out;
    for (const Particle& p : m_particles) out.push_back(p.pose);
    return out;
}

std::size_t RbpfMapper::distinctTiles() const {
    std::unordered_set<const MapTile*> seen;
    for (const Particle& p : m_particles)
        for (const auto& t : p.map.tiles())
            if (t) seen.insert(t.get());
    return seen.size();
}

OccupancyGrid RbpfMapper::map() const {
    return render(m_particles.empty() ? nullptr : &m_particles[m_best].map);
}

OccupancyGrid RbpfMapper::particleMap(std::size_t i) const {
    return render(&m_particles.at(i).map);
}

OccupancyGrid RbpfMapper::render(const SharedTileMap* mp) const {
    constexpr int T = kMapTileSize;
    TileRect r = m_observed;
    if (r.empty()) {
        const int tx = tileOf(static_cast<int>(std::floor(m_start_pose.x / m_params.delta)));
        const int ty = tileOf(static_cast<int>(std::floor(m_start_pose.y / m_params.delta)));
        r = {tx, ty, tx + 1, ty + 1};
    }
    const double res = m_params.delta;
    const GridInfo info{res, r.x0 * T * res, r.y0 * T * res, (r.x1 - r.x0) * T, (r.y1 - r.y0) * T};
    OccupancyGrid g(info, kUnknown);
    if (!mp) return g;
    const SharedTileMap& m = *mp;
    auto& d = g.mutableData();
    for (int ty = r.y0; ty < r.y1; ++ty) {
        for (int tx = r.x0; tx < r.x1; ++tx) {
            const MapTile* t = m.tileAt(tx, ty);
            if (!t) continue;
            for (int cy = 0; cy < T; ++cy) {
                const std::size_t row = static_cast<std::size_t>((ty - r.y0) * T + cy) *
                                        static_cast<std::size_t>(info.width);
                const std::size_t col = static_cast<std::size_t>((tx - r.x0) * T);
                for (int cx = 0; cx < T; ++cx)
                    d[row + col + static_cast<std::size_t>(cx)] = cellValue(
                        t->cells[static_cast<std::size_t>(cy * T + cx)], m_params.occ_thresh);
            }
        }
    }
    // The operator's edits over the laser's counts.
    const int cx0 = r.x0 * T, cy0 = r.y0 * T;
    for (const auto& [key, occupied] : m_forced) {
        const int cx = keyX(key) - cx0, cy = keyY(key) - cy0;
        if (cx < 0 || cy < 0 || cx >= info.width || cy >= info.height) continue;
        d[static_cast<std::size_t>(cy) * static_cast<std::size_t>(info.width) +
          static_cast<std::size_t>(cx)] = occupied ? std::int8_t{100} : std::int8_t{0};
    }
    return g;
}

RbpfMapper::TileEdits RbpfMapper::groupByTile(const OccupancyGrid& m,
                                              std::span<const std::size_t> cells) const {
    const GridInfo& mi = m.info();
    const double res = m_params.delta;
    TileEdits by_tile;
    for (std::size_t idx : cells) {
        if (idx >= m.data().size()) continue;
        const std::int8_t v = m.data()[idx];
        if (v < 0) continue;  // unknown: the particles keep what they have
        const CellIndex mc = mi.cellAt(idx);
        const int cx = static_cast<int>(std::floor(mi.cellCenterX(mc.x) / res));
        const int cy = static_cast<int>(std::floor(mi.cellCenterY(mc.y) / res));
        by_tile[tileKey(tileOf(cx), tileOf(cy))].push_back(
            {((cy & kMapTileMask) << kMapTileBits) | (cx & kMapTileMask), v >= kOccupiedThreshold});
    }
    return by_tile;
}

void RbpfMapper::growOver(const TileEdits& edits) {
    TileRect bounds;
    for (const auto& [key, cells] : edits)
        bounds = bounds.united({keyX(key), keyY(key), keyX(key) + 1, keyY(key) + 1});
    if (bounds.empty()) return;
    growMaps(bounds);
    m_observed = m_observed.united(bounds);
}

template <class Needed, class Write>
void RbpfMapper::writeParticleCells(const TileEdits& edits, Needed needed, Write write) {
    for (const auto& [key, cells] : edits) {
        // One written copy per distinct tile, so particles that shared a tile still share it.
        std::unordered_map<const MapTile*, std::shared_ptr<MapTile>> written;
        for (Particle& p : m_particles) {
            const std::size_t slot = p.map.slot(keyX(key), keyY(key));
            const std::shared_ptr<MapTile>& cur = p.map.tiles()[slot];
            auto it = written.find(cur.get());
            if (it == written.end()) {
                std::shared_ptr<MapTile> next = cur;
                if (needed(cur.get(), cells)) {
                    next = cur ? std::make_shared<MapTile>(*cur) : std::make_shared<MapTile>();
                    for (const CellEdit& e : cells)
                        write(next->cells[static_cast<std::size_t>(e.local)], e.occupied);
                }
                it = written.emplace(cur.get(), std::move(next)).first;
            }
            if (it->second != cur) p.map.replaceTile(slot, it->second);
        }
    }
}

void RbpfMapper::mapOver(const OccupancyGrid& m, std::span<const std::size_t> edited) {
    if (m_particles.empty()) return;
    const TileEdits by_tile = groupByTile(m, edited);
    std::unordered_map<std::int64_t, bool> forced;
    forced.reserve(edited.size());
    // What the laser saw in a cell newly forced free is forgotten, in every particle; cells
    // already forced free keep what the laser has seen there since.
    TileEdits cleared;
    for (const auto& [key, cells] : by_tile) {
        for (const CellEdit& e : cells) {
            const int cx = (keyX(key) << kMapTileBits) | (e.local & kMapTileMask);
            const int cy = (keyY(key) << kMapTileBits) | (e.local >> kMapTileBits);
            const std::int64_t ck = cellKey(cx, cy);
            forced[ck] = e.occupied;
            if (e.occupied) continue;
            const auto was = m_forced.find(ck);
            if (was == m_forced.end() || was->second) cleared[key].push_back(e);
        }
    }
    m_forced = std::move(forced);
    growOver(by_tile);
    writeParticleCells(
        cleared,
        [](const MapTile* t, const std::vector<CellEdit>& cells) {
            if (!t) return false;
            for (const CellEdit& e : cells)
                if (t->cells[static_cast<std::size_t>(e.local)].known()) return true;
            return false;
        },
        [](MapCell& c, bool) { c = MapCell{}; });
}

void RbpfMapper::loadPrior(const OccupancyGrid& m, std::span<const std::size_t> cells) {
    if (m_particles.empty()) return;
    const double thr = m_params.occ_thresh;
    const TileEdits by_tile = groupByTile(m, cells);
    growOver(by_tile);
    writeParticleCells(
        by_tile,
        [thr](const MapTile* t, const std::vector<CellEdit>& edits) {
            if (!t) return true;
            for (const CellEdit& e : edits) {
                const MapCell& c = t->cells[static_cast<std::size_t>(e.local)];
                if (e.occupied ? !(c.visits > 0 && c.fullness() >= thr)
                               : !(c.visits > 0 && 10 * static_cast<int>(c.n) < c.visits))
                    return true;
            }
            return false;
        },
        [](MapCell& c, bool occupied) {
            c.visits = kEditVisits;
            c.n = occupied ? kEditVisits : 0;
            c.mx = c.my = 0.0f;
        });
}

void RbpfMapper::resetPose(const Pose2D& pose) {
    if (!m_initialized) {
        m_start_pose = pose;
        return;
    }
    // Every hypothesis starts again from the one the operator saw and corrected: its map (the
    // one the edits were judged on) and its path, shared copy-on-write. The other hypotheses'
    // maps hold their own versions of the error, which no edit covers.
    const Particle shown = m_particles[m_best];
    RbpfRng rng = RbpfRng::stream(m_opts.seed, m_scan_index, m_particles.size() + 1);
    for (std::size_t i = 0; i < m_particles.size(); ++i) {
        Particle& p = m_particles[i];
        p = shown;
        p.pose = i == 0 ? pose
                        : Pose2D{pose.x + rng.gaussian(0.02), pose.y + rng.gaussian(0.02),
                                 normalizeAngle(pose.theta + rng.gaussian(0.01))};
        p.log_weight = 0.0;
    }
    m_weights.assign(m_particles.size(), 1.0 / static_cast<double>(m_particles.size()));
    m_best = 0;
    m_force_update = true;  // match and integrate the next scan from the corrected pose
    m_corrected_pose = pose;
}

MapperHealth RbpfMapper::health() const {
    MapperHealth h;
    h.particles = static_cast<int>(m_particles.empty() ? m_params.particles : m_particles.size());
    h.neff = m_particles.empty() ? static_cast<double>(h.particles) : m_neff;
    h.resamples = m_resamples;
    h.match_score = m_particles.empty() ? 0.0 : m_particles[m_best].score;
    h.map_updates = m_updates;
    return h;
}

std::unique_ptr<Mapper> makeRbpfMapper(const GMappingParams& params, RbpfOptions opts) {
    return std::make_unique<RbpfMapper>(params, opts);
}

}  // namespace augmap
