#include <QtTest>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "io/grid_json.h"
#include "tst_io_helpers.h"

using namespace augmap;
namespace fs = std::filesystem;

namespace {
// A rosbridge message with the given info fields and data, as text.
std::string message(const std::string& width, const std::string& height, const std::string& data,
                    const std::string& resolution = "0.05",
                    const std::string& orientation = R"({"x":0,"y":0,"z":0,"w":1})") {
    return R"({"header":{"seq":7,"stamp":{"secs":12,"nsecs":500},"frame_id":"map"},)"
           R"("info":{"map_load_time":{"secs":1,"nsecs":2},"resolution":)" +
           resolution + R"(,"width":)" + width + R"(,"height":)" + height +
           R"(,"origin":{"position":{"x":-2.5,"y":1.0,"z":0.0},"orientation":)" + orientation +
           R"(}},"data":)" + data + "}";
}

// Expects parsing `text` to fail with an IoError naming grid.json and containing `needle`.
#define QVERIFY_ERROR(text, needle) \
    AUGMAP_VERIFY_IO_ERROR(gridMessageFromJson(text, "grid.json"), "grid.json", needle)
}  // namespace

class TstGridJson : public QObject {
    Q_OBJECT
private slots:
    void parsesRosbridgeMessage() {
        const GridMessage m = gridMessageFromJson(message("3", "2", "[0,100,-1,50,-128,127]"));
        QCOMPARE(m.grid.width(), 3);
        QCOMPARE(m.grid.height(), 2);
        QCOMPARE(m.grid.info().resolution, 0.05);
        QCOMPARE(m.grid.info().origin_x, -2.5);
        QCOMPARE(m.grid.info().origin_y, 1.0);
        QCOMPARE(m.grid.at(1, 0), std::int8_t(100));  // ROS order: row 0 first
        QCOMPARE(m.grid.at(0, 1), std::int8_t(50));
        QCOMPARE(m.grid.at(2, 1), std::int8_t(127));
        QCOMPARE(m.seq, 7u);
        QCOMPARE(m.stamp, (RosTime{12, 500}));
        QCOMPARE(m.map_load_time, (RosTime{1, 2}));
        QCOMPARE(m.frame_id, std::string("map"));
        QCOMPARE(m.yaw, 0.0);
    }
    void roundTrip() {
        GridMessage m;
        m.grid = OccupancyGrid(GridInfo{0.1, -3.25, 7.5, 40, 30}, kUnknown);
        for (std::size_t i = 0; i < m.grid.data().size(); ++i)
            m.grid.mutableData()[i] = static_cast<std::int8_t>(static_cast<int>(i % 256) - 128);
        m.yaw = 0.25;
        m.seq = 99;
        m.stamp = {1700000000, 123456789};
        m.frame_id = "odom";
        const std::string text = gridMessageToJson(m);
        // It is the rosbridge layout.
        const auto j = nlohmann::json::parse(text);
        QVERIFY(j["header"]["stamp"].contains("secs"));
        QCOMPARE(j["info"]["width"].get<int>(), 40);
        QCOMPARE(j["data"].size(), std::size_t(1200));
        const GridMessage back = gridMessageFromJson(text);
        QVERIFY(back.grid == m.grid);
        QVERIFY(std::abs(back.yaw - 0.25) < 1e-12);
        QCOMPARE(back.seq, 99u);
        QCOMPARE(back.stamp, m.stamp);
        QCOMPARE(back.frame_id, std::string("odom"));

        QTemporaryDir tmp;
        const fs::path file = fs::path(tmp.path().toStdString()) / "g.json";
        writeGridJson(file, m);
        QVERIFY(readGridJson(file).grid == m.grid);
    }
    void acceptsRos2StampsAndMinimalMessages() {
        const std::string text =
            R"({"header":{"stamp":{"sec":5,"nanosec":6},"frame_id":"map"},)"
            R"("info":{"resolution":0.5,"width":2,"height":1,"origin":{"position":{"x":0,"y":0}}},)"
            R"("data":[0,100]})";
        const GridMessage m = gridMessageFromJson(text);
        QCOMPARE(m.stamp, (RosTime{5, 6}));
        QCOMPARE(m.grid.at(1, 0), std::int8_t(100));
        // An all-zero quaternion (default ROS 1 message) is identity.
        QCOMPARE(
            gridMessageFromJson(message("1", "1", "[0]", "0.05", R"({"x":0,"y":0,"z":0,"w":0})"))
                .yaw,
            0.0);
        // Empty grid.
        QVERIFY(gridMessageFromJson(message("0", "0", "[]")).grid.empty());
    }
    void yawIsReportedNotLost() {
        const double yaw = 0.7;
        const std::string q = R"({"x":0,"y":0,"z":)" + std::to_string(std::sin(yaw / 2)) +
                              R"(,"w":)" + std::to_string(std::cos(yaw / 2)) + "}";
        const GridMessage m = gridMessageFromJson(message("1", "1", "[0]", "0.05", q));
        QVERIFY(std::abs(m.yaw - yaw) < 1e-5);
        QVERIFY_ERROR(
            message("1", "1", "[0]", "0.05", R"({"x":0.7071068,"y":0,"z":0,"w":0.7071068})"),
            "not a rotation about z");
        QVERIFY_ERROR(message("1", "1", "[0]", "0.05", R"({"x":0,"y":0,"z":0,"w":2})"),
                      "not a unit quaternion");
        QVERIFY_ERROR(message("1", "1", "[0]", "0.05", R"({"x":0,"y":0,"z":0})"),
                      "/info/origin/orientation/w: is missing");
    }
    void malformedJsonNamesThePosition() {
        const std::string text = "{\n  \"info\": {\n    \"width\": ,\n  }\n}";
        try {
            gridMessageFromJson(text, "grid.json");
            QFAIL("no IoError");
        } catch (const IoError& e) {
            QCOMPARE(e.line(), 3);
            const std::string what = e.what();
            QVERIFY2(what.rfind("grid.json:3: invalid JSON at byte", 0) == 0, e.what());
            QVERIFY2(what.find("column 14") != std::string::npos, e.what());
        }
        QVERIFY_ERROR("", "invalid JSON");
        QVERIFY_ERROR(message("3", "2", "[0,1,2").substr(0, 150), "invalid JSON");
        QVERIFY_ERROR("[1,2,3]", "the document must be an object");
    }
    void missingAndMistypedFields() {
        QVERIFY_ERROR(R"({"data":[]})", "/info: is missing");
        QVERIFY_ERROR(
            R"({"info":{"resolution":1,"height":1,"origin":{"position":{"x":0,"y":0}}},"data":[0]})",
            "/info/width: is missing");
        QVERIFY_ERROR(
            R"({"info":{"resolution":1,"width":1,"height":1,"origin":{"position":{"x":0}}},"data":[0]})",
            "/info/origin/position/y: is missing");
        QVERIFY_ERROR(
            R"({"info":{"resolution":1,"width":1,"height":1,"origin":{"position":{"x":0,"y":0}}}})",
            "/data: is missing");
        QVERIFY_ERROR(message("1", "1", R"("AA==")"),
                      "/data: must be an array of int8, not string");
        QVERIFY_ERROR(message("\"3\"", "1", "[0,0,0]"), "/info/width: must be a whole number");
        QVERIFY_ERROR(message("1.5", "1", "[0]"), "/info/width: must be a whole number");
        QVERIFY_ERROR(message("1", "1", "[0]", "\"fine\""), "/info/resolution: must be a number");
        QVERIFY_ERROR(message("1", "1", "[0]", "0"), "/info/resolution: must be a positive number");
        QVERIFY_ERROR(message("1", "1", "[0]", "-0.05"),
                      "/info/resolution: must be a positive number");
    }
    void sizeChecks() {
        QVERIFY_ERROR(message("3", "2", "[0,0,0,0,0]"),
                      "/data: has 5 values but width x height = 3 x 2 = 6");
        QVERIFY_ERROR(message("-3", "2", "[]"), "/info/width: must be a whole number in 0..");
        QVERIFY_ERROR(message("4294967296", "2", "[]"),
                      "/info/width: must be a whole number in 0..");
        // Each side fits in 32 bits but is beyond the largest side any grid may have.
        QVERIFY_ERROR(message("2147483647", "2147483647", "[]"),
                      "/info/width: must be a whole number in 0..16777216");
        // Each side is allowed, the product exceeds the limit.
        QVERIFY_ERROR(message("16777216", "16777216", "[]"), "exceeds the limit of 100000000");
        QVERIFY_ERROR(message("20000", "10000", "[]"), "exceeds the limit");
    }
    void dataValues() {
        QVERIFY_ERROR(message("2", "1", "[0,128]"), "/data/1: 128 is outside the int8 range");
        QVERIFY_ERROR(message("2", "1", "[-129,0]"), "/data/0: -129 is outside the int8 range");
        QVERIFY_ERROR(message("2", "1", "[0,1.5]"), "/data/1: 1.5 is not an integer");
        QVERIFY_ERROR(message("2", "1", "[0,\"5\"]"),
                      "/data/1: must be an integer -128..127, not a string");
        QVERIFY_ERROR(message("2", "1", "[0,[5]]"),
                      "/data/1: must be an integer -128..127, not an array");
        QVERIFY_ERROR(message("2", "1", "[0,null]"), "not null");
        // A whole number written as a float is a whole number.
        QCOMPARE(gridMessageFromJson(message("2", "1", "[0,100.0]")).grid.at(1, 0),
                 std::int8_t(100));
    }
    void unusualButValidLayouts() {
        // Data first, white space everywhere, an escaped key, floats and exponents.
        const std::string info =
            R"("info" : {"resolution":0.5,"width":3,"height":1,"origin":{"position":{"x":0,"y":0}}})";
        const auto values = [](const std::string& text) {
            const GridMessage m = gridMessageFromJson(text);
            return std::vector<int>(m.grid.data().begin(), m.grid.data().end());
        };
        const std::vector<int> expect{-1, 0, 100};
        QCOMPARE(values("{\"data\" :\n[ -1 ,\t0,100 ] , " + info + "}"), expect);
        QCOMPARE(values("{" + info + ", \"d\\u0061ta\": [-1,0,100]}"), expect);
        QCOMPARE(values("{" + info + ", \"data\": [-1.0,-0,1e2]}"), expect);
        QCOMPARE(
            values("{\"header\":{\"frame_id\":\"x\\\"data\"}," + info + ",\"data\":[-1,0,100]}"),
            expect);
        // Not JSON: leading zeros, a trailing comma, a plus sign.
        QVERIFY_ERROR("{" + info + ", \"data\": [-1,00,100]}", "invalid JSON");
        QVERIFY_ERROR("{" + info + ", \"data\": [-1,0,100,]}", "invalid JSON");
        QVERIFY_ERROR("{" + info + ", \"data\": [-1,+0,100]}", "invalid JSON");
        QVERIFY_ERROR("{" + info + ", \"data\": [-1,0,100]} trailing", "invalid JSON");
        QVERIFY_ERROR("{" + info + ", \"data\": [-1,0,100], \"data\": [1,2,3]}",
                      "data appears twice");
    }
    void occupancyValidation() {
        OccupancyGrid g(GridInfo{0.05, 0, 0, 4, 3}, 0);
        QVERIFY(!findInvalidOccupancy(g));
        g.set(2, 1, -100);
        g.set(3, 2, 101);
        const auto bad = findInvalidOccupancy(g);
        QVERIFY(bad);
        QCOMPARE(bad->index, std::size_t(6));
        QCOMPARE(bad->cell, (CellIndex{2, 1}));
        QCOMPARE(bad->value, -100);
    }
    void fileErrors() {
        QTemporaryDir tmp;
        const fs::path dir = tmp.path().toStdString();
        try {
            readGridJson(dir / "nope.json");
            QFAIL("no IoError");
        } catch (const IoError& e) {
            QCOMPARE(e.file(), dir / "nope.json");
        }
        std::ofstream(dir / "plain") << "x";
        GridMessage m;
        m.grid = OccupancyGrid(GridInfo{0.05, 0, 0, 2, 2}, 0);
        QVERIFY_THROWS_EXCEPTION(IoError, writeGridJson(dir / "plain" / "g.json", m));
        QCOMPARE(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1L);
    }
};

QTEST_APPLESS_MAIN(TstGridJson)
#include "tst_grid_json.moc"
