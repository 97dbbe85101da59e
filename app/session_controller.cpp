#include "session_controller.h"

#include <QCoreApplication>
#include <QDir>
#include <QSettings>
#include <QStandardPaths>

#include <utility>

#include "local_path.h"
#include "rosbridge/rosbridge_source.h"
#include "session_files.h"
#ifdef AUGMAP_WITH_ROS1
#include "ros1_link.h"
#endif
#include "sim/scenario.h"
#include "snapshot_builder.h"

namespace augmap {

namespace {

std::filesystem::path defaultStateDir() {
    const QByteArray env = qgetenv("AUGMAP_STATE_DIR");
    if (!env.isEmpty()) return env.toStdString();
    return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation).toStdString();
}

// The operator's settings: the user's QSettings, or beside the journal when $AUGMAP_STATE_DIR
// is set (tests, several instances side by side).
std::unique_ptr<QSettings> openSettings() {
    const QByteArray env = qgetenv("AUGMAP_STATE_DIR");
    if (!env.isEmpty())
        return std::make_unique<QSettings>(QString::fromLocal8Bit(env) + "/settings.ini",
                                           QSettings::IniFormat);
    return std::make_unique<QSettings>();
}

const char* const kViewModeNames[] = {"merged", "robot", "side", "difference"};

std::vector<EditChange> cellsOf(const EditLayer& layer) {
    std::vector<EditChange> changes;
    changes.reserve(layer.size());
    for (const auto& [w, v] : layer.cells()) changes.push_back({w, v});
    return changes;
}

}  // namespace

SessionController::SessionController(QObject* parent)
    : QObject(parent),
      m_edits(this),
      m_keepout(this),
      m_run(this),
      m_status(this),
      m_journal(defaultStateDir(), this),
      m_export(
          [this] {
              const MapSnapshotPtr& s = m_status.latest();
              return MapExport::Source{s ? s->robot : nullptr, &m_edits.layer(),
                                       &m_keepout.layer()};
          },
          this),
      m_settings(openSettings()),
      m_bridge(m_settings.get(), this) {
#ifdef AUGMAP_WITH_ROS1
    registerRos1Source();  // SourceSpec::Kind::Ros1 (connectRos, a restored crash journal)
#endif
    registerRosbridgeSource();  // SourceSpec::Kind::Rosbridge (connectRosbridge, the journal)
    connect(&m_bridge, &RosbridgeService::serverChanged, this,
            [this] { m_run.setServer(m_bridge.server()); });
    connect(&m_bridge, &RosbridgeService::failed, this, &SessionController::setError);
    m_keepout.shareHistoryWith(&m_edits);  // Undo steps back through keepout strokes too
    m_spec.scenario_dirs =
        defaultScenarioDirs(QCoreApplication::applicationDirPath().toStdString());
    connect(&m_run, &RunControl::snapshotArrived, this, &SessionController::onSnapshot);
    connect(&m_run, &RunControl::failed, this, &SessionController::setError);
    connect(&m_export, &MapExport::failed, this, &SessionController::setError);
    connect(&m_run, &RunControl::editsAcknowledged, this, [this](quint64 rev) {
        m_acked = rev;
        emit editsAcknowledged(rev);
    });
    connect(&m_run, &RunControl::stateChanged, this, [this] {
        if (m_settings->value("speed").toDouble() != m_run.speed() ||
            m_settings->value("mapper").toString() != m_run.mapperName())
            storeSettings();
    });
    connect(&m_run, &RunControl::closureAdded, this, [this](quint64 token, int id) {
        if (m_closure_requests.erase(token) == 0) return;  // a replaced run's
        if (id == 0)
            setError(tr("No loop closure added: the scan has no graph node to tie it to"));
        else
            emit notice(tr("Loop closure %1 added; the graph is re-optimised").arg(id));
        emit closureAnswered(id);
    });

    m_sync_timer.setSingleShot(true);
    m_sync_timer.setInterval(100);
    connect(&m_sync_timer, &QTimer::timeout, this, &SessionController::syncPending);
    connect(&m_edits, &EditLayerModel::changed, this, [this] {
        if (m_auto_sync && m_edits.pendingCount() > 0 && !m_sync_timer.isActive())
            m_sync_timer.start();
        emit unsavedChanged();
    });
    connect(&m_keepout, &EditLayerModel::changed, this, &SessionController::unsavedChanged);
    applyViewSettings(
        {{"speed", m_settings->value("speed", 1.0).toDouble()},
         {"auto_sync", m_settings->value("autoSync", false).toBool()},
         {"view_mode", m_settings->value("viewMode", "merged").toString().toStdString()},
         {"mapper", m_settings->value("mapper", m_run.mapperName()).toString().toStdString()}});
    m_bridge.restore();  // serving when the app last ran: serve again (an error says why not)
}

