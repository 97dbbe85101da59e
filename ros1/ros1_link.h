#pragma once
// augmap's side of the ROS 1 node (C++20, no ROS header): a LiveSource the node feeds and a
// MapLink that hands the node each publication and takes the edits it received.

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "pipeline/map_link.h"
#include "pipeline/mapping_pipeline.h"
#include "ros1_node.h"
#include "pipeline/source_spec.h"
#include "sources/live_source.h"

namespace augmap {

// Publishes every MapUpdate through the ROS node and queues the /Edited_map grids it received.
class Ros1Link final : public MapLink {
public:
    Ros1Link() = default;
    ~Ros1Link() override;
    void publishMaps(const MapUpdate& update) override;
    std::vector<OccupancyGrid> takeRemoteEdits() override;

    // Queues a checked remote edit grid (called on a ROS thread).
    void addRemoteEdit(OccupancyGrid u);
    // The node this link publishes through (set once, by startRos1Session).
    void attach(std::unique_ptr<ros1::Node> node) { m_node = std::move(node); }
    const ros1::Node& node() const { return *m_node; }
    // Leaves the ROS graph (idempotent).
    void shutdown();

private:
    std::unique_ptr<ros1::Node> m_node;
    std::mutex m_mutex;
    std::vector<OccupancyGrid> m_edits;
};

// A running ROS 1 link: the source to map, the link to publish through and the mapper settings
// read from the parameter server.
struct Ros1Session {
    std::shared_ptr<LiveSource> source;
    std::shared_ptr<Ros1Link> link;
    // The mapper (makeMapper): ~mapper's kind, ~seed, ~threads, and the server's values of that
    // kind's parameters (slam_gmapping's names for rbpf, the graph mapper's for graph).
    SourceSpec mapper;
    PipelineConfig pipeline;  // publish_period = ~map_update_interval
    ros1::NodeSettings settings;
};

// Joins the ROS graph (see ros1::startNode) and wires the node to a new LiveSource and link.
// Throws std::runtime_error (master unreachable) or std::invalid_argument (a bad parameter,
// named).
Ros1Session startRos1Session(const ros1::NodeOptions& opts, double wait_seconds = 10.0);

// Builds the pipeline for a session: the mapper of session.mapper (makeMapper, as every other
// source), the link added.
std::unique_ptr<MappingPipeline> makeRos1Pipeline(const Ros1Session& session);

// Registers the SourceSpec::Kind::Ros1 factory with makePipeline: location = master URI (empty:
// ROS_MASTER_URI); link_options "scan_topic", "odom_topic", "imu_topic", "map_topic",
// "edits_topic", "node_name". One ROS node per process (roscpp cannot join twice).
void registerRos1Source();

// The status of the link the factory started last, while its pipeline lives; nullopt otherwise.
std::optional<LinkStatus> ros1LinkStatus();

}  // namespace augmap
