#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/json_fields.h"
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

// What the worker should map: a simulated scenario, a recorded log or a live robot link, and
// with which mapper.
struct SourceSpec {
    // Ros1: a live robot through the native ROS 1 link (location = master URI, empty for
    // ROS_MASTER_URI; link_options = topic names); built by the factory the link registers.
    // Rosbridge: a live robot behind a rosbridge server (location = ws://HOST:PORT,
    // link_options = topic names); built by the factory app/rosbridge registers.
    enum class Kind { Scenario, CarmenLog, Ros1, Rosbridge };
    enum class MapperKind { ParticleFilter, Odometry, Graph };
    Kind kind = Kind::Scenario;
    std::string location = "lab";  // scenario name / path, or log path
    std::uint64_t seed = 1;
    MapperKind mapper = MapperKind::ParticleFilter;
    int particles = 30;
    int threads = 0;                                  // 0: all cores
    std::map<std::string, double> mapper_params;      // GMapping parameter overrides by name
    std::vector<std::string> scenario_dirs;           // where scenarios are looked up
    std::map<std::string, std::string> link_options;  // live links: "scan_topic" -> "/scan"...
    std::shared_ptr<const ResumeState> resume;        // null: start from scratch
    std::uint64_t run_id = 0;  // echoed in every snapshot, so stale ones can be told apart
};

using SourceSpecPtr = std::shared_ptr<const SourceSpec>;

// The one place mapper kinds meet their names: "rbpf", "odometry", "graph".
std::string mapperKindName(SourceSpec::MapperKind kind);
// The kind's name for the operator: "particle filter", "odometry only", "pose graph".
std::string mapperKindLabel(SourceSpec::MapperKind kind);
// Every mapper kind, the default (rbpf) first.
std::vector<SourceSpec::MapperKind> mapperKinds();
// The kind named `name`, or nullopt for an unknown name.
std::optional<SourceSpec::MapperKind> mapperKindFromName(std::string_view name);
// "rbpf, odometry or graph" (for messages).
std::string mapperKindNames();
// Checks `params` against the parameter set of mapper `kind`; throws std::invalid_argument
// naming the bad parameter.
void validateMapperParams(SourceSpec::MapperKind kind, const std::map<std::string, double>& params);

// Scenario folders: next to the executable (installed layout), the configured install folder and
// the source tree's (developer builds); existing folders only.
std::vector<std::string> defaultScenarioDirs(const std::string& executable_dir);

// The spec's source and mapper settings as JSON (no scenario dirs, resume state or run id).
nlohmann::json sourceSpecToJson(const SourceSpec& spec);
// Reads sourceSpecToJson() output into `spec` (other fields kept), with the typed JSON reader:
// a bad field throws `where`'s error (an InputError) naming it, e.g. "/settings/source/kind".
// Without `where`: an InputError of "source spec", fields named from its root ("/kind").
void sourceSpecFromJson(const nlohmann::json& j, SourceSpec& spec, const json_fields::Where& where);
void sourceSpecFromJson(const nlohmann::json& j, SourceSpec& spec);

// Builds the pipelines of a live kind (a robot link library registers one at start-up, so the
// engine stays free of middleware). Replaces any factory registered before for `kind`.
using PipelineFactory = std::function<std::unique_ptr<MappingPipeline>(const SourceSpec&)>;
void registerPipelineFactory(SourceSpec::Kind kind, PipelineFactory factory);
class Mapper;
// The mapper the spec describes (seed, particles, parameters), for any source. Throws
// std::invalid_argument for a bad parameter.
std::unique_ptr<Mapper> makeMapper(const SourceSpec& spec);

// Builds the pipeline the spec describes. Throws std::exception with a message that names the
// file (missing scenario, unreadable log, bad parameter).
std::unique_ptr<MappingPipeline> makePipeline(const SourceSpec& spec);

}  // namespace augmap