SessionController::~SessionController() {
    // A clean end with every sent edit saved: the journal has nothing left to protect. With
    // unsaved edits the journal stays, as after a crash (the window asks before it closes).
    if (!m_journal.hasUnsaved()) m_journal.endRun();
}

void SessionController::setError(const QString& message) {
    m_last_error = message;
    emit errorOccurred(message);
}

bool SessionController::unsavedEdits() const {
    const bool changed = m_edits.revision() != m_saved_edits_revision ||
                         m_keepout.revision() != m_saved_keepout_revision;
    const bool anything = m_edits.count() > 0 || m_keepout.count() > 0 || !m_session_file.isEmpty();
    return (changed && anything) || m_journal.hasUnsaved();
}

void SessionController::markClean() {
    m_saved_edits_revision = m_edits.revision();
    m_saved_keepout_revision = m_keepout.revision();
    emit unsavedChanged();
}

// --- settings ---------------------------------------------------------------------------

nlohmann::json SessionController::viewSettingsJson() const {
    return {{"speed", m_run.speed()},
            {"auto_sync", m_auto_sync},
            {"view_mode", kViewModeNames[static_cast<int>(m_view_mode)]},
            {"mapper", m_run.mapperName().toStdString()}};
}

void SessionController::applyViewSettings(const nlohmann::json& j) {
    if (const auto s = j.find("speed"); s != j.end() && s->is_number()) m_run.setSpeed(*s);
    if (const auto a = j.find("auto_sync"); a != j.end() && a->is_boolean()) setAutoSync(*a);
    if (const auto v = j.find("view_mode"); v != j.end() && v->is_string())
        for (int i = 0; i < 4; ++i)
            if (*v == kViewModeNames[i]) setViewMode(static_cast<ViewMode>(i));
    // The mapper of the next run, by the engine's names (an unknown name is ignored).
    if (const auto m = j.find("mapper"); m != j.end() && m->is_string())
        if (mapperKindFromName(m->get<std::string>()))
            m_run.setMapperName(QString::fromStdString(m->get<std::string>()));
}

void SessionController::storeSettings() {
    m_settings->setValue("speed", m_run.speed());
    m_settings->setValue("autoSync", m_auto_sync);
    m_settings->setValue("viewMode", kViewModeNames[static_cast<int>(m_view_mode)]);
    m_settings->setValue("mapper", m_run.mapperName());
}

void SessionController::setLiveView(bool live) {
    if (live == m_live) return;
    m_live = live;
    emit settingsChanged();
    if (live) acquireMap();
}

void SessionController::setAutoSync(bool on) {
    if (on == m_auto_sync) return;
    m_auto_sync = on;
    storeSettings();
    emit settingsChanged();
    if (on) syncPending();
}

void SessionController::setViewMode(ViewMode mode) {
    if (mode == m_view_mode) return;
    m_view_mode = mode;
    storeSettings();
    emit settingsChanged();
}

// --- runs -------------------------------------------------------------------------------

SourceSpec SessionController::baseSpec() const {
    SourceSpec s = m_spec;
    s.resume.reset();  // an opened session's map belongs to that run only
    return s;
}

void SessionController::start(SourceSpec spec) {
    startWith(std::move(spec), QString());
}

void SessionController::startWith(SourceSpec spec, const QString& session_file) {
    if (spec.scenario_dirs.empty()) spec.scenario_dirs = m_spec.scenario_dirs;
    spec.mapper = m_run.mapper();
    nlohmann::json source = sourceSpecToJson(spec);
    if (!session_file.isEmpty()) source["session"] = session_file.toStdString();
    m_journal.beginRun(std::move(source));
    m_spec = std::move(spec);
    // A new run starts with a clean edit layer and keepout zone (restore and open put theirs
    // back right after); sent edits of the old run are in the journal kept aside.
    m_edits.reset(m_edits.layer().resolution());
    m_keepout.reset(m_keepout.layer().resolution());
    m_status.clear();
    m_view.reset();
    m_acked = 0;
    m_closure_requests.clear();
    m_last_error.clear();
    m_session_file = session_file;
    m_spec.run_id = m_run.start(m_spec);
    markClean();
    emit latestChanged();
    emit viewSnapshotChanged();
}

void SessionController::startScenario(const QString& name) {
    SourceSpec s = baseSpec();
    s.kind = SourceSpec::Kind::Scenario;
    s.location = name.toStdString();
    start(std::move(s));
}

