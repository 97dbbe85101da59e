#include "ros1_link.h"

#include <algorithm>
#include <stdexcept>

#include "pipeline/source_spec.h"
#include "slam/gmapping_params.h"
#include "slam/graph/graph_params.h"

namespace augmap {
namespace {

ros1::PlainGrid plain(const std::shared_ptr<const OccupancyGrid>& g) {
    ros1::PlainGrid p;
    // Shares the grid (kept alive by the aliasing pointer), no copy on the mapping thread.
    p.data = std::shared_ptr<const std::int8_t>(g, g->data().data());
    p.width = g->width();
    p.height = g->height();
    p.resolution = g->info().resolution;
    p.origin_x = g->info().origin_x;
    p.origin_y = g->info().origin_y;
    return p;
}

ros1::PlainPose plain(const Pose2D& p) {
    return {p.x, p.y, p.theta};
}

std::mutex g_current_mutex;
std::weak_ptr<LiveSource> g_current;  // the factory's last source, for ros1LinkStatus()

}  // namespace

Ros1Link::~Ros1Link() {
    shutdown();
}

void Ros1Link::shutdown() {
    if (m_node) m_node->shutdown();
}

void Ros1Link::publishMaps(const MapUpdate& update) {
    if (!m_node || !update.robot || !update.merged || !update.navigation) return;
    ros1::PlainMaps maps;
    maps.m = plain(update.navigation);
    maps.h = plain(update.merged);
    maps.g = plain(update.robot);
    maps.pose = plain(update.pose);
    maps.odom = plain(update.last_scan.odom);
    maps.stamp = update.stamp;
    m_node->publish(std::move(maps));
}

std::vector<OccupancyGrid> Ros1Link::takeRemoteEdits() {
    std::lock_guard lock(m_mutex);
    std::vector<OccupancyGrid> out;
    out.swap(m_edits);
    return out;
}

void Ros1Link::addRemoteEdit(OccupancyGrid u) {
    std::lock_guard lock(m_mutex);
    m_edits.push_back(std::move(u));
}

Ros1Session startRos1Session(const ros1::NodeOptions& opts, double wait_seconds) {
    Ros1Session s;
    s.source = std::make_shared<LiveSource>("ROS 1 node " + opts.node_name);
    s.link = std::make_shared<Ros1Link>();
    // Both mappers' parameter names are read; ~mapper says which set applies.
    std::vector<std::string> gmapping_names, graph_names, names;
    for (const GMappingParamInfo& p : listGMappingParams()) gmapping_names.push_back(p.name);
    for (const GraphParamInfo& p : listGraphParams()) graph_names.push_back(p.name);
    names = gmapping_names;
    names.insert(names.end(), graph_names.begin(), graph_names.end());

    ros1::NodeSink sink;
    const std::shared_ptr<LiveSource> live = s.source;
    // The link owns the node, whose threads call these: capture the link weakly (no cycle).
    const std::weak_ptr<Ros1Link> link = s.link;
    sink.scan = [live](ros1::PlainScan p) {
        LaserScan scan;
        scan.stamp = p.stamp;
        scan.angle_min = p.angle_min;
        scan.angle_increment = p.angle_increment;
        scan.range_min = p.range_min;
        scan.range_max = p.range_max;
        scan.ranges = std::move(p.ranges);
        scan.odom = {p.odom.x, p.odom.y, p.odom.theta};
        scan.laser_offset = {p.laser.x, p.laser.y, p.laser.theta};
        live->push(std::move(scan));
    };
    sink.imu = [live](double stamp, double yaw_rate) { live->push(Imu{stamp, yaw_rate}); };
    sink.dropScan = [live](const std::string& reason) { live->dropScan(reason); };
    sink.message = [live](const std::string& channel) { live->noteMessage(channel); };
    sink.odometry = [live] { live->noteOdometry(); };
    sink.warn = [live](const std::string& w) { live->warn(w); };
    sink.connection = [live](bool up, const std::string& state) { live->setConnection(up, state); };
    sink.edit = [link](ros1::PlainEdit e) {
        GridInfo info;
        info.resolution = e.resolution;
        info.origin_x = e.origin_x;
        info.origin_y = e.origin_y;
        info.width = e.width;
        info.height = e.height;
        OccupancyGrid u(info, 0);
        u.mutableData() = std::move(e.data);
        if (auto l = link.lock()) l->addRemoteEdit(std::move(u));
    };
    s.link->attach(ros1::startNode(opts, std::move(sink), names, wait_seconds));
    s.settings = s.link->node().settings();
    const std::optional<SourceSpec::MapperKind> kind = mapperKindFromName(s.settings.mapper);
    if (!kind) {
        s.link->shutdown();
        throw std::invalid_argument("parameter ~mapper must be " + mapperKindNames() + ", got '" +
                                    s.settings.mapper + "'");
    }
    s.mapper.mapper = *kind;
    s.mapper.seed = static_cast<std::uint64_t>(std::max(0, s.settings.seed));
    s.mapper.threads = s.settings.threads;
    const std::vector<std::string>& own =
        *kind == SourceSpec::MapperKind::Graph ? graph_names : gmapping_names;
    for (const auto& [name, value] : s.settings.mapper_params)
        if (std::find(own.begin(), own.end(), name) != own.end())
            s.mapper.mapper_params[name] = value;
    try {
        validateMapperParams(s.mapper.mapper, s.mapper.mapper_params);
        if (*kind == SourceSpec::MapperKind::ParticleFilter) {
            GMappingParams g;
            for (const auto& [name, value] : s.mapper.mapper_params)
                setGMappingParam(g, name, value);
            validateGMappingParams(g);
        }
    } catch (const std::invalid_argument& e) {
        s.link->shutdown();
        throw std::invalid_argument(std::string("parameter ~") + e.what());
    }
    if (!(s.settings.map_update_interval > 0))
        throw std::invalid_argument("parameter ~map_update_interval must be positive");
    s.pipeline.publish_period = s.settings.map_update_interval;
    s.source->setConnection(true, "connected");
    return s;
}

std::unique_ptr<MappingPipeline> makeRos1Pipeline(const Ros1Session& session) {
    auto pipeline = std::make_unique<MappingPipeline>(
        readerOf(session.source), makeMapper(session.mapper), session.pipeline);
    pipeline->addLink(session.link);
    return pipeline;
}

}  // namespace augmap

namespace augmap {

void registerRos1Source() {
    registerPipelineFactory(SourceSpec::Kind::Ros1, [](const SourceSpec& spec) {
        ros1::NodeOptions opts;
        opts.master_uri = spec.location;
        const auto option = [&](const char* name, std::string& into) {
            auto it = spec.link_options.find(name);
            if (it != spec.link_options.end() && !it->second.empty()) into = it->second;
        };
        option("node_name", opts.node_name);
        option("scan_topic", opts.scan_topic);
        option("odom_topic", opts.odom_topic);
        option("imu_topic", opts.imu_topic);
        option("map_topic", opts.map_topic);
        option("edits_topic", opts.edits_topic);
        Ros1Session session = startRos1Session(opts, 10.0);
        {
            std::lock_guard lock(g_current_mutex);
            g_current = session.source;
        }
        return makeRos1Pipeline(session);
    });
}

std::optional<LinkStatus> ros1LinkStatus() {
    std::shared_ptr<LiveSource> live;
    {
        std::lock_guard lock(g_current_mutex);
        live = g_current.lock();
    }
    return live ? live->linkStatus() : std::nullopt;
}

}  // namespace augmap
