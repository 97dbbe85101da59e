#include "session_controller.h"

#include <QCoreApplication>

#include "mapper_worker.h"
#include "sim/scenario.h"

namespace augmap {

SessionController::SessionController(QObject* parent) : QObject(parent), m_edits(this) {
    qRegisterMetaType<MapSnapshotPtr>();
    qRegisterMetaType<EditLayerPtr>();
    qRegisterMetaType<EditChangesPtr>();
    qRegisterMetaType<SourceSpecPtr>();
    qRegisterMetaType<Pose2D>();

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
}

SessionController::~SessionController() {
    m_thread.quit();
    m_thread.wait();
}

void SessionController::start(SourceSpec spec) {
    if (spec.scenario_dirs.empty()) spec.scenario_dirs = m_spec.scenario_dirs;
    m_spec = std::move(spec);
    m_spec.run_id = ++m_run_id;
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
    if (first && !m_edits.count() && m_latest->merged)
        m_edits.reset(m_latest->merged->info().resolution);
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
    m_last_error = message;
    m_running = false;
    emit stateChanged();
    emit errorOccurred(message);
}

void SessionController::acquireMap() {
    if (!m_latest || m_view == m_latest) return;
    m_view = m_latest;
    emit viewSnapshotChanged();
}

void SessionController::sendMap() {
    m_sync_timer.stop();
    m_sent_layer = m_edits.takeSnapshot();
    m_last_sent = static_cast<int>(m_sent_layer->size());
    emit editsOut(m_sent_layer, m_edits.revision());
    emit editsSent(m_last_sent);
}

void SessionController::syncPending() {
    if (m_edits.pendingCount() == 0) return;
    EditChangesPtr changes = m_edits.takePendingChanges();
    if (changes->empty()) return;
    m_last_sent = static_cast<int>(changes->size());
    EditLayer sent = m_sent_layer ? *m_sent_layer : EditLayer(m_edits.layer().resolution());
    for (const EditChange& c : *changes) sent.apply(c);
    m_sent_layer = std::make_shared<const EditLayer>(std::move(sent));
    emit editChangesOut(changes, m_edits.layer().resolution(), m_edits.revision());
    emit editsSent(m_last_sent);
}

void SessionController::correctPose(double x, double y, double theta) {
    emit poseOut(Pose2D{x, y, theta});
    emit poseCorrectionRequested();
}

int SessionController::sentEditAt(int cx, int cy) const {
    if (!m_sent_layer || !m_view) return 0;
    return m_sent_layer->get(m_view->merged->info().toWorldCell({cx, cy}));
}

}  // namespace augmap
