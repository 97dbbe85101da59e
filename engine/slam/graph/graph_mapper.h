#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "slam/graph/graph_map.h"
#include "slam/graph/graph_params.h"
#include "slam/graph/pose_graph.h"
#include "slam/mapper.h"

namespace augmap {

// Counts of the loop search (diagnostics, benchmarks).
struct GraphStats {
    int searches = 0;               // loop searches run
    int matched = 0;                // searches that found a match above the score threshold
    int rejected_gate = 0;          // closures rejected by the innovation gate
    int rejected_residual = 0;      // closures rejected after optimising (inconsistent residuals)
    int accepted = 0;               // automatic closures kept
    int optimizations = 0;          // graph optimisations run
    std::size_t redrawn_nodes = 0;  // node scans redrawn in G after optimisations, in total
};

// Graph-based mapper (the Karto / slam_toolbox / Cartographer family). Each node (every
// node_distance metres or node_angle radians, the RBPF's update rule) is matched by correlative
// multi-resolution search to a local map of the recent nodes plus the operator's forced cells;
// the match is a constraint to the previous node. Older parts of the map near the estimate are
// searched for loop closures; a closure must score loop_min_score, pass an innovation gate that
// grows with the path between the nodes, and after the (Ceres, Huber-robust) optimisation leave
// its own and the other closures' residuals small, or it is taken out again. G is drawn from
// the nodes' scans at their optimised poses; only nodes that moved are redrawn. Operator edits
// are world-anchored forced cells (they never ride with node poses). A pose correction is a
// prior on the current node. Deterministic: no randomness, one-threaded solver.
class GraphMapper final : public Mapper {
public:
    // Throws std::invalid_argument on inconsistent parameters.
    explicit GraphMapper(const GraphParams& params);

    std::string name() const override { return "graph (pose graph)"; }
    bool addScan(const LaserScan& scan) override;
    Pose2D pose() const override;
    std::vector<TimedPose> trajectory() const override;
    OccupancyGrid map() const override;
    void mapOver(const OccupancyGrid& m, std::span<const std::size_t> edited) override;
    // A prior on the current node at the pose the operator gave (the constraints into it are
    // dropped: they are what went wrong), then the graph is re-optimised.
    void resetPose(const Pose2D& pose) override;
    MapperHealth health() const override;

    const GraphParams& params() const { return m_params; }
    std::size_t nodeCount() const { return m_graph.nodeCount(); }
    // The nodes: stamp of their scan and current pose.
    std::vector<TimedPose> nodes() const;
    // Index of the node whose scan is nearest in time to `stamp` (nullopt when there is none).
    std::optional<std::size_t> nodeAt(double stamp) const;
    // The node's scan points (robot frame), for drawing a scan being dragged.
    const std::vector<Point2>& nodePoints(std::size_t node) const { return m_scans.at(node).match; }
    // The node's whole scan as G draws it (robot frame), for checking G against a redraw.
    const NodeScan& nodeScan(std::size_t node) const { return m_scans.at(node); }
    // Every closure kept so far (disabled ones included, flagged), with current poses.
    std::vector<LoopClosure> closures() const;
    std::vector<LoopClosure> loopClosures() const override { return closures(); }
    // Operator's closure: node `node` belongs at `world` (map frame). Tied to the nearest node
    // that is not one of its neighbours in the chain; with `refine` its scan is first matched
    // around `world` (0.5 m, 0.2 rad; kept only if it scores local_min_score, else the drop
    // pose stands). The graph is re-optimised. Returns the closure id, or
    // nullopt when there is no node to tie it to or the node index is bad.
    std::optional<int> addManualClosure(std::size_t node, const Pose2D& world, bool refine = true);
    // Disables (removes) or re-enables a closure, automatic or manual, and re-optimises: this is
    // the undo of both adding and removing one. False for an unknown id.
    bool setClosureEnabled(int id, bool enabled);
    // Offers a closure as the loop search would: it must pass the score threshold, the gate and
    // the residual check. Returns its id when kept, nullopt when rejected.
    std::optional<int> offerClosure(std::size_t from, std::size_t to, const Pose2D& measured,
                                    double score);
    const GraphStats& stats() const { return m_stats; }
    const GraphMap& graphMap() const { return m_map; }
    const PoseGraph& graph() const { return m_graph; }

private:
    struct ScanRecord {
        double stamp;
        Pose2D odom;
        std::size_t node;  // last node at or before this scan
        // A scan between nodes matched to the local map: its pose seen from `node` (nodes
        // themselves hold identity; nullopt = not matched, the trajectory follows odometry).
        std::optional<Pose2D> matched;
    };
    std::optional<Pose2D> matchBetweenNodes(const NodeScan& ns, const Pose2D& odom) const;
    std::array<double, 3> matchWeight(const LikelihoodField& field, const NodeScan& ns,
                                      const Pose2D& pose) const;
    NodeScan prepare(const LaserScan& scan) const;
    std::vector<Point2> worldPoints(std::size_t first, std::size_t last, std::size_t skip_from,
                                    const Pose2D& around, double range) const;
    void addForcedPoints(std::vector<Point2>& pts, const Pose2D& around, double range) const;
    void searchLoop(std::size_t k);
    std::optional<int> verifyAndAdd(std::size_t from, std::size_t to, const Pose2D& measured,
                                    double score, ClosureKind kind);
    void optimize();
    void redrawMoved();
    double pathBetween(std::size_t a, std::size_t b) const;

    GraphParams m_params;
    PoseGraph m_graph;
    GraphMap m_map;
    std::vector<NodeScan> m_scans;  // per node
    std::vector<double> m_node_stamp, m_path;
    std::vector<Pose2D> m_node_odom, m_drawn;
    std::vector<ScanRecord> m_records;
    struct ClosureEntry {
        int id;
        std::size_t edge;
        double score;
        ClosureKind kind;
    };
    std::vector<ClosureEntry> m_closures;
    int m_next_id = 1;
    GraphStats m_stats;
    Pose2D m_start_pose, m_last_odom;
    std::optional<Pose2D> m_corrected;
    double m_moved = 0.0, m_turned = 0.0, m_last_closure_path = 0.0;
    bool m_force_node = false;
    double m_last_score = 0.0;
    int m_updates = 0;
    std::size_t m_since_loop = 0;
    int m_pending = 0;                   // consistent closures added since the last optimisation
    std::vector<Point2> m_prior_points;  // occupied cells of a resumed session's map
    LikelihoodField m_between_field;     // the last node's local map, for the scans after it
    Pose2D m_between_anchor;             // the last node's pose in that field's frame
};

// The graph mapper behind the Mapper interface.
std::unique_ptr<Mapper> makeGraphMapper(const GraphParams& params);

}  // namespace augmap
