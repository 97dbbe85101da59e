// The one tool dispatcher: the app's tools (operatorAction) and the edit scripts (parsed
// actions) give the same changes through actionChanges, and the forced-unknown edit (-1).
#include <QtTest>

#include <nlohmann/json.hpp>
#include <set>
#include <utility>

#include "edit/edit_dispatch.h"
#include "edit/edit_script.h"
#include "merge/merger.h"

using namespace augmap;

namespace {

// 2 m x 2 m at 5 cm: free, a wall along row 20, unknown in the top-right quarter.
OccupancyGrid makeRobotMap() {
    OccupancyGrid g({0.05, 0.0, 0.0, 40, 40}, 0);
    for (int x = 0; x < 40; ++x) g.set(x, 20, 100);
    for (int y = 30; y < 40; ++y)
        for (int x = 30; x < 40; ++x) g.set(x, y, kUnknown);
    return g;
}

EditAction scriptAction(const char* action) {
    const nlohmann::json doc = {{"actions", {nlohmann::json::parse(action)}}};
    return parseEditScript(doc, "test.json").actions.at(0);
}

std::set<std::pair<std::pair<long long, long long>, int>> asSet(const std::vector<EditChange>& c) {
    std::set<std::pair<std::pair<long long, long long>, int>> out;
    for (const EditChange& e : c) out.insert({{e.cell.x, e.cell.y}, e.value});
    return out;
}

}  // namespace

class TstEditDispatch : public QObject {
    Q_OBJECT
private slots:
    // Each script tool and the app tool it stands for give identical changes.
    void appAndScriptToolsAgree_data() {
        QTest::addColumn<QString>("script");
        QTest::addColumn<int>("tool");
        QTest::addColumn<double>("x0");
        QTest::addColumn<double>("y0");
        QTest::addColumn<double>("x1");
        QTest::addColumn<double>("y1");
        QTest::addColumn<double>("radius");
        QTest::addColumn<bool>("alternate");
        QTest::addColumn<bool>("keepout");
        using T = OperatorTool;
        QTest::newRow("line")
            << R"({"t": 0, "tool": "line", "from": [0.3, 0.4], "to": [1.6, 1.3], "width": 0.2})"
            << int(T::Line) << 0.3 << 0.4 << 1.6 << 1.3 << 0.1 << false << false;
        QTest::newRow("line one cell")
            << R"({"t": 0, "tool": "line", "from": [0.3, 0.4], "to": [1.6, 0.6]})" << int(T::Line)
            << 0.3 << 0.4 << 1.6 << 0.6 << 0.0 << false << false;
        QTest::newRow("rect") << R"({"t": 0, "tool": "rect", "min": [0.2, 0.2], "max": [0.9, 1.4]})"
                              << int(T::Rect) << 0.9 << 1.4 << 0.2 << 0.2 << 0.0 << false << false;
        QTest::newRow("rect outline")
            << R"({"t": 0, "tool": "rect", "min": [0.2, 0.2], "max": [0.9, 1.4], "filled": false})"
            << int(T::Rect) << 0.2 << 0.2 << 0.9 << 1.4 << 0.0 << true << false;
        QTest::newRow("erase")
            << R"({"t": 0, "tool": "erase", "min": [0.1, 0.8], "max": [1.2, 1.3]})" << int(T::Erase)
            << 0.1 << 0.8 << 1.2 << 1.3 << 0.0 << false << false;
        QTest::newRow("revert")
            << R"({"t": 0, "tool": "revert", "min": [0.0, 0.0], "max": [1.0, 1.2]})"
            << int(T::Revert) << 0.0 << 0.0 << 1.0 << 1.2 << 0.0 << false << false;
        QTest::newRow("tile add") << R"({"t": 0, "tool": "tile", "at": [0.52, 0.33]})"
                                  << int(T::Add) << 0.52 << 0.33 << 0.52 << 0.33 << 0.0 << false
                                  << false;
        QTest::newRow("tile delete")
            << R"({"t": 0, "tool": "tile", "at": [0.62, 1.02], "value": "free"})" << int(T::Delete)
            << 0.62 << 1.02 << 0.62 << 1.02 << 0.0 << false << false;
        QTest::newRow("keepout brush")
            << R"({"t": 0, "tool": "brush", "at": [1.0, 1.0], "radius": 0.25})" << int(T::Keepout)
            << 1.0 << 1.0 << 1.0 << 1.0 << 0.25 << false << true;
        QTest::newRow("keepout erase")
            << R"({"t": 0, "tool": "brush", "at": [0.5, 0.5], "radius": 0.25, "value": "none"})"
            << int(T::Keepout) << 0.5 << 0.5 << 0.5 << 0.5 << 0.25 << true << true;
    }
    void appAndScriptToolsAgree() {
        QFETCH(QString, script);
        QFETCH(int, tool);
        QFETCH(double, x0);
        QFETCH(double, y0);
        QFETCH(double, x1);
        QFETCH(double, y1);
        QFETCH(double, radius);
        QFETCH(bool, alternate);
        QFETCH(bool, keepout);
        const OccupancyGrid g = makeRobotMap();
        // Edits in force: added cells, deleted wall cells, a forced-unknown cell, or a zone.
        EditLayer current(0.05);
        for (int x = 5; x < 25; x += 3) current.set(g.info().toWorldCell({x, 10}), 100);
        for (int x = 2; x < 30; x += 4) current.set(g.info().toWorldCell({x, 20}), -100);
        current.set(g.info().toWorldCell({12, 14}), -1);
        if (keepout) {
            current.clear();
            for (int x = 0; x < 40; ++x) current.set(g.info().toWorldCell({x, 10}), 100);
        }
        const auto app = actionChanges(
            operatorAction(static_cast<OperatorTool>(tool), {x0, y0}, {x1, y1}, radius, alternate),
            g, current);
        const auto scr = actionChanges(scriptAction(script.toUtf8().constData()), g, current);
        QVERIFY(!app.empty());
        QCOMPARE(asSet(app), asSet(scr));
        QCOMPARE(app.size(), asSet(app).size());  // one change per cell
    }

