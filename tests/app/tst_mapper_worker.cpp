// The worker thread round trip: edits sent through queued signals come back in the next H and
// stay there for at least 50 further mapper updates.
#include <QSignalSpy>
#include <QThread>
#include <QtTest>

#include <type_traits>

#include "mapper_worker.h"

using namespace augmap;

// Stands in for the UI side: typed signals only.
class Sender : public QObject {
    Q_OBJECT
signals:
    void start(augmap::SourceSpecPtr spec);
    void edits(augmap::EditLayerPtr layer, quint64 revision);
    void changes(augmap::EditChangesPtr changes, double resolution, quint64 revision);
    void speed(double factor);
    void paused(bool paused);
};

class TstMapperWorker : public QObject {
    Q_OBJECT
    QThread m_thread;
    MapperWorker* m_worker = nullptr;
    QPointer<MapperWorker> m_guard;
    Sender m_sender;
    QList<MapSnapshotPtr> m_snapshots;

private slots:
    void init() {
        qRegisterMetaType<MapSnapshotPtr>();
        qRegisterMetaType<EditLayerPtr>();
        qRegisterMetaType<EditChangesPtr>();
        qRegisterMetaType<SourceSpecPtr>();
        QCoreApplication::sendPostedEvents();  // snapshots still queued from the last test's worker
        m_snapshots.clear();
        m_worker = new MapperWorker;
        m_guard = m_worker;
        m_worker->moveToThread(&m_thread);
        connect(&m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
        connect(&m_sender, &Sender::start, m_worker, &MapperWorker::start);
        connect(&m_sender, &Sender::edits, m_worker, &MapperWorker::setEdits);
        connect(&m_sender, &Sender::changes, m_worker, &MapperWorker::applyEditChanges);
        connect(&m_sender, &Sender::speed, m_worker, &MapperWorker::setSpeed);
        connect(&m_sender, &Sender::paused, m_worker, &MapperWorker::setPaused);
        connect(m_worker, &MapperWorker::snapshotReady, this,
                [this](MapSnapshotPtr s) { m_snapshots.append(s); });
        m_thread.start();
    }
    void cleanup() {
        m_thread.quit();
        QVERIFY(m_thread.wait(10000));
        QVERIFY2(m_guard.isNull(), "finished -> deleteLater destroyed the worker");
        m_worker = nullptr;
    }

    void snapshotsCrossThreadsImmutable() {
        QVERIFY(m_worker->thread() == &m_thread);
        SourceSpec spec;
        spec.kind = SourceSpec::Kind::Scenario;
        spec.location = "lab";
        spec.mapper = SourceSpec::MapperKind::Odometry;
        spec.scenario_dirs = defaultScenarioDirs(".");
        emit m_sender.speed(0.0);
        emit m_sender.start(std::make_shared<const SourceSpec>(spec));
        static_assert(std::is_const_v<MapSnapshotPtr::element_type>);
        QTRY_VERIFY_WITH_TIMEOUT(m_snapshots.size() >= 2, 30000);
        const MapSnapshotPtr first = m_snapshots.first();
        QVERIFY(first->robot && first->merged);
        QVERIFY(first->merged->info().sameGeometry(first->robot->info()));
        // A copy of what the first snapshot holds now; the worker maps on and publishes more,
        // and must never write into a snapshot it already handed over (nor into its tiles,
        // which later snapshots share).
        const GridInfo info = first->robot->info();
        std::vector<std::int8_t> robot, merged;
        for (int y = 0; y < info.height; ++y)
            for (int x = 0; x < info.width; ++x) {
                robot.push_back(first->robot->at(x, y));
                merged.push_back(first->merged->at(x, y));
            }
        const std::size_t scans = first->scans_processed, poses = first->trajectory->size();
        const qsizetype seen = m_snapshots.size();
        QTRY_VERIFY_WITH_TIMEOUT(m_snapshots.size() >= seen + 3, 30000);
        QVERIFY(m_snapshots.last()->scans_processed > first->scans_processed);
        std::size_t i = 0, same = 0;
        for (int y = 0; y < info.height; ++y)
            for (int x = 0; x < info.width; ++x, ++i)
                same += first->robot->at(x, y) == robot[i] && first->merged->at(x, y) == merged[i];
        QCOMPARE(same, robot.size());
        QCOMPARE(first->scans_processed, scans);
        QCOMPARE(first->trajectory->size(), poses);
    }

    // An edit while the robot stands still: the next snapshot shares G whole and every tile of H
    // but the edited one with the snapshot before it, so it carries one tile, not the map.
    void snapshotsCarryOnlyWhatChanged() {
        SourceSpec spec;
        spec.location = "building";  // a map of many tiles
        spec.mapper = SourceSpec::MapperKind::Odometry;
        spec.scenario_dirs = defaultScenarioDirs(".");
        emit m_sender.speed(0.0);
        emit m_sender.start(std::make_shared<const SourceSpec>(spec));
        QTRY_VERIFY_WITH_TIMEOUT(m_snapshots.size() >= 20, 30000);
        emit m_sender.paused(true);
        QSignalSpy acked(m_worker, &MapperWorker::editsAcknowledged);
        // Whatever was queued before the pause has arrived once the pause is through; the
        // worker publishes again only for the edit.
        auto none = std::make_shared<const std::vector<EditChange>>();
        emit m_sender.changes(none, 0.05, 1);
        QTRY_COMPARE_WITH_TIMEOUT(acked.count(), 1, 10000);
        QTRY_VERIFY_WITH_TIMEOUT(m_snapshots.last()->edits_revision == 1, 10000);
        const MapSnapshotPtr before = m_snapshots.last();
        const TiledGrid& g = *before->robot;
        QVERIFY2(g.tilesX() * g.tilesY() >= 6, "the building's map spans several tiles");
        // A free cell seen by the robot, in the middle of some tile.
        std::optional<CellIndex> cell;
        for (int y = 0; y < g.height() && !cell; y += 13)
            for (int x = 0; x < g.width() && !cell; x += 13)
                if (const int v = g.at(x, y); v >= 0 && v < 20) cell = CellIndex{x, y};
        QVERIFY(cell);
        auto change = std::make_shared<const std::vector<EditChange>>(
            std::vector<EditChange>{{g.info().toWorldCell(*cell), 100}});
        emit m_sender.changes(change, g.info().resolution, 2);
        QTRY_VERIFY_WITH_TIMEOUT(m_snapshots.last()->edits_revision == 2, 10000);
        const MapSnapshotPtr after = m_snapshots.last();
        QCOMPARE(after->merged->at(*cell), std::int8_t(100));
        QVERIFY(before->merged->at(*cell) < kOccupiedThreshold);
        QVERIFY(after->robot == before->robot);  // G did not change: the same grid
        const DirtyTiles changed = after->merged->changedSince(before->merged.get());
        QCOMPARE(changed.count(), 1);
        const int tile = g.tileSize();
        QVERIFY(changed.isDirty(cell->x / tile, cell->y / tile));
        const std::size_t carried = after->merged->bytesNotIn(before->merged.get());
        QVERIFY(carried > 0 && carried <= std::size_t(tile) * tile);
        QVERIFY(carried * 6 <= g.info().cellCount());
        // A publication with nothing new shares everything.
        QCOMPARE(after->merged->bytesNotIn(after->merged.get()), std::size_t(0));
        QVERIFY(after->merged->changedSince(nullptr).all());
    }

    void editsRoundTripAndPersist() {
        SourceSpec spec;
        spec.location = "lab";
        spec.mapper = SourceSpec::MapperKind::Odometry;
        spec.scenario_dirs = defaultScenarioDirs(".");
        emit m_sender.speed(0.0);
        emit m_sender.start(std::make_shared<const SourceSpec>(spec));
        QTRY_VERIFY_WITH_TIMEOUT(!m_snapshots.isEmpty(), 30000);
        const MapSnapshotPtr s0 = m_snapshots.last();
        const OccupancyGrid g = s0->robot->toGrid();
        // A free cell to add to and an occupied cell to delete, both seen by the robot.
        std::optional<CellIndex> free_cell, occ_cell;
        for (std::size_t i = 0; i < g.data().size() && (!free_cell || !occ_cell); ++i) {
            const int v = g.data()[i];
            if (v >= 0 && v < 20 && !free_cell) free_cell = g.info().cellAt(i);
            if (v >= 80 && !occ_cell) occ_cell = g.info().cellAt(i);
        }
        QVERIFY(free_cell && occ_cell);
        const double fx = g.info().cellCenterX(free_cell->x),
                     fy = g.info().cellCenterY(free_cell->y);
        const double ox = g.info().cellCenterX(occ_cell->x), oy = g.info().cellCenterY(occ_cell->y);
        auto layer = std::make_shared<EditLayer>(g.info().resolution);
        layer->set(g.info().toWorldCell(*free_cell), 100);
        layer->set(g.info().toWorldCell(*occ_cell), -100);
        QSignalSpy acked(m_worker, &MapperWorker::editsAcknowledged);
        emit m_sender.edits(layer, 7);
        QTRY_COMPARE_WITH_TIMEOUT(acked.count(), 1, 10000);
        QCOMPARE(acked.first().first().toULongLong(), quint64(7));
        // The next H carries the edits.
        QTRY_VERIFY_WITH_TIMEOUT(m_snapshots.last()->edits_revision == 7, 10000);
        const qsizetype first_with_edits = [&] {
            for (qsizetype i = 0; i < m_snapshots.size(); ++i)
                if (m_snapshots[i]->edits_revision == 7) return i;
            return qsizetype(-1);
        }();
        QVERIFY(first_with_edits >= 0);
        const std::size_t updates_then = m_snapshots[first_with_edits]->map_updates;
        // ...and 50 further mapper updates keep them (edits in world coordinates).
        QTRY_VERIFY_WITH_TIMEOUT(m_snapshots.last()->map_updates >= updates_then + 50, 120000);
        int checked = 0;
        for (qsizetype i = first_with_edits; i < m_snapshots.size(); ++i) {
            const TiledGrid& h = *m_snapshots[i]->merged;
            QCOMPARE(h.valueAtWorld(fx, fy), std::int8_t(100));
            QCOMPARE(h.valueAtWorld(ox, oy), std::int8_t(-100));
            ++checked;
        }
        QVERIFY(checked >= 50);
        // Incremental changes: drop the deletion, the next H shows the robot's wall again.
        auto change = std::make_shared<const std::vector<EditChange>>(
            std::vector<EditChange>{{g.info().toWorldCell(*occ_cell), 0}});
        emit m_sender.changes(change, g.info().resolution, 8);
        QTRY_VERIFY_WITH_TIMEOUT(m_snapshots.last()->edits_revision == 8, 10000);
        QCOMPARE(m_snapshots.last()->merged->valueAtWorld(fx, fy), std::int8_t(100));
        QVERIFY(m_snapshots.last()->merged->valueAtWorld(ox, oy) != -100);
    }

    void badSourceReportsFailure() {
        QSignalSpy failed(m_worker, &MapperWorker::failed);
        SourceSpec spec;
        spec.kind = SourceSpec::Kind::CarmenLog;
        spec.location = "/nonexistent/robot.log";
        emit m_sender.start(std::make_shared<const SourceSpec>(spec));
        QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 5000);
        QVERIFY(failed.first().first().toString().contains("/nonexistent/robot.log"));
    }
};

QTEST_GUILESS_MAIN(TstMapperWorker)
#include "tst_mapper_worker.moc"
