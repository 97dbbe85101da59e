// Hostile input cannot hurt augmap (issue 14): one test per defect the reliability pass found.
// Each feeds the small, valid-looking input that used to cost gigabytes, run into undefined
// behaviour or drop an edit silently, and checks for a clear error or a bounded result.
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>
#include <QtTest>
// ASan replaces malloc, so glibc's mallinfo2 would see nothing: ask the sanitizer's allocator.
// gcc says __SANITIZE_ADDRESS__, clang __has_feature(address_sanitizer).
#if defined(__SANITIZE_ADDRESS__)
#define AUGMAP_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define AUGMAP_ASAN 1
#endif
#endif
#if defined(AUGMAP_ASAN)
#include <sanitizer/allocator_interface.h>
#else
#include <malloc.h>
#endif

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "edit/edit_script.h"
#include "edit/edit_tools.h"
#include "grid/dirty_tiles.h"
#include "grid/map_limits.h"
#include "io/atomic_file.h"
#include "io/edit_journal.h"
#include "io/grid_json.h"
#include "io/map_yaml.h"
#include "io/session.h"
#include "merge/merger.h"
#include "rosbridge/ros_messages.h"
#include "rosbridge/rosbridge_frame.h"
#include "sim/scenario.h"
#include "slam/log_odds_mapper.h"
#include "slam/shared_tile_map.h"
#include "sources/carmen_log_source.h"

using namespace augmap;
namespace fs = std::filesystem;

namespace {

std::string flaser(double x, double y, double ts) {
    std::string s = "FLASER 5";
    for (int i = 0; i < 5; ++i) s += " 2.0";
    s += " " + std::to_string(x) + " " + std::to_string(y) + " 0 " + std::to_string(x) + " " +
         std::to_string(y) + " 0 " + std::to_string(ts) + " host 0\n";
    return s;
}

void writeGz(const fs::path& p, const std::string& text) {
    gzFile f = gzopen(p.c_str(), "wb");
    gzwrite(f, text.data(), static_cast<unsigned>(text.size()));
    gzclose(f);
}

// Every reading's stamp and the source's warnings after reading it all.
struct Read {
    std::vector<double> stamps;
    std::vector<std::string> warnings;
    std::size_t skipped = 0;
};
Read readAll(const fs::path& p) {
    CarmenLogSource src(p.string());
    Read r;
    while (auto x = src.next()) std::visit([&](const auto& v) { r.stamps.push_back(v.stamp); }, *x);
    r.warnings = src.warnings();
    r.skipped = src.skippedLines();
    return r;
}

bool anyContains(const std::vector<std::string>& v, const std::string& needle) {
    for (const std::string& s : v)
        if (s.find(needle) != std::string::npos) return true;
    return false;
}

template <class E, class F>
std::string errorOf(F&& f) {
    try {
        f();
    } catch (const E& e) {
        return e.what();
    }
    return {};
}

// Bytes the heap holds now (the sanitizer's allocator under ASan, glibc's otherwise).
std::size_t heapInUse() {
#if defined(AUGMAP_ASAN)
    return __sanitizer_get_current_allocated_bytes();
#else
    const struct mallinfo2 m = mallinfo2();
    return m.uordblks + m.hblkhd;
#endif
}

#define VERIFY_CONTAINS(text, needle)                             \
    QVERIFY2(std::string(text).find(needle) != std::string::npos, \
             ("expected '" + std::string(needle) + "' in '" + std::string(text) + "'").c_str())

}  // namespace

class TstHostileInput : public QObject {
    Q_OBJECT

    fs::path m_dir;

private slots:
    void initTestCase() {
        m_dir = fs::path(QDir::tempPath().toStdString()) /
                ("tst_hostile_" + std::to_string(QCoreApplication::applicationPid()));
        fs::create_directories(m_dir);
    }
    void cleanupTestCase() { fs::remove_all(m_dir); }

