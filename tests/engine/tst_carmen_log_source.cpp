#include <zlib.h>
#include <QtTest>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "sources/carmen_log_source.h"
#include "test_data.h"

using namespace augmap;

namespace {
std::string ranges(int n, double r) {
    std::string s;
    for (int i = 0; i < n; ++i) {
        s += ' ';
        s += std::to_string(r);
    }
    return s;
}
std::string flaser(int n, double r, double x, double ts) {
    return std::string("FLASER ") + std::to_string(n) + ranges(n, r) + std::string(" ") +
           std::to_string(x) + std::string(" 0 0 ") + std::to_string(x) + std::string(" 0.5 0.1 ") +
           std::to_string(ts) + " host 0.0\n";
}

class TempDir {
public:
    TempDir()
        : m_dir(QDir::tempPath().toStdString() + std::string("/tst_carmen_") +
                std::to_string(QCoreApplication::applicationPid())) {
        std::filesystem::create_directories(m_dir);
    }
    ~TempDir() { std::filesystem::remove_all(m_dir); }
    std::string write(const std::string& name, const std::string& text) const {
        const std::string p = m_dir + std::string("/") + name;
        std::ofstream(p, std::ios::binary) << text;
        return p;
    }
    std::string writeGz(const std::string& name, const std::string& text) const {
        const std::string p = m_dir + std::string("/") + name;
        gzFile f = gzopen(p.c_str(), "wb");
        gzwrite(f, text.data(), static_cast<unsigned>(text.size()));
        gzclose(f);
        return p;
    }

private:
    std::string m_dir;
};

std::vector<SensorReading> readAll(SensorSource& s) {
    std::vector<SensorReading> out;
    while (auto r = s.next()) out.push_back(std::move(*r));
    return out;
}
}  // namespace

