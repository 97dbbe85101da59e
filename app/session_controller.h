#pragma once

#include <QtQml/qqmlregistration.h>
#include <QObject>
#include <QStringList>
#include <QTimer>
#include <QVariantMap>

#include <filesystem>
#include <memory>
#include <set>

#include "crash_journal.h"
#include "edit_layer_model.h"
#include "map_export.h"
#include "map_snapshot.h"
#include "rosbridge_service.h"
#include "run_control.h"
#include "run_status.h"

class QSettings;
#include "map_snapshot_ref.h"
#include "merge/merger.h"

namespace augmap {

// The UI thread's side of a mapping session. It ties the parts together and owns what belongs
// to the session as a whole: the edit layer and keepout zone, the map shown in the view, the
// sending of edits, and the session file. Each part has one job:
//   run      (RunControl)   the worker thread: start a source, play / pause, speed, stop
//   status   (RunStatus)    the newest snapshot's numbers and their history (plots)
//   journal  (CrashJournal) edits durable before they are sent; restore after a crash
//   exporter (MapExport)    map_server and picture exports
// Session files are read and written by session_files.h.
class SessionController : public QObject {
    Q_OBJECT
    QML_ELEMENT
    Q_PROPERTY(augmap::EditLayerModel* editLayer READ editLayer CONSTANT)
    Q_PROPERTY(augmap::EditLayerModel* keepoutLayer READ keepoutLayer CONSTANT)
    Q_PROPERTY(augmap::RunControl* run READ run CONSTANT)
    Q_PROPERTY(augmap::RunStatus* status READ status CONSTANT)
    Q_PROPERTY(augmap::CrashJournal* journal READ journal CONSTANT)
    Q_PROPERTY(augmap::MapExport* exporter READ exporter CONSTANT)
    // The rosbridge server of the session (File > Serve rosbridge...).
    Q_PROPERTY(augmap::RosbridgeService* bridge READ bridge CONSTANT)
    // Show every new map as it arrives (off: only on acquireMap()).
    Q_PROPERTY(bool liveView READ liveView WRITE setLiveView NOTIFY settingsChanged)
    // Send edits to the merger as they are made.
    Q_PROPERTY(bool autoSync READ autoSync WRITE setAutoSync NOTIFY settingsChanged)
    Q_PROPERTY(ViewMode viewMode READ viewMode WRITE setViewMode NOTIFY settingsChanged)
    Q_PROPERTY(bool viewIsLatest READ viewIsLatest NOTIFY viewSnapshotChanged)
    // The snapshot shown in the view, for TileGridItem.snapshot.
    Q_PROPERTY(augmap::MapSnapshotRef viewMap READ viewMap NOTIFY viewSnapshotChanged)
    Q_PROPERTY(quint64 acknowledgedRevision READ acknowledgedRevision NOTIFY editsAcknowledged)
    Q_PROPERTY(int lastSentCount READ lastSentCount NOTIFY editsSent)
    Q_PROPERTY(QString lastError READ lastError NOTIFY errorOccurred)
    // Edits or keepout changed since the session was last saved or opened.
    Q_PROPERTY(bool unsavedEdits READ unsavedEdits NOTIFY unsavedChanged)
    Q_PROPERTY(QString sessionFile READ sessionFile NOTIFY unsavedChanged)
    Q_PROPERTY(QStringList scenarios READ scenarios CONSTANT)
    // Where save dialogs start: the user's documents folder (home when there is none).
    Q_PROPERTY(QString documentsFolder READ documentsFolder CONSTANT)

public:
    // What the view shows: the merged map H, the robot's own map G, both side by side, or H
    // with the cells where it differs from G highlighted.
    enum class ViewMode { Merged, Robot, SideBySide, Difference };
    Q_ENUM(ViewMode)

    explicit SessionController(QObject* parent = nullptr);
    ~SessionController() override;

    EditLayerModel* editLayer() { return &m_edits; }
    EditLayerModel* keepoutLayer() { return &m_keepout; }
    RunControl* run() { return &m_run; }
    RunStatus* status() { return &m_status; }
    CrashJournal* journal() { return &m_journal; }
    MapExport* exporter() { return &m_export; }
    RosbridgeService* bridge() { return &m_bridge; }
    bool liveView() const { return m_live; }
    void setLiveView(bool live);
    bool autoSync() const { return m_auto_sync; }
    void setAutoSync(bool on);
    ViewMode viewMode() const { return m_view_mode; }
    void setViewMode(ViewMode mode);
    bool viewIsLatest() const { return m_view == m_status.latest(); }
    quint64 acknowledgedRevision() const { return m_acked; }
    int lastSentCount() const { return m_last_sent; }
    QString lastError() const { return m_last_error; }
    bool unsavedEdits() const;
    QString sessionFile() const { return m_session_file; }
    QStringList scenarios() const;
    QString documentsFolder() const;

    // The snapshot shown in the view (the last acquired one).
    MapSnapshotPtr viewSnapshot() const { return m_view; }
    MapSnapshotRef viewMap() const { return MapSnapshotRef(m_view); }
    // The newest snapshot from the worker.
    MapSnapshotPtr latestSnapshot() const { return m_status.latest(); }
    // Shows `s` as the newest snapshot of the current run (a loaded map, a test, a benchmark).
    void presentSnapshot(MapSnapshotPtr s);
    // Starts mapping what `spec` describes: a new run with a clean edit layer and keepout.
    void start(SourceSpec spec);
    const SourceSpec& spec() const { return m_spec; }

