#include "run_control.h"

#include "mapper_worker.h"

namespace augmap {

RunControl::RunControl(QObject* parent) : QObject(parent) {
    qRegisterMetaType<MapSnapshotPtr>();
    qRegisterMetaType<EditLayerPtr>();
    qRegisterMetaType<EditChangesPtr>();
    qRegisterMetaType<SourceSpecPtr>();
    qRegisterMetaType<Pose2D>();
    m_thread.setObjectName(QStringLiteral("augmap-mapper"));
    m_worker = new MapperWorker;  // parentless, so it can move to the thread
    m_worker->moveToThread(&m_thread);
    connect(&m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
    connect(m_worker, &MapperWorker::snapshotReady, this, [this](MapSnapshotPtr s) {
        if (s->run_id == m_run_id) emit snapshotArrived(std::move(s));
    });
    connect(m_worker, &MapperWorker::failed, this, [this](const QString& message) {
        m_running = false;
        emit stateChanged();
        emit failed(message);
    });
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
    connect(m_worker, &MapperWorker::editsAcknowledged, this, &RunControl::editsAcknowledged);
    connect(m_worker, &MapperWorker::closureAdded, this, &RunControl::closureAdded);
    m_thread.start();
}

RunControl::~RunControl() {
    m_thread.quit();
    m_thread.wait();
}

std::uint64_t RunControl::start(SourceSpec spec) {
    spec.mapper = m_mapper;
    spec.run_id = ++m_run_id;
    m_run_mapper = mapperName();
    m_finished = false;
    auto shared = std::make_shared<const SourceSpec>(std::move(spec));
    MapperWorker* w = m_worker;
    const double speed = m_speed;
    const bool paused = m_paused;
    QMetaObject::invokeMethod(
        w,
        [w, shared, speed, paused] {
            w->setSpeed(speed);
            w->setPaused(paused);
            w->start(shared);
        },
        Qt::QueuedConnection);
    emit stateChanged();
    return m_run_id;
}

void RunControl::stop() {
    MapperWorker* w = m_worker;
    QMetaObject::invokeMethod(
        w, [w] { w->stop(); }, Qt::QueuedConnection);
    m_running = false;
    emit stateChanged();
}

void RunControl::setPaused(bool p) {
    if (p == m_paused) return;
    m_paused = p;
    MapperWorker* w = m_worker;
    QMetaObject::invokeMethod(
        w, [w, p] { w->setPaused(p); }, Qt::QueuedConnection);
    emit stateChanged();
}

void RunControl::setSpeed(double s) {
    if (s < 0) s = 1.0;
    if (s == m_speed) return;
    m_speed = s;
    MapperWorker* w = m_worker;
    QMetaObject::invokeMethod(
        w, [w, s] { w->setSpeed(s); }, Qt::QueuedConnection);
    emit stateChanged();
}

QString RunControl::mapperName() const {
    return QString::fromStdString(mapperKindName(m_mapper));
}

void RunControl::setMapperName(const QString& name) {
    const auto k =
        mapperKindFromName(name.toStdString()).value_or(SourceSpec::MapperKind::ParticleFilter);
    if (k == m_mapper) return;
    m_mapper = k;
    emit stateChanged();
}

bool RunControl::runTakesClosures() const {
    return mapperKindFromName(m_run_mapper.toStdString()) == SourceSpec::MapperKind::Graph;
}

QStringList RunControl::mapperNames() const {
    QStringList names;
    for (const SourceSpec::MapperKind k : mapperKinds())
        names << QString::fromStdString(mapperKindName(k));
    return names;
}

QString RunControl::mapperLabel(const QString& name) const {
    const auto k = mapperKindFromName(name.toStdString());
    if (!k) return name;
    return tr(mapperKindLabel(*k).c_str());
}

quint64 RunControl::addManualClosure(double stamp, Pose2D picked, Pose2D world) {
    const quint64 token = ++m_closure_token;
    MapperWorker* w = m_worker;
    QMetaObject::invokeMethod(
        w, [w, token, stamp, picked, world] { w->addManualClosure(token, stamp, picked, world); },
        Qt::QueuedConnection);
    return token;
}

void RunControl::setClosureEnabled(int id, bool enabled) {
    MapperWorker* w = m_worker;
    QMetaObject::invokeMethod(
        w, [w, id, enabled] { w->setClosureEnabled(id, enabled); }, Qt::QueuedConnection);
}

void RunControl::setRequestedClosureEnabled(quint64 token, bool enabled) {
    MapperWorker* w = m_worker;
    QMetaObject::invokeMethod(
        w, [w, token, enabled] { w->setRequestedClosureEnabled(token, enabled); },
        Qt::QueuedConnection);
}

void RunControl::sendEdits(EditLayerPtr layer, quint64 revision) {
    MapperWorker* w = m_worker;
    QMetaObject::invokeMethod(
        w, [w, layer, revision] { w->setEdits(layer, revision); }, Qt::QueuedConnection);
}

void RunControl::sendChanges(EditChangesPtr changes, double resolution, quint64 revision) {
    MapperWorker* w = m_worker;
    QMetaObject::invokeMethod(
        w,
        [w, changes, resolution, revision] { w->applyEditChanges(changes, resolution, revision); },
        Qt::QueuedConnection);
}

void RunControl::setServer(std::shared_ptr<RosbridgeServer> server) {
    MapperWorker* w = m_worker;
    QMetaObject::invokeMethod(
        w, [w, server = std::move(server)]() mutable { w->setServer(std::move(server)); },
        Qt::QueuedConnection);
}

void RunControl::resetPose(Pose2D pose, double stamp) {
    MapperWorker* w = m_worker;
    QMetaObject::invokeMethod(
        w, [w, pose, stamp] { w->resetPose(pose, stamp); }, Qt::QueuedConnection);
}

}  // namespace augmap
