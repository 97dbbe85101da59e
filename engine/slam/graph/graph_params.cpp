#include "slam/graph/graph_params.h"

#include <cmath>
#include <stdexcept>

namespace augmap {

namespace {

enum class Range { NonNegative, Positive, AtLeastOne, Fraction, Flag };

struct Descriptor {
    const char* name;
    double GraphParams::*d = nullptr;
    int GraphParams::*i = nullptr;
    Range range;
    const char* description;
};

using P = GraphParams;
constexpr Descriptor kParams[] = {
    {"resolution", &P::resolution, nullptr, Range::Positive, "map and matcher cell size, m"},
    {"node_distance", &P::node_distance, nullptr, Range::NonNegative,
     "metres travelled before a scan becomes a node"},
    {"node_angle", &P::node_angle, nullptr, Range::NonNegative,
     "radians turned before a scan becomes a node"},
    {"max_range", &P::max_range, nullptr, Range::NonNegative,
     "beams at or beyond are ignored, m (0 = the scan's range_max)"},
    {"match_range", &P::match_range, nullptr, Range::Positive, "beams matched up to, m"},
    {"match_margin", &P::match_margin, nullptr, Range::NonNegative,
     "beams matched up to this much short of range_max, m"},
    {"map_range", &P::map_range, nullptr, Range::Positive, "beams drawn into G up to, m"},
    {"fill_gap", &P::fill_gap, nullptr, Range::NonNegative,
     "reference hits closer than this are joined, m"},
    {"field_sigma", &P::field_sigma, nullptr, Range::Positive, "likelihood field spread, m"},
    {"local_nodes", nullptr, &P::local_nodes, Range::AtLeastOne,
     "recent nodes forming the local map"},
    {"local_window", &P::local_window, nullptr, Range::Positive,
     "local search translation half-width, m"},
    {"local_angle", &P::local_angle, nullptr, Range::Positive,
     "local search rotation half-width, rad"},
    {"local_min_score", &P::local_min_score, nullptr, Range::Fraction,
     "local matches scoring below are not trusted"},
    {"local_translation_cost", &P::local_translation_cost, nullptr, Range::NonNegative,
     "local search prior towards the odometry, 1/m^2"},
    {"local_rotation_cost", &P::local_rotation_cost, nullptr, Range::NonNegative,
     "local search prior towards the odometry, 1/rad^2"},
    {"local_retry_score", &P::local_retry_score, nullptr, Range::Fraction,
     "local matches scoring below are searched again wider"},
    {"wide_factor", &P::wide_factor, nullptr, Range::Positive,
     "the wider local search's size, times the normal one"},
    {"match_between_nodes", nullptr, &P::match_between_nodes, Range::Flag,
     "1: scans between nodes are matched to the local map (else they follow odometry)"},
    {"loop_min_path", &P::loop_min_path, nullptr, Range::NonNegative,
     "path back to a loop candidate, m"},
    {"loop_radius", &P::loop_radius, nullptr, Range::Positive,
     "loop candidates lie this close to the estimate, m"},
    {"loop_nodes", nullptr, &P::loop_nodes, Range::AtLeastOne,
     "nodes each side of a candidate in the loop map"},
    {"loop_window", &P::loop_window, nullptr, Range::Positive,
     "loop search translation half-width, m"},
    {"loop_window_rate", &P::loop_window_rate, nullptr, Range::NonNegative,
     "loop window growth per metre of path"},
    {"loop_max_window", &P::loop_max_window, nullptr, Range::Positive, "largest loop window, m"},
    {"loop_angle", &P::loop_angle, nullptr, Range::Positive,
     "loop search rotation half-width, rad"},
    {"loop_min_score", &P::loop_min_score, nullptr, Range::Fraction, "least score of a loop match"},
    {"loop_every", nullptr, &P::loop_every, Range::AtLeastOne, "nodes between loop searches"},
    {"optimize_every", nullptr, &P::optimize_every, Range::AtLeastOne,
     "consistent closures gathered before optimising"},
    {"gate_translation", &P::gate_translation, nullptr, Range::NonNegative,
     "consistency gate at zero path, m"},
    {"gate_rate", &P::gate_rate, nullptr, Range::NonNegative,
     "consistency gate growth per metre of path"},
    {"check_translation", &P::check_translation, nullptr, Range::Positive,
     "largest closure residual after optimising, m"},
    {"check_rotation", &P::check_rotation, nullptr, Range::Positive,
     "largest closure residual after optimising, rad"},
    {"check_sigmas", &P::check_sigmas, nullptr, Range::Positive,
     "largest chain residual after a closure, sigmas"},
    {"seq_sigma_xy", &P::seq_sigma_xy, nullptr, Range::Positive, "scan-match constraint sigma, m"},
    {"seq_sigma_theta", &P::seq_sigma_theta, nullptr, Range::Positive,
     "scan-match constraint sigma, rad"},
    {"seq_anisotropy", &P::seq_anisotropy, nullptr, Range::AtLeastOne,
     "scan-match sigma along its weakest direction, times seq_sigma_xy (1 = isotropic)"},
    {"odom_sigma_xy", &P::odom_sigma_xy, nullptr, Range::Positive, "odometry constraint sigma, m"},
    {"odom_sigma_theta", &P::odom_sigma_theta, nullptr, Range::Positive,
     "odometry constraint sigma, rad"},
    {"loop_sigma_xy", &P::loop_sigma_xy, nullptr, Range::Positive, "loop constraint sigma, m"},
    {"loop_sigma_theta", &P::loop_sigma_theta, nullptr, Range::Positive,
     "loop constraint sigma, rad"},
    {"loop_huber", &P::loop_huber, nullptr, Range::Positive,
     "Huber loss width on loop constraints, sigmas"},
    {"redraw_translation", &P::redraw_translation, nullptr, Range::NonNegative,
     "node moved this far is redrawn, m"},
    {"redraw_rotation", &P::redraw_rotation, nullptr, Range::NonNegative,
     "node turned this much is redrawn, rad"},
    {"occ_thresh", &P::occ_thresh, nullptr, Range::Fraction, "hit fraction shown as occupied"},
};

const Descriptor& find(std::string_view name) {
    for (const Descriptor& d : kParams)
        if (name == d.name) return d;
    throw std::invalid_argument("unknown graph mapper parameter '" + std::string(name) + "'");
}

}  // namespace

void setGraphParam(GraphParams& p, std::string_view name, double value) {
    const Descriptor& d = find(name);
    auto bad = [&](const char* why) {
        throw std::invalid_argument("graph mapper parameter '" + std::string(name) + "' " + why);
    };
    if (!std::isfinite(value)) bad("must be finite");
    switch (d.range) {
        case Range::NonNegative:
            if (value < 0) bad("must be >= 0");
            break;
        case Range::Positive:
            if (value <= 0) bad("must be > 0");
            break;
        case Range::AtLeastOne:
            if (value < 1) bad("must be >= 1");
            break;
        case Range::Fraction:
            if (value < 0 || value > 1) bad("must be in [0, 1]");
            break;
        case Range::Flag:
            if (value != 0 && value != 1) bad("must be 0 or 1");
            break;
    }
    if (d.i) {
        if (value != std::floor(value) || value > 1e6) bad("must be an integer");
        p.*d.i = static_cast<int>(value);
    } else {
        p.*d.d = value;
    }
}

double getGraphParam(const GraphParams& p, std::string_view name) {
    const Descriptor& d = find(name);
    return d.i ? static_cast<double>(p.*d.i) : p.*d.d;
}

std::vector<GraphParamInfo> listGraphParams(const GraphParams& p) {
    std::vector<GraphParamInfo> out;
    for (const Descriptor& d : kParams)
        out.push_back(
            {d.name, d.i ? static_cast<double>(p.*d.i) : p.*d.d, d.i != nullptr, d.description});
    return out;
}

}  // namespace augmap
