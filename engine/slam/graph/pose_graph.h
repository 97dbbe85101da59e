#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "core/pose2d.h"

namespace augmap {

// A relative constraint: node `to` seen from node `from` at `measured`, with standard deviations.
struct GraphEdge {
    std::size_t from = 0, to = 0;
    Pose2D measured;
    double sigma_xy = 0.05, sigma_theta = 0.02;
    // Translation weight in the measured frame when anisotropic: upper-triangular square root
    // of the information {l00, l01, l11} (residual = L e); all zero = isotropic 1 / sigma_xy.
    std::array<double, 3> sqrt_info_xy{0.0, 0.0, 0.0};
    bool robust = false;  // loop constraints: Huber loss, so one bad edge cannot fold the graph
    bool enabled = true;
};

// A unary constraint: node `node` is at `pose` (an operator's pose correction).
struct GraphPrior {
    std::size_t node = 0;
    Pose2D pose;
    double sigma_xy = 0.01, sigma_theta = 0.005;
};

struct OptimizeReport {
    bool converged = false;
    int iterations = 0;
    double initial_cost = 0.0, final_cost = 0.0;
};

// A 2D pose graph optimised with Ceres (sparse normal Cholesky, one thread: deterministic).
// Node 0 is held fixed (the gauge); priors pull single nodes.
class PoseGraph {
public:
    // Appends a node at `pose`; returns its index.
    std::size_t addNode(const Pose2D& pose);
    // Appends an edge; returns its index.
    std::size_t addEdge(const GraphEdge& e);
    void addPrior(const GraphPrior& p) { m_priors.push_back(p); }
    // Width of the Huber loss on robust edges, in standard deviations.
    void setHuberWidth(double w) { m_huber = w; }
    void setEdgeEnabled(std::size_t edge, bool enabled) { m_edges.at(edge).enabled = enabled; }

    std::size_t nodeCount() const { return m_poses.size(); }
    const Pose2D& pose(std::size_t i) const { return m_poses.at(i); }
    void setPose(std::size_t i, const Pose2D& p) { m_poses.at(i) = p; }
    const std::vector<Pose2D>& poses() const { return m_poses; }
    void setPoses(std::vector<Pose2D> p) { m_poses = std::move(p); }
    const std::vector<GraphEdge>& edges() const { return m_edges; }
    const GraphEdge& edge(std::size_t i) const { return m_edges.at(i); }
    const std::vector<GraphPrior>& priors() const { return m_priors; }

    // The edge's error at the current poses: measured^-1 (+) (from^-1 (+) to).
    Pose2D residual(std::size_t edge) const;
    // The residual in standard deviations: the larger of the weighted translation and rotation.
    double residualSigmas(std::size_t edge) const;
    // Optimises every node from the current estimate (warm start).
    OptimizeReport optimize(int max_iterations = 30);

private:
    std::vector<Pose2D> m_poses;
    std::vector<GraphEdge> m_edges;
    std::vector<GraphPrior> m_priors;
    double m_huber = 1.0;
};

}  // namespace augmap
