#include <QtTest>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "io/session.h"
#include "tst_io_helpers.h"

using namespace augmap;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
Session sample() {
    Session s;
    s.robot_map = OccupancyGrid(GridInfo{0.05, -12.375, 3.1, 300, 200}, kUnknown);
    for (std::size_t i = 0; i < s.robot_map.data().size(); i += 7)
        s.robot_map.mutableData()[i] = static_cast<std::int8_t>(i % 101);
    s.edits = EditLayer(0.05);
    s.edits.set({-5, 7}, kEditOccupied);
    s.edits.set({1LL << 40, -(1LL << 40)}, kEditFree);
    s.edits.set({0, 0}, kEditFree);
    s.edits.set({3, -4}, kEditUnknown);  // forced unknown survives a round trip
    s.trajectory = {{0.0, {0.0, 0.0, 0.0}},
                    {0.1, {0.1234567890123, -2.5, 3.14159}},
                    {1e9 + 0.123, {-1e-9, 1e6, -0.5}}};
    s.settings = {{"auto_sync", true}, {"tile", 256}, {"name", "lab run \"3\""}};
    return s;
}
// Expects parsing `text` to fail with an IoError naming s.augmap and containing `needle`.
#define QVERIFY_ERROR(text, needle) \
    AUGMAP_VERIFY_IO_ERROR(sessionFromJson(text, "s.augmap"), "s.augmap", needle)
}  // namespace

class TstSession : public QObject {
    Q_OBJECT
private slots:
    void roundTrip() {
        const Session s = sample();
        QTemporaryDir tmp;
        const fs::path file = fs::path(tmp.path().toStdString()) / "run.augmap";
        saveSession(file, s);
        const Session back = loadSession(file);
        QVERIFY(back.robot_map == s.robot_map);
        QVERIFY(back.edits == s.edits);
        QCOMPARE(back.trajectory.size(), s.trajectory.size());
        for (std::size_t i = 0; i < s.trajectory.size(); ++i) {
            QCOMPARE(back.trajectory[i].stamp, s.trajectory[i].stamp);  // exact
            QVERIFY(back.trajectory[i].pose == s.trajectory[i].pose);
        }
        QCOMPARE(back.settings, s.settings);
        // Deterministic output, and compact: 60000 cells compress well.
        QCOMPARE(sessionToJson(back), sessionToJson(s));
        QVERIFY(fs::file_size(file) < 20000);
        // An empty session round-trips too.
        const Session empty;
        const Session e = sessionFromJson(sessionToJson(empty));
        QVERIFY(e.robot_map.empty());
        QVERIFY(e.edits.empty());
    }
    void rejectsBadDocuments() {
        const json good = json::parse(sessionToJson(sample()));
        QVERIFY_ERROR("{\"format\": ", "invalid JSON");
        QVERIFY_ERROR("{}", "is not an augmap session");
        json j = good;
        j["version"] = kSessionFormatVersion + 1;
        QVERIFY_ERROR(j.dump(), "/version: 2 is newer than this augmap reads");
        j = good;
        j.erase("trajectory");
        QVERIFY_ERROR(j.dump(), "/trajectory: is missing");
        j = good;
        j["robot_map"].erase("crc32");
        QVERIFY_ERROR(j.dump(), "/robot_map/crc32: is missing");
        j = good;
        j["robot_map"]["crc32"] = j["robot_map"]["crc32"].get<std::uint32_t>() ^ 1u;
        QVERIFY_ERROR(j.dump(), "/robot_map/data: fails its crc32 check");
        j = good;
        std::string data = j["robot_map"]["data"];
        j["robot_map"]["data"] = data.substr(0, data.size() / 2);
        QVERIFY_ERROR(j.dump(), "/robot_map/data: is not valid");
        j = good;
        j["robot_map"]["data"] = "not base64!";
        QVERIFY_ERROR(j.dump(), "/robot_map/data: is not valid base64");
        j = good;
        j["robot_map"]["width"] = 301;
        QVERIFY_ERROR(j.dump(), "/robot_map/data: holds 60000 cells, not width x height = 60200");
        j = good;
        j["robot_map"]["width"] = 299;
        QVERIFY_ERROR(j.dump(), "/robot_map/data: holds more than width x height");
        j = good;
        j["robot_map"]["width"] = 20000;
        j["robot_map"]["height"] = 10000;
        QVERIFY_ERROR(j.dump(), "20000 x 10000 = 200000000 cells exceeds the limit");
        j = good;
        j["robot_map"]["height"] = -1;
        QVERIFY_ERROR(j.dump(), "/robot_map/height: must be a whole number");
        j = good;
        j["edits"]["cells"][0][2] = 50;
        QVERIFY_ERROR(j.dump(), "/edits/cells/0/2: must be 100, -100 or -1 (forced unknown)");
        j = good;
        j["edits"]["cells"].push_back(j["edits"]["cells"][0]);
        QVERIFY_ERROR(j.dump(), "/edits/cells/4: repeats an earlier cell");
        j = good;
        j["edits"]["resolution"] = 0.1;
        QVERIFY_ERROR(j.dump(), "/edits/resolution: differs from /robot_map/resolution");
        j = good;
        j["trajectory"][1] = {1, 2, 3};
        QVERIFY_ERROR(j.dump(), "/trajectory/1: must be [t, x, y, theta]");
        j = good;
        j["trajectory"][1][2] = "north";
        QVERIFY_ERROR(j.dump(), "/trajectory/1/2: must be a number");
        j = good;
        j["settings"] = 5;
        QVERIFY_ERROR(j.dump(), "/settings: must be an object");
        // A truncated file names the file.
        QTemporaryDir tmp;
        const fs::path file = fs::path(tmp.path().toStdString()) / "cut.augmap";
        const std::string text = good.dump();
        std::ofstream(file) << text.substr(0, text.size() - 10);
        try {
            loadSession(file);
            QFAIL("no IoError");
        } catch (const IoError& e) {
            QCOMPARE(e.file(), file);
            QVERIFY2(std::string(e.what()).find("invalid JSON") != std::string::npos, e.what());
        }
    }
    void saveChecksAndIsAtomic() {
        QTemporaryDir tmp;
        const fs::path dir = tmp.path().toStdString();
        Session s = sample();
        s.robot_map.set(3, 3, -100);  // an H value, not a robot map value
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, saveSession(dir / "h.augmap", s));
        s = sample();
        s.edits = EditLayer(0.1);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, saveSession(dir / "r.augmap", s));
        std::ofstream(dir / "plain") << "x";
        QVERIFY_THROWS_EXCEPTION(IoError, saveSession(dir / "plain" / "s.augmap", sample()));
        QCOMPARE(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1L);
        // Overwriting keeps the old session until the new one is complete.
        saveSession(dir / "s.augmap", sample());
        Session other = sample();
        other.settings["tile"] = 512;
        saveSession(dir / "s.augmap", other);
        QCOMPARE(loadSession(dir / "s.augmap").settings["tile"].get<int>(), 512);
        QCOMPARE(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2L);
    }
};

QTEST_APPLESS_MAIN(TstSession)
#include "tst_session.moc"