    // 1. Edit-script shapes are bounded by the map (and its growth margin).
    void editShapesAreClippedToTheMap() {
        const GridInfo info{0.5, 0.0, 0.0, 100, 100};
        const std::size_t margin = static_cast<std::size_t>(kEditMargin / info.resolution);
        const std::size_t bound = (100 + 2 * margin + 2) * (100 + 2 * margin + 2);
        QVERIFY(cellsInRect(info, {-1000, -1000}, {1000, 1000}).size() <= bound);
        QVERIFY(cellsInRect(info, {-1000, -1000}, {1000, 1000}, false).empty());  // border far out
        QVERIFY(cellsInDisc(info, {2.5, 2.5}, 2000.0).size() <= bound);
        QVERIFY(cellsOnLine(info, {-1e6, 2.5}, {1e6, 2.5}, 0.5).size() <= bound);
        const WorldPoint poly[] = {{-3000, -3000}, {3000, -3000}, {0, 3000}};
        QVERIFY(cellsInPolygon(info, poly).size() <= bound);
        // The map's own cells are all still there.
        const auto in_map = cellsInRect(info, {-1000, -1000}, {1000, 1000});
        QVERIFY(std::find(in_map.begin(), in_map.end(), CellIndex{0, 0}) != in_map.end());
        QVERIFY(std::find(in_map.begin(), in_map.end(), CellIndex{99, 99}) != in_map.end());
        // A shape wholly beyond the margin lists nothing.
        QVERIFY(cellsInDisc(info, {5000, 5000}, 1.0).empty());
        QVERIFY(cellsOnLine(info, {1e5, 1e5}, {2e5, 1e5}, 1.0).empty());
        // Scripts refuse absurd geometry with the field.
        const auto parse = [](const char* text) {
            return parseEditScript(nlohmann::json::parse(text), "s.json");
        };
        VERIFY_CONTAINS(
            errorOf<EditScriptError>([&] {
                parse(R"({"actions":[{"t":0,"tool":"brush","at":[0,0],"radius":5000000}]})");
            }),
            "/actions/0/radius");
        VERIFY_CONTAINS(
            errorOf<EditScriptError>([&] {
                parse(R"({"actions":[{"t":0,"tool":"rect","min":[-1e300,0],"max":[1,1]}]})");
            }),
            "/actions/0/min");
    }

