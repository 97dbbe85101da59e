#include "mapper_worker.h"

#include <exception>

#include "pipeline/mapping_pipeline.h"
#include "rosbridge/rosbridge_server.h"
#include "sources/simulator_source.h"

namespace augmap {
namespace {
constexpr qint64 kTickBudgetMs = 15;  // keep the worker's event loop responsive to edits
constexpr std::size_t kMaxLiveAccuracyCells = 4'000'000;
constexpr int kRemoteEditPollMs = 50;  // as augmap-cli checks its lingering server
}  // namespace

// The app's rosbridge server as a link of every pipeline the worker builds: the server outlives
// runs and may come and go during one. Used on the worker's thread only.
class ServedLink final : public MapLink {
public:
    std::shared_ptr<RosbridgeServer> server;
    void publishMaps(const MapUpdate& update) override {
        if (server) server->publishMaps(update);
    }
    void relayReading(const SensorReading& reading) override {
        if (server) server->relayReading(reading);
    }
    std::vector<OccupancyGrid> takeRemoteEdits() override {
        return server ? server->takeRemoteEdits() : std::vector<OccupancyGrid>{};
    }
};

MapperWorker::MapperWorker()
    : m_timer(this), m_served(std::make_shared<ServedLink>()), m_remote_timer(this) {
    m_timer.setInterval(5);
    connect(&m_timer, &QTimer::timeout, this, &MapperWorker::tick);
    m_remote_timer.setInterval(kRemoteEditPollMs);
    connect(&m_remote_timer, &QTimer::timeout, this, &MapperWorker::pollRemoteEdits);
}

MapperWorker::~MapperWorker() {
    stop();
}

void MapperWorker::start(SourceSpecPtr spec) {
    stop();
    try {
        m_pipeline = makePipeline(*spec);
    } catch (const std::exception& e) {
        emit failed(QString::fromStdString(e.what()));
        return;
    }
    m_pipeline->addLink(m_served);
    // A live robot publishes its own stream; a log's or a simulation's is served.
    if (m_served->server) m_served->server->setRelayStream(!m_pipeline->source().isLive());
    m_snapshots.reset();
    m_requested_closures.clear();
    m_edits_revision = 0;
    m_run_id = spec->run_id;
    if (m_pipeline->source().isLive()) {
        // Readings come in the robot's time: wake up when one arrives instead of polling. The
        // source stops calling this once the callback is cleared (stop()), before it goes away.
        m_pipeline->setReadyCallback(
            [this] { QMetaObject::invokeMethod(this, &MapperWorker::wake, Qt::QueuedConnection); });
    }
    emit runStarted(QString::fromStdString(m_pipeline->source().description()));
    restartClock();
    m_sensor_start = -1.0;
    if (!m_paused) m_timer.start();
}

void MapperWorker::stop() {
    m_timer.stop();
    if (m_pipeline) m_pipeline->setReadyCallback({});
    m_pipeline.reset();
}

void MapperWorker::setServer(std::shared_ptr<RosbridgeServer> server) {
    m_served->server = std::move(server);
    if (!m_served->server) {
        m_remote_timer.stop();
        return;
    }
    m_remote_timer.start();
    if (!m_pipeline) return;
    m_served->server->setRelayStream(!m_pipeline->source().isLive());
    // The latched /map at once, also when the run is paused or over.
    if (m_pipeline->scansProcessed() > 0) emitSnapshot(m_pipeline->publish());
}

void MapperWorker::pollRemoteEdits() {
    if (!m_pipeline || !m_served->server || m_pipeline->scansProcessed() == 0) return;
    // While mapping, step() takes them and the next publication carries them.
    if (m_timer.isActive() && !m_pipeline->finished()) return;
    if (m_served->server->hasRemoteEdits()) emitSnapshot(m_pipeline->publish());
}

void MapperWorker::wake() {
    if (m_pipeline && !m_paused && !m_pipeline->finished() && !m_timer.isActive()) m_timer.start();
}

void MapperWorker::restartClock() {
    m_clock.restart();
    m_sensor_start = m_pipeline ? m_pipeline->stamp() : 0.0;
}

void MapperWorker::setSpeed(double factor) {
    m_speed = factor < 0 ? 1.0 : factor;
    restartClock();
}

void MapperWorker::setPaused(bool paused) {
    m_paused = paused;
    if (paused) {
        m_timer.stop();
    } else if (m_pipeline && !m_pipeline->finished()) {
        restartClock();
        m_timer.start();
    }
}

void MapperWorker::setEdits(EditLayerPtr layer, quint64 revision) {
    if (!m_pipeline || !layer) return;
    try {
        m_pipeline->setEdits(*layer);
    } catch (const std::exception& e) {
        emit failed(QString::fromStdString(e.what()));
        return;
    }
    acknowledgeEdits(revision);
}

void MapperWorker::acknowledgeEdits(quint64 revision) {
    m_edits_revision = revision;
    emit editsAcknowledged(revision);
    if (m_pipeline->scansProcessed() > 0) emitSnapshot(m_pipeline->publish());  // H with them
}

void MapperWorker::applyEditChanges(EditChangesPtr changes, double resolution, quint64 revision) {
    if (!m_pipeline || !changes) return;
    try {
        m_pipeline->applyEditChanges(*changes, resolution);
    } catch (const std::exception& e) {
        emit failed(QString::fromStdString(e.what()));
        return;
    }
    acknowledgeEdits(revision);
}

void MapperWorker::resetPose(Pose2D pose, double stamp) {
    if (!m_pipeline) return;
    m_pipeline->resetPose(pose, stamp >= 0.0 ? std::optional<double>(stamp) : std::nullopt);
    if (m_pipeline->scansProcessed() > 0) emitSnapshot(m_pipeline->publish());
}

void MapperWorker::addManualClosure(quint64 token, double stamp, Pose2D picked, Pose2D world) {
    if (!m_pipeline) return;
    const int id = m_pipeline->addManualClosure(stamp, picked, world).value_or(0);
    if (id > 0) m_requested_closures[token] = id;
    emit closureAdded(token, id);
    if (id > 0) emitSnapshot(m_pipeline->publish());
}

void MapperWorker::setClosureEnabled(int id, bool enabled) {
    if (m_pipeline && m_pipeline->setClosureEnabled(id, enabled))
        emitSnapshot(m_pipeline->publish());
}

void MapperWorker::setRequestedClosureEnabled(quint64 token, bool enabled) {
    const auto it = m_requested_closures.find(token);
    if (it != m_requested_closures.end()) setClosureEnabled(it->second, enabled);
}

void MapperWorker::tick() {
    if (!m_pipeline) return;
    QElapsedTimer budget;
    budget.start();
    try {
        while (budget.elapsed() < kTickBudgetMs) {
            if (m_sensor_start < 0.0 && m_pipeline->scansProcessed() > 0) restartClock();
            const bool live = m_pipeline->source().isLive();  // the robot's clock, no speed
            if (!live && m_speed > 0.0 && m_sensor_start >= 0.0) {
                const double allowed =
                    m_sensor_start + static_cast<double>(m_clock.elapsed()) * 1e-3 * m_speed;
                if (m_pipeline->stamp() > allowed) break;  // ahead of real time: wait
            }
            std::optional<MapUpdate> u = m_pipeline->step();
            if (u) {
                emitSnapshot(std::move(*u));
                break;  // let queued edits in between publications
            }
            if (m_pipeline->waiting()) {
                m_timer.stop();  // wake() restarts it when the robot sends a reading
                return;
            }
            if (m_pipeline->finished()) {
                m_timer.stop();
                emitSnapshot(m_pipeline->publish());
                emit runFinished(m_pipeline->source().skippedLines());
                return;
            }
        }
    } catch (const std::exception& e) {
        m_timer.stop();
        emit failed(QString::fromStdString(e.what()));
    }
}

void MapperWorker::emitSnapshot(MapUpdate&& u) {
    // Live accuracy when the source knows the truth; skipped on huge maps to keep the cycle short.
    std::optional<MapAccuracy> accuracy;
    if (const auto* sim = dynamic_cast<const SimulatorSource*>(&m_pipeline->source());
        sim && u.navigation && u.navigation->info().cellCount() <= kMaxLiveAccuracyCells) {
        if (const std::optional<Pose2D> frame = mapFrameInWorld(*sim))
            accuracy = computeMapAccuracy(*u.navigation, sim->groundTruth(), *frame);
    }
    emit snapshotReady(m_snapshots.build(std::move(u), m_run_id, m_edits_revision, accuracy));
}

}  // namespace augmap
