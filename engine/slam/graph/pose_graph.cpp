#include "slam/graph/pose_graph.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace augmap {

namespace {

template <typename T>
T wrapAngle(const T& a) {
    using std::floor;
    const T two_pi(2.0 * M_PI);
    return a - two_pi * floor((a + T(M_PI)) / two_pi);
}

// Residual of a relative constraint, weighted by its standard deviations.
// Upper-triangular translation weight of an edge: its square-root information, or 1 / sigma.
std::array<double, 3> translationWeight(const GraphEdge& e) {
    if (e.sqrt_info_xy[0] > 0.0 && e.sqrt_info_xy[2] > 0.0) return e.sqrt_info_xy;
    return {1.0 / e.sigma_xy, 0.0, 1.0 / e.sigma_xy};
}

struct RelativeCost {
    RelativeCost(const Pose2D& m, const std::array<double, 3>& l, double st)
        : z(m), L(l), wt(1.0 / st) {}
    template <typename T>
    bool operator()(const T* a, const T* b, T* r) const {
        using std::cos;
        using std::sin;
        const T dx = b[0] - a[0], dy = b[1] - a[1];
        const T ca = cos(a[2]), sa = sin(a[2]);
        const T px = ca * dx + sa * dy, py = -sa * dx + ca * dy;
        // Error expressed in the measured frame.
        const double cz = std::cos(z.theta), sz = std::sin(z.theta);
        const T ex = px - T(z.x), ey = py - T(z.y);
        const T mx = T(cz) * ex + T(sz) * ey, my = T(-sz) * ex + T(cz) * ey;
        r[0] = T(L[0]) * mx + T(L[1]) * my;
        r[1] = T(L[2]) * my;
        r[2] = T(wt) * wrapAngle(b[2] - a[2] - T(z.theta));
        return true;
    }
    Pose2D z;
    std::array<double, 3> L;
    double wt;
};

struct PriorCost {
    PriorCost(const Pose2D& m, double sxy, double st) : z(m), wxy(1.0 / sxy), wt(1.0 / st) {}
    template <typename T>
    bool operator()(const T* a, T* r) const {
        r[0] = T(wxy) * (a[0] - T(z.x));
        r[1] = T(wxy) * (a[1] - T(z.y));
        r[2] = T(wt) * wrapAngle(a[2] - T(z.theta));
        return true;
    }
    Pose2D z;
    double wxy, wt;
};

}  // namespace

std::size_t PoseGraph::addNode(const Pose2D& pose) {
    m_poses.push_back(pose);
    return m_poses.size() - 1;
}

std::size_t PoseGraph::addEdge(const GraphEdge& e) {
    if (e.from >= m_poses.size() || e.to >= m_poses.size() || e.from == e.to)
        throw std::invalid_argument("PoseGraph::addEdge: bad node index");
    m_edges.push_back(e);
    return m_edges.size() - 1;
}

Pose2D PoseGraph::residual(std::size_t edge) const {
    const GraphEdge& e = m_edges.at(edge);
    return e.measured.between(m_poses[e.from].between(m_poses[e.to]));
}

double PoseGraph::residualSigmas(std::size_t edge) const {
    const GraphEdge& e = m_edges.at(edge);
    const Pose2D r = residual(edge);
    const std::array<double, 3> L = translationWeight(e);
    const double t = std::hypot(L[0] * r.x + L[1] * r.y, L[2] * r.y);
    return std::max(t, std::abs(r.theta) / e.sigma_theta);
}

OptimizeReport PoseGraph::optimize(int max_iterations) {
    OptimizeReport rep;
    if (m_poses.size() < 2) return rep;
    std::vector<double> x(m_poses.size() * 3);
    for (std::size_t i = 0; i < m_poses.size(); ++i) {
        x[3 * i] = m_poses[i].x;
        x[3 * i + 1] = m_poses[i].y;
        x[3 * i + 2] = m_poses[i].theta;
    }
    ceres::Problem::Options po;
    po.loss_function_ownership = ceres::TAKE_OWNERSHIP;
    po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    for (const GraphEdge& e : m_edges) {
        if (!e.enabled) continue;
        auto* cost = new ceres::AutoDiffCostFunction<RelativeCost, 3, 3, 3>(
            new RelativeCost(e.measured, translationWeight(e), e.sigma_theta));
        ceres::LossFunction* loss = e.robust ? new ceres::HuberLoss(m_huber) : nullptr;
        problem.AddResidualBlock(cost, loss, &x[3 * e.from], &x[3 * e.to]);
    }
    for (const GraphPrior& p : m_priors) {
        auto* cost = new ceres::AutoDiffCostFunction<PriorCost, 3, 3>(
            new PriorCost(p.pose, p.sigma_xy, p.sigma_theta));
        problem.AddResidualBlock(cost, nullptr, &x[3 * p.node]);
    }
    if (problem.NumResidualBlocks() == 0) return rep;
    if (problem.HasParameterBlock(&x[0])) problem.SetParameterBlockConstant(&x[0]);
    ceres::Solver::Options opts;
    opts.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    opts.num_threads = 1;
    opts.max_num_iterations = max_iterations;
    opts.logging_type = ceres::SILENT;
    opts.minimizer_progress_to_stdout = false;
    ceres::Solver::Summary summary;
    ceres::Solve(opts, &problem, &summary);
    for (std::size_t i = 0; i < m_poses.size(); ++i)
        m_poses[i] = {x[3 * i], x[3 * i + 1], normalizeAngle(x[3 * i + 2])};
    rep.converged = summary.termination_type == ceres::CONVERGENCE;
    rep.iterations = static_cast<int>(summary.iterations.size());
    rep.initial_cost = summary.initial_cost;
    rep.final_cost = summary.final_cost;
    return rep;
}

}  // namespace augmap
