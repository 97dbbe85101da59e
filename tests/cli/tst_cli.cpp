// augmap-cli merge and run, end to end.
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

#include "io/grid_json.h"
#include "io/map_yaml.h"
#include "merge/merge_rule.h"

using namespace augmap;

namespace {

struct Result {
    int code = -1;
    QString err;
};

Result cli(const QStringList& args) {
    QProcess p;
    p.start(QStringLiteral(AUGMAP_CLI), args);
    if (!p.waitForFinished(240000)) return {-1, QStringLiteral("timeout")};
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
            QString::fromLocal8Bit(p.readAllStandardError())};
}

void writeText(const QString& path, const QByteArray& text) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
}

// A rosbridge OccupancyGrid message as JSON text.
QByteArray gridJson(int w, int h, const std::vector<int>& data, double res = 0.05) {
    nlohmann::json j = {
        {"header", {{"seq", 0}, {"stamp", {{"secs", 0}, {"nsecs", 0}}}, {"frame_id", "map"}}},
        {"info",
         {{"map_load_time", {{"secs", 0}, {"nsecs", 0}}},
          {"resolution", res},
          {"width", w},
          {"height", h},
          {"origin",
           {{"position", {{"x", -1.0}, {"y", 2.0}, {"z", 0.0}}},
            {"orientation", {{"x", 0.0}, {"y", 0.0}, {"z", 0.0}, {"w", 1.0}}}}}}},
        {"data", data}};
    return QByteArray::fromStdString(j.dump());
}

}  // namespace

class TstCli : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString path(const QString& name) const { return m_dir.filePath(name); }

