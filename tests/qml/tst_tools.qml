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
        run.mapperName: "odometry"
        run.speed: 0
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
        snapshot: session.viewMap
        editLayer: session.editLayer
        keepoutLayer: session.keepoutLayer
        onPoseCorrectionRequested: (x, y, theta, stamp) => session.correctPose(x, y, theta, stamp)
    }

    TestCase {
        name: "Tools"
        when: windowShown

        function initTestCase() {
            session.startScenario("lab");
            tryVerify(() => grid.hasMap && session.status.mapUpdates >= 10, 30000);
            session.run.paused = true;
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

        // Item point of the centre of the first robot cell satisfying pred, or null.
        function cellPoint(pred) {
            for (let cy = 2; cy < grid.mapHeight - 2; cy += 2)
                for (let cx = 2; cx < grid.mapWidth - 2; cx += 2) {
                    if (!pred(grid.robotValueAt(cx, cy))) continue;
                    const p = grid.itemPointOfCell(cx, cy);
                    if (p.x > 20 && p.y > 20 && p.x < grid.width - 20 && p.y < grid.height - 20) return {x: p.x, y: p.y, cx: cx, cy: cy};
                }
            return null;
        }

        function test_lineAndRectAreOneUndoStepEach() {
            grid.fitMap();
            grid.scale = grid.scale * 2;
            session.editLayer.clearAll();  // earlier tests' edits would absorb some line cells
            const before = session.editLayer.count;
            const p = cellPoint(g => g >= 0 && g < 20);
            verify(p !== null);
            grid.tool = TileGridItem.Line;
            grid.brushRadius = 0;
            mouseDrag(grid, p.x, p.y, 60, 0);
            const afterLine = session.editLayer.count;
            verify(afterLine - before >= 60 / grid.scale - 1, "one cell per cell along the line: " + (afterLine - before));
            compare(grid.editValueAt(p.cx, p.cy), 100);
            grid.tool = TileGridItem.Rect;
            mouseDrag(grid, p.x, p.y + 20, 30, 30);
            verify(session.editLayer.count > afterLine + 4);
            session.editLayer.undo();
            compare(session.editLayer.count, afterLine);
            session.editLayer.undo();
            compare(session.editLayer.count, before);
        }

        function test_eraseAndRevert() {
            grid.fitMap();
            const occ = cellPoint(g => g >= 60);
            verify(occ !== null);
            grid.tool = TileGridItem.Erase;
            compare(grid.applyDrag(occ.x - 8, occ.y - 8, occ.x + 8, occ.y + 8) > 0, true);
            compare(grid.editValueAt(occ.cx, occ.cy), -100);
            grid.tool = TileGridItem.Revert;
            mouseDrag(grid, occ.x - 10, occ.y - 10, 20, 20);
            compare(grid.editValueAt(occ.cx, occ.cy), 0);
        }

        function test_brushPaintsADisc() {
            grid.fitMap();
            // A free cell with free cells all around it, zoomed in on.
            let found = null;
            for (let cy = 4; cy < grid.mapHeight - 4 && !found; ++cy)
                for (let cx = 4; cx < grid.mapWidth - 4 && !found; ++cx) {
                    let ok = true;
                    for (let dy = -3; dy <= 3 && ok; ++dy)
                        for (let dx = -3; dx <= 3 && ok; ++dx) {
                            const g = grid.robotValueAt(cx + dx, cy + dy);
                            ok = g >= 0 && g < 20 && grid.editValueAt(cx + dx, cy + dy) === 0;
                        }
                    if (ok) found = {cx: cx, cy: cy};
                }
            verify(found !== null);
            const p = grid.itemPointOfCell(found.cx, found.cy);
            grid.panBy(p.x - grid.width / 2, p.y - grid.height / 2);
            grid.zoomAt(8 / grid.scale, grid.width / 2, grid.height / 2);
            const q = grid.itemPointOfCell(found.cx, found.cy);
            verify(Math.abs(q.x - grid.width / 2) < 8 && Math.abs(q.y - grid.height / 2) < 8);
            grid.tool = TileGridItem.Add;
            grid.brushRadius = 0.1;  // 2 cells at 5 cm
            const before = session.editLayer.count;
            mouseClick(grid, q.x, q.y);
            const painted = session.editLayer.count - before;
            verify(painted >= 9 && painted <= 13, "a disc of radius 2 cells: " + painted);
            grid.brushRadius = 0;
        }

        function test_poseToolSendsACorrection() {
            grid.fitMap();
            grid.tool = TileGridItem.Pose;
            const spy = Qt.createQmlObject('import QtTest; SignalSpy { signalName: "poseCorrectionRequested" }', root);
            spy.target = session;
            mouseDrag(grid, 300, 300, 40, 0);
            compare(spy.count, 1);
        }

        // The robot maps on while the operator drags a pose: the view holds the map the drag
        // started on, and shows the newer one when the drag ends.
        function test_viewHoldsStillUnderADrag() {
            grid.fitMap();
            session.liveView = true;
            grid.tool = TileGridItem.Pose;
            const spy = Qt.createQmlObject('import QtTest; SignalSpy { signalName: "poseCorrectionRequested" }', root);
            spy.target = session;
            mousePress(grid, 300, 300);
            mouseMove(grid, 320, 300);
            const shown = grid.shownMapUpdates;
            verify(shown > 0);
            session.run.paused = false;
            tryVerify(() => session.status.mapUpdates >= shown + 3, 10000);
            session.run.paused = true;
            wait(20);
            compare(grid.shownMapUpdates, shown);
            mouseMove(grid, 340, 300);
            mouseRelease(grid, 340, 300);
            compare(spy.count, 1);
            tryVerify(() => grid.shownMapUpdates > shown, 2000);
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
