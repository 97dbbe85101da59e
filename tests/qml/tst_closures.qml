import QtQuick
import QtTest
import Augmap.Core
import Augmap.Test

// The graph mapper's loop closures in the view (synthetic snapshots, software renderer): lines
// in the automatic and the operator's colours when the layer is on, none when it is off or the
// closure was removed; the Closure tool picks a place of the path and drags it (a request with
// the picked pose and where it was dropped), and a click on a line asks for its removal.
Item {
    id: root
    width: 400
    height: 400

    SyntheticMap { id: maps }
    TileGridItem {
        id: grid
        anchors.fill: parent
        tool: TileGridItem.Closure
        focus: true
    }
    SignalSpy { id: requested; target: grid; signalName: "closureRequested" }
    SignalSpy { id: removal; target: grid; signalName: "closureRemovalRequested" }

    TestCase {
        name: "Closures"
        when: windowShown

        // 400 x 240 cells at 5 cm from (-5, -3): known area x 0..10 m, y 0..6 m; the path runs
        // from (4, 3) to (5, 3).
        readonly property color automatic: Qt.rgba(30 / 255, 136 / 255, 229 / 255, 1)
        readonly property color manual: Qt.rgba(142 / 255, 36 / 255, 170 / 255, 1)
        property var base: null

        function init() {
            base = maps.rooms(400, 240, 0.05, -5.0, -3.0);
            // An automatic closure up the free strip at x = 1 m, a manual one along y = 1 m,
            // a removed one along y = 5 m.
            let s = maps.withClosure(base, 1.0, 0.5, 1.0, 1.7, false, true);
            s = maps.withClosure(s, 6.2, 1.0, 7.6, 1.0, true, true);
            s = maps.withClosure(s, 2.3, 5.0, 3.6, 5.0, false, false);
            grid.snapshot = s;
            grid.showClosures = true;
            grid.tool = TileGridItem.Closure;
            grid.fitMap();  // 2 px per cell, 40 px per metre
            requested.clear();
            removal.clear();
            waitForRendering(grid);
        }
        function itemOf(wx, wy) {
            return grid.itemPointOfCell(Math.floor((wx + 5.0) / 0.05), Math.floor((wy + 3.0) / 0.05));
        }
        function near(a, b) {
            return Math.abs(a.r - b.r) < 0.12 && Math.abs(a.g - b.g) < 0.12 && Math.abs(a.b - b.b) < 0.12;
        }
        // Whether colour c is drawn within 3 px of world point (wx, wy).
        function drawnAt(img, wx, wy, c) {
            const p = itemOf(wx, wy);
            for (let dy = -3; dy <= 3; ++dy)
                for (let dx = -3; dx <= 3; ++dx)
                    if (near(img.pixel(Math.floor(p.x) + dx, Math.floor(p.y) + dy), c))
                        return true;
            return false;
        }

        function test_linesDrawnWhenTheLayerIsOn() {
            const on = grabImage(grid);
            verify(drawnAt(on, 1.0, 1.1, automatic), "automatic closure drawn in blue");
            verify(!drawnAt(on, 1.0, 1.1, manual));
            verify(drawnAt(on, 6.9, 1.0, manual), "the operator's closure drawn in purple");
            verify(!drawnAt(on, 6.9, 1.0, automatic));
            verify(!drawnAt(on, 3.0, 5.0, automatic), "a removed closure is not drawn");
            grid.showClosures = false;
            waitForRendering(grid);
            const off = grabImage(grid);
            verify(!drawnAt(off, 1.0, 1.1, automatic), "layer off: no automatic closure");
            verify(!drawnAt(off, 6.9, 1.0, manual), "layer off: no manual closure");
            compare(grid.closureAt(itemOf(1.0, 1.1).x, itemOf(1.0, 1.1).y), 0);
        }

        function test_clickOnALineAsksForItsRemoval() {
            const p = itemOf(6.9, 1.0);
            compare(grid.closureAt(p.x, p.y), 2);
            compare(grid.closureAt(p.x, p.y + 20), 0);
            mouseClick(grid, p.x, p.y);
            compare(removal.count, 1);
            compare(removal.signalArguments[0][0], 2);
            compare(requested.count, 0);
            // The removed closure's line is not there to click.
            const q = itemOf(3.0, 5.0);
            compare(grid.closureAt(q.x, q.y), 0);
            mouseClick(grid, q.x, q.y);
            compare(removal.count, 1);
        }

        function test_dragFromThePathRequestsAClosure() {
            const from = itemOf(5.0, 3.0);  // the path's last pose (stamp 1)
            mousePress(grid, from.x, from.y);
            mouseMove(grid, from.x + 20, from.y - 10);
            mouseMove(grid, from.x + 40, from.y - 20);
            mouseRelease(grid, from.x + 40, from.y - 20);
            compare(requested.count, 1);
            const a = requested.signalArguments[0];
            fuzzyCompare(a[0], 1.0, 1e-9);            // the picked scan's time
            fuzzyCompare(a[1], 5.0, 1e-9);            // picked pose
            fuzzyCompare(a[2], 3.0, 1e-9);
            fuzzyCompare(a[4], 5.0 + 40 / 40, 0.03);  // dropped 1 m right, 0.5 m up
            fuzzyCompare(a[5], 3.0 + 20 / 40, 0.03);
            fuzzyCompare(a[6], a[3], 1e-9);           // heading kept
            // Far from the path: nothing to pick.
            const empty = itemOf(8.0, 5.0);
            mousePress(grid, empty.x, empty.y);
            mouseMove(grid, empty.x + 40, empty.y);
            mouseRelease(grid, empty.x + 40, empty.y);
            compare(requested.count, 1);
            compare(removal.count, 0);
        }
    }
}
