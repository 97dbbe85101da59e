// SessionController persistence: crash journal and restore, session save / open / resume,
// exports, and bad files that leave the operator's work untouched.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <fstream>

#include "io/edit_journal.h"
#include "io/map_yaml.h"
#include "io/session.h"
#include "session_controller.h"
#include "session_files.h"
#include "snapshot_builder.h"

using namespace augmap;

class TstSessionController : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;

    // A controller mapping the lab fast with the odometry mapper, paused after some maps.
    static void startLab(SessionController& s) {
        s.run()->setMapperName(QStringLiteral("odometry"));
        s.run()->setSpeed(0);
        s.startScenario(QStringLiteral("lab"));
        QTRY_VERIFY_WITH_TIMEOUT(s.status()->mapUpdates() >= 10, 30000);
        s.run()->setPaused(true);
    }
    // n free and m occupied cells of the newest robot map, as world cells.
    static std::vector<EditChange> someEdits(const SessionController& s, int n, int m) {
        const OccupancyGrid g = s.latestSnapshot()->robot->toGrid();
        std::vector<EditChange> out;
        int free = 0, occ = 0;
        for (std::size_t i = 0; i < g.data().size(); i += 7) {
            const int v = g.data()[i];
            if (v >= 0 && v < 20 && free < n) {
                out.push_back({g.info().toWorldCell(g.info().cellAt(i)), 100});
                ++free;
            } else if (v >= 80 && occ < m) {
                out.push_back({g.info().toWorldCell(g.info().cellAt(i)), -100});
                ++occ;
            }
        }
        return out;
    }

    // A session file of the lab that ended at sensor time `stamp` (1e6: after the lab's end),
    // with `edits` added cells, written by hand (no simulator run needed).
    QString syntheticSession(const QString& name, double stamp, int edits) {
        Session s;
        GridInfo info;
        info.width = info.height = 32;
        s.robot_map = OccupancyGrid(info, 0);
        s.edits = EditLayer(info.resolution);
        for (int i = 0; i < edits; ++i) s.edits.set({i % 32, i / 32}, kEditOccupied);
        s.keepout = EditLayer(info.resolution);
        s.keepout.set({3, 4}, kEditOccupied);
        s.trajectory = {{stamp - 1.0, {0.5, 0.5, 0.0}}, {stamp, {0.8, 0.5, 0.0}}};
        SourceSpec spec;
        spec.kind = SourceSpec::Kind::Scenario;
        spec.location = "lab";
        spec.mapper = SourceSpec::MapperKind::Odometry;
        const QString file = m_dir.filePath(name);
        writeSessionFile(file.toStdString(), s, spec, stamp,
                         {{"speed", 0.0}, {"auto_sync", true}, {"view_mode", "difference"}});
        return file;
    }
    // A snapshot of a 40 x 30 map, all free but one wall column, without the simulator.
    static MapSnapshotPtr syntheticSnapshot(double stamp) {
        GridInfo info;
        info.width = 40;
        info.height = 30;
        OccupancyGrid g(info, 0);
        for (int y = 0; y < 30; ++y) g.set(20, y, 100);
        Session session;
        session.robot_map = g;
        session.edits = EditLayer(info.resolution);
        session.trajectory = {{stamp, {0.5, 0.5, 0.0}}};
        MapUpdate u = sessionUpdate(session, stamp);
        u.scans_processed = 10;
        u.map_updates = 2;
        SnapshotBuilder b;
        return b.build(std::move(u), 0, 0);
    }
    void clearState() { QDir(m_dir.filePath("state")).removeRecursively(); }

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        qputenv("AUGMAP_STATE_DIR", m_dir.filePath("state").toUtf8());
    }
    // A pose set on a map 3 s old reaches the mapper as that old: carried forward by the
    // odometry the robot drove since, not applied as where it is now.
    // Settings read with the engine's typed JSON reader: the legacy settings.keepout
    // ([x, y, value] cells, files written before keepout had its own field) is read, and a bad
    // settings field is an IoError naming the file and the field as a JSON pointer.
    void sessionSettingsAreReadFieldByField() {
        const std::string file = syntheticSession("legacy.augmap", 1e6, 1).toStdString();
        Session s = loadSession(file);
        s.keepout = EditLayer(s.edits.resolution());
        s.settings["keepout"] = nlohmann::json::parse("[[5, 6, 100], [7, 8, 100]]");
        saveSession(file, s);
        const SessionFile f = readSessionFile(file, SourceSpec{});
        QCOMPARE(f.session.keepout.size(), std::size_t(2));
        QCOMPARE(int(f.session.keepout.get({7, 8})), 100);
        const auto fieldOf = [&](const char* pointer, nlohmann::json value) -> std::string {
            Session bad = s;
            bad.settings[nlohmann::json::json_pointer(pointer)] = std::move(value);
            saveSession(file, bad);
            try {
                readSessionFile(file, SourceSpec{});
            } catch (const IoError& e) {
                if (e.file() != file) return "wrong file: " + e.file().string();
                return e.field();
            }
            return "(accepted)";
        };
        QCOMPARE(fieldOf("/keepout/1/0", "7"), std::string("/settings/keepout/1/0"));
        QCOMPARE(fieldOf("/keepout/0", nlohmann::json::array({1, 2})),
                 std::string("/settings/keepout/0"));
        QCOMPARE(fieldOf("/stamp", "late"), std::string("/settings/stamp"));
        QCOMPARE(fieldOf("/view", 3), std::string("/settings/view"));
        QCOMPARE(fieldOf("/source/kind", "tape"), std::string("/settings/source/kind"));
        QCOMPARE(fieldOf("/source/seed", -1), std::string("/settings/source/seed"));
        Session none = s;
        none.settings.erase("source");
        saveSession(file, none);
        QVERIFY_THROWS_EXCEPTION(IoError, readSessionFile(file, SourceSpec{}));
    }

    void poseCorrectionCarriesTheShownMapsTime() {
        SessionController s;
        startLab(s);
        const MapSnapshotPtr then = s.latestSnapshot();
        s.run()->setPaused(false);
        QTRY_VERIFY_WITH_TIMEOUT(s.latestSnapshot()->stamp >= then->stamp + 3.0, 30000);
        s.run()->setPaused(true);
        // Let a snapshot already on its way arrive first (the pause is queued behind it).
        for (MapSnapshotPtr seen; seen != s.latestSnapshot();) {
            seen = s.latestSnapshot();
            QTest::qWait(100);
        }
        const MapSnapshotPtr now = s.latestSnapshot();
        const Pose2D moved = then->pose.between(now->pose);
        QVERIFY(std::hypot(moved.x, moved.y) > 0.5);
        const Pose2D corrected = then->pose.compose({0.3, 0.2, -0.1});
        s.correctPose(corrected.x, corrected.y, corrected.theta, then->stamp);
        QTRY_VERIFY_WITH_TIMEOUT(s.latestSnapshot() != now, 5000);
        const Pose2D expected = corrected.compose(moved);
        const Pose2D got = s.latestSnapshot()->pose;
        QVERIFY2(
            std::hypot(got.x - expected.x, got.y - expected.y) < 1e-6,
            qPrintable(
                QString("%1 %2 vs %3 %4").arg(got.x).arg(got.y).arg(expected.x).arg(expected.y)));
    }
    // A CARMEN log counts Unix seconds; the status bar's run time counts from its first line.
    void runTimeCountsFromTheFirstReading() {
        const QString log = m_dir.filePath("unix-clock.log");
        {
            std::ofstream out(log.toStdString());
            for (int i = 0; i < 60; ++i) {
                out << "FLASER 181";
                for (int k = 0; k < 181; ++k) out << " 3.0";
                const double x = 0.05 * i, t = 1134863807.0 + 0.2 * i;
                out << ' ' << x << " 0 0 " << x << " 0 0 " << std::fixed << t << " host " << t
                    << '\n';
                out.unsetf(std::ios::fixed);
            }
        }
        SessionController s;
        s.run()->setMapperName(QStringLiteral("odometry"));
        s.run()->setSpeed(0);
        s.openLog(log);
        QTRY_VERIFY_WITH_TIMEOUT(s.run()->finished(), 30000);
        QVERIFY(s.status()->sensorTime() > 1.1e9);
        QVERIFY2(std::abs(s.status()->runTime() - 0.2 * 59) < 1e-6,
                 qPrintable(QString::number(s.status()->runTime())));
    }
    void scenarioMenuShowsDescriptions() {
        SessionController s;
        QVERIFY(s.scenarios().contains(QStringLiteral("lab-slip")));
        const QString d = s.scenarioDescription(QStringLiteral("lab-slip"));
        QVERIFY2(d.contains(QStringLiteral("56 deg")) && d.contains(QStringLiteral("no IMU")),
                 qPrintable(d));
        QVERIFY(s.scenarioDescription(QStringLiteral("no-such-scenario")).isEmpty());
    }

    // Defect 1: a session that ended after the lab's end resumes nothing; a scenario started
    // after it must map from the start, not inherit the session's resume state.
    void anOpenedSessionDoesNotLeakIntoLaterRuns() {
        clearState();
        const QString file = syntheticSession("late.augmap", 1e6, 3);
        SessionController s;
        s.run()->setMapperName(QStringLiteral("odometry"));
        QVERIFY2(s.openSession(file), qPrintable(s.lastError()));
        QVERIFY(s.spec().resume);
        QCOMPARE(s.sessionFile(), file);
        s.startScenario(QStringLiteral("lab"));
        QVERIFY(!s.spec().resume);
        QVERIFY(s.sessionFile().isEmpty());  // Ctrl+S must not write the lab into late.augmap
        QCOMPARE(s.editLayer()->count(), 0);
        QCOMPARE(s.keepoutLayer()->count(), 0);
        QTRY_VERIFY_WITH_TIMEOUT(s.status()->scansProcessed() > 20, 30000);
        QVERIFY(!s.run()->finished());
        QVERIFY(s.status()->runTime() < 1000.0);
        const auto traj = s.latestSnapshot()->trajectory;
        QVERIFY(traj->front().stamp < 1000.0);  // not the session's old trajectory
        s.run()->setPaused(true);
    }

    // Defect 2: session opened (its edits sent, so journaled), then another source run, then a
    // clean end: the next start has nothing to restore, and never the session's edits for
    // the other source.
    void aCleanEndLeavesNothingToRestore() {
        clearState();
        const QString file = syntheticSession("clean.augmap", 1e6, 40);
        {
            SessionController s;
            QVERIFY2(s.openSession(file), qPrintable(s.lastError()));
            QVERIFY(!s.unsavedEdits());
            s.run()->setSpeed(0);
            s.startScenario(QStringLiteral("lab"));
            s.run()->setPaused(true);
        }
        SessionController next;
        QCOMPARE(next.journal()->recoverableEdits(), 0);
        QVERIFY(!QFile::exists(m_dir.filePath("state/edits.journal")));
    }

    // Defect 2: the journal names the source its edits belong to; without that name it is
    // never offered (it would put the edits onto whatever runs next).
    void theJournalNamesItsSource() {
        clearState();
        const QString file = syntheticSession("named.augmap", 1e6, 5);
        {
            SessionController s;
            QVERIFY(s.openSession(file));
            s.editLayer()->applyChanges({{{30, 30}, kEditOccupied}});
            s.sendMap();  // journaled, not saved: a crash now must offer the session back
            QVERIFY(s.unsavedEdits());
        }
        {
            SessionController s;
            QCOMPARE(s.journal()->recoverableEdits(), 1);  // the one edit made since opening
            QCOMPARE(s.journal()->recoverableSource(), file);
            QVERIFY2(s.restoreJournal(), qPrintable(s.lastError()));
            QCOMPARE(s.sessionFile(), file);
            QCOMPARE(s.editLayer()->count(), 6);
            QCOMPARE(s.keepoutLayer()->count(), 1);
            s.run()->setPaused(true);
        }
        // A journal whose source description is gone is kept aside, not offered.
        QFile::remove(m_dir.filePath("state/edits.journal.source.json"));
        SessionController t;
        QCOMPARE(t.journal()->recoverableEdits(), 0);
        QVERIFY(QFile::exists(m_dir.filePath("state/edits.journal.1")));
    }

    // Defect 2: unsent edits count as unsaved (the quit prompt asks), and discarding them ends
    // the run cleanly.
    void unsentEditsAreUnsavedAndDiscardEndsCleanly() {
        clearState();
        {
            SessionController s;
            s.presentSnapshot(syntheticSnapshot(5.0));
            QVERIFY(!s.unsavedEdits());
            s.editLayer()->applyChanges({{{1, 1}, kEditOccupied}});
            QVERIFY(s.unsavedEdits());  // never sent, never saved
            s.sendMap();
            QVERIFY(s.unsavedEdits());
            s.discardEdits();
            QVERIFY(!s.unsavedEdits());
        }
        SessionController next;
        QCOMPARE(next.journal()->recoverableEdits(), 0);
    }

    // Defect 3: a file that is not a CARMEN log gets an error naming it and what was expected.
    void aFileThatIsNotACarmenLogIsReported() {
        const QString log = m_dir.filePath("dpkg.log");
        {
            std::ofstream out(log.toStdString());
            for (int i = 0; i < 300; ++i)
                out << "2024-01-0" << (i % 9 + 1) << " 10:00:0" << i % 10
                    << " status installed libfoo:amd64 1.2-" << i << "\n";
        }
        SessionController s;
        s.run()->setSpeed(0);
        s.openLog(log);
        QTRY_VERIFY_WITH_TIMEOUT(!s.lastError().isEmpty(), 10000);
        QVERIFY2(s.lastError().contains(QStringLiteral("dpkg.log")), qPrintable(s.lastError()));
        QVERIFY2(s.lastError().contains(QStringLiteral("no laser lines")),
                 qPrintable(s.lastError()));
        QVERIFY(!s.run()->running());
    }

    // Defect 11: speed, auto-sync and view mode survive a restart (QSettings) and travel in
    // the session file.
    void settingsPersistAndTravelInTheSession() {
        clearState();
        {
            SessionController s;
            s.run()->setSpeed(4);
            s.setAutoSync(true);
            s.setViewMode(SessionController::ViewMode::SideBySide);
        }
        {
            SessionController s;
            QCOMPARE(s.run()->speed(), 4.0);
            QVERIFY(s.autoSync());
            QCOMPARE(s.viewMode(), SessionController::ViewMode::SideBySide);
            s.setAutoSync(false);
            s.setViewMode(SessionController::ViewMode::Merged);
            // The session file brings its own (speed 0, auto-sync, difference).
            QVERIFY(s.openSession(syntheticSession("settings.augmap", 1e6, 1)));
            QCOMPARE(s.run()->speed(), 0.0);
            QVERIFY(s.autoSync());
            QCOMPARE(s.viewMode(), SessionController::ViewMode::Difference);
            // Saving writes them back.
            s.setViewMode(SessionController::ViewMode::Robot);
            const QString again = m_dir.filePath("settings2.augmap");
            QVERIFY2(s.saveSession(again), qPrintable(s.lastError()));
            const SessionFile f = readSessionFile(again.toStdString(), SourceSpec{});
            QCOMPARE(QString::fromStdString(f.view_settings.at("view_mode").get<std::string>()),
                     QStringLiteral("robot"));
            // Keepout is a field of its own in the file.
            QCOMPARE(f.session.keepout.size(), std::size_t(1));
            s.run()->setPaused(true);
        }
        clearState();  // the other tests start from the defaults
    }

    void acknowledgedEditsSurviveACrash() {
        EditLayer expected(0.05);
        {
            SessionController a;
            QCOMPARE(a.journal()->recoverableEdits(), 0);
            startLab(a);
            const auto edits = someEdits(a, 6, 4);
            QCOMPARE(edits.size(), std::size_t(10));
            a.editLayer()->applyChanges(edits);
            a.sendMap();
            QTRY_COMPARE_WITH_TIMEOUT(a.acknowledgedRevision(), a.editLayer()->revision(), 5000);
            QVERIFY2(a.lastError().isEmpty(), qPrintable(a.lastError()));
            QVERIFY(a.unsavedEdits());
            // Acknowledged means durable: the journal on disk already holds every change.
            const JournalReplay r =
                EditJournal::replay(m_dir.filePath("state/edits.journal").toStdString());
            EditLayer onDisk(r.resolution);
            r.applyTo(onDisk);
            QVERIFY(onDisk == a.editLayer()->layer());
            expected = a.editLayer()->layer();
            // Destroyed with unsaved edits: to the journal this is the same as a crash.
        }
        SessionController b;
        QCOMPARE(b.journal()->recoverableEdits(), 10);
        QCOMPARE(b.journal()->recoverableSource(), QStringLiteral("lab"));
        QVERIFY(b.restoreJournal());
        QCOMPARE(b.journal()->recoverableEdits(), 0);
        QVERIFY(b.editLayer()->layer() == expected);
        QTRY_VERIFY_WITH_TIMEOUT(b.status()->hasLatest(), 30000);
        QTRY_COMPARE_WITH_TIMEOUT(b.acknowledgedRevision(), b.editLayer()->revision(), 5000);
        b.run()->setPaused(true);
        // The edits are in the merged map again (by Table I: a deletion on a cell the new run
        // has not seen yet stays unknown until it does).
        QTRY_VERIFY_WITH_TIMEOUT(b.status()->latestEditsRevision() == b.editLayer()->revision(),
                                 5000);
        const auto h = b.latestSnapshot()->merged;
        const auto g = b.latestSnapshot()->robot;
        int added = 0;
        for (const auto& [w, v] : expected.cells()) {
            const CellIndex c = h->info().fromWorldCell(w);
            if (!h->info().contains(c)) continue;
            QCOMPARE(h->at(c), mergeCell(g->at(c), v).h);
            added += v == 100;
        }
        QCOMPARE(added, 6);
    }

    void aNewRunKeepsUnsavedEditsAside() {
        SessionController s;
        if (s.journal()->recoverableEdits() > 0) s.journal()->discardRecovered();
        QFile::remove(m_dir.filePath("state/edits.journal.1"));
        startLab(s);
        s.editLayer()->applyChanges(someEdits(s, 3, 0));
        s.sendMap();
        const EditLayer sent = s.editLayer()->layer();
        s.startScenario(QStringLiteral("lab"));  // the operator starts over without saving
        QCOMPARE(s.editLayer()->count(), 0);     // a new run starts clean
        const JournalReplay aside =
            EditJournal::replay(m_dir.filePath("state/edits.journal.1").toStdString());
        EditLayer kept(aside.resolution);
        aside.applyTo(kept);
        QVERIFY(kept == sent);
        s.run()->setPaused(true);
    }

    void saveOpenAndResume() {
        const QString file = m_dir.filePath("lab.augmap");
        EditLayer saved(0.05);
        double stamp = 0;
        {
            SessionController a;
            if (a.journal()->recoverableEdits() > 0) a.journal()->discardRecovered();
            startLab(a);
            a.editLayer()->applyChanges(someEdits(a, 3, 2));
            a.sendMap();
            a.keepoutLayer()->applyChanges({{{10, 10}, 100}, {{11, 10}, 100}});
            QVERIFY2(a.saveSession(file), qPrintable(a.lastError()));
            QVERIFY(!a.unsavedEdits());
            saved = a.editLayer()->layer();
            stamp = a.latestSnapshot()->stamp;
        }
        SessionController b;
        QCOMPARE(b.journal()->recoverableEdits(), 0);  // saved, clean exit: nothing to recover
        b.run()->setMapperName(QStringLiteral("odometry"));
        b.run()->setSpeed(0);
        QVERIFY2(b.openSession(file), qPrintable(b.lastError()));
        QVERIFY(b.editLayer()->layer() == saved);
        QCOMPARE(b.keepoutLayer()->count(), 2);
        QVERIFY(b.viewSnapshot());  // the saved map shows at once
        QCOMPARE(b.viewSnapshot()->stamp, stamp);
        // Mapping resumes after the saved sensor time.
        QTRY_VERIFY_WITH_TIMEOUT(b.latestSnapshot() && b.latestSnapshot()->scans_processed > 0,
                                 30000);
        QVERIFY(b.latestSnapshot()->stamp >= stamp);
        QVERIFY(b.latestSnapshot()->trajectory->size() > 10);
        b.run()->setPaused(true);
    }

    void badSessionFilesChangeNothing() {
        SessionController s;
        if (s.journal()->recoverableEdits() > 0) s.journal()->discardRecovered();
        startLab(s);
        s.editLayer()->applyChanges(someEdits(s, 2, 1));
        const EditLayer before = s.editLayer()->layer();
        const MapSnapshotPtr view = s.viewSnapshot();
        const QString bad = m_dir.filePath("bad.augmap");
        for (const QByteArray& content :
             {QByteArray("{\"format\": \"augmap-session\", \"vers"), QByteArray("not json"),
              QByteArray("{\"format\":\"something-else\",\"version\":1}")}) {
            QFile f(bad);
            QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
            f.write(content);
            f.close();
            QVERIFY(!s.openSession(bad));
            QVERIFY2(s.lastError().contains(QStringLiteral("bad.augmap")),
                     qPrintable(s.lastError()));
            QVERIFY(s.editLayer()->layer() == before);
            QCOMPARE(s.viewSnapshot(), view);
        }
        QVERIFY(!s.openSession(m_dir.filePath("missing.augmap")));
        QVERIFY(s.lastError().contains(QStringLiteral("missing.augmap")));
        QVERIFY(s.editLayer()->layer() == before);
    }

    void exports() {
        SessionController s;
        if (s.journal()->recoverableEdits() > 0) s.journal()->discardRecovered();
        startLab(s);
        const auto edits = someEdits(s, 4, 3);
        s.editLayer()->applyChanges(edits);
        s.keepoutLayer()->applyChanges({{edits.front().cell, 100}});
        QVERIFY(s.exporter()->exportMergedMap(m_dir.filePath("merged.yaml")));
        QVERIFY(s.exporter()->exportRobotMap(m_dir.filePath("robot.yaml")));
        QVERIFY(s.exporter()->exportEditLayer(m_dir.filePath("edits.yaml")));
        QVERIFY(s.exporter()->exportKeepoutMask(m_dir.filePath("keepout.yaml")));
        QVERIFY(s.exporter()->exportMapPicture(m_dir.filePath("map.png")));
        const LoadedMap merged = loadMap(m_dir.filePath("merged.yaml").toStdString());
        const LoadedMap robot = loadMap(m_dir.filePath("robot.yaml").toStdString());
        const LoadedMap layer = loadMap(m_dir.filePath("edits.yaml").toStdString());
        const LoadedMap keepout = loadMap(m_dir.filePath("keepout.yaml").toStdString());
        const GridInfo& info = merged.grid.info();
        QVERIFY(info.sameGeometry(keepout.grid.info()) && info.sameGeometry(layer.grid.info()));
        for (const EditChange& e : edits) {
            const CellIndex c = info.fromWorldCell(e.cell);
            QCOMPARE(int(merged.grid.at(c)), e.value == 100 ? 100 : 0);
            QCOMPARE(int(layer.grid.at(c)), e.value == 100 ? 100 : 0);
            QVERIFY(robot.grid.at(c) == (e.value == 100 ? 0 : 100));  // the robot's own view
        }
        int keep = 0;
        for (auto v : keepout.grid.data()) keep += v == 100;
        QCOMPARE(keep, 1);
        // A folder that cannot exist: an error naming it, nothing written.
        QFile blocker(m_dir.filePath("blocker"));
        QVERIFY(blocker.open(QIODevice::WriteOnly));
        blocker.close();
        QVERIFY(!s.exporter()->exportMergedMap(m_dir.filePath("blocker/out.yaml")));
        QVERIFY(s.lastError().contains(QStringLiteral("blocker")));
    }
};

QTEST_GUILESS_MAIN(TstSessionController)
#include "tst_session_controller.moc"
