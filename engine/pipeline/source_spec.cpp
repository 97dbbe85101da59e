#include <filesystem>

#include "pipeline/mapping_pipeline.h"
#include "pipeline/source_spec.h"
#include "sim/scenario.h"
#include "slam/log_odds_mapper.h"
#include "slam/rbpf_mapper.h"
#include "sources/carmen_log_source.h"
#include "sources/simulator_source.h"

namespace augmap {

std::vector<std::string> defaultScenarioDirs(const std::string& executable_dir) {
    namespace fs = std::filesystem;
    const std::vector<fs::path> candidates = {
        fs::path(executable_dir) / "../share/augmap/scenarios",  // installed layout
        fs::path(AUGMAP_INSTALL_SCENARIO_DIR),
        fs::path(AUGMAP_SOURCE_SCENARIO_DIR),  // developer build
    };
    std::vector<std::string> dirs;
    std::error_code ec;
    for (const fs::path& p : candidates)
        if (fs::is_directory(p, ec)) dirs.push_back(fs::weakly_canonical(p, ec).string());
    return dirs;
}

std::unique_ptr<MappingPipeline> makePipeline(const SourceSpec& spec) {
    std::unique_ptr<SensorSource> source;
    if (spec.kind == SourceSpec::Kind::Scenario) {
        const Scenario scenario = loadScenario(findScenario(spec.location, spec.scenario_dirs));
        source = makeSimulatorSource(scenario, spec.seed);
    } else {
        source = openCarmenLog(spec.location);
    }
    std::unique_ptr<Mapper> mapper;
    if (spec.mapper == SourceSpec::MapperKind::Odometry) {
        mapper = std::make_unique<LogOddsMapper>();
    } else {
        GMappingParams params;
        params.particles = spec.particles;
        for (const auto& [name, value] : spec.mapper_params) setGMappingParam(params, name, value);
        mapper = makeRbpfMapper(params, RbpfOptions{spec.seed, spec.threads});
    }
    return std::make_unique<MappingPipeline>(std::move(source), std::move(mapper));
}

}  // namespace augmap
