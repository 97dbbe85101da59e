#pragma once

#include <QMetaType>

#include <memory>
#include <vector>

#include "eval/map_accuracy.h"
#include "grid/tiled_grid.h"
#include "merge/edit_layer.h"
#include "pipeline/source_spec.h"
#include "slam/mapper.h"

namespace augmap {

// Everything the UI draws from one mapper publication. Built once in the worker thread and
// never modified afterwards: it crosses threads as std::shared_ptr<const MapSnapshot>.
// G and H are tiled grids that share every unchanged tile with the previous snapshot's, so a
// snapshot carries only the tiles that changed (TiledGrid::changedSince tells which).
struct MapSnapshot {
    std::shared_ptr<const TiledGrid> robot;   // G: the best particle's map
    std::shared_ptr<const TiledGrid> merged;  // H: the merger's output for the operator
    Pose2D pose;
    std::shared_ptr<const std::vector<TimedPose>> trajectory;
    std::vector<std::pair<float, float>> scan_points;  // world coordinates of the last scan's hits
    double stamp = 0.0;        // sensor time (a log's own clock: Unix seconds for CARMEN logs)
    double start_stamp = 0.0;  // sensor time of the run's first reading
    std::size_t scans_processed = 0;
    std::size_t map_updates = 0;
    std::uint64_t run_id = 0;          // SourceSpec::run_id of the run that produced it
    std::uint64_t edits_revision = 0;  // revision of the last edit layer the merger had
    MapperHealth health;
    // Graph mapper: its loop closures (node poses at both ends, automatic or operator-added,
    // enabled or removed); empty for the other mappers.
    std::vector<LoopClosure> closures;
    double progress = 0.0;
    // Accuracy of the merged map M against the scenario's ground truth (simulations only).
    std::optional<MapAccuracy> accuracy;
};

using MapSnapshotPtr = std::shared_ptr<const MapSnapshot>;
using EditLayerPtr = std::shared_ptr<const EditLayer>;
using EditChangesPtr = std::shared_ptr<const std::vector<EditChange>>;

}  // namespace augmap

Q_DECLARE_METATYPE(augmap::MapSnapshotPtr)
Q_DECLARE_METATYPE(augmap::EditLayerPtr)
Q_DECLARE_METATYPE(augmap::EditChangesPtr)
Q_DECLARE_METATYPE(augmap::Pose2D)
Q_DECLARE_METATYPE(augmap::SourceSpecPtr)