    // 2. World coordinates beyond the integer cell range: refused, never cast.
    void worldCoordinatesOutOfRangeAreRefused() {
        const GridInfo tiny_res{1e-300, 0, 0, 10, 10}, far{0.05, 1e300, 0, 10, 10};
        const GridInfo fine{0.05, -500, 200, 4000, 4000};
        QVERIFY(!tiny_res.geometryError().empty());
        QVERIFY(!far.geometryError().empty());
        QVERIFY(fine.geometryError().empty());
        const GridInfo ok{0.05, 0, 0, 10, 10};
        QVERIFY(!ok.contains(ok.worldToCell(1e300, -1e300)));  // saturated, not UB
        QVERIFY(!ok.contains(ok.worldToCell(std::nan(""), 0)));
        const auto grid = [](const char* origin_x, const char* res) {
            return std::string(R"({"info":{"resolution":)") + res +
                   R"(,"width":1,"height":1,"origin":{"position":{"x":)" + origin_x +
                   R"(,"y":0}}},"data":[100]})";
        };
        VERIFY_CONTAINS(
            errorOf<IoError>([&] { gridMessageFromJson(grid("1e300", "0.05"), "u.json"); }),
            "u.json: /info: origin");
        VERIFY_CONTAINS(
            errorOf<IoError>([&] { gridMessageFromJson(grid("0", "1e-300"), "u.json"); }),
            "u.json: /info: resolution");
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 OccupancyGrid(GridInfo{0.05, 1e300, 0, 1, 1}));
    }

    // 3. A pose jump: the line is reported, and no mapper grows past the map limit.
    void poseJumpIsReportedAndMapsAreLimited() {
        const fs::path p = m_dir / "jump.log";
        std::ofstream(p) << flaser(0, 0, 1.0) << flaser(0.1, 0, 1.1) << flaser(1000, 1000, 1.2)
                         << flaser(0.2, 0, 1.3);
        const Read r = readAll(p);
        QCOMPARE(r.stamps.size(), std::size_t(3));
        QCOMPARE(r.skipped, std::size_t(1));
        QVERIFY(anyContains(r.warnings, "jump.log:3: FLASER: odometry jumps"));

        LogOddsMapper mapper;
        LaserScan s;
        s.ranges.assign(5, 2.0f);
        s.angle_min = -1.0;
        s.angle_increment = 0.5;
        s.range_max = 10.0f;
        QVERIFY(mapper.addScan(s) || true);
        s.odom = {1e7, 1e7, 0.0};
        s.stamp = 1.0;
        const auto t0 = std::chrono::steady_clock::now();
        VERIFY_CONTAINS(errorOf<MapLimitError>([&] { mapper.addScan(s); }), "odometry mapper");
        QVERIFY(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(2));
        SharedTileMap tiles(0.05, {0, 0, 1, 1});
        VERIFY_CONTAINS(errorOf<MapLimitError>([&] {
                            tiles.growTo({0, 0, 200000, 200000});
                        }),
                        "particle maps");
    }

    // 4. A line longer than the limit is skipped without being kept.
    void overlongLineIsSkipped() {
        const fs::path p = m_dir / "long.log.gz";
        std::string text = flaser(0, 0, 1.0);
        text += "FLASER 5 " + std::string(3u << 20, '1') + "\n";
        text += flaser(0.1, 0, 1.1);
        writeGz(p, text);
        const Read r = readAll(p);
        QCOMPARE(r.stamps.size(), std::size_t(2));
        QVERIFY(anyContains(r.warnings, "long.log.gz:2: line longer than"));
    }

    // 5. A truncated or corrupt .gz is not a normal end of file.
    void truncatedGzipIsAnError() {
        const fs::path p = m_dir / "cut.log.gz";
        std::string text;
        for (int i = 0; i < 2000; ++i) text += flaser(i * 0.01, 0, 1.0 + i * 0.1);
        writeGz(p, text);
        std::string bytes;
        {
            std::ifstream in(p, std::ios::binary);
            bytes.assign(std::istreambuf_iterator<char>(in), {});
        }
        std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 2);
        VERIFY_CONTAINS(errorOf<CarmenError>([&] { readAll(p); }), "cut.log.gz:");
        VERIFY_CONTAINS(errorOf<CarmenError>([&] { readAll(p); }), "truncated");
        std::string corrupt = bytes;
        for (std::size_t i = corrupt.size() / 3; i < corrupt.size() / 3 + 64; ++i)
            corrupt[i] ^= 0x5a;
        std::ofstream(p, std::ios::binary | std::ios::trunc) << corrupt;
        QVERIFY(!errorOf<CarmenError>([&] { readAll(p); }).empty());
    }

    // 6. A number no double holds (1e400) is an error naming the file, in every JSON reader.
    void jsonNumberOverflowNamesTheFile() {
        VERIFY_CONTAINS(
            errorOf<IoError>([&] { sessionFromJson(R"({"format": 1e400})", "s.augmap"); }),
            "s.augmap");
        const fs::path script = m_dir / "edits.json";
        std::ofstream(script) << R"({"actions":[{"t":1e400,"tool":"tile","at":[0,0]}]})";
        VERIFY_CONTAINS(errorOf<EditScriptError>([&] { loadEditScript(script.string()); }),
                        script.string());
        const fs::path scenario = m_dir / "scenario.json";
        std::ofstream(scenario) << R"({"name": 1e400})";
        VERIFY_CONTAINS(errorOf<ScenarioError>([&] { loadScenario(scenario.string()); }),
                        scenario.string());
        // All of them are InputErrors.
        QVERIFY_THROWS_EXCEPTION(InputError, loadEditScript(script.string()));
        QVERIFY_THROWS_EXCEPTION(InputError, loadScenario(scenario.string()));
    }

    // 7. Absurd dimensions are refused even when the product is zero.
    void zeroCellGridWithHugeSideIsRefused() {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, DirtyTiles(0, 2147483647, 256));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, DirtyTiles(10, 10, 0));
        VERIFY_CONTAINS(errorOf<IoError>([&] {
                            gridMessageFromJson(
                                R"({"info":{"resolution":0.05,"width":0,"height":2147483647,
                    "origin":{"position":{"x":0,"y":0}}},"data":[]})",
                                "z.json");
                        }),
                        "z.json: /info/height");
    }

    // 8. Map images: devices and FIFOs are refused at once, and a header claiming a huge image
    // in any format is refused before decoding.
    void hostileMapImagesAreRefused() {
        const auto yaml = [&](const std::string& name, const std::string& image) {
            const fs::path y = m_dir / name;
            std::ofstream(y) << "image: " << image
                             << "\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                                "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
            return y;
        };
        const auto t0 = std::chrono::steady_clock::now();
        VERIFY_CONTAINS(errorOf<IoError>([&] { loadMap(yaml("zero.yaml", "/dev/zero")); }),
                        "not a regular file");
        const fs::path fifo = m_dir / "fifo.pgm";
        QCOMPARE(::mkfifo(fifo.c_str(), 0600), 0);
        VERIFY_CONTAINS(errorOf<IoError>([&] { loadMap(yaml("fifo.yaml", "fifo.pgm")); }),
                        "not a regular file");
        QVERIFY(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5));
        // A BMP header claiming 30000 x 30000 pixels (118 bytes).
        std::string bmp(118, '\0');
        bmp[0] = 'B';
        bmp[1] = 'M';
        const auto le32 = [&](std::size_t o, std::uint32_t v) {
            for (int i = 0; i < 4; ++i) bmp[o + i] = static_cast<char>((v >> (8 * i)) & 0xff);
        };
        le32(2, 118);
        le32(10, 54);
        le32(14, 40);
        le32(18, 30000);
        le32(22, 30000);
        bmp[26] = 1;
        bmp[28] = 8;
        std::ofstream(m_dir / "big.bmp", std::ios::binary) << bmp;
        VERIFY_CONTAINS(errorOf<IoError>([&] { loadMap(yaml("bmp.yaml", "big.bmp")); }),
                        "30000 x 30000");
        // Formats without a known header are refused rather than handed to OpenCV.
        std::ofstream(m_dir / "x.img", std::ios::binary) << std::string(64, 'x');
        VERIFY_CONTAINS(errorOf<IoError>([&] { loadMap(yaml("x.yaml", "x.img")); }),
                        "unsupported image format");
    }

    // 9. A fully edited grid is stored as compactly as the grid, and merges as Table I says.
    void denseEditLayerIsCompact() {
        const GridInfo info{0.05, -3.0, 2.0, 500, 300};
        OccupancyGrid u(info, kEditOccupied);
        for (int x = 0; x < 500; ++x) u.set({x, 7}, kEditFree);
        u.set({5, 5}, kEditNone);
        const EditLayer layer = EditLayer::fromGrid(u);
        QCOMPARE(layer.size(), info.cellCount() - 1);
        QVERIFY2(layer.memoryBytes() <= info.cellCount() + 4096,
                 std::to_string(layer.memoryBytes()).c_str());
        QCOMPARE(layer.get(info.toWorldCell({3, 7})), kEditFree);
        QCOMPARE(layer.get(info.toWorldCell({5, 5})), kEditNone);
        // Same content as the sparse layer the cell-by-cell way builds; toGrid round-trips.
        EditLayer sparse(info.resolution);
        for (const auto& [w, v] : layer.cells()) sparse.set(w, v);
        QVERIFY(sparse == layer);
        QCOMPARE(layer.toGrid(info).data(), u.data());
        // Edits beyond the block go to the sparse part; changes inside it update the count.
        EditLayer mixed = layer;
        mixed.set({1'000'000, 5}, kEditOccupied);
        mixed.set(info.toWorldCell({0, 0}), kEditNone);
        QCOMPARE(mixed.size(), layer.size());
        QCOMPARE(mixed.diffFrom(layer).size(), std::size_t(2));
        Merger merger;
        merger.setEdits(layer);
        OccupancyGrid g(info, 0);
        g.set({3, 7}, 100);
        const MergeResult r = merger.merge(g, false);
        QCOMPARE(r.edited_count, info.cellCount() - 1);
        QVERIFY(r.edited.empty());
        QCOMPARE(r.m.at({3, 7}), std::int8_t(0));
        QCOMPARE(r.h.at({3, 7}), std::int8_t(-100));
        QCOMPARE(r.m.at({1, 1}), std::int8_t(100));
        QCOMPARE(r.m.at({5, 5}), std::int8_t(0));
        QCOMPARE(merger.merge(g).edited.size(), info.cellCount() - 1);
    }

    // 10. Log timestamps: going back is warned about with the line and kept monotonic; absurd
    // stamps are not taken.
    void logTimestampsAreNotTrusted() {
        const fs::path p = m_dir / "time.log";
        std::ofstream(p) << flaser(0, 0, 100.0) << flaser(0, 0, 101.0) << flaser(0, 0, 50.0)
                         << flaser(0, 0, 1e300) << flaser(0, 0, 102.0);
        const Read r = readAll(p);
        QCOMPARE(r.stamps, (std::vector<double>{100.0, 101.0, 101.0, 102.0}));
        QVERIFY(anyContains(r.warnings, "time.log:3: FLASER: timestamp goes back 51"));
        QVERIFY(anyContains(r.warnings, "time.log:4: FLASER: timestamp"));
        QCOMPARE(r.skipped, std::size_t(1));
    }

    // 11a. Temporaries of a killed writer are removed at the next write; a live one is not.
    void staleTemporariesAreRemoved() {
        const fs::path target = m_dir / "map.yaml";
        const fs::path stale = m_dir / ".map.yaml.tmp-0123456789abcdef0001";
        const fs::path live = m_dir / ".map.yaml.tmp-0123456789abcdef0002";
        const fs::path other = m_dir / ".other.yaml.tmp-0123456789abcdef0003";
        for (const fs::path& f : {stale, live, other}) {
            std::ofstream(f) << std::string(1000, 'x');
            fs::last_write_time(f, fs::file_time_type::clock::now() - std::chrono::hours(1));
        }
        const int fd = ::open(live.c_str(), O_RDONLY);
        QVERIFY(fd >= 0 && ::flock(fd, LOCK_EX) == 0);
        writeFileAtomic(target, "image: map.pgm\n");
        ::close(fd);
        QVERIFY(!fs::exists(stale));
        QVERIFY(fs::exists(live));
        QVERIFY(fs::exists(other));
    }

    // 11b. The journal does not replace an existing file that is not a journal.
    void journalKeepsForeignFiles() {
        const fs::path p = m_dir / "notes.txt";
        std::ofstream(p) << "my notes, no newline";
        VERIFY_CONTAINS(errorOf<IoError>([&] { EditJournal(p, 0.05); }),
                        "not an augmap edit journal");
        std::ifstream in(p);
        QCOMPARE(std::string(std::istreambuf_iterator<char>(in), {}),
                 std::string("my notes, no newline"));
        // A header torn by a crash is still started afresh.
        const fs::path torn = m_dir / "torn.journal";
        std::ofstream(torn) << "1a2b3c4d {\"augmap_edi";
        EditJournal j(torn, 0.05);
        QCOMPARE(j.nextSeq(), std::uint64_t(1));
    }

    // 12 (fuzzing the rosbridge decoders). A fragment claiming total = 1e6 reserved a table of
    // 1e6 parts (40 MB) before any part beyond the first arrived: 16 such frames of 60 bytes
    // each held 640 MB of one client's memory. Parts are now kept as they come.
    void fragmentTotalsReserveNothing() {
        ros::FragmentAssembler a(64u << 20, 16);
        const std::size_t before = heapInUse();
        for (int i = 0; i < 16; ++i)
            QVERIFY(!a.add({{"op", "fragment"}, {"id", "s" + std::to_string(i)}, {"data", "x"},
                            {"num", 0}, {"total", 1'000'000}}));
        const std::size_t held = heapInUse() - before;
        QVERIFY2(held < (1u << 20), (std::to_string(held) + " bytes held").c_str());
        VERIFY_CONTAINS(errorOf<ros::FrameError>([&] {
                            a.add({{"op", "fragment"}, {"id", "s16"}, {"data", "x"}, {"num", 0},
                                   {"total", 2}});
                        }),
                        "too many unfinished fragment sets");
        // Parts received out of order, and a repeated one, still give the text in order.
        ros::FragmentAssembler b(1000);
        QVERIFY(!b.add({{"id", "t"}, {"data", "cd"}, {"num", 1}, {"total", 3}}));
        QVERIFY(!b.add({{"id", "t"}, {"data", "cd"}, {"num", 1}, {"total", 3}}));
        QVERIFY(!b.add({{"id", "t"}, {"data", "ef"}, {"num", 2}, {"total", 3}}));
        QCOMPARE(b.add({{"id", "t"}, {"data", "ab"}, {"num", 0}, {"total", 3}}).value_or(""),
                 std::string("abcdef"));
        QCOMPARE(b.pending(), std::size_t(0));
        // Every part counts its overhead: 20 empty parts of a set go past 1000 bytes.
        ros::FragmentAssembler c(1000);
        std::string error;
        for (int i = 0; i < 20 && error.empty(); ++i)
            error = errorOf<ros::FrameError>(
                [&] { c.add({{"id", "e"}, {"data", ""}, {"num", i}, {"total", 100}}); });
        VERIFY_CONTAINS(error, "larger than the limit of 1000 bytes");
        QCOMPARE(c.pending(), std::size_t(0));
    }

    // 13 (fuzzing the rosbridge decoders). An OccupancyGrid published by a UI with a resolution
    // of 1e-9 m, a side of 2^25 cells (and height 0: no data needed) or an origin of 1e300 got
    // through readOccupancyGrid to the OccupancyGrid constructor, whose invalid_argument no link
    // catches: the server's thread ended the app. It is now a MessageError naming the field.
    void rosbridgeGridGeometryIsAMessageError() {
        const auto grid = [](double resolution, int width, int height, double ox) {
            nlohmann::json msg = {
                {"header", {{"stamp", {{"secs", 1}, {"nsecs", 0}}}, {"frame_id", "map"}}},
                {"info",
                 {{"resolution", resolution},
                  {"width", width},
                  {"height", height},
                  {"origin", {{"position", {{"x", ox}, {"y", 0.0}}}}}}},
                {"data", std::vector<int>(static_cast<std::size_t>(width) * height, 0)}};
            return errorOf<ros::MessageError>([&] { ros::readOccupancyGrid(msg); });
        };
        VERIFY_CONTAINS(grid(1e-9, 1, 1, 0.0), "info resolution 1e-09 is outside");
        VERIFY_CONTAINS(grid(0.05, 1 << 25, 0, 0.0), "info size 33554432 x 0 is outside");
        VERIFY_CONTAINS(grid(0.05, 2, 2, 1e300), "is more than");
        QCOMPARE(grid(0.05, 2, 2, 1.0), std::string());  // a sane grid still reads
    }

    // 14 (fuzz_rosbridge_json, first 30 s). A text frame holding a number beyond double, such
    // as {"op":"publish","msg":{"x":1e400}}, threw nlohmann's out_of_range.406 out of
    // parseJsonFrame, which the server and the client catch only as FrameError: a 30-byte frame
    // from any websocket client ended the app. It is now a FrameError like any malformed JSON.
    void rosbridgeNumberOverflowIsAFrameError() {
        for (const char* text : {R"({"op":"publish","topic":"/Edited_map","msg":{"x":1e400}})",
                                 R"({"op":"publish","msg":{"data":[0,1e400]}})", R"({"id":-1e999})"})
            VERIFY_CONTAINS(errorOf<ros::FrameError>([&] { ros::parseJsonFrame(text); }),
                            "number overflow");
    }
};

QTEST_GUILESS_MAIN(TstHostileInput)
#include "tst_hostile_input.moc"
