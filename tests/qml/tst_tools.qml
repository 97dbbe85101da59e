import QtQuick
import QtQuick.Controls
import QtTest
import Augmap.Core
import Augmap.Ui
import Augmap.Test

// The toolbar and the tools on a known synthetic map (no simulator): zoom buttons change the
// scale, tool buttons and the actions' single-key shortcuts switch the grid's tool (the one
// definition of each key, shown in the tooltip and the menu item), and each tool's edits are
// checked cell by cell and on the drawn pixels.
Item {
    id: root
    width: 1100
    height: 700

    // Only for its edit layer and keepout zone (no run is started); emptied before each test.
    SessionController { id: session }
    SyntheticMap { id: maps }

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
        editLayer: session.editLayer
        keepoutLayer: session.keepoutLayer
    }
    Menu {
        id: toolsMenu
        AppMenuItem { id: unknownMenuItem; action: toolbar.acts.unknownTool }
    }

    TestCase {
        name: "Tools"
        when: windowShown

        // 400 x 240 cells at 5 cm: known area x 100..299, y 60..179, walls at x = 100, 139,
        // 179, ... and y = 60, 99, 139, 179; unknown padding round it.
        property var map: null

        function init() {
            session.editLayer.clearAll();
            session.keepoutLayer.clearAll();
            map = maps.rooms(400, 240, 0.05, -5.0, -3.0);
            grid.snapshot = map;
            grid.brushRadius = 0;
            grid.tool = TileGridItem.Add;
            grid.fitMap();
            settle();
        }

        // Every tile drawn as the map and edits are now.
        function settle() {
            tryCompare(grid, "tilesPending", 0, 5000);  // grabImage renders what is synced
        }
        function colourAt(cx, cy) {
            settle();
            const p = grid.itemPointOfCell(cx, cy);
            return grabImage(grid).pixel(Math.floor(p.x), Math.floor(p.y));
        }
        function sameColour(a, b) {
            return Math.abs(a.r - b.r) < 0.02 && Math.abs(a.g - b.g) < 0.02 && Math.abs(a.b - b.b) < 0.02;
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

        // Each tool's key is its action's shortcut: pressing it selects the tool (the grid has
        // no key map of its own), and the tooltip and the menu item show the same key.
        function test_toolKeysComeFromTheActions() {
            const a = toolbar.acts;
            const tools = [[a.unknownTool, "unknownTool"], [a.measureTool, "measureTool"],
                           [a.addTool, "addTool"], [a.deleteTool, "deleteTool"],
                           [a.lineTool, "lineTool"], [a.rectTool, "rectTool"],
                           [a.eraseTool, "eraseTool"], [a.revertTool, "revertTool"],
                           [a.keepoutTool, "keepoutTool"], [a.poseTool, "poseTool"],
                           [a.panTool, "panTool"], [a.closureTool, "closureTool"]];
            grid.forceActiveFocus();
            for (const [action, name] of tools) {
                const key = String(action.shortcut);
                compare(key.length, 1, name + " has a single-key shortcut");
                keyClick(key.toLowerCase());
                compare(grid.tool, action.tool, "key " + key + " selects " + name);
                const button = findChild(toolbar, name);
                verify(button.tip.indexOf("(" + key + ")") >= 0, name + " tooltip: " + button.tip);
            }
            compare(unknownMenuItem.shortcutText, "U");
            const label = findChild(unknownMenuItem, "shortcutLabel");
            toolsMenu.open();
            tryVerify(() => label && label.visible, 2000, "the open menu shows the key");
            compare(label.text, "U");
            toolsMenu.close();
        }

        function test_panToolDragMovesTheView() {
            grid.tool = TileGridItem.Pan;
            const x0 = grid.viewX;
            mouseDrag(grid, 300, 300, -100, 0);
            verify(grid.viewX > x0, "dragging left shows more to the right");
            compare(session.editLayer.count, 0);  // panning never edits
        }

        function test_lineAndRectAreOneUndoStepEach() {
            grid.scale = grid.scale * 2;
            const p = cellPoint(g => g === 0);
            verify(p !== null);
            grid.tool = TileGridItem.Line;
            mouseDrag(grid, p.x, p.y, 60, 0);
            const afterLine = session.editLayer.count;
            verify(afterLine >= 60 / grid.scale - 1, "one cell per cell along the line: " + afterLine);
            compare(grid.editValueAt(p.cx, p.cy), 100);
            verify(sameColour(colourAt(p.cx, p.cy), MapPalette.added), "the line is drawn as added cells");
            grid.tool = TileGridItem.Rect;
            mouseDrag(grid, p.x, p.y + 20, 30, 30);
            verify(session.editLayer.count > afterLine + 4);
            session.editLayer.undo();
            compare(session.editLayer.count, afterLine);
            session.editLayer.undo();
            compare(session.editLayer.count, 0);
            verify(sameColour(colourAt(p.cx, p.cy), MapPalette.free), "undone: free again");
        }

        function test_eraseAndRevert() {
            const w = grid.itemPointOfCell(139, 80);  // an inner wall of the first room
            const occ = {x: w.x, y: w.y, cx: 139, cy: 80};
            compare(grid.robotValueAt(occ.cx, occ.cy), 100);
            grid.tool = TileGridItem.Erase;
            verify(grid.applyDrag(occ.x - 8, occ.y - 8, occ.x + 8, occ.y + 8) > 0);
            compare(grid.editValueAt(occ.cx, occ.cy), -100);
            verify(sameColour(colourAt(occ.cx, occ.cy), MapPalette.deleted), "erased wall drawn as deleted");
            grid.tool = TileGridItem.Revert;
            mouseDrag(grid, occ.x - 10, occ.y - 10, 20, 20);
            compare(grid.editValueAt(occ.cx, occ.cy), 0);
            verify(sameColour(colourAt(occ.cx, occ.cy), MapPalette.occupied), "reverted: the wall again");
        }

        function test_brushPaintsADisc() {
            // Cell (120, 80) lies in the first room, free cells all round it.
            const p = grid.itemPointOfCell(120, 80);
            grid.panBy(p.x - grid.width / 2, p.y - grid.height / 2);
            grid.zoomAt(8 / grid.scale, grid.width / 2, grid.height / 2);
            const q = grid.itemPointOfCell(120, 80);
            verify(Math.abs(q.x - grid.width / 2) < 8 && Math.abs(q.y - grid.height / 2) < 8);
            grid.brushRadius = 0.1;  // 2 cells at 5 cm
            mouseClick(grid, q.x, q.y);
            const painted = session.editLayer.count;
            verify(painted >= 9 && painted <= 13, "a disc of radius 2 cells: " + painted);
            for (const [dx, dy] of [[0, 0], [1, 0], [0, -1], [-1, 1]])
                compare(grid.editValueAt(120 + dx, 80 + dy), 100, "in the disc: " + dx + ", " + dy);
            for (const [dx, dy] of [[3, 0], [0, 3], [2, 2]])
                compare(grid.editValueAt(120 + dx, 80 + dy), 0, "outside the disc: " + dx + ", " + dy);
            verify(sameColour(colourAt(121, 80), MapPalette.added));
            verify(sameColour(colourAt(123, 80), MapPalette.free));
        }

        // The pose tool asks for a correction at the pressed point, heading along the drag.
        function test_poseToolRequestsACorrection() {
            grid.tool = TileGridItem.Pose;
            const spy = Qt.createQmlObject('import QtTest; SignalSpy { signalName: "poseCorrectionRequested" }', root);
            spy.target = grid;
            const p = grid.itemPointOfCell(150, 120);
            mouseDrag(grid, p.x, p.y, 40, 0);
            compare(spy.count, 1);
            const [x, y, theta, stamp] = spy.signalArguments[0];
            fuzzyCompare(x, -5.0 + 150.5 * 0.05, 0.05);
            fuzzyCompare(y, -3.0 + 120.5 * 0.05, 0.05);
            fuzzyCompare(theta, 0, 0.05);  // dragged towards +x
            compare(stamp, 12.5);          // the time of the map shown
        }

        // New maps arrive while the operator drags a pose: the view holds the map the drag
        // started on, and shows the newest one when the drag ends.
        function test_viewHoldsStillUnderADrag() {
            grid.tool = TileGridItem.Pose;
            mousePress(grid, 300, 300);
            mouseMove(grid, 320, 300);
            const shown = grid.shownMapUpdates;
            let next = map;
            for (let k = 0; k < 3; ++k) {
                next = maps.withCell(next, 150 + k, 150, 100);
                grid.snapshot = next;
            }
            compare(grid.shownMapUpdates, shown);
            compare(grid.robotValueAt(150, 150), 0, "the held map");
            mouseMove(grid, 340, 300);
            mouseRelease(grid, 340, 300);
            verify(grid.shownMapUpdates > shown);
            compare(grid.robotValueAt(152, 150), 100, "the newest map");
        }

        function test_undoRedoButtons() {
            const p = cellPoint(g => g === 0);
            verify(p !== null);
            mouseClick(grid, p.x, p.y);
            compare(grid.editValueAt(p.cx, p.cy), 100);
            mouseClick(findChild(toolbar, "undoButton"));
            compare(grid.editValueAt(p.cx, p.cy), 0);
            mouseClick(findChild(toolbar, "redoButton"));
            compare(grid.editValueAt(p.cx, p.cy), 100);
        }
    }
}
