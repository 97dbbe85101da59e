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

nlohmann::json sourceSpecToJson(const SourceSpec& spec) {
    return {{"kind", spec.kind == SourceSpec::Kind::Scenario ? "scenario" : "carmen_log"},
            {"location", spec.location},
            {"seed", spec.seed},
            {"mapper", spec.mapper == SourceSpec::MapperKind::ParticleFilter ? "rbpf" : "odometry"},
            {"particles", spec.particles},
            {"threads", spec.threads},
            {"params", spec.mapper_params}};
}

void sourceSpecFromJson(const nlohmann::json& j, SourceSpec& spec) {
    auto field = [&](const char* name) -> const nlohmann::json& {
        if (!j.is_object() || !j.contains(name))
            throw std::invalid_argument(std::string("source: missing ") + name);
        return j.at(name);
    };
    try {
        const std::string kind = field("kind").get<std::string>();
        if (kind != "scenario" && kind != "carmen_log")
            throw std::invalid_argument("source.kind must be scenario or carmen_log");
        const std::string mapper = field("mapper").get<std::string>();
        if (mapper != "rbpf" && mapper != "odometry")
            throw std::invalid_argument("source.mapper must be rbpf or odometry");
        const int particles = field("particles").get<int>();
        if (particles < 1 || particles > 10000)
            throw std::invalid_argument("source.particles out of range");
        spec.kind = kind == "scenario" ? SourceSpec::Kind::Scenario : SourceSpec::Kind::CarmenLog;
        spec.location = field("location").get<std::string>();
        spec.seed = field("seed").get<std::uint64_t>();
        spec.mapper = mapper == "rbpf" ? SourceSpec::MapperKind::ParticleFilter
                                       : SourceSpec::MapperKind::Odometry;
        spec.particles = particles;
        spec.threads = j.value("threads", 0);
        spec.mapper_params = j.value("params", std::map<std::string, double>{});
    } catch (const nlohmann::json::exception& e) {
        throw std::invalid_argument(std::string("source: ") + e.what());
    }
}

std::unique_ptr<Mapper> makeMapper(const SourceSpec& spec) {
    if (spec.mapper == SourceSpec::MapperKind::Odometry) return std::make_unique<LogOddsMapper>();
    GMappingParams params;
    params.particles = spec.particles;
    for (const auto& [name, value] : spec.mapper_params) setGMappingParam(params, name, value);
    return makeRbpfMapper(params, RbpfOptions{spec.seed, spec.threads});
}

std::unique_ptr<MappingPipeline> makePipeline(const SourceSpec& spec) {
    std::unique_ptr<SensorSource> source;
    if (spec.kind == SourceSpec::Kind::Scenario) {
        const Scenario scenario = loadScenario(findScenario(spec.location, spec.scenario_dirs));
        source = makeSimulatorSource(scenario, spec.seed);
    } else {
        source = openCarmenLog(spec.location);
    }
    auto pipeline = std::make_unique<MappingPipeline>(std::move(source), makeMapper(spec));
    if (spec.resume)
        pipeline->resumeFrom(spec.resume->robot_map, spec.resume->trajectory, spec.resume->stamp);
    return pipeline;
}

}  // namespace augmap