class TstCarmenLogSource : public QObject {
    Q_OBJECT
private slots:
    void flaserAndOdom() {
        TempDir d;
        const std::string p =
            d.write("a.clf", std::string("# comment\nPARAM robot_x 1 0 h 0\n") +
                                 flaser(361, 2.0, 1.0, 10.0) +
                                 std::string("ODOM 1 2 0.3 0.5 0.1 0 10.5 host 0\n") +
                                 flaser(180, 81.91, 2.0, 11.0));
        CarmenLogSource src(p);
        const auto all = readAll(src);
        QCOMPARE(all.size(), std::size_t(3));
        const auto& s = std::get<LaserScan>(all[0]);
        QCOMPARE(s.ranges.size(), std::size_t(361));
        QCOMPARE(s.stamp, 10.0);
        QCOMPARE(s.odom.x, 1.0);
        QCOMPARE(s.odom.y, 0.5);
        QCOMPARE(s.odom.theta, 0.1);
        QVERIFY(std::abs(s.angle_min + std::numbers::pi / 2) < 1e-12);
        QVERIFY(std::abs(s.angle_increment - std::numbers::pi / 360) < 1e-12);
        QVERIFY(s.isHit(0));
        const auto& o = std::get<Odometry>(all[1]);
        QCOMPARE(o.pose.x, 1.0);
        QCOMPARE(o.linear_velocity, 0.5);
        QCOMPARE(o.stamp, 10.5);
        const auto& s2 = std::get<LaserScan>(all[2]);
        QVERIFY(std::abs(s2.angle_increment - std::numbers::pi / 179) < 1e-12);  // 180 over pi
        QVERIFY(!s2.isHit(0));  // max-range reading is no obstacle
        QCOMPARE(src.skippedLines(), std::size_t(0));
        QCOMPARE(src.progress(), 1.0);
    }
    void beamOverride() {
        TempDir d;
        CarmenOptions o;
        o.fov = std::numbers::pi * 179.0 / 180.0;
        o.start_angle = -std::numbers::pi / 2;
        const std::string p = d.write("b.clf", flaser(180, 2.0, 0.0, 1.0));
        const auto scans = readCarmenScans(p, o);
        QCOMPARE(scans.size(), std::size_t(1));
        QVERIFY(std::abs(scans[0].angle_increment - std::numbers::pi / 180) < 1e-12);
    }
    void robotLaser() {
        TempDir d;
        // type start fov res maxrange acc remmode n ranges k rem laser(3) robot(3) tv rv fsd ssd ta
        // ts host lts
        const std::string line = std::string("ROBOTLASER1 0 -1.5 3.0 0.5 30.0 0.01 0 7") +
                                 ranges(7, 1.5) +
                                 " 2 0.1 0.2 1.2 2.0 0 1.0 2.0 0 0 0 0 0 0 42.0 host 0\n";
        const std::string p = d.write("c.log", line);
        CarmenLogSource src(p);
        const auto all = readAll(src);
        QCOMPARE(all.size(), std::size_t(1));
        const auto& s = std::get<LaserScan>(all[0]);
        QCOMPARE(s.angle_min, -1.5);
        QCOMPARE(s.angle_increment, 0.5);
        QCOMPARE(s.range_max, 30.0f);
        QCOMPARE(s.stamp, 42.0);
        QCOMPARE(s.odom.x, 1.0);
        QVERIFY(std::abs(s.laser_offset.x - 0.2) < 1e-12);
        QVERIFY(std::abs(s.laser_offset.y) < 1e-12);
        QCOMPARE(src.skippedLines(), std::size_t(0));
    }
    void rawLaserInterpolatesOdometry() {
        TempDir d;
        const std::string raw = std::string("RAWLASER1 0 -1.57 3.14 0.0174 20.0 0.01 0 5") +
                                ranges(5, 3.0) + " 0 15.0 host 0\n";
        const std::string p =
            d.write("d.log", std::string("ODOM 0 0 0 0 0 0 10.0 h 0\n") + raw +
                                 std::string("RAWLASER4 0 -1.57 3.14 0.0174 20.0 0.01 0 5") +
                                 ranges(5, 3.0) + std::string(" 0 16.0 host 0\n") +
                                 "ODOM 2 0 0.2 0 0 0 20.0 h 0\n");
        CarmenLogSource src(p);
        const auto all = readAll(src);
        QCOMPARE(all.size(), std::size_t(4));  // time order kept: odom, scan, scan, odom
        QVERIFY(std::holds_alternative<Odometry>(all[0]));
        const auto& s = std::get<LaserScan>(all[1]);
        QVERIFY(std::abs(s.odom.x - 1.0) < 1e-9);
        QVERIFY(std::abs(s.odom.theta - 0.1) < 1e-9);
        QVERIFY(std::abs(std::get<LaserScan>(all[2]).odom.x - 1.2) < 1e-9);
        QVERIFY(std::holds_alternative<Odometry>(all[3]));
    }
    void gzip() {
        TempDir d;
        std::string text;
        for (int i = 0; i < 50; ++i) text += flaser(361, 1.0 + i * 0.01, i * 0.1, i);
        const std::string p = d.writeGz("e.clf.gz", text);
        const auto scans = readCarmenScans(p);
        QCOMPARE(scans.size(), std::size_t(50));
        QCOMPARE(scans[49].odom.x, 4.9);
        QCOMPARE(scans[49].ranges[0], 1.49f);
    }
    void malformedLinesAreReportedAndSkipped() {
        TempDir d;
        // count mismatch: header says 300, the line holds 361 ranges
        const std::string bad_count =
            std::string("FLASER 300") + ranges(361, 2.0) + " 0 0 0 0 0 0 2.0 h 0\n";
        const std::string non_numeric = "FLASER 3 2.0 abc 2.0 0 0 0 0 0 0 3.0 h 0\n";
        const std::string nan_line = "FLASER 3 2.0 nan 2.0 0 0 0 0 0 0 4.0 h 0\n";
        const std::string full = flaser(361, 2.0, 0.0, 5.0);
        const std::string truncated(full.begin(), full.begin() + 900);  // last line cut short
        const std::string p = d.write(
            "mit-test.clf", flaser(10, 2.0, 0.0, 1.0) + bad_count + non_numeric + nan_line +
                                std::string("ODOM 1 2\n") + flaser(10, 2.0, 0.0, 6.0) + truncated);
        CarmenLogSource src(p);
        const auto all = readAll(src);
        QCOMPARE(all.size(), std::size_t(2));
        QCOMPARE(src.skippedLines(), std::size_t(5));
        const auto& w = src.warnings();
        QCOMPARE(w.size(), std::size_t(5));
        QVERIFY2(w[0].rfind("mit-test.clf:2: FLASER: expected 300 ranges, got 361", 0) == 0,
                 w[0].c_str());
        QVERIFY2(w[1].rfind("mit-test.clf:3: FLASER: non-numeric range 'abc'", 0) == 0,
                 w[1].c_str());
        QVERIFY2(w[2].rfind("mit-test.clf:4: FLASER: non-finite range", 0) == 0, w[2].c_str());
        QVERIFY2(w[3].rfind("mit-test.clf:5: ODOM:", 0) == 0, w[3].c_str());
        QVERIFY2(w[4].rfind("mit-test.clf:7: FLASER: expected 361 ranges, got ", 0) == 0,
                 w[4].c_str());
    }
    void missingFileThrows() {
        bool thrown = false;
        try {
            openCarmenLog("/nonexistent/dir/x.clf");
        } catch (const std::runtime_error& e) {
            thrown = std::string(e.what()).find("/nonexistent/dir/x.clf") != std::string::npos;
        }
        QVERIFY(thrown);
    }
    void realLogMitCsail() {
        AUGMAP_REQUIRE_SHARED(path, "mit-csail/mit-csail.clf.gz");
        CarmenLogSource src(path);
        std::size_t scans = 0;
        while (auto r = src.next()) {
            auto* s = std::get_if<LaserScan>(&*r);
            QVERIFY(s);
            QCOMPARE(s->ranges.size(), std::size_t(361));
            ++scans;
        }
        QCOMPARE(scans, std::size_t(1988));
        QCOMPARE(src.skippedLines(), std::size_t(0));
    }
    void fixedNoReturnValueIsDetected() {
        // A laser that logs "no return" as 50 m, below the 80 m cut: a room of 2-9 m ranges
        // (centimetres, as CARMEN logs print them) with a third of the beams at 50.00.
        TempDir d;
        std::string text;
        const int scans = 150;
        for (int k = 0; k < scans; ++k) {
            text += "FLASER 180";
            for (int i = 0; i < 180; ++i) {
                const bool none = (i + k) % 3 == 0;
                const double r = none ? 50.0 : 2.0 + 7.0 * std::abs(std::sin(0.037 * i + 0.01 * k));
                char buf[32];
                std::snprintf(buf, sizeof buf, " %.2f", r);
                text += buf;
            }
            text += " 0 0 0 0 0 0 " + std::to_string(100.0 + 0.1 * k) + " host 0.0\n";
        }
        const std::string p = d.write("none50.clf", text);
        CarmenLogSource src(p);
        std::vector<LaserScan> out;
        while (auto r = src.next())
            if (auto* s = std::get_if<LaserScan>(&*r)) out.push_back(*s);
        QCOMPARE(out.size(), std::size_t(scans));
        QCOMPARE(src.skippedLines(), std::size_t(0));  // a warning, no line skipped
        QCOMPARE(src.warnings().size(), std::size_t(1));
        qInfo("%s", src.warnings()[0].c_str());
        QVERIFY(src.warnings()[0].find("none50.clf") == 0);
        QVERIFY(src.warnings()[0].find("no-return value 50.000 m") != std::string::npos);
        // Every scan, the first ones (read ahead for the verdict) too: 50 m is no return, and
        // the real ranges are untouched.
        for (const LaserScan& s : out) {
            for (std::size_t i = 0; i < s.ranges.size(); ++i) {
                const bool none = (i + static_cast<std::size_t>(&s - out.data())) % 3 == 0;
                QCOMPARE(s.isHit(i), !none);
            }
        }
        // Switched off, the log reads as it is.
        CarmenOptions off;
        off.detect_no_return = false;
        const auto raw = readCarmenScans(p, off);
        QVERIFY(raw.front().isHit(0));
        QCOMPARE(raw.front().ranges[0], 50.0f);
    }
    void noFalseNoReturnValue() {
        // Real distances, however often they recur, are not taken for a no-return value:
        // constant ranges (a robot standing in front of a wall) and a log with no such value.
        TempDir d;
        std::string text;
        for (int k = 0; k < 150; ++k) text += flaser(180, 3.0, 0.0, 1.0 + k);
        CarmenLogSource constant(d.write("constant.clf", text));
        std::size_t hits = 0;
        while (auto r = constant.next())
            if (auto* s = std::get_if<LaserScan>(&*r)) hits += s->isHit(0) ? 1 : 0;
        QCOMPARE(hits, std::size_t(150));
        QVERIFY(constant.warnings().empty());
        for (const char* log :
             {"mit-csail/mit-csail.clf.gz", "mit-csail/csail-corrected.log.gz",
              "intel/intel-corrected.log.gz", "intel/intel-mrpt-raw.carmen.log.gz"}) {
            const std::string path = test::sharedData(log);
            if (path.empty()) continue;
            CarmenLogSource src(path);
            while (src.next()) {
            }
            // Other warnings (the corrected logs' ODOM stamps restart at 0) are not ours here.
            for (const std::string& w : src.warnings())
                QVERIFY2(w.find("no-return value") == std::string::npos, w.c_str());
        }
    }
};

QTEST_MAIN(TstCarmenLogSource)
#include "tst_carmen_log_source.moc"
