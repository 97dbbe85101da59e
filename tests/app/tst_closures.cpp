// The operator's loop closures through the app's path (SessionController -> RunControl -> the
// worker thread -> the graph mapper) on a simulated ring corridor: a closure request reaches the
// worker and changes the graph, Ctrl+Z (the edit layer's undo history) takes it out and puts the
// poses back, redo restores it; a removed automatic closure comes back with undo and goes again
// with redo. Also: the mapper kind of the next run persists in the settings and session files.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "ring_scenario.h"
#include "session_controller.h"
#include "session_files.h"

using namespace augmap;

namespace {

// The largest distance between the poses of two trajectories of the same scans.
double maxShift(const std::vector<TimedPose>& a, const std::vector<TimedPose>& b) {
    double m = 0.0;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
        m = std::max(m, std::hypot(a[i].pose.x - b[i].pose.x, a[i].pose.y - b[i].pose.y));
    return m;
}

}  // namespace

class TstClosures : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString m_ring;

    // Maps the whole ring with the graph mapper (`loops`: automatic loop search on), as fast as
    // it goes; returns when the run has ended and its last map arrived.
    void mapRing(SessionController& s, bool loops) {
        s.run()->setMapperName(QStringLiteral("graph"));
        s.run()->setSpeed(0);
        SourceSpec spec;
        spec.kind = SourceSpec::Kind::Scenario;
        spec.location = m_ring.toStdString();
        // tst_graph_mapper's chained(): scan matching carries the chain, loops searched 5 m round.
        spec.mapper_params = {{"local_min_score", 1.0},
                              {"local_retry_score", 0.0},
                              {"loop_radius", 5.0},
                              {"loop_window_rate", 0.05}};
        if (!loops) spec.mapper_params["loop_min_score"] = 1.0;  // nothing can score this
        s.start(spec);
        QTRY_VERIFY_WITH_TIMEOUT(s.run()->finished(), 240000);
        QTRY_VERIFY_WITH_TIMEOUT(s.latestSnapshot() && s.latestSnapshot()->trajectory->size() > 300,
                                 10000);
        settle(s);
    }
    // Waits until no snapshot arrives for 300 ms.
    static void settle(SessionController& s) {
        for (MapSnapshotPtr seen; seen != s.latestSnapshot();) {
            seen = s.latestSnapshot();
            QTest::qWait(300);
        }
    }
    static const LoopClosure* closureWithId(const MapSnapshot& snap, int id) {
        for (const LoopClosure& c : snap.closures)
            if (c.id == id) return &c;
        return nullptr;
    }

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        qputenv("AUGMAP_STATE_DIR", m_dir.filePath("state").toUtf8());
        m_ring = m_dir.filePath("ring.json");
        std::ofstream(m_ring.toStdString()) << augmap::test::ringScenarioJson().dump(2);
    }

    // The operator drags the end of the path (7 m into the first corridor again, where odometry
    // drift put it off) onto the first lap: a closure request through the worker; the graph has
    // one manual closure and its nodes moved. Undo (the app's history, as Ctrl+Z) removes it and
    // the poses come back; redo restores it.
    void manualClosureThroughTheWorkerAndItsUndo() {
        SessionController s;
        mapRing(s, /*loops=*/false);
        const MapSnapshotPtr before = s.latestSnapshot();
        QVERIFY(before->closures.empty());
        QCOMPARE(s.status()->closures(), 0);
        QVERIFY(s.run()->runTakesClosures());  // the Closure tool and the health field show
        const std::vector<TimedPose>& path = *before->trajectory;
        const TimedPose end = path.back();
        // The first-lap pose nearest to where the end should be: the drive started at (1, 1)
        // heading +x, so the end of the overlap lies about 7 m from the first pose.
        const Pose2D start = path.front().pose;
        const Pose2D target{start.x + 7.0 * std::cos(start.theta),
                            start.y + 7.0 * std::sin(start.theta), end.pose.theta};
        QVERIFY(std::hypot(end.pose.x - target.x, end.pose.y - target.y) > 0.3);  // drifted off
        QSignalSpy answered(&s, &SessionController::closureAnswered);
        QVERIFY(s.addClosure(end.stamp, end.pose.x, end.pose.y, end.pose.theta, target.x, target.y,
                             target.theta));
        QVERIFY(s.editLayer()->canUndo());
        QTRY_COMPARE_WITH_TIMEOUT(answered.count(), 1, 20000);
        const int id = answered.at(0).at(0).toInt();
        QVERIFY(id > 0);
        QTRY_VERIFY_WITH_TIMEOUT(s.latestSnapshot()->closures.size() == 1, 20000);
        settle(s);
        const MapSnapshotPtr closed = s.latestSnapshot();
        const LoopClosure& c = closed->closures.front();
        QCOMPARE(c.id, id);
        QVERIFY(c.kind == ClosureKind::Manual);
        QVERIFY(c.enabled);
        QCOMPARE(s.status()->closures(), 1);
        QCOMPARE(s.status()->manualClosures(), 1);
        const double moved = maxShift(closed->trajectory ? *closed->trajectory : path, path);
        const Pose2D now_end = closed->trajectory->back().pose;
        qInfo("closure %d: path moved up to %.3f m; end %.3f m from the target (was %.3f m)", id,
              moved, std::hypot(now_end.x - target.x, now_end.y - target.y),
              std::hypot(end.pose.x - target.x, end.pose.y - target.y));
        QVERIFY(moved > 0.2);
        QVERIFY(std::hypot(now_end.x - target.x, now_end.y - target.y) <
                std::hypot(end.pose.x - target.x, end.pose.y - target.y));

        // Undo: the closure is removed (kept, disabled) and the path is back where it was.
        s.editLayer()->undo();
        QTRY_VERIFY_WITH_TIMEOUT(!s.latestSnapshot()->closures.front().enabled, 20000);
        settle(s);
        QVERIFY(s.editLayer()->canRedo());
        QCOMPARE(s.status()->closures(), 0);
        const double back = maxShift(*s.latestSnapshot()->trajectory, path);
        qInfo("after undo the path is within %.4f m of where it was", back);
        QVERIFY(back < 0.02);

        // Redo: in force again, the path as it was with it.
        s.editLayer()->redo();
        QTRY_VERIFY_WITH_TIMEOUT(s.latestSnapshot()->closures.front().enabled, 20000);
        settle(s);
        QCOMPARE(s.status()->manualClosures(), 1);
        QVERIFY(maxShift(*s.latestSnapshot()->trajectory, *closed->trajectory) < 0.02);
    }

    // Removing a wrong automatic closure (a click on its line): the map unfolds; undo brings the
    // closure back (and the poses), redo removes it again.
    void removedAutomaticClosureUndoAndRedo() {
        SessionController s;
        mapRing(s, /*loops=*/true);
        const MapSnapshotPtr closed = s.latestSnapshot();
        QVERIFY2(!closed->closures.empty(), "the ring's loop closes automatically");
        const LoopClosure automatic = closed->closures.front();
        QVERIFY(automatic.kind == ClosureKind::Automatic);
        QVERIFY(automatic.enabled);
        const int before = s.status()->closures();
        // Remove every automatic closure (one undo step each), so the loop is open.
        int removed = 0;
        for (const LoopClosure& c : closed->closures)
            if (c.enabled && c.kind == ClosureKind::Automatic) {
                QVERIFY(s.removeClosure(c.id));
                ++removed;
            }
        QTRY_COMPARE_WITH_TIMEOUT(s.status()->closures(), before - removed, 20000);
        settle(s);
        const MapSnapshotPtr open = s.latestSnapshot();
        const double unfolded = maxShift(*open->trajectory, *closed->trajectory);
        qInfo("%d automatic closures removed: the path moved up to %.3f m", removed, unfolded);
        QVERIFY(unfolded > 0.1);
        QVERIFY(!closureWithId(*open, automatic.id)->enabled);
        // Undo every removal: the closures are back, and so are the poses.
        for (int i = 0; i < removed; ++i) s.editLayer()->undo();
        QTRY_COMPARE_WITH_TIMEOUT(s.status()->closures(), before, 20000);
        settle(s);
        QVERIFY(closureWithId(*s.latestSnapshot(), automatic.id)->enabled);
        const double refolded = maxShift(*s.latestSnapshot()->trajectory, *closed->trajectory);
        qInfo("closures restored: the path within %.3f m of where it was with them", refolded);
        QVERIFY(refolded < 0.1 * unfolded);
        // Redo the first removal: that closure is out again.
        s.editLayer()->redo();
        QTRY_VERIFY_WITH_TIMEOUT(!closureWithId(*s.latestSnapshot(), automatic.id)->enabled, 20000);
        QCOMPARE(s.status()->closures(), before - 1);

        // The pose tool with the graph mapper: a prior on the current node (the engine's
        // GraphMapper::resetPose), through the same request as for the RBPF.
        settle(s);
        const Pose2D p = s.latestSnapshot()->pose;
        const std::size_t n = s.latestSnapshot()->trajectory->size();
        s.correctPose(p.x + 0.3, p.y - 0.2, p.theta + 0.05);
        QTRY_VERIFY_WITH_TIMEOUT(std::hypot(s.latestSnapshot()->pose.x - p.x - 0.3,
                                            s.latestSnapshot()->pose.y - p.y + 0.2) < 0.05,
                                 20000);
        QCOMPARE(s.latestSnapshot()->trajectory->size(), n);  // no re-seeding: the path is kept
    }

    // Without the graph mapper there is no closure to add: refused, said, no undo step.
    void closuresNeedTheGraphMapper() {
        SessionController s;
        s.run()->setMapperName(QStringLiteral("odometry"));
        s.run()->setSpeed(0);
        s.startScenario(QStringLiteral("lab"));
        QTRY_VERIFY_WITH_TIMEOUT(s.status()->mapUpdates() >= 2, 30000);
        QVERIFY(!s.run()->runTakesClosures());  // no Closure tool on the toolbar
        QSignalSpy errors(&s, &SessionController::errorOccurred);
        QVERIFY(!s.addClosure(1.0, 0, 0, 0, 1, 0, 0));
        QVERIFY(!s.removeClosure(1));
        QCOMPARE(errors.count(), 2);
        QVERIFY(s.lastError().contains("graph mapper"));
        QVERIFY(!s.editLayer()->canUndo());
    }

    // The mapper kind of the next run: kept in the settings for the next start, written into a
    // saved session, and an opened session maps on with the mapper it was made with.
    void mapperKindPersists() {
        {
            SessionController s;
            QCOMPARE(s.run()->mapperNames(),
                     QStringList({QStringLiteral("rbpf"), QStringLiteral("odometry"),
                                  QStringLiteral("graph")}));
            QCOMPARE(s.run()->mapperLabel(QStringLiteral("graph")), QStringLiteral("pose graph"));
            s.run()->setMapperName(QStringLiteral("graph"));
        }
        {
            SessionController s;  // the next start of the app
            QCOMPARE(s.run()->mapperName(), QStringLiteral("graph"));
            s.run()->setMapperName(QStringLiteral("odometry"));
            s.run()->setSpeed(0);
            s.startScenario(QStringLiteral("lab"));
            QTRY_VERIFY_WITH_TIMEOUT(s.status()->mapUpdates() >= 2, 30000);
            s.run()->setPaused(true);
            QCOMPARE(s.run()->runMapperName(), QStringLiteral("odometry"));
            const QString file = m_dir.filePath("odometry.augmap");
            s.run()->setMapperName(QStringLiteral("rbpf"));  // for the next run
            QVERIFY(s.saveSession(file));
            std::ifstream in(file.toStdString());
            const nlohmann::json j = nlohmann::json::parse(in);
            QCOMPARE(j.at("settings").at("source").at("mapper").get<std::string>(),
                     std::string("odometry"));
            QCOMPARE(j.at("settings").at("view").at("mapper").get<std::string>(),
                     std::string("rbpf"));
            s.run()->setMapperName(QStringLiteral("graph"));
            QVERIFY(s.openSession(file));
            QVERIFY(s.spec().mapper == SourceSpec::MapperKind::Odometry);  // maps on with its own
            QCOMPARE(s.run()->runMapperName(), QStringLiteral("odometry"));
            QCOMPARE(s.run()->mapperName(), QStringLiteral("rbpf"));  // the file's next-run choice
        }
    }
};

QTEST_MAIN(TstClosures)
#include "tst_closures.moc"
