#include <QtTest>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "io/map_picture.h"
#include "io/map_yaml.h"
#include "tst_io_helpers.h"

using namespace augmap;
namespace fs = std::filesystem;

using augmap::test::entries;
using augmap::test::put;
using augmap::test::slurp;

namespace {
// The IoError message of loading yaml, or "" if it loads.
std::string loadError(const fs::path& yaml) {
    return augmap::test::ioErrorOf([&] { loadMap(yaml); });
}
// A binary PGM written by hand; `top_first` lists the rows from the top of the image.
void writePgm(const fs::path& p, int w, int h, const std::vector<int>& top_first) {
    std::string s = "P5\n# test\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
    for (int v : top_first) s += static_cast<char>(static_cast<unsigned char>(v));
    put(p, s);
}
std::string yamlText(const std::string& image, const std::string& mode = "trinary",
                     const std::string& extra = "", const std::string& origin = "[-1.5, 2.0, 0.0]",
                     const std::string& free = "0.196", const std::string& occ = "0.65",
                     const std::string& negate = "0") {
    return "image: " + image + "\nresolution: 0.1\norigin: " + origin + "\nnegate: " + negate +
           "\noccupied_thresh: " + occ + "\nfree_thresh: " + free + "\nmode: " + mode + "\n" +
           extra;
}
bool hasIssue(const std::vector<MapIssue>& issues, const std::string& needle,
              MapIssue::Severity sev = MapIssue::Severity::Warning) {
    for (const MapIssue& i : issues)
        if (i.severity == sev && i.message.find(needle) != std::string::npos) return true;
    return false;
}
std::string dump(const std::vector<MapIssue>& issues) {
    std::string s;
    for (const MapIssue& i : issues) s += i.text() + "\n";
    return s;
}
#define QVERIFY_ISSUE(issues, needle, sev)  \
    QVERIFY2(hasIssue(issues, needle, sev), \
             (std::string(needle) + " not in:\n" + dump(issues)).c_str())

// A grid with every interesting value, asymmetric so that a row flip shows.
OccupancyGrid sampleGrid() {
    OccupancyGrid g(GridInfo{0.1, -1.5, 2.0, 5, 3}, 0);
    const int rows[3][5] = {{0, 100, -1, 10, 25},   // row 0 (bottom)
                            {26, 64, 65, 99, 0},    // row 1
                            {-1, -1, 100, 0, 50}};  // row 2 (top)
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x) g.set(x, y, static_cast<std::int8_t>(rows[y][x]));
    return g;
}
constexpr auto kWarn = MapIssue::Severity::Warning;
constexpr auto kError = MapIssue::Severity::Error;
}  // namespace

