#pragma once

#include <QtQml/qqmlregistration.h>
#include <QObject>
#include <QStringList>
#include <QThread>
#include <QTimer>
#include <QUrl>

#include <filesystem>
#include <functional>
#include <optional>

#include "edit_layer_model.h"
#include "io/edit_journal.h"
#include "map_snapshot.h"
#include "map_snapshot_ref.h"
#include "merge/merger.h"

namespace augmap {

class MapperWorker;

// The UI thread's side of a mapping session: owns the worker thread, the edit layer and the
// snapshot shown in the view. Talks to the worker only through typed queued signals.
class SessionController : public QObject {
    Q_OBJECT
    QML_ELEMENT
    Q_PROPERTY(augmap::EditLayerModel* editLayer READ editLayer CONSTANT)
    Q_PROPERTY(bool running READ running NOTIFY stateChanged)
    Q_PROPERTY(bool paused READ paused WRITE setPaused NOTIFY stateChanged)
    Q_PROPERTY(bool finished READ finished NOTIFY stateChanged)
    Q_PROPERTY(double speed READ speed WRITE setSpeed NOTIFY stateChanged)
    Q_PROPERTY(bool liveView READ liveView WRITE setLiveView NOTIFY stateChanged)
    Q_PROPERTY(bool autoSync READ autoSync WRITE setAutoSync NOTIFY stateChanged)
    Q_PROPERTY(QString sourceName READ sourceName NOTIFY stateChanged)
    Q_PROPERTY(QString mapperName READ mapperName WRITE setMapperName NOTIFY stateChanged)
    Q_PROPERTY(QString lastError READ lastError NOTIFY errorOccurred)
    Q_PROPERTY(bool hasLatest READ hasLatest NOTIFY latestChanged)
    Q_PROPERTY(double sensorTime READ sensorTime NOTIFY latestChanged)
    // Seconds since the run's first reading (what the status bar shows; a CARMEN log's own
    // clock is Unix time).
    Q_PROPERTY(double runTime READ runTime NOTIFY latestChanged)
    Q_PROPERTY(int scansProcessed READ scansProcessed NOTIFY latestChanged)
    Q_PROPERTY(int mapUpdates READ mapUpdates NOTIFY latestChanged)
    Q_PROPERTY(double progress READ progress NOTIFY latestChanged)
    Q_PROPERTY(int particles READ particles NOTIFY latestChanged)
    Q_PROPERTY(double neff READ neff NOTIFY latestChanged)
    Q_PROPERTY(int resamples READ resamples NOTIFY latestChanged)
    Q_PROPERTY(double matchScore READ matchScore NOTIFY latestChanged)
    // Accuracy of the merged map against the scenario's ground truth (when it has one).
    Q_PROPERTY(bool hasAccuracy READ hasAccuracy NOTIFY latestChanged)
    Q_PROPERTY(double f1 READ f1 NOTIFY latestChanged)
    Q_PROPERTY(double precision READ precision NOTIFY latestChanged)
    Q_PROPERTY(double recall READ recall NOTIFY latestChanged)
    Q_PROPERTY(double freeAgreement READ freeAgreement NOTIFY latestChanged)
    Q_PROPERTY(bool viewIsLatest READ viewIsLatest NOTIFY viewSnapshotChanged)
    // The snapshot shown in the view, for TileGridItem.snapshot.
    Q_PROPERTY(augmap::MapSnapshotRef viewMap READ viewMap NOTIFY viewSnapshotChanged)
    // Edit revision that the newest merged map H carries.
    Q_PROPERTY(quint64 latestEditsRevision READ latestEditsRevision NOTIFY latestChanged)
    Q_PROPERTY(quint64 acknowledgedRevision READ acknowledgedRevision NOTIFY editsAcknowledged)
    Q_PROPERTY(int lastSentCount READ lastSentCount NOTIFY editsSent)
    Q_PROPERTY(QStringList scenarios READ scenarios CONSTANT)
    Q_PROPERTY(augmap::EditLayerModel* keepoutLayer READ keepoutLayer CONSTANT)
    // Where the crash journal lives ($AUGMAP_STATE_DIR, else the user's app data folder).
    Q_PROPERTY(QString stateDir READ stateDir CONSTANT)
    // Edits acknowledged in a run that did not end cleanly, ready to restore.
    Q_PROPERTY(int recoverableEdits READ recoverableEdits NOTIFY recoveryChanged)
    Q_PROPERTY(QString recoverableSource READ recoverableSource NOTIFY recoveryChanged)
    // Sent edits not yet saved in a session file.
    Q_PROPERTY(bool unsavedEdits READ unsavedEdits NOTIFY stateChanged)
    Q_PROPERTY(QString sessionFile READ sessionFile NOTIFY stateChanged)

public:
    explicit SessionController(QObject* parent = nullptr);
    ~SessionController() override;

