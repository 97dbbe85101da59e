#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/input_error.h"
#include "grid/grid_info.h"
#include "sim/lidar.h"
#include "sim/odometry_sim.h"
#include "sim/tour.h"
#include "sim/world.h"

namespace augmap {

// A malformed or missing scenario: names the file and the JSON field at fault.
class ScenarioError : public InputError {
public:
    // `field` is a JSON pointer such as "/world/obstacles/2/z" (empty for the whole file); line
    // is 1-based (0: none).
    ScenarioError(std::string file, std::string field, const std::string& message, int line = 0);
};

// Scenario files (JSON; lengths in metres, times in seconds, angles in degrees where the key
// ends in _deg; unknown keys are errors; every section but "world" and "tour" is optional):
//   name, description, seed (unsigned), robot {height}, ground_truth {resolution}
//   world {
//     interior: [[[x,y],...], ...]   free space of the building (default: walls' bounding box)
//     walls: [{id, from:[x,y], to:[x,y] | points:[[x,y],...], thickness=0.15, z=[0,2.5],
//              material="opaque"|"glass", seen_rotation_deg, seen_offset:[dx,dy]}]
//     obstacles: [{id, box:{center, size, yaw_deg} | polygon:[[x,y],...], z:[z_min,z_max],
//                  material, movable=false, seen_rotation_deg, seen_offset}]
//   }
//   lidar {height, fov_deg, beams, range_min, range_max, noise_sigma, outlier_probability,
//          rate_hz, offset {x, y, theta_deg}}
//   odometry {rate_hz, translation_noise, rotation_noise, rotation_per_translation_noise,
//             translation_bias, rotation_bias, heading_drift}
//   imu {enabled=true, rate_hz, noise_sigma, bias}   enabled: false = a robot without IMU
//   tour {start {x, y, theta_deg}, waypoints:[[x,y],...], max_linear_speed,
//         max_angular_speed_deg, waypoint_tolerance, max_duration}
//   events: [{type:"slip", t0, t1, angular_velocity_deg}
//            | {type:"move", t, obstacle, to:[x,y], rotate_deg} | {type:"remove", t, obstacle}]
// "seen_*" make the LIDAR see the geometry turned about its centroid / shifted (skewed walls);
// walls are extended by half their thickness at both ends so that corners close.

// Everything a simulated run needs: the world, the robot's sensors, its tour and the script.
struct Scenario {
    std::string name;         // e.g. "lab"
    std::string description;  // one line for the operator
    std::string file;         // where it was loaded from (empty when built in code)
    std::uint64_t seed = 1;
    World world;
    LidarConfig lidar;
    OdometryConfig odometry;
    ImuConfig imu;
    TourConfig tour;
    std::vector<SlipEvent> slips;
    std::vector<MoveEvent> moves;
    double robot_height = 0.8;  // m: obstacles starting below this block the robot
    double ground_truth_resolution = kDefaultResolution;  // m per cell of the ground-truth map
};

// Parses a scenario document; `file` names its origin in errors. Throws ScenarioError.
Scenario parseScenario(const nlohmann::json& doc, const std::string& file);
// Reads and parses a scenario file. Throws ScenarioError (missing file, bad JSON, bad field).
Scenario loadScenario(const std::string& path);
// Resolves a scenario name ("lab" -> <dir>/lab.json, first dir that has it) or an existing
// path. Throws ScenarioError listing the directories searched when nothing is found.
std::string findScenario(const std::string& nameOrPath, const std::vector<std::string>& searchDirs);
// Names of the scenarios (*.json stems) in the given directories, sorted, without duplicates;
// missing directories are skipped.
std::vector<std::string> listScenarios(const std::vector<std::string>& searchDirs);

}  // namespace augmap