    // Starts the simulated scenario `name` (e.g. "lab") or a scenario file path.
    Q_INVOKABLE void startScenario(const QString& name);
    // The scenario's one-line description for the operator; empty when it cannot be read.
    Q_INVOKABLE QString scenarioDescription(const QString& name) const;
    // Opens and replays a CARMEN log (path or file:// URL).
    Q_INVOKABLE void openLog(const QString& pathOrUrl);
    // Maps a live robot through ROS 1: `masterUri` (empty: $ROS_MASTER_URI), `topics` by
    // name ("scan_topic", "odom_topic", "map_topic", "edits_topic", "node_name").
    Q_INVOKABLE void connectRos(const QString& masterUri, const QVariantMap& topics);
    // Maps a live robot through its rosbridge server at `url` (ws://HOST:PORT), ROS 1 or ROS 2
    // messages; `topics` by name ("scan_topic", "odom_topic", "tf_topic", "tf_static_topic",
    // "map_topic": where M goes back, "" for none; see rosbridge_source.h). Reconnects when the
    // link drops; remembered for the next time the dialog opens.
    Q_INVOKABLE void connectRosbridge(const QString& url, const QVariantMap& topics);
    // Pulls the latest H into the view.
    Q_INVOKABLE void acquireMap();
    // Sends the whole edit layer to the merger.
    Q_INVOKABLE void sendMap();
    // Operator pose correction: the robot is at (x, y, theta) in the map frame; with `stamp`
    // (sensor time, >= 0) it was there at that time (the time of the map corrected on).
    Q_INVOKABLE void correctPose(double x, double y, double theta, double stamp = -1.0);
    // Operator's loop closure (graph mapper): the path pose (px, py, pt) of the scan at sensor
    // time `stamp` belongs at (wx, wy, wt) (map frame). A queued request to the worker, which
    // re-optimises the graph and publishes; one undo step (undo removes it, redo restores it).
    // False (and lastError) when the run's mapper is not the graph mapper.
    Q_INVOKABLE bool addClosure(double stamp, double px, double py, double pt, double wx,
                                double wy, double wt);
    // Removes loop closure `id` (a wrong automatic one, or one of mine): the graph is
    // re-optimised without it; one undo step (undo restores it).
    Q_INVOKABLE bool removeClosure(int id);
    // Writes the session (robot map, edit layer, keepout, trajectory, settings) atomically.
    Q_INVOKABLE bool saveSession(const QString& pathOrUrl);
    // Opens a session: shows its map with its edits and maps on over it from where it ended.
    Q_INVOKABLE bool openSession(const QString& pathOrUrl);
    // Restarts the crashed run's source and puts its journaled edits back (sent again).
    Q_INVOKABLE bool restoreJournal();
    // The operator gives up the unsaved edits (quitting without saving): the run ends cleanly,
    // the journal is kept aside as <journal>.1 and not offered at the next start.
    Q_INVOKABLE void discardEdits();
    // The edit value the merger was last sent for grid cell (cx, cy) of the shown map.
    Q_INVOKABLE int sentEditAt(int cx, int cy) const;

signals:
    void latestChanged();
    void viewSnapshotChanged();
    void settingsChanged();
    void unsavedChanged();
    void errorOccurred(QString message);
    void notice(QString message);
    void editsAcknowledged(quint64 revision);
    void editsSent(int count);
    void poseCorrectionRequested();
    // A closure request was answered: `id` > 0 the closure made, 0 none (the error says why).
    void closureAnswered(int id);

private:
    void onSnapshot(MapSnapshotPtr s);
    void syncPending();
    // Appends the changes to the crash journal (durable before they are sent). False on error.
    bool journalChanges(const std::vector<EditChange>& changes);
    void setError(const QString& message);
    // A spec for a new source: this session's settings, no resume state.
    SourceSpec baseSpec() const;
    void startWith(SourceSpec spec, const QString& session_file);
    // The edit layer and keepout as they are now count as saved.
    void markClean();
    nlohmann::json viewSettingsJson() const;
    void applyViewSettings(const nlohmann::json& j);
    void storeSettings();
    // True when the current run maps with the graph mapper; else says so (lastError).
    bool graphRun();

    EditLayerModel m_edits;
    EditLayerModel m_keepout;
    RunControl m_run;
    RunStatus m_status;
    CrashJournal m_journal;
    MapExport m_export;
    std::unique_ptr<QSettings> m_settings;
    RosbridgeService m_bridge;  // after m_settings: it keeps its settings there
    SourceSpec m_spec;
    MapSnapshotPtr m_view;
    QTimer m_sync_timer;
    bool m_live = true, m_auto_sync = false;
    ViewMode m_view_mode = ViewMode::Merged;
    quint64 m_saved_edits_revision = 0, m_saved_keepout_revision = 0;
    QString m_session_file, m_last_error;
    quint64 m_acked = 0;
    std::set<quint64> m_closure_requests;  // this run's closure requests not answered yet
    int m_last_sent = 0;
};

}  // namespace augmap