    // Add with the brush: the single-tile rule on every cell of the disc, nothing outside G.
    void addWithTheBrushIsTheTileRuleOnADisc() {
        const OccupancyGrid g = makeRobotMap();
        EditLayer current(0.05);
        current.set(g.info().toWorldCell({1, 20}), -100);  // my deletion of a wall cell
        const auto c =
            actionChanges(operatorAction(OperatorTool::Add, {0.075, 1.025}, {}, 0.1), g, current);
        for (const EditChange& e : c) {
            const CellIndex i = g.info().fromWorldCell(e.cell);
            QVERIFY(g.info().contains(i));
            // Free cells are added; on the wall only my deletion is dropped.
            QCOMPARE(int(e.value), g.at(i) >= kOccupiedThreshold ? 0 : 100);
        }
        const WorldCell mine = (*current.cells().begin()).first;
        QVERIFY(asSet(c).count({{mine.x, mine.y}, 0}));
        const auto one = actionChanges(operatorAction(OperatorTool::Add, {0.075, 0.525}, {}, 0.0),
                                       g, EditLayer(0.05));
        QCOMPARE(one.size(), std::size_t(1));
    }

    // Defect 6: a forced-unknown edit turns M and H unknown whatever G says.
    void forcedUnknownMakesMAndHUnknown() {
        const OccupancyGrid g = makeRobotMap();
        const auto c = actionChanges(operatorAction(OperatorTool::Unknown, {1.0, 1.0}, {}, 0.15), g,
                                     EditLayer(0.05));
        QVERIFY(c.size() >= 9);
        Merger merger;
        merger.applyChanges(c, 0.05);
        const MergeResult r = merger.merge(g);
        bool wall = false;
        for (const EditChange& e : c) {
            QCOMPARE(int(e.value), int(kEditUnknown));
            const CellIndex i = g.info().fromWorldCell(e.cell);
            wall |= g.at(i) >= kOccupiedThreshold;
            QCOMPARE(int(r.m.at(i)), -1);
            QCOMPARE(int(r.h.at(i)), -1);
        }
        QVERIFY2(wall, "the disc covers wall cells too");
        QCOMPARE(int(r.m.at(5, 5)), 0);  // elsewhere Table I as before
    }

    void poseMakesNoChanges() {
        const EditAction a = scriptAction(R"({"t": 0, "tool": "pose", "pose": [1.0, 1.0, 90]})");
        QVERIFY(actionChanges(a, makeRobotMap(), EditLayer(0.05)).empty());
    }
};

QTEST_APPLESS_MAIN(TstEditDispatch)
#include "tst_edit_dispatch.moc"
