#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "grid/grid_info.h"

namespace augmap {

// Parameters of the graph mapper (GraphMapper), by name for `augmap-cli params` and --param.
struct GraphParams {
    double resolution = kDefaultResolution;  // map and matcher cell size, metres
    double node_distance = 0.5;  // metres travelled before a scan becomes a node
    double node_angle = 0.5;     // radians turned before a scan becomes a node
    double max_range = 0.0;      // beams at or beyond are ignored (0 = the scan's range_max)
    double match_range = 25.0;   // beams used for matching are cropped here, metres
    double match_margin = 1.0;   // ... and this much short of the scan's range_max (the map's edge)
    double map_range = 30.0;     // beams drawn into G are cropped here, metres
    double fill_gap = 0.4;       // reference: neighbouring hits closer than this are joined, metres
    double field_sigma = 0.06;   // likelihood field: spread of a hit, metres
    int local_nodes = 30;        // recent nodes forming the local map the scan is matched to
    double local_window = 0.4;   // local search: translation half-width, metres
    double local_angle = 0.25;   // local search: rotation half-width, radians
    double local_min_score = 0.35;        // below: the match is not trusted, odometry is used
    double local_translation_cost = 1.0;  // local search: prior towards the odometry, 1/m^2
    double local_rotation_cost = 1.0;     // ... 1/rad^2
    double local_retry_score = 0.5;       // below: searched again in a window wide_factor as wide
    double wide_factor = 3.0;             // (odometry that slipped or turned badly)
    int match_between_nodes = 1;          // 1: scans between nodes are matched to the local map too
    double loop_min_path = 10.0;      // a node is a loop candidate this many metres of path back
    double loop_radius = 4.0;         // candidates lie this close to the current estimate, metres
    int loop_nodes = 10;              // nodes each side of the candidate forming the loop map
    double loop_window = 1.5;         // loop search: translation half-width, metres
    double loop_window_rate = 0.02;   // ... plus this much per metre of path since the candidate
    double loop_max_window = 4.0;     // ... at most, metres
    double loop_angle = 0.35;         // loop search: rotation half-width, radians
    double loop_min_score = 0.55;     // a loop match must score at least this
    int loop_every = 2;               // nodes between loop searches
    int optimize_every = 3;           // consistent closures gathered before optimising them
    double gate_translation = 0.4;    // consistency: innovation allowed at zero path, metres
    double gate_rate = 0.06;          // ... plus this much per metre of path between the nodes
    double check_translation = 0.25;  // after optimising, a closure's residual must stay below
    double check_rotation = 0.06;     // ... (radians)
    double check_sigmas = 4.0;  // ... and no chain constraint may end up more sigmas off than this
    double seq_sigma_xy = 0.015;     // scan-to-local-map constraint: sigma, metres
    double seq_sigma_theta = 0.005;  // ... radians
    double seq_anisotropy = 1.0;  // ... up to this many times seq_sigma_xy where the match is weak
    double odom_sigma_xy = 0.2;   // odometry-only constraint (match not trusted): sigma, m
    double odom_sigma_theta = 0.1;     // ... radians
    double loop_sigma_xy = 0.05;       // loop constraint: sigma, metres
    double loop_sigma_theta = 0.02;    // ... radians
    double loop_huber = 1.0;           // robust (Huber) loss width on loop constraints, in sigmas
    double redraw_translation = 0.02;  // a node is redrawn in G when it moved this far, metres
    double redraw_rotation = 0.002;    // ... or turned this much, radians
    double occ_thresh = 0.25;          // hit fraction at which a cell shows as occupied
};

// One parameter: its name, current value and a one-line description.
struct GraphParamInfo {
    std::string name;
    double value = 0.0;
    bool integer = false;
    std::string description;
};

// Sets parameter `name`; throws std::invalid_argument on an unknown name or a bad value.
void setGraphParam(GraphParams& p, std::string_view name, double value);
// Value of parameter `name`; throws std::invalid_argument on an unknown name.
double getGraphParam(const GraphParams& p, std::string_view name);
// Every parameter with its value in `p`, in declaration order.
std::vector<GraphParamInfo> listGraphParams(const GraphParams& p = {});

}  // namespace augmap
