#include <filesystem>
#include <iterator>
#include <mutex>
#include <stdexcept>

#include "pipeline/mapping_pipeline.h"
#include "pipeline/source_spec.h"
#include "sim/scenario.h"
#include "slam/graph/graph_mapper.h"
#include "slam/log_odds_mapper.h"
#include "slam/rbpf_mapper.h"
#include "sources/carmen_log_source.h"
#include "sources/simulator_source.h"

namespace augmap {
namespace {

std::mutex g_factories_mutex;
std::map<SourceSpec::Kind, PipelineFactory>& factories() {
    static std::map<SourceSpec::Kind, PipelineFactory> f;
    return f;
}

const char* kindName(SourceSpec::Kind k) {
    switch (k) {
        case SourceSpec::Kind::Scenario:
            return "scenario";
        case SourceSpec::Kind::CarmenLog:
            return "carmen_log";
        case SourceSpec::Kind::Ros1:
            return "ros1";
        case SourceSpec::Kind::Rosbridge:
            return "rosbridge";
    }
    return "scenario";
}

}  // namespace

void registerPipelineFactory(SourceSpec::Kind kind, PipelineFactory factory) {
    std::lock_guard lock(g_factories_mutex);
    factories()[kind] = std::move(factory);
}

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

namespace {
struct MapperKindEntry {
    SourceSpec::MapperKind kind;
    const char* name;   // command lines, files, ROS parameters
    const char* label;  // for the operator
};
constexpr MapperKindEntry kMapperNames[] = {
    {SourceSpec::MapperKind::ParticleFilter, "rbpf", "particle filter"},
    {SourceSpec::MapperKind::Odometry, "odometry", "odometry only"},
    {SourceSpec::MapperKind::Graph, "graph", "pose graph"},
};
}  // namespace

std::string mapperKindName(SourceSpec::MapperKind kind) {
    for (const MapperKindEntry& e : kMapperNames)
        if (e.kind == kind) return e.name;
    return "rbpf";
}

std::string mapperKindLabel(SourceSpec::MapperKind kind) {
    for (const MapperKindEntry& e : kMapperNames)
        if (e.kind == kind) return e.label;
    return kMapperNames[0].label;
}

std::vector<SourceSpec::MapperKind> mapperKinds() {
    std::vector<SourceSpec::MapperKind> kinds;
    for (const MapperKindEntry& e : kMapperNames) kinds.push_back(e.kind);
    return kinds;
}

std::optional<SourceSpec::MapperKind> mapperKindFromName(std::string_view name) {
    for (const MapperKindEntry& e : kMapperNames)
        if (name == e.name) return e.kind;
    return std::nullopt;
}

std::string mapperKindNames() {
    std::string out;
    const std::size_t n = std::size(kMapperNames);
    for (std::size_t i = 0; i < n; ++i) {
        if (i > 0) out += i + 1 == n ? " or " : ", ";
        out += kMapperNames[i].name;
    }
    return out;
}

void validateMapperParams(SourceSpec::MapperKind kind,
                          const std::map<std::string, double>& params) {
    GMappingParams g;
    GraphParams p;
    for (const auto& [name, value] : params) {
        if (kind == SourceSpec::MapperKind::Graph)
            setGraphParam(p, name, value);
        else
            setGMappingParam(g, name, value);
    }
}

nlohmann::json sourceSpecToJson(const SourceSpec& spec) {
    nlohmann::json j = {{"kind", kindName(spec.kind)}, {"location", spec.location},
                        {"seed", spec.seed},           {"mapper", mapperKindName(spec.mapper)},
                        {"particles", spec.particles}, {"threads", spec.threads},
                        {"params", spec.mapper_params}};
    if (!spec.link_options.empty()) j["link"] = spec.link_options;
    return j;
}

void sourceSpecFromJson(const nlohmann::json& j, SourceSpec& spec,
                        const json_fields::Where& where) {
    namespace jf = json_fields;
    const auto field = [&](const char* name) -> const nlohmann::json& {
        return jf::member(j, where, name);
    };
    const std::string& kind = jf::string(field("kind"), where / "kind");
    if (kind != "scenario" && kind != "carmen_log" && kind != "ros1" && kind != "rosbridge")
        jf::fail(where / "kind",
                 "must be scenario, carmen_log, ros1 or rosbridge, not \"" + kind + "\"");
    const std::string& mapper_name = jf::string(field("mapper"), where / "mapper");
    const std::optional<SourceSpec::MapperKind> mapper = mapperKindFromName(mapper_name);
    if (!mapper)
        jf::fail(where / "mapper",
                 "must be " + mapperKindNames() + ", not \"" + mapper_name + "\"");
    const auto particles =
        static_cast<int>(jf::integer(field("particles"), where / "particles", 1, 10000));
    const std::string& location = jf::string(field("location"), where / "location");
    const std::uint64_t seed = jf::unsignedInteger(field("seed"), where / "seed");
    int threads = 0;
    if (const auto* t = jf::find(j, where, "threads"))
        threads = static_cast<int>(jf::integer(*t, where / "threads", 0, 1024));
    std::map<std::string, double> params;
    if (const auto* p = jf::find(j, where, "params"))
        for (const auto& [name, value] : jf::object(*p, where / "params").items())
            params[name] = jf::number(value, where / "params" / name);
    std::map<std::string, std::string> link;
    if (const auto* l = jf::find(j, where, "link"))
        for (const auto& [name, value] : jf::object(*l, where / "link").items())
            link[name] = jf::string(value, where / "link" / name);
    spec.kind = kind == "scenario"     ? SourceSpec::Kind::Scenario
                : kind == "carmen_log" ? SourceSpec::Kind::CarmenLog
                : kind == "ros1"       ? SourceSpec::Kind::Ros1
                                       : SourceSpec::Kind::Rosbridge;
    spec.location = location;
    spec.seed = seed;
    spec.mapper = *mapper;
    spec.particles = particles;
    spec.threads = threads;
    spec.mapper_params = std::move(params);
    spec.link_options = std::move(link);
}

void sourceSpecFromJson(const nlohmann::json& j, SourceSpec& spec) {
    const json_fields::Source source{"source spec"};
    sourceSpecFromJson(j, spec, {source, ""});
}

std::unique_ptr<Mapper> makeMapper(const SourceSpec& spec) {
    if (spec.mapper == SourceSpec::MapperKind::Odometry) return std::make_unique<LogOddsMapper>();
    if (spec.mapper == SourceSpec::MapperKind::Graph) {
        GraphParams graph;
        for (const auto& [name, value] : spec.mapper_params) setGraphParam(graph, name, value);
        return makeGraphMapper(graph);
    }
    GMappingParams params;
    params.particles = spec.particles;
    for (const auto& [name, value] : spec.mapper_params) setGMappingParam(params, name, value);
    return makeRbpfMapper(params, RbpfOptions{spec.seed, spec.threads});
}

std::unique_ptr<MappingPipeline> makePipeline(const SourceSpec& spec) {
    if (spec.kind == SourceSpec::Kind::Ros1 || spec.kind == SourceSpec::Kind::Rosbridge) {
        PipelineFactory f;
        {
            std::lock_guard lock(g_factories_mutex);
            auto it = factories().find(spec.kind);
            if (it != factories().end()) f = it->second;
        }
        if (!f)
            throw std::runtime_error(spec.kind == SourceSpec::Kind::Ros1
                                         ? "augmap was built without the ROS 1 link (AUGMAP_WITH_ROS1)"
                                         : "augmap was built without the rosbridge link (Qt WebSockets)");
        return f(spec);
    }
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
