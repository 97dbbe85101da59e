#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <map>
#include <memory>

#include "map_snapshot.h"
#include "snapshot_builder.h"

namespace augmap {

class RosbridgeServer;
class ServedLink;

// Runs source -> mapper -> merger in its own thread. A parentless QObject moved to a QThread:
// it is driven only through its slots (queued, typed) and answers only through its signals,
// carrying immutable snapshots. It shares no mutable state with the UI.
class MapperWorker : public QObject {
    Q_OBJECT
public:
    MapperWorker();
    ~MapperWorker() override;

    // Serves every run from now on through `server` (null: no longer): it gets each publication
    // and, for a log or a simulation, each reading; its clients' edits are merged, also while
    // the run is paused or over. Call on the worker's thread (RunControl::setServer).
    void setServer(std::shared_ptr<RosbridgeServer> server);

public slots:
    // Opens the source of `spec` and starts mapping (replacing any current run).
    void start(augmap::SourceSpecPtr spec);
    // Replaces U (the whole edit layer); the next H carries it. Publishes at once.
    void setEdits(augmap::EditLayerPtr layer, quint64 revision);
    // Applies incremental edit changes (auto-sync); the next H carries them.
    void applyEditChanges(augmap::EditChangesPtr changes, double resolution, quint64 revision);
    // Playback speed relative to sensor time; 0 means as fast as possible.
    void setSpeed(double factor);
    void setPaused(bool paused);
    // Operator pose correction: the robot was at `pose` at sensor time `stamp` (now when
    // negative); publishes at once.
    void resetPose(augmap::Pose2D pose, double stamp = -1.0);
    // Operator's loop closure (graph mapper): the path pose `picked` of the scan at sensor time
    // `stamp` belongs at `world`. Answers closureAdded(token, id) (id 0: not added) and
    // publishes at once.
    void addManualClosure(quint64 token, double stamp, augmap::Pose2D picked,
                          augmap::Pose2D world);
    // Removes (enabled false) or restores closure `id` (an automatic one, or any), publishes.
    void setClosureEnabled(int id, bool enabled);
    // The same for the closure added by request `token` (its id may not have reached the UI).
    void setRequestedClosureEnabled(quint64 token, bool enabled);
    // Stops the run and releases the source.
    void stop();

signals:
    void snapshotReady(augmap::MapSnapshotPtr snapshot);
    // The merger now holds the edits of `revision`.
    void editsAcknowledged(quint64 revision);
    void runStarted(QString description);
    // Request `token` of addManualClosure made closure `id` (0: the mapper could not add it).
    void closureAdded(quint64 token, int id);
    void runFinished(quint64 skippedLines);
    void failed(QString message);

private:
    void tick();
    // A live source has a reading: resume ticking (queued from the source's thread).
    void wake();
    void emitSnapshot(MapUpdate&& update);
    void restartClock();
    void acknowledgeEdits(quint64 revision);
    // Remote edits came while the pipeline is not stepping (paused, over, waiting): publish.
    void pollRemoteEdits();

    std::unique_ptr<MappingPipeline> m_pipeline;
    QTimer m_timer;
    QElapsedTimer m_clock;
    double m_speed = 1.0;
    bool m_paused = false;
    double m_sensor_start = 0.0;
    quint64 m_edits_revision = 0;
    std::uint64_t m_run_id = 0;
    SnapshotBuilder m_snapshots;
    std::map<quint64, int> m_requested_closures;  // request token -> closure id, this run
    std::shared_ptr<ServedLink> m_served;  // in every pipeline; forwards to the server, if any
    QTimer m_remote_timer;
};

}  // namespace augmap
