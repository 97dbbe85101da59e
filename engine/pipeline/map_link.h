#pragma once

#include <vector>

#include "core/sensor_types.h"
#include "grid/occupancy_grid.h"

namespace augmap {

struct MapUpdate;

// A pipeline's connection to the outside world besides its source: a ROS node or a rosbridge
// server that publishes the maps and relays the stream, and takes edits from remote UIs.
// The pipeline calls it on its own thread; an implementation hands work to its own threads
// without blocking (copy or queue), so a slow peer never slows mapping.
class MapLink {
public:
    virtual ~MapLink() = default;
    // After each publication: G, H, M, pose, trajectory of `update` (grids shared, immutable).
    virtual void publishMaps(const MapUpdate& update) = 0;
    // Each reading the pipeline consumed, in order (a server relays /scan, /odom, /tf).
    virtual void relayReading(const SensorReading& /*reading*/) {}
    // Edit grids received from remote UIs since the last call, oldest first, each a full U in
    // the paper's encoding (0 none, 100 occupied, -100 free) in its own geometry, already
    // checked by the link (values, size). The newest replaces the previous remote U.
    virtual std::vector<OccupancyGrid> takeRemoteEdits() = 0;
};

}  // namespace augmap