void SessionController::openLog(const QString& pathOrUrl) {
    SourceSpec s = baseSpec();
    s.kind = SourceSpec::Kind::CarmenLog;
    s.location = localPath(pathOrUrl).string();
    start(std::move(s));
}

void SessionController::connectRos(const QString& masterUri, const QVariantMap& topics) {
    SourceSpec s = baseSpec();
    s.kind = SourceSpec::Kind::Ros1;
    s.location = masterUri.trimmed().toStdString();
    s.link_options.clear();
    for (auto it = topics.begin(); it != topics.end(); ++it)
        s.link_options[it.key().toStdString()] = it.value().toString().trimmed().toStdString();
    start(std::move(s));
}

void SessionController::connectRosbridge(const QString& url, const QVariantMap& topics) {
    SourceSpec s = baseSpec();
    s.kind = SourceSpec::Kind::Rosbridge;
    s.location = url.trimmed().toStdString();
    s.link_options.clear();
    for (auto it = topics.begin(); it != topics.end(); ++it)
        s.link_options[it.key().toStdString()] = it.value().toString().trimmed().toStdString();
    m_bridge.rememberConnect(url.trimmed(), topics);
    start(std::move(s));
}

QString SessionController::scenarioDescription(const QString& name) const {
    try {
        return QString::fromStdString(
            loadScenario(findScenario(name.toStdString(), m_spec.scenario_dirs)).description);
    } catch (const std::exception&) {
        return {};  // the menu shows the name alone; starting it reports the error
    }
}

QStringList SessionController::scenarios() const {
    QStringList names;
    for (const std::string& n : listScenarios(m_spec.scenario_dirs))
        names << QString::fromStdString(n);
    return names;
}

QString SessionController::documentsFolder() const {
    const QString docs = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    return docs.isEmpty() || !QDir(docs).exists() ? QDir::homePath() : docs;
}

void SessionController::onSnapshot(MapSnapshotPtr s) {
    const bool first = !m_status.latest() || !m_view;
    m_status.update(s);
    if (first && !m_edits.count() && s->merged) {
        const bool dirty = unsavedEdits();
        m_edits.reset(s->merged->info().resolution);
        if (!m_keepout.count()) m_keepout.reset(s->merged->info().resolution);
        if (!dirty) markClean();
    }
    emit latestChanged();
    if (m_live || first)
        acquireMap();
    else
        emit viewSnapshotChanged();  // viewIsLatest changed
}

void SessionController::presentSnapshot(MapSnapshotPtr s) {
    auto copy = std::make_shared<MapSnapshot>(*s);
    copy->run_id = m_run.runId();
    onSnapshot(std::move(copy));
}

void SessionController::acquireMap() {
    if (!m_status.latest() || m_view == m_status.latest()) return;
    m_view = m_status.latest();
    emit viewSnapshotChanged();
}

// --- edits to the merger ----------------------------------------------------------------

bool SessionController::journalChanges(const std::vector<EditChange>& changes) {
    try {
        m_journal.append(m_status.sensorTime(), changes, m_edits.layer().resolution());
        return true;
    } catch (const std::exception& e) {
        setError(tr("Edit journal not written (a crash could lose these edits): %1")
                     .arg(QString::fromUtf8(e.what())));
        return false;
    }
}

void SessionController::sendMap() {
    m_sync_timer.stop();
    journalChanges(*m_edits.takePendingChanges());
    auto layer = std::make_shared<const EditLayer>(m_edits.sentLayer());
    m_last_sent = static_cast<int>(layer->size());
    m_run.sendEdits(std::move(layer), m_edits.revision());
    emit editsSent(m_last_sent);
    emit unsavedChanged();
}

void SessionController::syncPending() {
    if (m_edits.pendingCount() == 0) return;
    EditChangesPtr changes = m_edits.takePendingChanges();
    if (changes->empty()) return;
    journalChanges(*changes);
    m_last_sent = static_cast<int>(changes->size());
    m_run.sendChanges(std::move(changes), m_edits.layer().resolution(), m_edits.revision());
    emit editsSent(m_last_sent);
    emit unsavedChanged();
}

void SessionController::correctPose(double x, double y, double theta, double stamp) {
    m_run.resetPose(Pose2D{x, y, theta}, stamp);
    emit poseCorrectionRequested();
}

bool SessionController::graphRun() {
    if (m_spec.mapper == SourceSpec::MapperKind::Graph && m_run.running()) return true;
    setError(tr("Loop closures need a run with the graph mapper (Robot menu)"));
    return false;
}

