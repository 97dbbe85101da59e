#pragma once

#include <cstddef>
#include <optional>
#include <unordered_set>

#include "core/pose2d.h"
#include "edit/edit_script.h"
#include "grid/occupancy_grid.h"
#include "merge/edit_layer.h"

namespace augmap {

class MappingPipeline;

// Plays a script into a pipeline: every action whose time has come is turned into EditChanges
// against the latest G and applied with MappingPipeline::applyEditChanges (changes, never whole
// arrays); pose actions call MappingPipeline::resetPose.
class EditScriptPlayer {
public:
    // `script_to_map` carries script coordinates into the mapper's map frame.
    explicit EditScriptPlayer(EditScript script, const Pose2D& script_to_map = {});
    void setScriptToMap(const Pose2D& t) { m_to_map = t; }
    const EditScript& script() const { return m_script; }
    // Time of the next action to apply (+infinity when done).
    double nextTime() const;
    bool done() const { return m_next >= m_script.actions.size(); }
    // The next action to apply, nullptr when done.
    const EditAction* nextAction() const { return done() ? nullptr : &m_script.actions[m_next]; }
    // Applies every action with t <= elapsed, using `robot` (the latest G) for the tools that
    // look at it. With robot == nullptr (a scan between publications) only pose actions are
    // applied, so a pose correction lands on the scan it was meant for; it stops at the first
    // due map edit. Returns how many actions it applied.
    std::size_t applyDue(MappingPipeline& pipeline, const OccupancyGrid* robot, double elapsed);
    std::size_t actionsApplied() const { return m_next; }
    // Distinct cells whose edit the script changed so far.
    std::size_t cellsChanged() const { return m_touched.size(); }
    // Distinct cells where a change turned the map handed to navigation (M) from occupied to
    // not occupied or back, judged on G at the time: the single-tile clicks the same fix takes
    // (painting an already free cell free, or a wall cell occupied, needs no click).
    std::size_t tileClicks() const { return m_clicks.size(); }
    // The edit layer the script has built so far (what must be in force).
    const EditLayer* layer() const { return m_layer ? &*m_layer : nullptr; }

private:
    EditScript m_script;
    Pose2D m_to_map;
    std::size_t m_next = 0;
    std::optional<EditLayer> m_layer;
    std::unordered_set<WorldCell, WorldCellHash> m_touched;
    std::unordered_set<WorldCell, WorldCellHash> m_clicks;
};

}  // namespace augmap
