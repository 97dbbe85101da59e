import QtQuick
import QtQuick.Controls
import QtTest
import Augmap.Core
import Augmap.Ui

// The toolbar: zoom buttons change the scale, tool buttons switch the grid's tool.
Item {
    id: root
    width: 1100
    height: 700

    SessionController {
        id: session
        mapperName: "odometry"
        speed: 0
    }
    MapToolBar {
        id: toolbar
        session: session
        grid: grid
        width: root.width
    }
    TileGridItem {
        id: grid
        anchors.top: toolbar.bottom
        anchors.left: parent.left
        anchors.right: parent.right
        anchors.bottom: parent.bottom
        session: session
    }

    TestCase {
        name: "Tools"
        when: windowShown

        function initTestCase() {
            session.startScenario("lab");
            tryVerify(() => grid.hasMap, 30000);
            session.paused = true;
        }

        function test_zoomButtons() {
            const zin = findChild(toolbar, "zoomInButton");
            const zout = findChild(toolbar, "zoomOutButton");
            verify(zin && zout);
            const s0 = grid.scale;
            mouseClick(zin);
            fuzzyCompare(grid.scale, s0 * 1.25, 1e-9);
            mouseClick(zout);
            mouseClick(zout);
            fuzzyCompare(grid.scale, s0 / 1.25, 1e-9);
        }

        function test_toolButtons() {
            mouseClick(findChild(toolbar, "panTool"));
            compare(grid.tool, TileGridItem.Pan);
            mouseClick(findChild(toolbar, "deleteTool"));
            compare(grid.tool, TileGridItem.Delete);
            mouseClick(findChild(toolbar, "addTool"));
            compare(grid.tool, TileGridItem.Add);
        }

        function test_panToolDragMovesTheView() {
            grid.tool = TileGridItem.Pan;
            const x0 = grid.viewX;
            const count = session.editLayer.count;
            mouseDrag(grid, 300, 300, -100, 0);
            verify(grid.viewX > x0, "dragging left shows more to the right");
            compare(session.editLayer.count, count);  // panning never edits
        }

        function test_undoRedoButtons() {
            grid.fitMap();
            grid.tool = TileGridItem.Add;
            let p = null;
            for (let y = 30; y < grid.height - 30 && !p; y += 9)
                for (let x = 30; x < grid.width - 30 && !p; x += 9) {
                    const c = grid.cellAtItemPoint(x, y);
                    const g = grid.robotValueAt(c.x, c.y);
                    if (g >= 0 && g < 20 && grid.editValueAt(c.x, c.y) === 0) p = {x: x, y: y, c: c};
                }
            verify(p !== null);
            mouseClick(grid, p.x, p.y);
            compare(grid.editValueAt(p.c.x, p.c.y), 100);
            mouseClick(findChild(toolbar, "undoButton"));
            compare(grid.editValueAt(p.c.x, p.c.y), 0);
            mouseClick(findChild(toolbar, "redoButton"));
            compare(grid.editValueAt(p.c.x, p.c.y), 100);
        }
    }
}
