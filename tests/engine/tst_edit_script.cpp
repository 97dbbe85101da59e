// Edit scripts: parsing, errors that name the file, action and field, and the player that
// applies due actions to a pipeline as changes and pose corrections.
#include <QtTest>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "edit/edit_script.h"
#include "pipeline/edit_script_player.h"
#include "pipeline/mapping_pipeline.h"
#include "pipeline/source_spec.h"
#include "test_data.h"

using namespace augmap;
using nlohmann::json;

namespace {

EditScript parse(const char* text) {
    return parseEditScript(json::parse(text), "script.json");
}

// The message of the EditScriptError that parsing `text` throws (empty if none).
QString errorOf(const char* text) {
    try {
        parse(text);
    } catch (const EditScriptError& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

}  // namespace

class TstEditScript : public QObject {
    Q_OBJECT
private slots:
    void parsesEveryToolSortedByTime() {
        const EditScript s = parse(R"({"frame": "map", "actions": [
            {"t": 5, "tool": "line", "from": [0, 0], "to": [1, 0], "width": 0.1},
            {"t": 1, "tool": "rect", "min": [0, 0], "max": [1, 1], "value": "free", "filled": false},
            {"t": 3, "tool": "erase", "polygon": [[0, 0], [1, 0], [0, 1]]},
            {"t": 3, "tool": "revert", "at": [2, 2], "radius": 0.5},
            {"t": 2, "tool": "brush", "at": [1, 1], "radius": 0.2, "value": "none"},
            {"t": 4, "tool": "tile", "at": [1, 2], "value": "free"},
            {"t": 0.5, "tool": "pose", "pose": [1, 2, 90]}]})");
        QVERIFY(s.map_frame);
        QCOMPARE(s.actions.size(), std::size_t(7));
        for (std::size_t i = 1; i < s.actions.size(); ++i)
            QVERIFY(s.actions[i - 1].t <= s.actions[i].t);
        QCOMPARE(s.actions[0].tool, EditTool::Pose);
        QVERIFY(std::abs(s.actions[0].pose.theta - std::numbers::pi / 2) < 1e-12);
        QCOMPARE(s.actions[1].tool, EditTool::Rect);
        QCOMPARE(s.actions[1].value, int(kEditFree));
        QVERIFY(!s.actions[1].filled);
        QCOMPARE(s.actions[2].value, int(kEditNone));
        // Equal times keep the file's order: erase (index 2) before revert (index 3).
        QCOMPARE(s.actions[3].tool, EditTool::Erase);
        QCOMPARE(s.actions[3].region, EditAction::Region::Polygon);
        QCOMPARE(s.actions[4].tool, EditTool::Revert);
        QCOMPARE(s.actions[4].region, EditAction::Region::Disc);
        QCOMPARE(s.actions[5].value, int(kEditFree));
        QCOMPARE(s.actions[6].width, 0.1);
        QCOMPARE(s.actions[6].index, std::size_t(0));
        QVERIFY(!parse(R"({"actions": []})").map_frame);
    }
    void errorsNameFileActionAndField() {
        const struct {
            const char* text;
            const char* expect;
        } cases[] = {
            {R"([1])", "script.json: the document must be an object, not array"},
            {R"({})", "script.json: /actions: is missing"},
            {R"({"actions": {}})", "/actions: must be an array, not object"},
            {R"({"actions": [], "extra": 1})", "/extra: unknown field"},
            {R"({"frame": "robot", "actions": []})", "/frame: expected \"world\" or \"map\""},
            {R"({"actions": [3]})", "/actions/0: must be an object, not number"},
            {R"({"actions": [{"tool": "line"}]})", "/actions/0/t: is missing"},
            {R"({"actions": [{"t": -1, "tool": "line"}]})", "/actions/0/t: must be >= 0"},
            {R"({"actions": [{"t": 1, "tool": "spray"}]})",
             "/actions/0/tool: unknown tool \"spray\""},
            {R"({"actions": [{"t": 1, "tool": "tile", "at": [0, 0]},
                             {"t": 1, "tool": "line", "from": [0], "to": [1, 1]}]})",
             "/actions/1/from: expected [x, y] in metres"},
            {R"({"actions": [{"t": 1, "tool": "rect", "min": [0, 0], "max": [1, 1], "value": "blue"}]})",
             "/actions/0/value: expected \"occupied\", \"free\" or \"none\", got \"blue\""},
            {R"({"actions": [{"t": 1, "tool": "tile", "at": [0, 0], "value": "none"}]})",
             "/actions/0/value: expected \"occupied\" or \"free\""},
            {R"({"actions": [{"t": 1, "tool": "erase"}]})", "/actions/0: give exactly one region"},
            {R"({"actions": [{"t": 1, "tool": "erase", "min": [0, 0], "max": [1, 1], "at": [0, 0]}]})",
             "/actions/0: give exactly one region"},
            {R"({"actions": [{"t": 1, "tool": "revert", "polygon": [[0, 0], [1, 1]]}]})",
             "/actions/0/polygon: expected at least 3 points"},
            {R"({"actions": [{"t": 1, "tool": "brush", "at": [0, 0], "radius": 0.1, "size": 2}]})",
             "/actions/0/size: unknown field"},
            {R"({"actions": [{"t": 1, "tool": "pose", "pose": [1, 2]}]})",
             "/actions/0/pose: expected [x, y, theta_deg]"},
            {R"({"actions": [{"t": 1, "tool": "line", "from": [0, 0], "to": [1, 1], "width": -1}]})",
             "/actions/0/width: must be a number in [0, 10000], not -1"},
        };
        for (const auto& c : cases) {
            const QString msg = errorOf(c.text);
            QVERIFY2(msg.contains(c.expect), qPrintable(QString(c.text) + " -> " + msg));
            QVERIFY2(msg.startsWith("script.json"), qPrintable(msg));
        }
    }
    void loadNamesTheFile() {
        const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                          ("tst_edit_script_" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir);
        const std::string bad = (dir / "bad.json").string();
        std::ofstream(bad) << "{\"actions\": [";
        QVERIFY_THROWS_EXCEPTION(EditScriptError, loadEditScript(bad));
        try {
            loadEditScript(bad);
        } catch (const EditScriptError& e) {
            QCOMPARE(e.file(), bad);
            QVERIFY(QString(e.what()).contains("invalid JSON"));
        }
        // A number no double holds: the file, the line and the field it is in.
        const std::string huge = (dir / "huge.json").string();
        std::ofstream(huge) << "{\"actions\": [\n {\"t\": 0, \"tool\": \"tile\", \"at\": [0, 0]},\n"
                               " {\"t\": 1, \"tool\": \"brush\", \"at\": [0, 1e400]}]}";
        try {
            loadEditScript(huge);
            QFAIL("1e400 accepted");
        } catch (const EditScriptError& e) {
            QCOMPARE(e.file(), huge);
            QCOMPARE(e.field(), std::string("/actions/1/at/1"));
            QCOMPARE(e.line(), 3);
            QVERIFY2(QString(e.what()).contains("number overflow"), e.what());
        }
        QVERIFY_THROWS_EXCEPTION(EditScriptError, loadEditScript((dir / "none.json").string()));
        const std::string good = (dir / "good.json").string();
        std::ofstream(good) << R"({"actions": [{"t": 0, "tool": "tile", "at": [0, 0]}]})";
        QCOMPARE(loadEditScript(good).actions.size(), std::size_t(1));
        std::filesystem::remove_all(dir);
    }
    void shippedScriptsParse() {
        for (const char* s : {"lab", "lab-low-high", "lab-clutter", "lab-slip", "lab-glass-skew"}) {
            const EditScript script = loadEditScript(
                test::sourcePath(std::string("resources/scenarios/edits/") + s + ".json"));
            QVERIFY(!script.actions.empty());
            QVERIFY(!script.map_frame);
        }
    }
    void actionsCarriedIntoTheMapFrame() {
        // The map frame starts at (1.5, 1.5) turned 90 deg in the script's frame.
        const Pose2D map_in_script{1.5, 1.5, std::numbers::pi / 2};
        const GridInfo info{0.05, -2.0, -2.0, 80, 80};
        const OccupancyGrid g(info, 0);
        const EditScript s = parse(R"({"actions": [
            {"t": 0, "tool": "rect", "min": [1.0, 1.75], "max": [2.0, 2.25]}]})");
        const auto c = actionChanges(s.actions[0], g, EditLayer(0.05), map_in_script.inverse());
        // 1 m along script x is 1 m along map -y: 10 cells across x, 20 along y.
        int x0 = 1 << 20, x1 = -x0, y0 = x0, y1 = -x0;
        for (const EditChange& e : c) {
            const CellIndex i = info.fromWorldCell(e.cell);
            x0 = std::min(x0, i.x), x1 = std::max(x1, i.x);
            y0 = std::min(y0, i.y), y1 = std::max(y1, i.y);
        }
        QCOMPARE(x1 - x0 + 1, 10);
        QCOMPARE(y1 - y0 + 1, 20);
        QVERIFY(std::abs(info.cellCenterX(x0) - 0.25 - 0.025) < 0.03);  // map x 0.25..0.75
        QVERIFY(std::abs(info.cellCenterY(y0) + 0.5 - 0.025) < 0.03);   // map y -0.5..0.5
        QCOMPARE(c.size(), std::size_t(200));
    }
    // A "closure" action is the app's Closure tool on the latest path pose: with the graph
    // mapper a manual closure through MappingPipeline::addManualClosure; ignored otherwise.
    void playerAddsAClosure() {
        const EditScript s = parse(R"({"frame": "map", "actions": [
            {"t": 1.0, "tool": "closure", "pose": [0.4, 0.1, 5]}]})");  // near the start
        QCOMPARE(s.actions[0].tool, EditTool::Closure);
        QVERIFY(std::abs(s.actions[0].pose.theta - 5.0 * std::numbers::pi / 180.0) < 1e-12);
        QVERIFY(errorOf(R"({"actions": [{"t": 1, "tool": "closure", "pose": [1, 2]}]})")
                    .contains("/actions/0/pose"));
        for (const auto kind : {SourceSpec::MapperKind::Graph, SourceSpec::MapperKind::Odometry}) {
            SourceSpec spec;
            spec.location = "lab";
            spec.mapper = kind;
            spec.scenario_dirs = {test::sourcePath("resources/scenarios")};
            std::unique_ptr<MappingPipeline> p = makePipeline(spec);
            std::optional<MapUpdate> u;
            // Far enough that the path has nodes beyond the latest one's chain neighbours.
            while (!p->finished() && (!u || u->stamp < 60.0))
                if (auto v = p->step()) u = std::move(v);
            QVERIFY(u);
            const std::size_t before = p->publish().closures.size();
            EditScriptPlayer player(s);
            QCOMPARE(player.applyDue(*p, u->robot.get(), u->stamp), std::size_t(1));
            const MapUpdate after = p->publish();
            if (kind == SourceSpec::MapperKind::Odometry) {
                QVERIFY(after.closures.empty());
                continue;
            }
            QCOMPARE(after.closures.size(), before + 1);
            QVERIFY(after.closures.back().kind == ClosureKind::Manual);
            QVERIFY(after.closures.back().enabled);
        }
    }

    void playerAppliesChangesAndReseedsThePose() {
        SourceSpec spec;
        spec.location = "lab";
        spec.particles = 4;
        spec.threads = 1;
        spec.scenario_dirs = {test::sourcePath("resources/scenarios")};
        std::unique_ptr<MappingPipeline> p = makePipeline(spec);
        std::optional<MapUpdate> u;
        while (!u || u->stamp < 2.0) u = p->step();
        EditScriptPlayer player(parse(R"({"frame": "map", "actions": [
            {"t": 1.0, "tool": "rect", "min": [1.0, 1.0], "max": [1.5, 1.5]},
            {"t": 1.0, "tool": "pose", "pose": [0.5, 0.2, 10]},
            {"t": 50.0, "tool": "tile", "at": [1.2, 1.2], "value": "free"}]})"));
        QCOMPARE(player.nextTime(), 1.0);
        // Between publications only pose actions would go: the rect waits for a G.
        QCOMPARE(player.applyDue(*p, nullptr, u->stamp), std::size_t(0));
        QCOMPARE(player.applyDue(*p, u->robot.get(), u->stamp), std::size_t(2));
        QCOMPARE(player.actionsApplied(), std::size_t(2));
        QCOMPARE(player.nextTime(), 50.0);
        // The rect reached the merger as changes: 10 x 10 cells, all in force.
        QVERIFY(p->merger().edits());
        QCOMPARE(p->merger().edits()->size(), std::size_t(100));
        QCOMPARE(player.cellsChanged(), std::size_t(100));
        QVERIFY(player.tileClicks() <= player.cellsChanged());
        QCOMPARE(*player.layer(), *p->merger().edits());
        // The filter re-seeded at the given pose (map frame): the next scan is matched from it.
        const std::size_t scans = p->scansProcessed();
        while (p->scansProcessed() == scans) p->step();
        const Pose2D at = p->mapper().pose();
        QVERIFY2(std::hypot(at.x - 0.5, at.y - 0.2) < 0.1,
                 qPrintable(QString("%1 %2").arg(at.x).arg(at.y)));
        QVERIFY(std::abs(normalizeAngle(at.theta - 10.0 * std::numbers::pi / 180.0)) < 0.05);
        std::optional<MapUpdate> next;
        for (int i = 0; i < 100; ++i) {
            std::optional<MapUpdate> v;
            while (!v) v = p->step();
            next = v;
        }
        const GridInfo& gi = next->merged->info();
        for (const auto& [w, v] : player.layer()->cells()) {
            QVERIFY(gi.contains(gi.fromWorldCell(w)));
            QCOMPARE(next->merged->at(gi.fromWorldCell(w)), std::int8_t(100));
        }
        QVERIFY(!player.done());
    }
};

QTEST_APPLESS_MAIN(TstEditScript)
#include "tst_edit_script.moc"
