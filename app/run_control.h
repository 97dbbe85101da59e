#pragma once

#include <QtQml/qqmlregistration.h>
#include <QObject>
#include <QStringList>
#include <QThread>

#include "map_snapshot.h"

namespace augmap {

class MapperWorker;
class RosbridgeServer;

// Run control: owns the worker thread and drives it (start a source, play / pause, speed,
// stop), and hands its snapshots on. Every source kind goes through start(SourceSpec): a new
// kind (a live robot link) is a SourceSpec kind the pipeline can open plus a menu entry that
// builds its spec; nothing here changes. Talks to the worker only through typed queued calls.
class RunControl : public QObject {
    Q_OBJECT
    QML_ELEMENT
    QML_UNCREATABLE("RunControl is owned by SessionController")
    Q_PROPERTY(bool running READ running NOTIFY stateChanged)
    Q_PROPERTY(bool paused READ paused WRITE setPaused NOTIFY stateChanged)
    Q_PROPERTY(bool finished READ finished NOTIFY stateChanged)
    // Playback speed relative to sensor time; 0 is as fast as possible.
    Q_PROPERTY(double speed READ speed WRITE setSpeed NOTIFY stateChanged)
    Q_PROPERTY(QString sourceName READ sourceName NOTIFY stateChanged)
    // "rbpf", "odometry" or "graph": the mapper of the next run.
    Q_PROPERTY(QString mapperName READ mapperName WRITE setMapperName NOTIFY stateChanged)
    // Every mapper kind's name (the engine's mapperKindName), the default first.
    Q_PROPERTY(QStringList mapperNames READ mapperNames CONSTANT)
    // The mapper of the current run ("" before the first run).
    Q_PROPERTY(QString runMapperName READ runMapperName NOTIFY stateChanged)
    // The current run's mapper keeps a graph the operator can add loop closures to.
    Q_PROPERTY(bool runTakesClosures READ runTakesClosures NOTIFY stateChanged)

public:
    explicit RunControl(QObject* parent = nullptr);
    ~RunControl() override;

    bool running() const { return m_running; }
    bool paused() const { return m_paused; }
    void setPaused(bool p);
    bool finished() const { return m_finished; }
    double speed() const { return m_speed; }
    void setSpeed(double s);
    QString sourceName() const { return m_source_name; }
    QString mapperName() const;
    void setMapperName(const QString& name);
    SourceSpec::MapperKind mapper() const { return m_mapper; }
    QStringList mapperNames() const;
    QString runMapperName() const { return m_run_mapper; }
    bool runTakesClosures() const;
    // The mapper kind `name` for the operator ("particle filter", "pose graph"...; the engine's
    // mapperKindLabel), translated; the name itself when unknown.
    Q_INVOKABLE QString mapperLabel(const QString& name) const;

    // Starts mapping what `spec` describes (its mapper: the one set here), replacing any run;
    // returns the run id its snapshots will carry.
    std::uint64_t start(SourceSpec spec);
    // The id of the current run (0 before the first).
    std::uint64_t runId() const { return m_run_id; }
    Q_INVOKABLE void play() { setPaused(false); }
    Q_INVOKABLE void pause() { setPaused(true); }
    Q_INVOKABLE void stop();

    // Replaces the merger's edit layer with `layer` (revision `revision`).
    void sendEdits(EditLayerPtr layer, quint64 revision);
    // Applies incremental changes to the merger's edit layer.
    void sendChanges(EditChangesPtr changes, double resolution, quint64 revision);
    // The robot was at `pose` at sensor time `stamp` (now when negative).
    void resetPose(Pose2D pose, double stamp);
    // Operator's loop closure (graph mapper): path pose `picked` at sensor time `stamp` belongs
    // at `world`. Returns the request's token; closureAdded(token, id) answers.
    quint64 addManualClosure(double stamp, Pose2D picked, Pose2D world);
    // Removes (false) or restores (true) closure `id`.
    void setClosureEnabled(int id, bool enabled);
    // The same for the closure of request `token`.
    void setRequestedClosureEnabled(quint64 token, bool enabled);
    // Serves this run and the next ones through `server` (null: no longer).
    void setServer(std::shared_ptr<RosbridgeServer> server);

signals:
    void stateChanged();
    // A snapshot of the current run (stale runs' snapshots are dropped here).
    void snapshotArrived(augmap::MapSnapshotPtr snapshot);
    // The merger holds the edits of `revision`.
    void editsAcknowledged(quint64 revision);
    void runFinished();
    // The closure request `token` made closure `id` (0: not added: no graph mapper, or no node
    // to tie the scan to).
    void closureAdded(quint64 token, int id);
    void failed(QString message);

private:
    QThread m_thread;
    MapperWorker* m_worker = nullptr;  // lives in m_thread; deleted by its finished signal
    bool m_running = false, m_paused = false, m_finished = false;
    double m_speed = 1.0;
    SourceSpec::MapperKind m_mapper = SourceSpec::MapperKind::ParticleFilter;
    QString m_source_name, m_run_mapper;
    quint64 m_closure_token = 0;
    std::uint64_t m_run_id = 0;
};

}  // namespace augmap