    EditLayerModel* editLayer() { return &m_edits; }
    EditLayerModel* keepoutLayer() { return &m_keepout; }
    QString stateDir() const { return QString::fromStdString(m_state_dir.string()); }
    int recoverableEdits() const { return m_recoverable; }
    QString recoverableSource() const { return m_recoverable_source; }
    bool unsavedEdits() const { return m_unsaved; }
    QString sessionFile() const { return m_session_file; }
    bool running() const { return m_running; }
    bool paused() const { return m_paused; }
    void setPaused(bool p);
    bool finished() const { return m_finished; }
    double speed() const { return m_speed; }
    void setSpeed(double s);
    bool liveView() const { return m_live; }
    void setLiveView(bool live);
    bool autoSync() const { return m_auto_sync; }
    void setAutoSync(bool on);
    QString sourceName() const { return m_source_name; }
    QString mapperName() const;
    void setMapperName(const QString& name);
    QString lastError() const { return m_last_error; }
    bool hasLatest() const { return m_latest != nullptr; }
    double sensorTime() const { return m_latest ? m_latest->stamp : 0.0; }
    double runTime() const { return m_latest ? m_latest->stamp - m_latest->start_stamp : 0.0; }
    int scansProcessed() const {
        return m_latest ? static_cast<int>(m_latest->scans_processed) : 0;
    }
    int mapUpdates() const { return m_latest ? static_cast<int>(m_latest->map_updates) : 0; }
    double progress() const { return m_latest ? m_latest->progress : 0.0; }
    int particles() const { return m_latest ? m_latest->health.particles : 0; }
    double neff() const { return m_latest ? m_latest->health.neff : 0.0; }
    int resamples() const { return m_latest ? m_latest->health.resamples : 0; }
    double matchScore() const { return m_latest ? m_latest->health.match_score : 0.0; }
    bool viewIsLatest() const { return m_view == m_latest; }
    bool hasAccuracy() const { return m_latest && m_latest->accuracy; }
    double f1() const { return hasAccuracy() ? m_latest->accuracy->f1 : 0.0; }
    double precision() const { return hasAccuracy() ? m_latest->accuracy->precision : 0.0; }
    double recall() const { return hasAccuracy() ? m_latest->accuracy->recall : 0.0; }
    double freeAgreement() const {
        return hasAccuracy() ? m_latest->accuracy->free_agreement : 0.0;
    }
    quint64 acknowledgedRevision() const { return m_acked; }
    quint64 latestEditsRevision() const { return m_latest ? m_latest->edits_revision : 0; }
    int lastSentCount() const { return m_last_sent; }
    QStringList scenarios() const;

    // The snapshot shown in the view (the last acquired one).
    MapSnapshotPtr viewSnapshot() const { return m_view; }
    MapSnapshotRef viewMap() const { return MapSnapshotRef(m_view); }
    // The newest snapshot from the worker.
    MapSnapshotPtr latestSnapshot() const { return m_latest; }
    // Shows `s` as the newest snapshot of the current run (a loaded map, a benchmark).
    void presentSnapshot(MapSnapshotPtr s);
    // Starts mapping what `spec` describes.
    void start(SourceSpec spec);
    const SourceSpec& spec() const { return m_spec; }

