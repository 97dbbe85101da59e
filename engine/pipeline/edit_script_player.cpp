#include "pipeline/edit_script_player.h"

#include <limits>
#include <vector>

#include "merge/merge_rule.h"
#include "pipeline/mapping_pipeline.h"

namespace augmap {

EditScriptPlayer::EditScriptPlayer(EditScript script, const Pose2D& script_to_map)
    : m_script(std::move(script)), m_to_map(script_to_map) {}

double EditScriptPlayer::nextTime() const {
    return done() ? std::numeric_limits<double>::infinity() : m_script.actions[m_next].t;
}

std::size_t EditScriptPlayer::applyDue(MappingPipeline& pipeline, const OccupancyGrid* robot,
                                       double elapsed) {
    std::size_t applied = 0;
    while (!done() && m_script.actions[m_next].t <= elapsed) {
        const EditAction& a = m_script.actions[m_next];
        if (a.tool == EditTool::Pose) {
            pipeline.resetPose(m_to_map.compose(a.pose));
        } else if (a.tool == EditTool::Closure) {
            // The app's Closure tool: the latest path pose dragged onto `pose` (the request the
            // app's worker makes, MappingPipeline::addManualClosure with the picked pose).
            const std::vector<TimedPose> path = pipeline.mapper().trajectory();
            if (!path.empty())
                pipeline.addManualClosure(path.back().stamp, path.back().pose,
                                          m_to_map.compose(a.pose));
        } else {
            if (!robot) break;
            const double res = robot->info().resolution;
            if (!m_layer) m_layer.emplace(res);
            const EditLayer* in_force = pipeline.merger().edits();
            const EditLayer& current = in_force ? *in_force : *m_layer;
            const std::vector<EditChange> changes = actionChanges(a, *robot, current, m_to_map);
            for (const EditChange& c : changes) {
                // A click is needed where the map handed to navigation changes its mind.
                const CellIndex ci = robot->info().fromWorldCell(c.cell);
                const int g = robot->info().contains(ci) ? robot->at(ci) : kUnknown;
                if ((mergeCell(g, current.get(c.cell)).m >= kOccupiedThreshold) !=
                    (mergeCell(g, c.value).m >= kOccupiedThreshold))
                    m_clicks.insert(c.cell);
                m_touched.insert(c.cell);
            }
            pipeline.applyEditChanges(changes, res);
            for (const EditChange& c : changes) m_layer->apply(c);
        }
        ++m_next;
        ++applied;
    }
    return applied;
}

}  // namespace augmap
