#pragma once

// The rosbridge link as a source kind of makePipeline (SourceSpec::Kind::Rosbridge), the way
// the ROS 1 link registers SourceSpec::Kind::Ros1: the app's File > Connect to rosbridge..., a
// restored crash journal and `augmap-cli run --rosbridge` all map a robot through it.

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "pipeline/mapping_pipeline.h"
#include "pipeline/source_spec.h"
#include "rosbridge/rosbridge_client.h"
#include "sources/link_status.h"
#include "sources/live_source.h"

namespace augmap {

// The link_options names a SourceSpec of kind Rosbridge takes, each the RosbridgeClientOptions
// field of that name: "scan_topic", "odom_topic", "tf_topic", "tf_static_topic", "imu_topic",
// "map_topic", "odom_frame", "base_frame", "style", "compression".
// The client options of `url` with `link` applied (an absent name keeps its default; "" is
// "not subscribed" for imu_topic / "not sent" for map_topic, the default for the others).
// Throws std::invalid_argument naming an unknown option.
RosbridgeClientOptions rosbridgeClientOptions(const std::string& url,
                                              const std::map<std::string, std::string>& link);

// A pipeline mapping the robot behind `options.url`: a LiveSource the client feeds, the mapper
// of `spec`, the client as a link (M goes back on the map topic). Needs a QCoreApplication.
// `live`, when given, gets the source (to close it: the CLI's Ctrl+C and idle timeout).
// Throws std::invalid_argument for a bad URL or option.
std::unique_ptr<MappingPipeline> makeRosbridgePipeline(const SourceSpec& spec,
                                                       const RosbridgeClientOptions& options,
                                                       std::shared_ptr<LiveSource>* live = nullptr);

// Registers the SourceSpec::Kind::Rosbridge factory with makePipeline: location = ws://HOST:PORT,
// link_options as rosbridgeClientOptions() reads them.
void registerRosbridgeSource();

// The status of the link makeRosbridgePipeline started last, while its pipeline lives; nullopt
// otherwise.
std::optional<LinkStatus> rosbridgeLinkStatus();

}  // namespace augmap