class TstMapYaml : public QObject {
    Q_OBJECT
    QTemporaryDir m_tmp;
    fs::path dir() const { return m_tmp.path().toStdString(); }

private slots:
    void trinarySaveWritesExactPixels() {
        const fs::path yaml = dir() / "tri.yaml";
        const auto warnings = saveMap(sampleGrid(), yaml);
        QVERIFY_ISSUE(warnings, "3 cells with values 26..64 are written as unknown (205)", kWarn);
        QVERIFY(fs::exists(dir() / "tri.pgm"));
        QVERIFY(slurp(dir() / "tri.pgm").rfind("P5", 0) == 0);
        const std::string y = slurp(yaml);
        AUGMAP_VERIFY_CONTAINS(y, "image: tri.pgm\n");
        AUGMAP_VERIFY_CONTAINS(y, "mode: trinary\n");
        AUGMAP_VERIFY_CONTAINS(y, "resolution: 0.1\n");
        AUGMAP_VERIFY_CONTAINS(y, "origin: [-1.5, 2, 0]\n");
        AUGMAP_VERIFY_CONTAINS(y, "negate: 0\n");
        AUGMAP_VERIFY_CONTAINS(y, "occupied_thresh: 0.65\n");
        AUGMAP_VERIFY_CONTAINS(y, "free_thresh: 0.196\n");
        const cv::Mat img = cv::imread((dir() / "tri.pgm").string(), cv::IMREAD_UNCHANGED);
        QCOMPARE(img.channels(), 1);
        QCOMPARE(img.cols, 5);
        QCOMPARE(img.rows, 3);
        const int expect[3][5] = {{205, 205, 0, 254, 205},  // top image row = grid row 2
                                  {205, 205, 0, 0, 254},
                                  {254, 0, 205, 254, 254}};  // bottom = grid row 0
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 5; ++c) QCOMPARE(int(img.at<std::uint8_t>(r, c)), expect[r][c]);
    }
    void trinaryRoundTrip() {
        const fs::path yaml = dir() / "tri.yaml";
        saveMap(sampleGrid(), yaml);
        const LoadedMap m = loadMap(yaml);
        QVERIFY2(m.issues.empty(), dump(m.issues).c_str());
        QCOMPARE(m.mode, MapMode::Trinary);
        QVERIFY(!m.negate);
        QCOMPARE(m.grid.info().resolution, 0.1);
        QCOMPARE(m.grid.info().origin_x, -1.5);
        QCOMPARE(m.grid.info().origin_y, 2.0);
        QCOMPARE(m.image, dir() / "tri.pgm");
        const int expect[3][5] = {{0, 100, -1, 0, 0}, {-1, -1, 100, 100, 0}, {-1, -1, 100, 0, -1}};
        for (int y = 0; y < 3; ++y)
            for (int x = 0; x < 5; ++x) QCOMPARE(int(m.grid.at(x, y)), expect[y][x]);
        // Saving the loaded map again gives the same map: unknown stays unknown.
        saveMap(m.grid, dir() / "tri2.yaml");
        QVERIFY(loadMap(dir() / "tri2.yaml").grid == m.grid);
    }
    void negatedTrinaryRoundTrip() {
        MapSaveOptions o;
        o.negate = true;
        const fs::path yaml = dir() / "neg.yaml";
        saveMap(sampleGrid(), yaml, o);
        AUGMAP_VERIFY_CONTAINS(slurp(yaml), "negate: 1\n");
        const cv::Mat img = cv::imread((dir() / "neg.pgm").string(), cv::IMREAD_UNCHANGED);
        QCOMPARE(int(img.at<std::uint8_t>(2, 0)), 1);    // free 254 inverted
        QCOMPARE(int(img.at<std::uint8_t>(2, 1)), 255);  // occupied 0 inverted
        QCOMPARE(int(img.at<std::uint8_t>(2, 2)), 50);   // unknown 205 inverted
        const LoadedMap m = loadMap(yaml);
        QVERIFY(m.negate);
        QVERIFY2(m.issues.empty(), dump(m.issues).c_str());
        QCOMPARE(int(m.grid.at(0, 0)), 0);
        QCOMPARE(int(m.grid.at(1, 0)), 100);
        QCOMPARE(int(m.grid.at(2, 0)), -1);
    }
    void scaleRoundTripIsLossless() {
        OccupancyGrid g(GridInfo{0.05, 3.0, -4.0, 17, 6}, 0);
        for (int i = 0; i < 102; ++i)
            g.mutableData()[static_cast<std::size_t>(i)] = static_cast<std::int8_t>(i - 1);
        for (bool negate : {false, true}) {
            MapSaveOptions o;
            o.mode = MapMode::Scale;
            o.negate = negate;
            const fs::path yaml = dir() / (negate ? "scale_neg.yaml" : "scale.yaml");
            const auto w = saveMap(g, yaml, o);
            QVERIFY2(w.empty(), dump(w).c_str());
            const fs::path png = dir() / (negate ? "scale_neg.png" : "scale.png");
            QVERIFY(fs::exists(png));
            const cv::Mat img = cv::imread(png.string(), cv::IMREAD_UNCHANGED);
            QCOMPARE(img.channels(), 4);
            QCOMPARE(int(img.at<cv::Vec4b>(5, 0)[3]), 0);  // cell (0,0) = -1: transparent
            QCOMPARE(int(img.at<cv::Vec4b>(5, 1)[0]), negate ? 0 : 255);  // value 0
            const LoadedMap m = loadMap(yaml);
            QCOMPARE(m.mode, MapMode::Scale);
            QVERIFY(m.grid == g);
            QVERIFY_ISSUE(m.issues, "not fully opaque load as unknown", kWarn);
        }
        MapSaveOptions pgm;
        pgm.mode = MapMode::Scale;
        pgm.image = "scale_bad.pgm";
        QVERIFY_THROWS_EXCEPTION(IoError, saveMap(g, dir() / "scale_bad.yaml", pgm));
        QVERIFY(!fs::exists(dir() / "scale_bad.yaml"));
        QVERIFY(!fs::exists(dir() / "scale_bad.pgm"));
    }
    void rawRoundTrip() {
        OccupancyGrid g(GridInfo{0.05, 0.0, 0.0, 10, 11}, 0);
        for (int i = 0; i < 110; ++i)
            g.mutableData()[static_cast<std::size_t>(i)] = static_cast<std::int8_t>(i % 102 - 1);
        MapSaveOptions o;
        o.mode = MapMode::Raw;
        const fs::path yaml = dir() / "raw.yaml";
        saveMap(g, yaml, o);
        const cv::Mat img = cv::imread((dir() / "raw.pgm").string(), cv::IMREAD_UNCHANGED);
        QCOMPARE(int(img.at<std::uint8_t>(10, 0)), 255);  // -1
        QCOMPARE(int(img.at<std::uint8_t>(10, 5)), 4);
        const LoadedMap m = loadMap(yaml);
        QCOMPARE(m.mode, MapMode::Raw);
        QVERIFY(m.grid == g);
    }
    void nav2Semantics() {
        // Grey levels from a hand-written PGM, against nav2's rules with thresholds 0.25 / 0.65.
        // p = (255 - v) / 255: 0 -> 1, 89 -> 0.651, 90 -> 0.647, 191 -> 0.251, 192 -> 0.247, 255 ->
        // 0.
        writePgm(dir() / "levels.pgm", 6, 2,
                 {0, 89, 90, 191, 192, 255, 255, 255, 255, 255, 255, 0});
        put(dir() / "tri_levels.yaml", yamlText("levels.pgm", "trinary", "", "[0, 0, 0]", "0.25"));
        LoadedMap m = loadMap(dir() / "tri_levels.yaml");
        const int tri[6] = {100, 100, -1, -1, 0, 0};
        for (int x = 0; x < 6; ++x) QCOMPARE(int(m.grid.at(x, 1)), tri[x]);  // top row -> row 1
        QCOMPARE(int(m.grid.at(5, 0)), 100);
        QVERIFY_ISSUE(m.issues, "2 pixels with grey levels other than 205 (e.g. 90, 191)", kWarn);

        put(dir() / "scale_levels.yaml", yamlText("levels.pgm", "scale", "", "[0, 0, 0]", "0.25"));
        m = loadMap(dir() / "scale_levels.yaml");
        // In between: rint(100 (p - 0.25) / 0.4): 90 -> p 0.647 -> 99; 191 -> p 0.251 -> 0.
        const int scale[6] = {100, 100, 99, 0, 0, 0};
        for (int x = 0; x < 6; ++x) QCOMPARE(int(m.grid.at(x, 1)), scale[x]);

        writePgm(dir() / "raw_levels.pgm", 4, 1, {0, 57, 100, 101});
        put(dir() / "raw_levels.yaml",
            yamlText("raw_levels.pgm", "raw", "", "[0, 0, 0]", "0.25", "0.65", "1"));
        m = loadMap(dir() / "raw_levels.yaml");
        const int raw[4] = {0, 57, 100, -1};
        for (int x = 0; x < 4; ++x) QCOMPARE(int(m.grid.at(x, 0)), raw[x]);
        QVERIFY_ISSUE(m.issues, "negate is ignored in raw mode", kWarn);

        // Colour is averaged: (30 + 60 + 90) / 3 = 60 -> p 0.765 -> occupied;
        // (250 + 250 + 220) / 3 = 240 -> p 0.059 -> free.
        cv::Mat colour(1, 2, CV_8UC3);
        colour.at<cv::Vec3b>(0, 0) = {30, 60, 90};
        colour.at<cv::Vec3b>(0, 1) = {250, 250, 220};
        cv::imwrite((dir() / "colour.png").string(), colour);
        put(dir() / "colour.yaml", yamlText("colour.png"));
        m = loadMap(dir() / "colour.yaml");
        QCOMPARE(int(m.grid.at(0, 0)), 100);
        QCOMPARE(int(m.grid.at(1, 0)), 0);
        QVERIFY(m.issues.empty());

        // 16-bit grey is scaled like 8-bit.
        cv::Mat deep(1, 2, CV_16UC1);
        deep.at<std::uint16_t>(0, 0) = 0;
        deep.at<std::uint16_t>(0, 1) = 205 * 257;
        cv::imwrite((dir() / "deep.png").string(), deep);
        put(dir() / "deep.yaml", yamlText("deep.png"));
        m = loadMap(dir() / "deep.yaml");
        QCOMPARE(int(m.grid.at(0, 0)), 100);
        QCOMPARE(int(m.grid.at(1, 0)), -1);
    }
    void alphaChannel() {
        // Opaque 205 and a transparent 254.
        cv::Mat rgba(1, 2, CV_8UC4);
        rgba.at<cv::Vec4b>(0, 0) = {205, 205, 205, 255};
        rgba.at<cv::Vec4b>(0, 1) = {254, 254, 254, 0};
        cv::imwrite((dir() / "alpha.png").string(), rgba);
        // Trinary (nav2): alpha is averaged in: (3 * 205 + 255) / 4 = 217.5 -> p 0.147 -> free;
        // (3 * 254 + 0) / 4 = 190.5 -> p 0.253 -> unknown.
        put(dir() / "alpha_tri.yaml", yamlText("alpha.png"));
        LoadedMap m = loadMap(dir() / "alpha_tri.yaml");
        QCOMPARE(int(m.grid.at(0, 0)), 0);
        QCOMPARE(int(m.grid.at(1, 0)), -1);
        QVERIFY_ISSUE(m.issues, "alpha channel: in trinary mode nav2 averages it", kWarn);
        // Scale: not fully opaque -> unknown; opaque 205 -> p 0.196 -> rint(100 * 0.196 / 0.454)...
        put(dir() / "alpha_scale.yaml", yamlText("alpha.png", "scale", "", "[0, 0, 0]", "0.1"));
        m = loadMap(dir() / "alpha_scale.yaml");
        QCOMPARE(int(m.grid.at(1, 0)), -1);
        QCOMPARE(int(m.grid.at(0, 0)), 17);  // rint((0.19608 - 0.1) / 0.55 * 100)
        QVERIFY_ISSUE(m.issues, "not fully opaque load as unknown", kWarn);
    }
    void lintOnLoad() {
        writePgm(dir() / "small.pgm", 2, 1, {0, 254});
        // Origin with 2 values: an error on its line.
        put(dir() / "origin2.yaml", yamlText("small.pgm", "trinary", "", "[1.0, 2.0]"));
        const std::string err = loadError(dir() / "origin2.yaml");
        AUGMAP_VERIFY_CONTAINS(err, "origin2.yaml:3: origin must have 3 values [x, y, yaw], not 2");
        QVERIFY_ISSUE(lintMap(dir() / "origin2.yaml"), "origin must have 3 values", kError);
        // Thresholds swapped: a warning in trinary, an error in scale.
        put(dir() / "swap.yaml", yamlText("small.pgm", "trinary", "", "[0,0,0]", "0.7", "0.3"));
        QVERIFY_ISSUE(loadMap(dir() / "swap.yaml").issues,
                      "free_thresh 0.7 is not below occupied_thresh 0.3", kWarn);
        put(dir() / "swap_scale.yaml", yamlText("small.pgm", "scale", "", "[0,0,0]", "0.7", "0.3"));
        AUGMAP_VERIFY_CONTAINS(loadError(dir() / "swap_scale.yaml"),
                               "swap_scale.yaml:6: free_thresh 0.7 is not below");
        // Outside [0, 1].
        put(dir() / "range.yaml", yamlText("small.pgm", "trinary", "", "[0,0,0]", "0.1", "1.5"));
        QVERIFY_ISSUE(loadMap(dir() / "range.yaml").issues, "occupied_thresh 1.5 is outside [0, 1]",
                      kWarn);
        // Yaw.
        put(dir() / "yaw.yaml", yamlText("small.pgm", "trinary", "", "[0, 0, 0.5]"));
        const LoadedMap yawed = loadMap(dir() / "yaw.yaml");
        QCOMPARE(yawed.yaw, 0.5);
        QVERIFY_ISSUE(yawed.issues, "origin yaw is 0.5 rad; augmap grids are axis-aligned", kWarn);
        // Unknown key, and the nav2 saver's free_thresh 0.25 that turns 205 into free.
        writePgm(dir() / "unk.pgm", 2, 1, {205, 205});
        put(dir() / "nav2.yaml",
            yamlText("unk.pgm", "trinary", "occupied_threshold: 0.6\n", "[0,0,0]", "0.25"));
        const LoadedMap nav2 = loadMap(dir() / "nav2.yaml");
        QCOMPARE(int(nav2.grid.at(0, 0)), 0);
        QVERIFY_ISSUE(nav2.issues, "unknown key 'occupied_threshold' is ignored", kWarn);
        QVERIFY_ISSUE(nav2.issues, "2 pixels of the unknown grey 205 load as free", kWarn);
        // Image missing; image outside the folder.
        put(dir() / "missing.yaml", yamlText("nothere.pgm"));
        AUGMAP_VERIFY_CONTAINS(loadError(dir() / "missing.yaml"),
                               "nothere.pgm: image file does not exist");
        put(dir() / "outside.yaml", yamlText("../elsewhere/map.pgm"));
        const auto out = lintMap(dir() / "outside.yaml");
        QVERIFY_ISSUE(out, "image path '../elsewhere/map.pgm' leaves the YAML's folder", kWarn);
        QVERIFY_ISSUE(out, "image file does not exist", kError);
        put(dir() / "absolute.yaml", yamlText((dir() / "small.pgm").string()));
        QVERIFY_ISSUE(loadMap(dir() / "absolute.yaml").issues, "leaves the YAML's folder", kWarn);
        // Missing and mistyped fields, all listed by the lint.
        put(dir() / "fields.yaml",
            "image: small.pgm\nresolution: fine\nmode: fancy\nnegate: maybe\n");
        const auto f = lintMap(dir() / "fields.yaml");
        QVERIFY_ISSUE(f, "resolution must be a number", kError);
        QVERIFY_ISSUE(f, "origin is missing", kError);
        QVERIFY_ISSUE(f, "mode must be trinary, scale or raw", kError);
        QVERIFY_ISSUE(f, "negate must be 0 or 1", kError);
        QVERIFY_ISSUE(f, "free_thresh is missing", kError);
        AUGMAP_VERIFY_CONTAINS(loadError(dir() / "fields.yaml"),
                               "fields.yaml:2: resolution must be a number");
        put(dir() / "res0.yaml", yamlText("small.pgm") + "resolution: 0\n");
        AUGMAP_VERIFY_CONTAINS(loadError(dir() / "res0.yaml"),
                               "res0.yaml:8: resolution appears twice (first on line 2)");
        // A clean map has no issues.
        put(dir() / "clean.yaml", yamlText("small.pgm"));
        QVERIFY(lintMap(dir() / "clean.yaml").empty());
    }
    void badInput() {
        // Unreadable / malformed YAML.
        AUGMAP_VERIFY_CONTAINS(loadError(dir() / "absent.yaml"),
                               "absent.yaml: cannot open: No such file");
        put(dir() / "broken.yaml", "image: a.pgm\nresolution: [0.05\norigin: [0, 0, 0]\n");
        const std::string broken = loadError(dir() / "broken.yaml");
        AUGMAP_VERIFY_CONTAINS(broken, "broken.yaml:");
        AUGMAP_VERIFY_CONTAINS(broken, "invalid YAML");
        put(dir() / "list.yaml", "- 1\n- 2\n");
        AUGMAP_VERIFY_CONTAINS(loadError(dir() / "list.yaml"), "is not a map_server YAML");
        put(dir() / "empty.yaml", "");
        AUGMAP_VERIFY_CONTAINS(loadError(dir() / "empty.yaml"), "is not a map_server YAML");
        // Truncated and corrupt images.
        writePgm(dir() / "trunc.pgm", 100, 100, std::vector<int>(5000, 254));
        put(dir() / "trunc.yaml", yamlText("trunc.pgm"));
        AUGMAP_VERIFY_CONTAINS(loadError(dir() / "trunc.yaml"),
                               "trunc.pgm: cannot decode the image");
        MapSaveOptions scale;
        scale.mode = MapMode::Scale;
        saveMap(sampleGrid(), dir() / "good.yaml", scale);
        const std::string png = slurp(dir() / "good.png");
        put(dir() / "cut.png", png.substr(0, png.size() / 2));
        put(dir() / "cut.yaml", yamlText("cut.png"));
        AUGMAP_VERIFY_CONTAINS(loadError(dir() / "cut.yaml"), "cut.png: cannot decode the image");
        put(dir() / "junk.png", "this is not an image at all");
        put(dir() / "junk.yaml", yamlText("junk.png"));
        AUGMAP_VERIFY_CONTAINS(loadError(dir() / "junk.yaml"), "junk.png: cannot decode the image");
        // Oversized: refused from the header, before decoding.
        put(dir() / "huge.pgm", "P5\n20000 10000\n255\n");
        put(dir() / "huge.yaml", yamlText("huge.pgm"));
        AUGMAP_VERIFY_CONTAINS(loadError(dir() / "huge.yaml"),
                               "huge.pgm: image is 20000 x 10000 pixels, more than the limit");
        std::string ihdr = png.substr(0, 33);
        for (int i = 16; i < 24; ++i) ihdr[static_cast<std::size_t>(i)] = static_cast<char>(0x7f);
        put(dir() / "huge.png", ihdr);
        put(dir() / "hugepng.yaml", yamlText("huge.png"));
        AUGMAP_VERIFY_CONTAINS(loadError(dir() / "hugepng.yaml"), "more than the limit");
    }
    void lintOnSaveAndFailedSaves() {
        const OccupancyGrid g = sampleGrid();
        MapSaveOptions o;
        o.yaw = 0.3;
        QVERIFY_ISSUE(lintMapSave(g, dir() / "y.yaml", o), "yaw 0.3 rad is written", kWarn);
        o = {};
        o.free_thresh = 0.25;  // nav2's saver default: 205 would reload as free
        QVERIFY_ISSUE(lintMapSave(g, dir() / "y.yaml", o),
                      "make unknown pixels (205, p = 0.196) reload as known", kError);
        o = {};
        o.free_thresh = 0.7;
        QVERIFY_ISSUE(lintMapSave(g, dir() / "y.yaml", o), "is not below occupied_thresh", kError);
        o = {};
        o.occupied_thresh = 1.2;
        QVERIFY_ISSUE(lintMapSave(g, dir() / "y.yaml", o), "occupied_thresh 1.2 is outside [0, 1]",
                      kError);
        o = {};
        o.image = "../up.pgm";
        QVERIFY_ISSUE(lintMapSave(g, dir() / "sub" / "y.yaml", o), "is outside the YAML's folder",
                      kWarn);
        o = {};
        o.image = "y.bmp";
        QVERIFY_ISSUE(lintMapSave(g, dir() / "y.yaml", o), "unsupported image format '.bmp'",
                      kError);
        OccupancyGrid h = g;
        h.set(0, 0, -100);
        QVERIFY_ISSUE(lintMapSave(h, dir() / "y.yaml"), "1 cells have values outside -1..100",
                      kWarn);
        QVERIFY_ISSUE(lintMapSave(OccupancyGrid(), dir() / "y.yaml"), "the map is empty", kError);

        // Errors: nothing is written.
        const auto before = entries(dir());
        o = {};
        o.free_thresh = 0.7;
        try {
            saveMap(g, dir() / "fail.yaml", o);
            QFAIL("no IoError");
        } catch (const IoError& e) {
            AUGMAP_VERIFY_CONTAINS(e.what(), "fail.yaml: free_thresh 0.7");
        }
        put(dir() / "afile", "x");
        QVERIFY_THROWS_EXCEPTION(IoError, saveMap(g, dir() / "afile" / "m.yaml"));
        // The YAML target is an existing folder: the image must not be left behind either.
        fs::create_directories(dir() / "dirmap.yaml" / "x");
        QVERIFY_THROWS_EXCEPTION(IoError, saveMap(g, dir() / "dirmap.yaml"));
        auto after = entries(dir());
        after.erase("afile");
        after.erase("dirmap.yaml");
        QCOMPARE(after, before);
        // Overwriting an existing map replaces both files.
        saveMap(g, dir() / "over.yaml");
        OccupancyGrid g2 = g;
        g2.set(0, 0, 100);
        saveMap(g2, dir() / "over.yaml");
        QVERIFY(loadMap(dir() / "over.yaml").grid.at(0, 0) == 100);
        // Image in a subfolder: named relative to the YAML.
        fs::create_directory(dir() / "img");
        o = {};
        o.image = "img/sub.pgm";
        saveMap(g, dir() / "sub.yaml", o);
        AUGMAP_VERIFY_CONTAINS(slurp(dir() / "sub.yaml"), "image: img/sub.pgm\n");
        QVERIFY(loadMap(dir() / "sub.yaml").issues.empty());
    }
    void picture() {
        OccupancyGrid g(GridInfo{0.1, 0.0, 0.0, 4, 2}, 0);
        g.set(1, 0, 100);
        g.set(2, 0, -1);
        g.set(3, 0, 59);
        g.set(0, 1, 60);
        g.set(1, 1, -100);
        EditLayer edits(0.1);
        edits.set(g.info().toWorldCell({2, 1}), kEditOccupied);
        edits.set(g.info().toWorldCell({3, 1}), kEditFree);
        edits.set(WorldCell{1000, 1000}, kEditOccupied);  // outside: ignored
        const fs::path png = dir() / "pic.png";
        writeMapPicture(g, png, &edits, 2);
        const cv::Mat img = cv::imread(png.string(), cv::IMREAD_COLOR);
        QCOMPARE(img.cols, 8);
        QCOMPARE(img.rows, 4);
        const auto rgb = [&](int cx, int cy) {  // grid cell -> RGB of its picture square
            const cv::Vec3b p = img.at<cv::Vec3b>((1 - cy) * 2 + 1, cx * 2 + 1);
            return std::vector<int>{p[2], p[1], p[0]};
        };
        QCOMPARE(rgb(0, 0), (std::vector<int>{255, 255, 255}));
        QCOMPARE(rgb(1, 0), (std::vector<int>{0, 0, 0}));
        QCOMPARE(rgb(2, 0), (std::vector<int>{205, 205, 205}));
        QCOMPARE(rgb(3, 0), (std::vector<int>{255, 255, 255}));
        QCOMPARE(rgb(0, 1), (std::vector<int>{0, 0, 0}));
        QCOMPARE(rgb(1, 1), (std::vector<int>{220, 40, 40}));
        QCOMPARE(rgb(2, 1), (std::vector<int>{40, 90, 230}));
        QCOMPARE(rgb(3, 1), (std::vector<int>{220, 40, 40}));
        writeMapPicture(g, dir() / "plain.png");
        QCOMPARE(cv::imread((dir() / "plain.png").string()).cols, 4);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, writeMapPicture(OccupancyGrid(), png));
        EditLayer coarse(0.2);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, writeMapPicture(g, png, &coarse));
        QVERIFY_THROWS_EXCEPTION(IoError, writeMapPicture(g, dir() / "pic.nonsense"));
    }
};

QTEST_APPLESS_MAIN(TstMapYaml)
#include "tst_map_yaml.moc"