private slots:
    void version() {
        const Result r = cli({"--version"});
        QCOMPARE(r.code, 0);
    }

    void mergeAppliesTableOne() {
        // Every g in -1..100 against every u: 102 columns x 3 rows.
        std::vector<int> g, u;
        const int us[3] = {0, 100, -100};
        for (int row = 0; row < 3; ++row)
            for (int v = -1; v <= 100; ++v) {
                g.push_back(v);
                u.push_back(us[row]);
            }
        writeText(path("g.json"), gridJson(102, 3, g));
        writeText(path("u.json"), gridJson(102, 3, u));
        const Result r = cli({"merge", "--robot", path("g.json"), "--edits", path("u.json"),
                              "--out-m", path("m.json"), "--out-h", path("h.json")});
        QCOMPARE(r.code, 0);
        const GridMessage m = readGridJson(path("m.json").toStdString());
        const GridMessage h = readGridJson(path("h.json").toStdString());
        QCOMPARE(m.grid.width(), 102);
        QCOMPARE(m.grid.info().origin_x, -1.0);
        for (std::size_t i = 0; i < g.size(); ++i) {
            const MergedCell want = mergeCell(g[i], u[i]);
            QCOMPARE(m.grid.data()[i], want.m);
            QCOMPARE(h.grid.data()[i], want.h);
        }
    }

    void mergeErrors_data() {
        QTest::addColumn<QByteArray>("robot");
        QTest::addColumn<QByteArray>("edits");
        QTest::addColumn<QString>("needle");
        const QByteArray ok = gridJson(2, 2, {0, 100, -1, 50});
        QTest::newRow("bad json") << QByteArray("{\"info\": [1, 2") << ok << "g.json";
        QTest::newRow("size mismatch") << ok << gridJson(3, 1, {0, 0, 0}) << "does not match";
        QTest::newRow("data count") << gridJson(2, 2, {0, 0, 0}) << ok << "g.json";
        QTest::newRow("robot out of range")
            << gridJson(2, 2, {0, 101, 0, 0}) << ok << "outside -1..100";
        QTest::newRow("edit value") << ok << gridJson(2, 2, {0, 50, 0, 0}) << "0, 100, -100";
        QTest::newRow("not int8") << ok << gridJson(2, 2, {0, 300, 0, 0}) << "u.json";
        QTest::newRow("missing field")
            << QByteArray("{\"info\":{\"width\":1,\"height\":1},\"data\":[0]}") << ok
            << "resolution";
        // Hostile geometry and numbers (issue 14): refused naming the file, never "0 edited".
        QByteArray far = ok;
        far.replace("\"x\":-1.0", "\"x\":1e300");
        QTest::newRow("origin 1e300") << ok << far << "u.json: /info: origin";
        QByteArray fine = ok;
        fine.replace("\"resolution\":0.05", "\"resolution\":1e-300");
        QTest::newRow("resolution 1e-300") << fine << ok << "g.json: /info: resolution";
        QByteArray huge = ok;
        huge.replace("\"x\":-1.0", "\"x\":1e400");
        QTest::newRow("number 1e400") << ok << huge << "u.json";
    }
    void mergeErrors() {
        QFETCH(QByteArray, robot);
        QFETCH(QByteArray, edits);
        QFETCH(QString, needle);
        writeText(path("g.json"), robot);
        writeText(path("u.json"), edits);
        QFile::remove(path("m.json"));
        QFile::remove(path("h.json"));
        const Result r = cli({"merge", "--robot", path("g.json"), "--edits", path("u.json"),
                              "--out-m", path("m.json"), "--out-h", path("h.json")});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(needle), qPrintable(r.err));
        QVERIFY(!QFile::exists(path("m.json")));
        QVERIFY(!QFile::exists(path("h.json")));
        // No temporary files left either.
        const QStringList left = QDir(m_dir.path()).entryList(QDir::Files);
        for (const QString& f : left) QVERIFY2(f == "g.json" || f == "u.json", qPrintable(f));
    }

    // `check MAP.yaml`: a good map passes with its summary, a refused one exits 2 naming why.
    void checkMap() {
        QTemporaryDir dir;
        const auto path = [&](const QString& name) { return dir.filePath(name); };
        OccupancyGrid g(GridInfo{0.05, -1.0, 2.0, 20, 10}, 0);
        g.set({3, 3}, 100);
        saveMap(g, path("good.yaml").toStdString());
        QProcess p;
        p.start(QStringLiteral(AUGMAP_CLI), {"check", path("good.yaml")});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 0);
        QVERIFY2(p.readAllStandardOutput().contains("20 x 10 cells"), "no summary");
        writeText(path("bad.yaml"),
                  "image: /dev/zero\nresolution: 0.05\norigin: [0, 0, 0]\n"
                  "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
        Result r = cli({"check", path("bad.yaml")});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("/dev/zero: error: is not a regular file"), qPrintable(r.err));
        writeText(path("typo.yaml"),
                  "image: good.pgm\nresolution: 0.05\norigin: [0, 0]\n"
                  "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
        r = cli({"check", path("typo.yaml")});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("typo.yaml:3: error: origin must have 3 values"),
                 qPrintable(r.err));
        QCOMPARE(cli({"check"}).code, 2);
    }

    void mergeMissingFileAndUsage() {
        Result r = cli({"merge", "--robot", path("nope.json"), "--edits", path("u.json"), "--out-m",
                        path("m.json"), "--out-h", path("h.json")});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("nope.json"));
        r = cli({"merge", "--robot", path("g.json")});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("--edits"));
        r = cli({"frobnicate"});
        QCOMPARE(r.code, 2);
    }

    void runWithTheGraphMapper() {
        const QString out = path("lab-graph");
        Result r = cli({"run", "--scenario", "lab", "--mapper", "graph", "--param",
                        "loop_min_score=0.6", "--out", out, "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QFile metrics(out + "/metrics.json");
        QVERIFY(metrics.open(QIODevice::ReadOnly));
        const auto m = nlohmann::json::parse(metrics.readAll().toStdString());
        QCOMPARE(m.at("mapper").get<std::string>(), std::string("graph (pose graph)"));
        // Parameters are checked against the graph mapper's own set.
        r = cli({"run", "--scenario", "lab", "--mapper", "graph", "--param", "particles=3"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("particles"));
        r = cli({"run", "--scenario", "lab", "--mapper", "slam"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("graph"));
        QCOMPARE(cli({"params"}).code, 0);
    }

    void runScenarioWritesMapServerFiles() {
        const QString out = path("lab");
        const Result r =
            cli({"run", "--scenario", "lab", "--mapper", "odometry", "--out", out, "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        for (const char* f : {"map.yaml", "map.pgm", "trajectory.txt", "metrics.json"})
            QVERIFY2(QFile::exists(out + "/" + f), f);
        const LoadedMap map = loadMap((out + "/map.yaml").toStdString());
        QCOMPARE(map.mode, MapMode::Trinary);
        QVERIFY(map.free_thresh <= 0.196);
        QCOMPARE(map.occupied_thresh, 0.65);
        int occ = 0, fr = 0, unk = 0;
        for (auto v : map.grid.data()) (v == 100 ? occ : v == 0 ? fr : unk)++;
        QVERIFY(occ > 100 && fr > 1000 && unk > 0);
        QCOMPARE(occ + fr + unk, static_cast<int>(map.grid.data().size()));
        QFile metrics(out + "/metrics.json");
        QVERIFY(metrics.open(QIODevice::ReadOnly));
        const auto m = nlohmann::json::parse(metrics.readAll().toStdString());
        QVERIFY(m.at("scans_read").get<int>() > 100);
        QVERIFY(m.at("wall_seconds").get<double>() > 0);
        QCOMPARE(m.at("cells").at("total").get<std::size_t>(), map.grid.data().size());
        QFile traj(out + "/trajectory.txt");
        QVERIFY(traj.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = traj.readAll().trimmed().split('\n');
        QCOMPARE(lines.size(), m.at("scans_read").get<int>());
        QCOMPARE(lines.first().split(' ').size(), 4);
    }

    void runBadInput() {
        Result r = cli({"run", "--scenario", "no-such-world", "--out", path("x")});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("no-such-world"));
        QVERIFY(!QFile::exists(path("x/map.yaml")));
        r = cli({"run", "--log", path("missing.log"), "--out", path("y")});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("missing.log"));
        r = cli({"run", "--scenario", "lab", "--particles", "zero"});
        QCOMPARE(r.code, 2);
        r = cli({"run", "--scenario", "lab", "--param", "nosuchparam=1"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("nosuchparam"));
    }
};

QTEST_GUILESS_MAIN(TstCli)
#include "tst_cli.moc"
