#include "session_controller.h"

#include <QCoreApplication>

#include <QStandardPaths>

#include <utility>

#include "io/atomic_file.h"
#include "io/map_picture.h"
#include "io/map_yaml.h"
#include "io/session.h"
#include "mapper_worker.h"
#include "sim/scenario.h"

namespace augmap {

namespace {

QString toLocalPath(const QString& pathOrUrl) {
    const QUrl url(pathOrUrl);
    return url.isLocalFile() ? url.toLocalFile() : pathOrUrl;
}

std::filesystem::path fsPath(const QString& pathOrUrl) {
    return toLocalPath(pathOrUrl).toStdString();
}

std::filesystem::path defaultStateDir() {
    const QByteArray env = qgetenv("AUGMAP_STATE_DIR");
    if (!env.isEmpty()) return env.toStdString();
    return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation).toStdString();
}

nlohmann::json cellsToJson(const EditLayer& layer) {
    nlohmann::json cells = nlohmann::json::array();
    for (const auto& [w, v] : layer.cells()) cells.push_back({w.x, w.y, v});
    return cells;
}

}  // namespace

SessionController::SessionController(QObject* parent)
    : QObject(parent), m_edits(this), m_keepout(this), m_state_dir(defaultStateDir()) {
    qRegisterMetaType<MapSnapshotPtr>();
    qRegisterMetaType<EditLayerPtr>();
    qRegisterMetaType<EditChangesPtr>();
    qRegisterMetaType<SourceSpecPtr>();
    qRegisterMetaType<Pose2D>();
    m_keepout.shareHistoryWith(&m_edits);  // Undo steps back through keepout strokes too

    m_spec.scenario_dirs =
        defaultScenarioDirs(QCoreApplication::applicationDirPath().toStdString());
    m_thread.setObjectName(QStringLiteral("augmap-mapper"));
    m_worker = new MapperWorker;  // parentless, so it can move to the thread
    m_worker->moveToThread(&m_thread);
    connect(&m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
    connect(this, &SessionController::startRequested, m_worker, &MapperWorker::start);
    connect(this, &SessionController::stopRequested, m_worker, &MapperWorker::stop);
    connect(this, &SessionController::editsOut, m_worker, &MapperWorker::setEdits);
    connect(this, &SessionController::editChangesOut, m_worker, &MapperWorker::applyEditChanges);
    connect(this, &SessionController::speedOut, m_worker, &MapperWorker::setSpeed);
    connect(this, &SessionController::pausedOut, m_worker, &MapperWorker::setPaused);
    connect(this, &SessionController::poseOut, m_worker, &MapperWorker::resetPose);
    connect(m_worker, &MapperWorker::snapshotReady, this, &SessionController::onSnapshot);
    connect(m_worker, &MapperWorker::failed, this, &SessionController::onFailed);
    connect(m_worker, &MapperWorker::runStarted, this, [this](const QString& d) {
        m_source_name = d;
        m_running = true;
        m_finished = false;
        emit stateChanged();
    });
    connect(m_worker, &MapperWorker::runFinished, this, [this](quint64) {
        m_finished = true;
        emit stateChanged();
        emit runFinished();
    });
    connect(m_worker, &MapperWorker::editsAcknowledged, this, [this](quint64 rev) {
        m_acked = rev;
        emit editsAcknowledged(rev);
    });
    m_thread.start();

    m_sync_timer.setSingleShot(true);
    m_sync_timer.setInterval(100);
    connect(&m_sync_timer, &QTimer::timeout, this, &SessionController::syncPending);
    connect(&m_edits, &EditLayerModel::changed, this, [this] {
        if (m_auto_sync && m_edits.pendingCount() > 0 && !m_sync_timer.isActive())
            m_sync_timer.start();
    });
    checkJournal();
}

SessionController::~SessionController() {
    m_thread.quit();
    m_thread.wait();
    // A clean end with every sent edit saved: the journal has nothing left to protect.
    if (m_journal && !m_unsaved) {
        const std::filesystem::path p = m_journal->path();
        m_journal.reset();
        std::error_code ec;
        std::filesystem::remove(p, ec);
        std::filesystem::remove(journalSourcePath(), ec);
    }
}

void SessionController::setError(const QString& message) {
    m_last_error = message;
    emit errorOccurred(message);
}

void SessionController::checkJournal() {
    m_recoverable = 0;
    m_recoverable_source.clear();
    std::error_code ec;
    if (!std::filesystem::exists(journalPath(), ec)) return;
    try {
        const JournalReplay replay = EditJournal::replay(journalPath());
        EditLayer layer(replay.resolution > 0 ? replay.resolution : 0.05);
        replay.applyTo(layer);
        m_recoverable = static_cast<int>(layer.size());
        const nlohmann::json src = nlohmann::json::parse(readFileBytes(journalSourcePath()));
        m_recoverable_source = QString::fromStdString(src.value("location", std::string("?")));
    } catch (const std::exception& e) {
        if (m_recoverable == 0)
            m_recoverable_source.clear();
        else
            m_recoverable_source =
                QStringLiteral("(unknown source: %1)").arg(QString::fromUtf8(e.what()));
    }
    emit recoveryChanged();
}

void SessionController::discardJournal() {
    std::error_code ec;
    std::filesystem::rename(journalPath(), journalPath().string() + ".1", ec);
    std::filesystem::remove(journalSourcePath(), ec);
    m_recoverable = 0;
    m_recoverable_source.clear();
    emit recoveryChanged();
}

bool SessionController::restoreJournal() {
    try {
        const JournalReplay replay = EditJournal::replay(journalPath());
        SourceSpec spec = m_spec;
        sourceSpecFromJson(nlohmann::json::parse(readFileBytes(journalSourcePath())), spec);
        EditLayer layer(replay.resolution);
        replay.applyTo(layer);
        m_recoverable = 0;
        emit recoveryChanged();
        m_journal.emplace(journalPath(), replay.resolution);  // go on appending to it
        m_restoring = true;
        start(std::move(spec));
        m_edits.reset(replay.resolution);
        std::vector<EditChange> changes;
        for (const auto& [w, v] : layer.cells()) changes.push_back({w, v});
        m_edits.applyChanges(changes);
        sendMap();
        emit notice(tr("Restored %1 edits from the journal").arg(changes.size()));
        return true;
    } catch (const std::exception& e) {
        setError(
            tr("Cannot restore the journal %1: %2")
                .arg(QString::fromStdString(journalPath().string()), QString::fromUtf8(e.what())));
        return false;
    }
}

bool SessionController::journal(const std::vector<EditChange>& changes) {
    if (changes.empty()) return true;
    try {
        if (!m_journal) {
            std::error_code ec;
            std::filesystem::create_directories(m_state_dir, ec);
            std::filesystem::remove(journalPath(), ec);  // a new run's journal
            m_journal.emplace(journalPath(), m_edits.layer().resolution());
        }
        m_journal->append(sensorTime(), changes);
        m_unsaved = true;
        return true;
    } catch (const std::exception& e) {
        setError(tr("Edit journal not written (a crash could lose these edits): %1")
                     .arg(QString::fromUtf8(e.what())));
        return false;
    }
}

void SessionController::start(SourceSpec spec) {
    if (spec.scenario_dirs.empty()) spec.scenario_dirs = m_spec.scenario_dirs;
    if (m_recoverable > 0) discardJournal();  // kept aside as <journal>.1, never overwritten
    const bool restoring = std::exchange(m_restoring, false);
    if (!restoring && m_journal) {
        // A new run replaces this one: unsaved sent edits stay on disk as <journal>.1.
        m_journal.reset();
        if (m_unsaved) discardJournal();
    }
    m_unsaved = false;
    try {
        std::error_code ec;
        std::filesystem::create_directories(m_state_dir, ec);
        writeFileAtomic(journalSourcePath(), sourceSpecToJson(spec).dump());
    } catch (const std::exception& e) {
        setError(tr("Crash journal disabled: %1").arg(QString::fromUtf8(e.what())));
    }
    m_spec = std::move(spec);
    m_spec.run_id = ++m_run_id;
    // A new run starts with a clean edit layer and keepout zone (restore and open put theirs
    // back right after); sent edits of the old run are in the journal kept aside.
    m_edits.reset(m_edits.layer().resolution());
    m_keepout.reset(m_keepout.layer().resolution());
    m_latest.reset();
    m_view.reset();
    m_sent_layer.reset();
    m_finished = false;
    m_last_error.clear();
    emit latestChanged();
    emit viewSnapshotChanged();
    emit speedOut(m_speed);
    emit pausedOut(m_paused);
    emit startRequested(std::make_shared<const SourceSpec>(m_spec));
    emit stateChanged();
}

void SessionController::startScenario(const QString& name) {
    SourceSpec s = m_spec;
    s.kind = SourceSpec::Kind::Scenario;
    s.location = name.toStdString();
    start(std::move(s));
}

void SessionController::openLog(const QString& pathOrUrl) {
    const QUrl url(pathOrUrl);
    const QString path = url.isLocalFile() ? url.toLocalFile() : pathOrUrl;
    SourceSpec s = m_spec;
    s.kind = SourceSpec::Kind::CarmenLog;
    s.location = path.toStdString();
    start(std::move(s));
}

void SessionController::stop() {
    emit stopRequested();
    m_running = false;
    emit stateChanged();
}

void SessionController::setPaused(bool p) {
    if (p == m_paused) return;
    m_paused = p;
    emit pausedOut(p);
    emit stateChanged();
}

void SessionController::setSpeed(double s) {
    if (s < 0) s = 1.0;
    if (s == m_speed) return;
    m_speed = s;
    emit speedOut(s);
    emit stateChanged();
}

void SessionController::setLiveView(bool live) {
    if (live == m_live) return;
    m_live = live;
    emit stateChanged();
    if (live) acquireMap();
}

void SessionController::setAutoSync(bool on) {
    if (on == m_auto_sync) return;
    m_auto_sync = on;
    emit stateChanged();
    if (on) syncPending();
}

QString SessionController::mapperName() const {
    return m_spec.mapper == SourceSpec::MapperKind::ParticleFilter ? QStringLiteral("rbpf")
                                                                   : QStringLiteral("odometry");
}

void SessionController::setMapperName(const QString& name) {
    const auto k = name == QLatin1String("odometry") ? SourceSpec::MapperKind::Odometry
                                                     : SourceSpec::MapperKind::ParticleFilter;
    if (k == m_spec.mapper) return;
    m_spec.mapper = k;
    emit stateChanged();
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

void SessionController::onSnapshot(MapSnapshotPtr s) {
    if (s->run_id != m_run_id) return;  // still in the queue from a run that was replaced
    const bool first = !m_latest || !m_view;
    m_latest = std::move(s);
    if (first && !m_edits.count() && m_latest->merged) {
        m_edits.reset(m_latest->merged->info().resolution);
        if (!m_keepout.count()) m_keepout.reset(m_latest->merged->info().resolution);
    }
    emit latestChanged();
    if (m_live || first)
        acquireMap();
    else
        emit viewSnapshotChanged();  // viewIsLatest changed
}

void SessionController::presentSnapshot(MapSnapshotPtr s) {
    auto copy = std::make_shared<MapSnapshot>(*s);
    copy->run_id = m_run_id;
    onSnapshot(std::move(copy));
}

void SessionController::onFailed(const QString& message) {
    m_running = false;
    emit stateChanged();
    setError(message);
}

void SessionController::acquireMap() {
    if (!m_latest || m_view == m_latest) return;
    m_view = m_latest;
    emit viewSnapshotChanged();
}

void SessionController::sendMap() {
    m_sync_timer.stop();
    const EditLayer before = m_sent_layer ? *m_sent_layer : EditLayer(m_edits.layer().resolution());
    journal(m_edits.layer().diffFrom(before));
    m_sent_layer = m_edits.takeSnapshot();
    m_last_sent = static_cast<int>(m_sent_layer->size());
    emit editsOut(m_sent_layer, m_edits.revision());
    emit editsSent(m_last_sent);
}

void SessionController::syncPending() {
    if (m_edits.pendingCount() == 0) return;
    EditChangesPtr changes = m_edits.takePendingChanges();
    if (changes->empty()) return;
    journal(*changes);
    m_last_sent = static_cast<int>(changes->size());
    EditLayer sent = m_sent_layer ? *m_sent_layer : EditLayer(m_edits.layer().resolution());
    for (const EditChange& c : *changes) sent.apply(c);
    m_sent_layer = std::make_shared<const EditLayer>(std::move(sent));
    emit editChangesOut(changes, m_edits.layer().resolution(), m_edits.revision());
    emit editsSent(m_last_sent);
}

bool SessionController::requireMap(const char* what) {
    if (m_latest) return true;
    setError(tr("Nothing to %1 yet: no map has arrived").arg(QLatin1String(what)));
    return false;
}

MergeResult SessionController::currentMerge() const {
    Merger merger;  // the operator's whole edit layer, sent or not: what they see
    merger.setEdits(m_edits.layer());
    return merger.merge(m_latest->robot->toGrid());
}

bool SessionController::saveSession(const QString& pathOrUrl) {
    if (!requireMap("save")) return false;
    const std::filesystem::path file = fsPath(pathOrUrl);
    try {
        Session s;
        s.robot_map = m_latest->robot->toGrid();
        s.edits = m_edits.layer();
        s.trajectory = *m_latest->trajectory;
        s.settings = {{"source", sourceSpecToJson(m_spec)},
                      {"stamp", m_latest->stamp},
                      {"keepout", cellsToJson(m_keepout.layer())}};
        augmap::saveSession(file, s);
        if (m_journal) m_journal->rotate();
        m_unsaved = false;
        m_session_file = QString::fromStdString(file.string());
        emit stateChanged();
        emit notice(tr("Saved session %1").arg(m_session_file));
        return true;
    } catch (const std::exception& e) {
        setError(QString::fromUtf8(e.what()));
        return false;
    }
}

bool SessionController::openSession(const QString& pathOrUrl) {
    const std::filesystem::path file = fsPath(pathOrUrl);
    Session s;
    SourceSpec spec = m_spec;
    EditLayer keepout(0.05);
    double stamp = 0.0;
    try {
        s = loadSession(file);  // nothing below changes unless the whole file is good
        if (!s.settings.contains("source"))
            throw IoError(file, "settings.source is missing: the session does not say what to map");
        sourceSpecFromJson(s.settings.at("source"), spec);
        stamp = s.settings.value("stamp", s.trajectory.empty() ? 0.0 : s.trajectory.back().stamp);
        keepout = EditLayer(s.robot_map.info().resolution);
        for (const auto& c : s.settings.value("keepout", nlohmann::json::array()))
            keepout.set({c.at(0).get<std::int64_t>(), c.at(1).get<std::int64_t>()},
                        c.at(2).get<int>());
    } catch (const std::exception& e) {
        setError(QString::fromUtf8(e.what()));
        return false;
    }
    auto resume = std::make_shared<ResumeState>();
    resume->robot_map = s.robot_map;
    resume->trajectory = s.trajectory;
    resume->stamp = stamp;
    spec.resume = resume;
    start(spec);
    const double res = s.robot_map.info().resolution;
    m_edits.reset(res);
    m_keepout.reset(res);
    std::vector<EditChange> changes;
    for (const auto& [w, v] : s.edits.cells()) changes.push_back({w, v});
    m_edits.applyChanges(changes);
    changes.clear();
    for (const auto& [w, v] : keepout.cells()) changes.push_back({w, v});
    m_keepout.applyChanges(changes);
    // Show the saved map at once; mapping resumes from where it ended.
    auto snap = std::make_shared<MapSnapshot>();
    Merger merger;
    merger.setEdits(s.edits);
    snap->robot = std::make_shared<const TiledGrid>(s.robot_map);
    snap->merged = std::make_shared<const TiledGrid>(merger.merge(s.robot_map).h);
    snap->trajectory = std::make_shared<const std::vector<TimedPose>>(s.trajectory);
    if (!s.trajectory.empty()) snap->pose = s.trajectory.back().pose;
    snap->stamp = stamp;
    snap->start_stamp = s.trajectory.empty() ? stamp : s.trajectory.front().stamp;
    presentSnapshot(snap);
    sendMap();
    m_unsaved = false;
    m_session_file = QString::fromStdString(file.string());
    emit stateChanged();
    return true;
}

namespace {
void saveMapOrThrow(const OccupancyGrid& g, const std::filesystem::path& yaml) {
    MapSaveOptions o;
    o.trinary_free_max = kOccupiedThreshold - 1;  // augmap's rule: occupied iff >= 60
    o.trinary_occupied_min = kOccupiedThreshold;
    saveMap(g, yaml, o);
}
}  // namespace

bool SessionController::exportWith(const std::function<void()>& write) {
    if (!requireMap("export")) return false;
    try {
        write();
        return true;
    } catch (const std::exception& e) {
        setError(QString::fromUtf8(e.what()));
        return false;
    }
}

bool SessionController::exportMergedMap(const QString& pathOrUrl) {
    return exportWith([&] { saveMapOrThrow(currentMerge().m, fsPath(pathOrUrl)); });
}

bool SessionController::exportRobotMap(const QString& pathOrUrl) {
    return exportWith([&] { saveMapOrThrow(m_latest->robot->toGrid(), fsPath(pathOrUrl)); });
}

bool SessionController::exportEditLayer(const QString& pathOrUrl) {
    return exportWith([&] {
        OccupancyGrid u = m_edits.layer().toGrid(m_latest->robot->info());
        for (auto& v : u.mutableData())
            v = v == kEditOccupied ? 100 : v == kEditFree ? 0 : kUnknown;
        saveMapOrThrow(u, fsPath(pathOrUrl));
    });
}

bool SessionController::exportKeepoutMask(const QString& pathOrUrl) {
    return exportWith([&] {
        OccupancyGrid k = m_keepout.layer().toGrid(m_latest->robot->info());
        for (auto& v : k.mutableData()) v = v == kEditOccupied ? 100 : 0;
        saveMapOrThrow(k, fsPath(pathOrUrl));
    });
}

bool SessionController::exportMapPicture(const QString& pathOrUrl) {
    return exportWith(
        [&] { writeMapPicture(currentMerge().h, fsPath(pathOrUrl), &m_edits.layer()); });
}

void SessionController::correctPose(double x, double y, double theta, double stamp) {
    emit poseOut(Pose2D{x, y, theta}, stamp);
    emit poseCorrectionRequested();
}

int SessionController::sentEditAt(int cx, int cy) const {
    if (!m_sent_layer || !m_view) return 0;
    return m_sent_layer->get(m_view->merged->info().toWorldCell({cx, cy}));
}

}  // namespace augmap
