#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

#include "pipeline/mapping_pipeline.h"

namespace augmap::cli {

// A run that started but could not finish (e.g. the output folder cannot be written): exit 1.
class RunFailure : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// M for navigation: G merged with the edits in force now (Table I).
OccupancyGrid navigationMap(const OccupancyGrid& g, const Merger& merger);
// A run's metrics.json body: source, mapper, timings (wall / CPU seconds since the start), peak
// RSS, scans, publications, sensor seconds since `first_stamp` (NaN: none), M's size and cells.
nlohmann::json runMetrics(const MappingPipeline& pipeline, const MapUpdate& final_update,
                          const OccupancyGrid& m, std::uint64_t seed, int threads, double wall,
                          double cpu, double first_stamp);
// Writes DIR/map.yaml + map.pgm (m), robot.png (G), edited.png, trajectory.txt, metrics.json.
// Throws RunFailure when the folder cannot be written.
void writeRunFolder(const std::filesystem::path& out_dir, const OccupancyGrid& m,
                    const MapUpdate& final_update, const EditLayer* edits,
                    const std::vector<TimedPose>& trajectory, const nlohmann::json& metrics);
// The closing lines on stderr: scans, times, peak RSS, skipped lines and the files written.
void printRunSummary(const MappingPipeline& pipeline, const MapUpdate& final_update,
                     const nlohmann::json& metrics, const std::filesystem::path& out_dir);

// `augmap-cli run ...`: maps a scenario or a CARMEN log headless. Returns the exit code.
int runRun(int argc, char** argv);
// `augmap-cli params`: prints the mapper parameters with their defaults.
int runParams();

}  // namespace augmap::cli
