// Headless runs with edit scripts, through augmap-cli as a user runs them: each lab scenario's
// shipped script reaches the target F1 with its edits in force 100 map updates later (and
// lab-slip needs it: without edits its map has the slip's ghost), and edits made early in the
// building survive the map's growth to the whole floor.
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

#include "test_data.h"

namespace {

struct Run {
    int code = -1;
    QString err;
    nlohmann::json metrics;
};

Run runCli(const QStringList& args, const QString& out) {
    QProcess p;
    p.start(QStringLiteral(AUGMAP_CLI), args + QStringList{"--out", out, "--quiet"});
    Run r;
    if (!p.waitForFinished(300000)) return r;
    r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.err = QString::fromLocal8Bit(p.readAllStandardError());
    QFile f(out + "/metrics.json");
    if (r.code == 0 && f.open(QIODevice::ReadOnly))
        r.metrics = nlohmann::json::parse(f.readAll().toStdString());
    return r;
}

}  // namespace

class TstEditRuns : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;

private slots:
    void scriptReachesTarget_data() {
        QTest::addColumn<QString>("scenario");
        for (const char* s : {"lab", "lab-low-high", "lab-clutter", "lab-slip", "lab-glass-skew"})
            QTest::newRow(s) << QString(s);
    }
    void scriptReachesTarget() {
        QFETCH(QString, scenario);
        const QString script = QString::fromStdString(augmap::test::sourcePath(
            "resources/scenarios/edits/" + scenario.toStdString() + ".json"));
        const QString out = m_dir.filePath(scenario);
        const Run r = runCli({"run", "--scenario", scenario, "--edits", script}, out);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const nlohmann::json& m = r.metrics;
        const double before = m["accuracy"]["before_edits"]["f1"].get<double>();
        const double after = m["accuracy"]["after_edits"]["f1"].get<double>();
        const double end = m["accuracy"]["end"]["f1"].get<double>();
        qInfo("%s: F1 before %.4f after %.4f end %.4f, %d actions for %d tile clicks",
              qPrintable(scenario), before, after, end, m["actions"].get<int>(),
              m["tile_clicks_equivalent"].get<int>());
        QVERIFY2(after >= 0.98, qPrintable(QString::number(after)));
        QVERIFY(before < after);
        QVERIFY(end >= 0.95);
        QCOMPARE(m["actions"].get<std::size_t>(), m["actions_in_script"].get<std::size_t>());
        QVERIFY(m["edits_in_force_at_end"].get<bool>());
        // Mapping time leaves out the scoring and the script's own work on its actions.
        QVERIFY(m["edit_actions_seconds"].get<double>() > 0.0);
        QVERIFY(m["mapping_cpu_seconds"].get<double>() < m["cpu_seconds"].get<double>());
        QVERIFY(m["mapping_wall_seconds"].get<double>() < m["wall_seconds"].get<double>());
        QVERIFY(m["edits_checked_after_updates"].get<int>() >= 100);
        // Region tools: at most a tenth of the single-tile clicks the same fix takes.
        QVERIFY(m["actions"].get<int>() * 10 <= m["tile_clicks_equivalent"].get<int>());
        for (const char* f : {"robot.png", "edited.png", "map.yaml", "metrics.json"})
            QVERIFY2(QFile::exists(out + "/" + f), f);
    }
    void slipLeavesGhostWithoutEdits() {
        // lab-slip's robot has no IMU and is spun 56 deg while its encoders read nothing: the
        // default mapper's map alone holds a rotated copy of the room (the lab maps at ~0.80).
        const QString out = m_dir.filePath("lab-slip-robot");
        const Run r = runCli({"run", "--scenario", "lab-slip"}, out);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const double f1 = r.metrics["accuracy"]["end"]["f1"].get<double>();
        qInfo("lab-slip robot only: F1 %.4f", f1);
        QVERIFY2(f1 < 0.5, qPrintable(QString::number(f1)));
    }
    void badScriptIsRejected() {
        const QString script = m_dir.filePath("bad-edits.json");
        QFile f(script);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"actions": [{"t": 1, "tool": "line", "from": [0, 0]}]})");
        f.close();
        const QString out = m_dir.filePath("bad");
        const Run r = runCli({"run", "--scenario", "lab", "--edits", script}, out);
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(script + ": /actions/0/to: is missing"), qPrintable(r.err));
        QVERIFY(!QFile::exists(out + "/metrics.json"));
    }
    void editsSurviveGrowth() {
        // Edits at 2 s, one of them beyond the map then; the odometry mapper keeps the run
        // short (about 4 minutes of sensor time) and moves the grid's origin as it grows.
        const QString script = m_dir.filePath("building-edits.json");
        QFile f(script);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"actions": [
            {"t": 2.0, "tool": "rect", "min": [1.75, 4.6], "max": [3.25, 5.4]},
            {"t": 2.0, "tool": "line", "from": [11.5, 25.0], "to": [18.5, 25.0], "width": 0.05},
            {"t": 2.0, "tool": "brush", "at": [36.0, 8.0], "radius": 0.3},
            {"t": 2.0, "tool": "rect", "min": [3.0, 14.5], "max": [3.5, 15.5], "value": "free"}]})");
        f.close();
        const QString out = m_dir.filePath("building");
        const Run r = runCli(
            {"run", "--scenario", "building", "--mapper", "odometry", "--edits", script}, out);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const nlohmann::json& m = r.metrics;
        QCOMPARE(m["actions"].get<int>(), 4);
        QVERIFY(m["edits_in_force_at_end"].get<bool>());
        QVERIFY(m["edits_checked_after_updates"].get<int>() >= 100);
        const nlohmann::json& then = m["map_after_edits"];
        const nlohmann::json& now = m["map"];
        const double res = now["resolution"].get<double>();
        // The map grew past where it was at the edits on at least one side and holds it all.
        const double x0 = then["origin"][0].get<double>(), y0 = then["origin"][1].get<double>();
        const double x1 = x0 + then["width"].get<double>() * res;
        const double y1 = y0 + then["height"].get<double>() * res;
        const double nx0 = now["origin"][0].get<double>(), ny0 = now["origin"][1].get<double>();
        const double nx1 = nx0 + now["width"].get<double>() * res;
        const double ny1 = ny0 + now["height"].get<double>() * res;
        QVERIFY(nx0 <= x0 + 1e-9 && ny0 <= y0 + 1e-9 && nx1 >= x1 - 1e-9 && ny1 >= y1 - 1e-9);
        QVERIFY(nx1 - nx0 > x1 - x0 + 10.0);  // it grew along the corridor
    }
};

QTEST_GUILESS_MAIN(TstEditRuns)
#include "tst_edit_runs.moc"