bool SessionController::addClosure(double stamp, double px, double py, double pt, double wx,
                                   double wy, double wt) {
    if (!graphRun()) return false;
    const quint64 token = m_run.addManualClosure(stamp, {px, py, pt}, {wx, wy, wt});
    m_closure_requests.insert(token);
    RunControl* run = &m_run;
    const std::uint64_t run_id = m_run.runId();
    m_edits.pushAction([run, token, run_id](bool redo) {
        if (run->runId() == run_id) run->setRequestedClosureEnabled(token, redo);
    });
    return true;
}

bool SessionController::removeClosure(int id) {
    if (!graphRun()) return false;
    if (id <= 0) {
        setError(tr("No loop closure to remove"));
        return false;
    }
    m_run.setClosureEnabled(id, false);
    RunControl* run = &m_run;
    const std::uint64_t run_id = m_run.runId();
    m_edits.pushAction([run, id, run_id](bool redo) {
        if (run->runId() == run_id) run->setClosureEnabled(id, !redo);
    });
    return true;
}

int SessionController::sentEditAt(int cx, int cy) const {
    if (!m_view) return 0;
    return m_edits.sentLayer().get(m_view->merged->info().toWorldCell({cx, cy}));
}

// --- session files and the journal -------------------------------------------------------

bool SessionController::saveSession(const QString& pathOrUrl) {
    const MapSnapshotPtr& latest = m_status.latest();
    if (!latest) {
        setError(tr("Nothing to save yet: no map has arrived"));
        return false;
    }
    const std::filesystem::path file = localPath(pathOrUrl);
    try {
        Session s;
        s.robot_map = latest->robot->toGrid();
        s.edits = m_edits.layer();
        s.keepout = m_keepout.layer();
        s.trajectory = *latest->trajectory;
        writeSessionFile(file, std::move(s), m_spec, latest->stamp, viewSettingsJson());
        m_journal.markSaved();
        m_session_file = QString::fromStdString(file.string());
        markClean();
        emit notice(tr("Saved session %1").arg(m_session_file));
        return true;
    } catch (const std::exception& e) {
        setError(QString::fromUtf8(e.what()));
        return false;
    }
}

bool SessionController::openSession(const QString& pathOrUrl) {
    const std::filesystem::path file = localPath(pathOrUrl);
    SessionFile f;
    try {
        f = readSessionFile(file, baseSpec());  // nothing below changes unless all is good
    } catch (const std::exception& e) {
        setError(QString::fromUtf8(e.what()));
        return false;
    }
    m_run.setMapperName(QString::fromStdString(mapperKindName(f.spec.mapper)));  // maps on with it
    startWith(f.spec, QString::fromStdString(file.string()));
    applyViewSettings(f.view_settings);
    const double res = f.session.robot_map.info().resolution;
    m_edits.reset(res);
    m_keepout.reset(res);
    m_edits.applyChanges(cellsOf(f.session.edits));
    m_keepout.applyChanges(cellsOf(f.session.keepout));
    // Show the saved map at once, built as the worker builds its snapshots; mapping resumes
    // from where it ended.
    SnapshotBuilder builder;
    presentSnapshot(builder.build(sessionUpdate(f.session, f.stamp), m_run.runId(), 0));
    sendMap();
    m_journal.markSaved();  // the file holds all of it
    markClean();
    return true;
}

bool SessionController::restoreJournal() {
    try {
        CrashJournal::Recovered r = m_journal.takeRecovered();
        if (r.source.contains("session")) {
            if (!openSession(QString::fromStdString(r.source.at("session").get<std::string>())))
                return false;
        } else {
            SourceSpec spec = baseSpec();
            sourceSpecFromJson(r.source, spec);
            m_run.setMapperName(QString::fromStdString(mapperKindName(spec.mapper)));
            start(std::move(spec));
            m_edits.reset(r.replay.resolution);
        }
        EditLayer restored = m_edits.layer();  // the session's edits, or none
        r.replay.applyTo(restored);
        const std::vector<EditChange> changes = restored.diffFrom(m_edits.layer());
        m_edits.applyChanges(changes);
        sendMap();
        emit notice(tr("Restored %1 edits from the journal").arg(changes.size()));
        return true;
    } catch (const std::exception& e) {
        setError(tr("Cannot restore the journal %1: %2")
                     .arg(QString::fromStdString(m_journal.path().string()),
                          QString::fromUtf8(e.what())));
        return false;
    }
}

void SessionController::discardEdits() {
    m_sync_timer.stop();
    m_journal.endRun();
    markClean();
}

}  // namespace augmap
