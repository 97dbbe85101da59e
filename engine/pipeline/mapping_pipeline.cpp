#include "pipeline/mapping_pipeline.h"

#include "merge/remote_edits.h"

#include <algorithm>
#include <iterator>
#include <stdexcept>

#include "slam/graph/graph_mapper.h"

namespace augmap {

MappingPipeline::MappingPipeline(std::unique_ptr<SensorSource> source,
                                 std::unique_ptr<Mapper> mapper, PipelineConfig cfg)
    : m_source(std::move(source)), m_mapper(std::move(mapper)), m_cfg(cfg) {
    if (!m_source || !m_mapper)
        throw std::invalid_argument("MappingPipeline: null source or mapper");
}

std::optional<MapUpdate> MappingPipeline::step() {
    if (m_finished) return std::nullopt;
    takeRemoteEdits();
    std::optional<SensorReading> r = m_source->next();
    m_waiting = false;
    if (!r) {
        if (m_source->isLive() && !m_source->ended())
            m_waiting = true;
        else
            m_finished = true;
        return std::nullopt;
    }
    for (const std::shared_ptr<MapLink>& link : m_links) link->relayReading(*r);
    bool scanned = false;
    const double t = std::visit([](const auto& v) { return v.stamp; }, *r);
    if (!m_start_stamp) m_start_stamp = t;
    m_stamp = t;
    if (m_resume && t < m_resume->stamp) return std::nullopt;  // before the saved end: mapped
    if (auto* scan = std::get_if<LaserScan>(&*r)) {
        if (m_resume) {
            if (!m_prior_trajectory.empty()) m_mapper->resetPose(m_prior_trajectory.back().pose);
            m_mapper->addScan(*scan);
            installPrior();
        } else {
            m_mapper->addScan(*scan);
        }
        m_recent_odom.emplace_back(scan->stamp, scan->odom);
        while (m_recent_odom.size() > 1 && m_recent_odom.front().first < scan->stamp - 60.0)
            m_recent_odom.pop_front();
        m_last_scan = std::move(*scan);
        ++m_scans;
        scanned = true;
    } else if (auto* imu = std::get_if<Imu>(&*r)) {
        m_mapper->addImu(*imu);
    }  // odometry readings only move the clock (scans carry the odometry pose)
    if (!scanned) return std::nullopt;
    const bool clock_stalled =
        m_stamp <= m_last_publish && m_scans - m_scans_at_publish >= m_cfg.stalled_clock_scans;
    if (m_stamp - m_last_publish >= m_cfg.publish_period || clock_stalled) return publish();
    return std::nullopt;
}

void MappingPipeline::setEdits(EditLayer u) {
    if (!m_remote_edits.empty() && m_remote_edits.resolution() == u.resolution())
        for (const auto& [w, v] : m_remote_edits.cells())
            if (u.get(w) == 0) u.set(w, v);
    m_merger.setEdits(std::move(u));
    m_edits_changed = true;
}

void MappingPipeline::takeRemoteEdits() {
    for (const std::shared_ptr<MapLink>& link : m_links)
        for (OccupancyGrid& u : link->takeRemoteEdits()) m_pending_remote.push_back(std::move(u));
    if (m_pending_remote.empty() || !m_g) return;  // placed once the map's lattice is known
    const double res = m_merger.edits() ? m_merger.edits()->resolution() : m_g->info().resolution;
    for (const OccupancyGrid& u : m_pending_remote) {
        EditLayer remote;
        try {
            remote = editLayerFromRemoteGrid(u, res);
        } catch (const EditError& e) {
            m_link_warnings.push_back(std::string("remote edits refused: ") + e.what());
            continue;
        }
        if (m_remote_edits.resolution() != res) m_remote_edits = EditLayer(res);
        const std::vector<EditChange> changes = remote.diffFrom(m_remote_edits);
        m_merger.applyChanges(changes, res);
        m_remote_edits = std::move(remote);
        m_edits_changed = true;
    }
    m_pending_remote.clear();
}

void MappingPipeline::resetPose(const Pose2D& p, std::optional<double> stamp) {
    Pose2D now = p;
    if (stamp && !m_recent_odom.empty() && *stamp >= m_recent_odom.front().first) {
        // The last scan at or before `stamp`, and the odometry travelled since.
        auto it = std::upper_bound(m_recent_odom.begin(), m_recent_odom.end(), *stamp,
                                   [](double t, const auto& e) { return t < e.first; });
        const Pose2D& then = std::prev(it)->second;
        now = p.compose(then.between(m_recent_odom.back().second));
    }
    m_mapper->resetPose(now);
}

std::optional<int> MappingPipeline::addManualClosure(double scan_stamp, const Pose2D& world) {
    auto* g = dynamic_cast<GraphMapper*>(m_mapper.get());
    if (!g) return std::nullopt;
    const std::optional<std::size_t> node = g->nodeAt(scan_stamp);
    if (!node) return std::nullopt;
    std::optional<int> id = g->addManualClosure(*node, world);
    if (id) m_maps_touched = true;
    return id;
}

std::optional<int> MappingPipeline::addManualClosure(double scan_stamp, const Pose2D& picked,
                                                     const Pose2D& world) {
    auto* g = dynamic_cast<GraphMapper*>(m_mapper.get());
    if (!g) return std::nullopt;
    const std::optional<std::size_t> node = g->nodeAt(scan_stamp);
    if (!node) return std::nullopt;
    const Pose2D node_pose = g->graph().pose(*node);
    const Pose2D target = world.compose(picked.inverse()).compose(node_pose);
    std::optional<int> id = g->addManualClosure(*node, target);
    if (id) m_maps_touched = true;
    return id;
}

bool MappingPipeline::setClosureEnabled(int id, bool enabled) {
    auto* g = dynamic_cast<GraphMapper*>(m_mapper.get());
    if (!g || !g->setClosureEnabled(id, enabled)) return false;
    m_maps_touched = true;
    return true;
}

void MappingPipeline::resumeFrom(OccupancyGrid prior, std::vector<TimedPose> trajectory,
                                 double stamp) {
    if (m_scans > 0) throw std::logic_error("MappingPipeline::resumeFrom after the first scan");
    m_resume = Resume{std::move(prior), stamp};
    m_prior_trajectory = std::move(trajectory);
}

void MappingPipeline::installPrior() {
    // The saved map's known cells, thresholded as Table I does, go into every hypothesis.
    Merger plain;
    plain.setEdits(EditLayer(m_resume->prior.info().resolution));
    const MergeResult m = plain.merge(m_resume->prior);
    std::vector<std::size_t> known;
    known.reserve(m.m.data().size());
    for (std::size_t i = 0; i < m.m.data().size(); ++i)
        if (m.m.data()[i] >= 0) known.push_back(i);
    m_mapper->loadPrior(m.m, known);
    m_maps_touched = true;
    m_resume.reset();
}

MapUpdate MappingPipeline::publish() {
    takeRemoteEdits();  // also after the end of the stream, while a server lingers
    m_last_publish = m_stamp;
    m_scans_at_publish = m_scans;
    MapUpdate u;
    // G is rebuilt only when the mapper integrated a scan or took M since the last build, and
    // merged again only when G or U changed: a quiet cycle republishes the same grids.
    const int integrated = m_mapper->health().map_updates;
    if (!m_g || integrated != m_g_updates || m_maps_touched) {
        m_g = std::make_shared<const OccupancyGrid>(m_mapper->map());
        m_g_updates = integrated;
        m_maps_touched = false;
        m_h.reset();
    }
    if (!m_h || m_edits_changed) {
        MergeResult mr = m_merger.merge(*m_g);
        // M goes back into the mapper when U changed or scans were integrated since it last did
        // (they may have worn the forced cells down).
        // An emptied U goes back too, once: the mapper drops the edits it held.
        const bool dropped = mr.edited.empty() && m_mapper_holds_edits && m_edits_changed;
        if (dropped ||
            (!mr.edited.empty() && (m_edits_changed || integrated != m_mapover_updates))) {
            m_mapper->mapOver(mr.m, mr.edited);
            m_mapper_holds_edits = !mr.edited.empty();
            m_mapover_updates = integrated;
            m_maps_touched = true;
        }
        m_edits_changed = false;
        m_h = std::make_shared<const OccupancyGrid>(std::move(mr.h));
        m_m = std::make_shared<const OccupancyGrid>(std::move(mr.m));
    }
    u.robot = m_g;
    u.merged = m_h;
    u.navigation = m_m;
    u.pose = m_mapper->pose();
    u.trajectory = m_prior_trajectory;
    const std::vector<TimedPose> now = m_mapper->trajectory();
    u.trajectory.insert(u.trajectory.end(), now.begin(), now.end());
    u.last_scan = m_last_scan;
    u.stamp = m_stamp;
    u.start_stamp = m_start_stamp.value_or(m_stamp);
    u.scans_processed = m_scans;
    u.map_updates = ++m_publications;
    u.health = m_mapper->health();
    u.closures = m_mapper->loopClosures();
    u.progress = m_source->progress();
    for (const std::shared_ptr<MapLink>& link : m_links) link->publishMaps(u);
    return u;
}

}  // namespace augmap