    // Starts the simulated scenario `name` (e.g. "lab") or a scenario file path.
    Q_INVOKABLE void startScenario(const QString& name);
    // The scenario's one-line description for the operator; empty when it cannot be read.
    Q_INVOKABLE QString scenarioDescription(const QString& name) const;
    // Opens and replays a CARMEN log (path or file:// URL).
    Q_INVOKABLE void openLog(const QString& pathOrUrl);
    Q_INVOKABLE void play() { setPaused(false); }
    Q_INVOKABLE void pause() { setPaused(true); }
    Q_INVOKABLE void stop();
    // Pulls the latest H into the view.
    Q_INVOKABLE void acquireMap();
    // Sends the whole edit layer to the merger.
    Q_INVOKABLE void sendMap();
    // Operator pose correction (map frame).
    // The robot is at (x, y, theta) in the map frame; with `stamp` (sensor time, >= 0), it was
    // there at that time (the time of the map the operator corrected on).
    Q_INVOKABLE void correctPose(double x, double y, double theta, double stamp = -1.0);
    // Writes the session (robot map, edit layer, keepout, trajectory, settings) atomically.
    Q_INVOKABLE bool saveSession(const QString& pathOrUrl);
    // Opens a session: shows its map with its edits and maps on over it from where it ended.
    Q_INVOKABLE bool openSession(const QString& pathOrUrl);
    // map_server YAML + image exports (atomic; the image beside the YAML). The merged map is M,
    // what goes to navigation; the edit layer is written as its own map (added cells occupied,
    // deleted cells free, the rest unknown); the keepout mask is a nav2 costmap-filter mask with
    // the map's origin and resolution (keepout occupied, the rest free).
    Q_INVOKABLE bool exportMergedMap(const QString& yamlPathOrUrl);
    Q_INVOKABLE bool exportRobotMap(const QString& yamlPathOrUrl);
    Q_INVOKABLE bool exportEditLayer(const QString& yamlPathOrUrl);
    Q_INVOKABLE bool exportKeepoutMask(const QString& yamlPathOrUrl);
    // The merged map as a picture (PNG), edits coloured.
    Q_INVOKABLE bool exportMapPicture(const QString& pngPathOrUrl);
    // Restarts the crashed run's source and puts its journaled edits back (sent again).
    Q_INVOKABLE bool restoreJournal();
    // Keeps the crashed run's journal aside (<journal>.1) and forgets it.
    Q_INVOKABLE void discardJournal();
    // The edit value the merger was last sent for grid cell (cx, cy) of the shown map.
    Q_INVOKABLE int sentEditAt(int cx, int cy) const;

signals:
    void stateChanged();
    void latestChanged();
    void viewSnapshotChanged();
    void errorOccurred(QString message);
    void recoveryChanged();
    void notice(QString message);
    void editsAcknowledged(quint64 revision);
    void editsSent(int count);
    void poseCorrectionRequested();
    void runFinished();

    // To the worker (queued; typed; immutable payloads).
    void startRequested(augmap::SourceSpecPtr spec);
    void stopRequested();
    void editsOut(augmap::EditLayerPtr layer, quint64 revision);
    void editChangesOut(augmap::EditChangesPtr changes, double resolution, quint64 revision);
    void speedOut(double factor);
    void pausedOut(bool paused);
    void poseOut(augmap::Pose2D pose, double stamp);

private:
    void onSnapshot(MapSnapshotPtr s);
    void onFailed(const QString& message);
    void syncPending();
    // Appends the changes to the crash journal (durable before they are sent). False on error.
    bool journal(const std::vector<EditChange>& changes);
    void checkJournal();
    void setError(const QString& message);
    bool requireMap(const char* what);
    // Runs an export once a map exists; an exception becomes lastError. False on failure.
    bool exportWith(const std::function<void()>& write);
    MergeResult currentMerge() const;
    std::filesystem::path journalPath() const { return m_state_dir / "edits.journal"; }
    std::filesystem::path journalSourcePath() const {
        return m_state_dir / "edits.journal.source.json";
    }

    EditLayerModel m_edits;
    EditLayerModel m_keepout;
    std::filesystem::path m_state_dir;
    std::optional<EditJournal> m_journal;
    int m_recoverable = 0;
    QString m_recoverable_source;
    bool m_unsaved = false;
    bool m_restoring = false;  // the next start() goes on with the restored journal
    QString m_session_file;
    QThread m_thread;
    MapperWorker* m_worker = nullptr;  // lives in m_thread; deleted by its finished signal
    SourceSpec m_spec;
    MapSnapshotPtr m_latest, m_view;
    EditLayerPtr m_sent_layer;
    QTimer m_sync_timer;
    bool m_running = false, m_paused = false, m_finished = false, m_live = true,
         m_auto_sync = false;
    double m_speed = 1.0;
    QString m_source_name, m_last_error;
    quint64 m_acked = 0;
    std::uint64_t m_run_id = 0;
    int m_last_sent = 0;
};

}  // namespace augmap
