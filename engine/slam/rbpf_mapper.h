#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "slam/gmapping_params.h"
#include "slam/mapper.h"
#include "slam/rbpf_random.h"
#include "slam/scan_matcher.h"
#include "slam/shared_tile_map.h"
#include "slam/thread_pool.h"

namespace augmap {

// Run options of the RBPF that are not GMapping parameters.
struct RbpfOptions {
    std::uint64_t seed = 0;  // same seed, same input -> same result (whatever the thread count)
    int threads = 0;         // worker threads; 0 = std::thread::hardware_concurrency()
    bool use_imu = true;     // use the IMU yaw rate for the rotation of a step it covers
    // With use_imu: true fuses the two (the gyro's yaw, its bias tracked against the odometry
    // while the odometry says the robot is not turning and agrees with the gyro); false lets
    // the raw gyro replace the odometry rotation.
    bool fuse_odometry = true;
};

// One pose of a particle's path. Paths are a tree: particles share their common past.
// `matched` nodes hold a scan-matched pose; the others the (IMU-fused) odometry pose at their
// scan, from which the path between two matched nodes is reconstructed.
struct TrajectoryNode {
    TimedPose pose;
    Pose2D odom;
    bool matched = false;
    std::shared_ptr<const TrajectoryNode> parent;
    TrajectoryNode(TimedPose p, Pose2D o, bool m, std::shared_ptr<const TrajectoryNode> up)
        : pose(p), odom(o), matched(m), parent(std::move(up)) {}
    // Frees a long unshared chain iteratively (no deep recursion).
    ~TrajectoryNode();
    TrajectoryNode(const TrajectoryNode&) = delete;
    TrajectoryNode& operator=(const TrajectoryNode&) = delete;
};

// Rao-Blackwellized particle filter mapper after Grisetti, Stachniss and Burgard (GMapping):
// odometry motion model, improved proposal from scan matching on each particle's map, adaptive
// resampling, per-particle copy-on-write tiled maps, particles processed in parallel.
class RbpfMapper final : public Mapper {
public:
    // Throws std::invalid_argument when the parameters are invalid.
    RbpfMapper(const GMappingParams& params, RbpfOptions opts = {});
    ~RbpfMapper() override;

    std::string name() const override { return "rbpf (GMapping)"; }
    void addImu(const Imu& imu) override;
    bool addScan(const LaserScan& scan) override;
    Pose2D pose() const override;
    std::vector<TimedPose> trajectory() const override;
    OccupancyGrid map() const override;
    // The operator's edits (the latest call's cells replace the earlier ones) shape map() and
    // every particle's rendered map, but never the scan match: forced cells keep the laser's
    // own counts underneath, and a cell newly forced free forgets what the laser saw there
    // before (a ghost, a wall the operator judged wrong), so only later observations count.
    void mapOver(const OccupancyGrid& m, std::span<const std::size_t> edited) override;
    // A saved map's cells enter every particle's map as observations (later scans may
    // overturn them), so a resumed run matches against them.
    void loadPrior(const OccupancyGrid& m, std::span<const std::size_t> cells) override;
    void resetPose(const Pose2D& pose) override;
    MapperHealth health() const override;

    const GMappingParams& params() const { return m_params; }
    int threads() const { return m_pool.size(); }
    // Current particle poses and normalised weights (diagnostics, tests).
    std::vector<Pose2D> particlePoses() const;
    const std::vector<double>& weights() const { return m_weights; }
    // Index of the best particle (highest weight).
    std::size_t bestParticle() const { return m_best; }
    // For each pose of trajectory(): 1 where it is a scan-matched pose, 0 where odometry-filled.
    std::vector<std::uint8_t> trajectoryMatched() const;
    // The map of particle i rendered like map() (diagnostics, tests).
    OccupancyGrid particleMap(std::size_t i) const;
    // Allocated tiles of particle i's map.
    std::size_t particleTiles(std::size_t i) const { return m_particles.at(i).map.tileCount(); }
    // Distinct map tiles over all particles (shared tiles counted once) and their bytes.
    std::size_t distinctTiles() const;
    std::size_t mapBytes() const { return distinctTiles() * sizeof(MapTile); }
    // Scans that went through scan matching and map update.
    int updates() const { return m_updates; }

private:
    struct Particle {
        Pose2D pose;
        double log_weight = 0.0;
        double score = 0.0;
        SharedTileMap map;
        std::shared_ptr<const TrajectoryNode> node;
    };

    // Cells of m at `cells` in the world cell lattice, grouped by world tile: local index and
    // whether m shows the cell occupied (unknown cells are left out).
    struct CellEdit {
        int local;
        bool occupied;
    };
    using TileEdits = std::unordered_map<std::int64_t, std::vector<CellEdit>>;
    TileEdits groupByTile(const OccupancyGrid& m, std::span<const std::size_t> cells) const;
    // Grows every particle's map (and map()'s extent) over the tiles of `edits`.
    void growOver(const TileEdits& edits);
    // Applies `write` to the cells of `edits` in every particle's map; `needed` says whether a
    // tile needs it. Particles that shared a tile still share the one written copy.
    template <class Needed, class Write>
    void writeParticleCells(const TileEdits& edits, Needed needed, Write write);
    OccupancyGrid render(const SharedTileMap* m) const;
    void initialize(const LaserScan& scan, const PreparedScan& ps);
    void improvePose(Particle& p, const PreparedScan& ps, RbpfRng& rng) const;
    void growMaps(const TileRect& r);
    void appendNodes(double stamp, bool matched);
    bool imuRotation(double t0, double t1, double* dtheta);
    // Fused rotation of a step of dt seconds from the gyro's and the odometry's rotations.
    double fuseYaw(double gyro, double odometry, double dt);

    GMappingParams m_params;
    RbpfOptions m_opts;
    ScanMatcher m_matcher;
    mutable ThreadPool m_pool;
    std::vector<Particle> m_particles;
    std::vector<double> m_weights;
    std::size_t m_best = 0;
    double m_neff = 0.0;
    int m_resamples = 0;
    int m_updates = 0;
    std::uint64_t m_scan_index = 0;
    bool m_initialized = false;
    bool m_force_update = false;
    std::optional<Pose2D> m_corrected_pose;  // the operator's pose until the next scan
    Pose2D m_start_pose;
    Pose2D m_last_odom;
    Pose2D m_fused_odom;  // odometry chained with IMU rotations (trajectory nodes)
    double m_last_stamp = 0.0;
    double m_last_update_stamp = 0.0;
    double m_moved = 0.0, m_turned = 0.0;
    TileRect m_observed;  // tiles any registered scan touched: the extent of map()
    std::deque<Imu> m_imu;
    double m_gyro_bias = 0.0;  // rad/s, learnt against the odometry (fuseYaw)
    // The operator's edits in force, by world cell key (cellKey): true = forced occupied.
    std::unordered_map<std::int64_t, bool> m_forced;
};

// The RBPF mapper behind the Mapper interface; throws std::invalid_argument on bad parameters.
std::unique_ptr<Mapper> makeRbpfMapper(const GMappingParams& params, RbpfOptions opts = {});

}  // namespace augmap
