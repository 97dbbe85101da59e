#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/lidar.h"
#include "sim/odometry_sim.h"
#include "sim/tour.h"
#include "sim/world.h"

namespace augmap {

// A malformed or missing scenario: names the file and the JSON field at fault.
class ScenarioError : public std::runtime_error {
public:
    // `field` is a JSON pointer such as "/world/obstacles/2/z" (empty for the whole file).
    ScenarioError(std::string file, std::string field, const std::string& message);
    const std::string& file() const { return m_file; }
    const std::string& field() const { return m_field; }

private:
    std::string m_file;
    std::string m_field;
};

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
    double robot_height = 0.8;              // m: obstacles starting below this block the robot
    double ground_truth_resolution = 0.05;  // m per cell of the ground-truth map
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
