#pragma once

#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "merge/merger.h"
#include "pipeline/map_link.h"
#include "slam/mapper.h"
#include "sources/sensor_source.h"

namespace augmap {

// One published cycle: G from the mapper, M and H from the merger, and what the robot saw.
struct MapUpdate {
    std::shared_ptr<const OccupancyGrid> robot;       // G
    std::shared_ptr<const OccupancyGrid> merged;      // H (operator's view)
    std::shared_ptr<const OccupancyGrid> navigation;  // M (handed back to the mapper)
    Pose2D pose;
    std::vector<TimedPose> trajectory;
    LaserScan last_scan;
    double stamp = 0.0;        // sensor time of the last reading in this update
    double start_stamp = 0.0;  // sensor time of the stream's first reading
    std::size_t scans_processed = 0;
    std::size_t map_updates = 0;  // count of published maps so far (this one included)
    MapperHealth health;
    std::vector<LoopClosure> closures;  // graph mapper: every closure kept, disabled ones flagged
    double progress = 0.0;
};

struct PipelineConfig {
    double publish_period = 0.5;  // seconds of sensor time between published maps
    // Scans after which a map is published anyway when the sensor clock has not moved since the
    // last publication (logs whose stamps were printed too coarsely to advance scan by scan).
    std::size_t stalled_clock_scans = 20;
};

// Source -> Mapper -> Merger, one reading at a time. Owned by one thread (the app's worker or
// the CLI); it shares nothing. G is published at most every publish_period of sensor time (or
// every stalled_clock_scans scans while the sensor clock stands still); each
// publication merges G with the current U, hands M back to the mapper and yields H.
class MappingPipeline {
public:
    MappingPipeline(std::unique_ptr<SensorSource> source, std::unique_ptr<Mapper> mapper,
                    PipelineConfig cfg = {});

    // Consumes one reading. Returns an update when a map publication fell due.
    // Returns nullopt (and sets finished()) at the end of the stream, or with waiting() set when
    // a live source has nothing yet.
    std::optional<MapUpdate> step();
    // Publishes now, whatever the period (used at the end of a run and after a new U); takes
    // the links' remote edits first.
    MapUpdate publish();
    bool finished() const { return m_finished; }
    // True when the last step() found no reading from a live source that has not ended.
    bool waiting() const { return m_waiting; }
    // Blocks until the source may have a reading (live sources), or `timeout` passed.
    void waitForReading(std::chrono::milliseconds timeout) { m_source->waitForReading(timeout); }
    // See SensorSource::setReadyCallback.
    void setReadyCallback(std::function<void()> ready) {
        m_source->setReadyCallback(std::move(ready));
    }
    // Adds a link that gets every publication and consumed reading, and whose remote edits are
    // merged as they arrive (the newest remote U replaces the previous one; local edits stay).
    void addLink(std::shared_ptr<MapLink> link) { m_links.push_back(std::move(link)); }
    // Remote edit grids the pipeline could not place (e.g. too large once resampled), oldest first.
    const std::vector<std::string>& linkWarnings() const { return m_link_warnings; }
    // Sensor time of the last reading consumed.
    double stamp() const { return m_stamp; }

    // Replaces the local U (the operator's whole layer); takes effect at the next publication.
    // The remote UIs' last U stays in force in the cells `u` leaves unedited.
    void setEdits(EditLayer u);
    void applyEditChanges(std::span<const EditChange> c, double resolution) {
        m_merger.applyChanges(c, resolution);
        m_edits_changed = true;
    }
    // Operator pose correction. Without `stamp` the robot is at `p` now. With it, the robot was
    // at `p` at that sensor time (the map the operator corrected on was that old, while the
    // robot kept moving): the pose now is `p` carried forward by the wheel odometry since then.
    // A stamp older than the odometry kept (the last 60 s) or unknown is taken as now.
    void resetPose(const Pose2D& p, std::optional<double> stamp = std::nullopt);
    // Operator's loop closure (graph mapper): the node of the scan nearest in time to
    // `scan_stamp` belongs at `world` (map frame). Returns the closure's id; nullopt when the
    // mapper is not a graph mapper or there is nothing to tie the node to.
    std::optional<int> addManualClosure(double scan_stamp, const Pose2D& world);
    // The operator's drag (the view's tool, an edit script's "closure" action): the path pose
    // `picked` (the trajectory at `scan_stamp`) belongs at `world`. The node nearest in time is
    // moved by the same rigid motion (world (+) picked^-1), so a pick between two nodes moves the
    // node it is tied to by what the operator dragged.
    std::optional<int> addManualClosure(double scan_stamp, const Pose2D& picked,
                                        const Pose2D& world);
    // Removes (enabled = false) or restores a closure, automatic or manual: the undo of both.
    // False when the mapper is not a graph mapper or the id is unknown.
    bool setClosureEnabled(int id, bool enabled);
    // Resumes a saved session: readings before `stamp` are skipped unmapped; at the first scan
    // from `stamp` on, the mapper starts at the trajectory's last pose and maps on over `prior`
    // (its known cells enter every hypothesis's map). Published trajectories start with
    // `trajectory`. Call before the first step().
    void resumeFrom(OccupancyGrid prior, std::vector<TimedPose> trajectory, double stamp);

    const Merger& merger() const { return m_merger; }
    const Mapper& mapper() const { return *m_mapper; }
    const SensorSource& source() const { return *m_source; }
    std::size_t scansProcessed() const { return m_scans; }

private:
    void installPrior();
    void takeRemoteEdits();

    std::unique_ptr<SensorSource> m_source;
    std::unique_ptr<Mapper> m_mapper;
    PipelineConfig m_cfg;
    Merger m_merger;
    bool m_finished = false;
    bool m_waiting = false;
    std::vector<std::shared_ptr<MapLink>> m_links;
    EditLayer m_remote_edits;  // the last U received from remote UIs, in the merger's lattice
    std::vector<OccupancyGrid> m_pending_remote;  // received before the first map
    std::vector<std::string> m_link_warnings;
    double m_stamp = 0.0;
    std::optional<double> m_start_stamp;
    double m_last_publish = -1e300;
    std::size_t m_scans = 0;
    std::size_t m_publications = 0;
    std::size_t m_scans_at_publish = 0;
    LaserScan m_last_scan;
    std::deque<std::pair<double, Pose2D>> m_recent_odom;  // (stamp, odometry) of recent scans
    struct Resume {
        OccupancyGrid prior;
        double stamp = 0.0;
    };
    std::optional<Resume> m_resume;
    // The last published grids, reused while nothing changed (see publish()).
    std::shared_ptr<const OccupancyGrid> m_g, m_h, m_m;
    int m_g_updates = -1, m_mapover_updates = -1;
    bool m_maps_touched = false, m_edits_changed = true;
    bool m_mapper_holds_edits = false;  // the last mapOver handed the mapper edited cells
    std::vector<TimedPose> m_prior_trajectory;
};

}  // namespace augmap
