#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "map_snapshot.h"
#include "pipeline/mapping_pipeline.h"

namespace augmap {

struct Session;

// Turns mapper publications into immutable MapSnapshots. One builder per run: each snapshot
// shares every unchanged tile with the previous one it built (a quiet cycle that republishes the
// same arrays shares the whole grids). Used by the worker for live maps and by session opening
// for the saved map, so both carry the same fields.
class SnapshotBuilder {
public:
    // Starts over (a new run): the next snapshot copies every tile.
    void reset();
    // The snapshot of `update`, stamped with the run and the edit revision the merger had.
    MapSnapshotPtr build(MapUpdate&& update, std::uint64_t run_id, std::uint64_t edits_revision,
                         std::optional<MapAccuracy> accuracy = std::nullopt);

private:
    std::shared_ptr<const TiledGrid> m_prev_robot, m_prev_merged;
    std::shared_ptr<const OccupancyGrid> m_prev_robot_source, m_prev_merged_source;
};

// What a saved session shows before mapping resumes: its robot map merged with its edits, its
// trajectory and the pose it ended at, at sensor time `stamp`.
MapUpdate sessionUpdate(const Session& session, double stamp);

}  // namespace augmap
