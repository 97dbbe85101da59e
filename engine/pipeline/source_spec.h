#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/pose2d.h"
#include "grid/occupancy_grid.h"

namespace augmap {

// A saved session to resume: its robot map, trajectory and the sensor time it ended at.
struct ResumeState {
    OccupancyGrid robot_map;
    std::vector<TimedPose> trajectory;
    double stamp = 0.0;
};

class MappingPipeline;

// What the worker should map: a simulated scenario or a recorded log, and with which mapper.
struct SourceSpec {
    enum class Kind { Scenario, CarmenLog };
    enum class MapperKind { ParticleFilter, Odometry };
    Kind kind = Kind::Scenario;
    std::string location = "lab";  // scenario name / path, or log path
    std::uint64_t seed = 1;
    MapperKind mapper = MapperKind::ParticleFilter;
    int particles = 30;
    int threads = 0;                              // 0: all cores
    std::map<std::string, double> mapper_params;  // GMapping parameter overrides by name
    std::vector<std::string> scenario_dirs;       // where scenarios are looked up
    std::shared_ptr<const ResumeState> resume;    // null: start from scratch
    std::uint64_t run_id = 0;  // echoed in every snapshot, so stale ones can be told apart
};

using SourceSpecPtr = std::shared_ptr<const SourceSpec>;

// Scenario folders: next to the executable (installed layout), the configured install folder and
// the source tree's (developer builds); existing folders only.
std::vector<std::string> defaultScenarioDirs(const std::string& executable_dir);

// The spec's source and mapper settings as JSON (no scenario dirs, resume state or run id).
nlohmann::json sourceSpecToJson(const SourceSpec& spec);
// Reads sourceSpecToJson() output into `spec` (other fields kept). Throws std::invalid_argument
// naming the bad field.
void sourceSpecFromJson(const nlohmann::json& j, SourceSpec& spec);

class Mapper;
// The mapper the spec describes (seed, particles, parameters), for any source. Throws
// std::invalid_argument for a bad parameter.
std::unique_ptr<Mapper> makeMapper(const SourceSpec& spec);

// Builds the pipeline the spec describes. Throws std::exception with a message that names the
// file (missing scenario, unreadable log, bad parameter).
std::unique_ptr<MappingPipeline> makePipeline(const SourceSpec& spec);

}  // namespace augmap
