#include "rosbridge/rosbridge_source.h"

#include <mutex>
#include <stdexcept>


namespace augmap {
namespace {

std::mutex g_current_mutex;
std::weak_ptr<LiveSource> g_current;  // the last pipeline's source, for rosbridgeLinkStatus()

}  // namespace

RosbridgeClientOptions rosbridgeClientOptions(const std::string& url,
                                              const std::map<std::string, std::string>& link) {
    RosbridgeClientOptions o;
    o.url = url;
    const std::map<std::string, std::string*> fields = {
        {"scan_topic", &o.scan_topic},   {"odom_topic", &o.odom_topic},
        {"tf_topic", &o.tf_topic},       {"tf_static_topic", &o.tf_static_topic},
        {"imu_topic", &o.imu_topic},     {"map_topic", &o.map_topic},
        {"odom_frame", &o.frames.odom},  {"base_frame", &o.frames.base},
        {"style", &o.style},             {"compression", &o.compression}};
    for (const auto& [name, value] : link) {
        const auto f = fields.find(name);
        if (f == fields.end())
            throw std::invalid_argument("rosbridge: unknown link option '" + name + "'");
        // Empty: not subscribed / not sent where that means something, else the default.
        if (!value.empty() || name == "imu_topic" || name == "map_topic") *f->second = value;
    }
    return o;
}

std::unique_ptr<MappingPipeline> makeRosbridgePipeline(const SourceSpec& spec,
                                                       const RosbridgeClientOptions& options,
                                                       std::shared_ptr<LiveSource>* live_out) {
    auto live = std::make_shared<LiveSource>(options.url, 1'000'000);
    std::unique_ptr<Mapper> mapper = makeMapper(spec);  // a bad parameter: before connecting
    std::shared_ptr<RosbridgeClient> client = RosbridgeClient::start(options, live);
    auto pipeline = std::make_unique<MappingPipeline>(readerOf(live), std::move(mapper));
    pipeline->addLink(std::move(client));
    {
        std::lock_guard lock(g_current_mutex);
        g_current = live;
    }
    if (live_out) *live_out = std::move(live);
    return pipeline;
}

void registerRosbridgeSource() {
    registerPipelineFactory(SourceSpec::Kind::Rosbridge, [](const SourceSpec& spec) {
        return makeRosbridgePipeline(spec, rosbridgeClientOptions(spec.location, spec.link_options));
    });
}

std::optional<LinkStatus> rosbridgeLinkStatus() {
    std::shared_ptr<LiveSource> live;
    {
        std::lock_guard lock(g_current_mutex);
        live = g_current.lock();
    }
    return live ? live->linkStatus() : std::nullopt;
}

}  // namespace augmap
