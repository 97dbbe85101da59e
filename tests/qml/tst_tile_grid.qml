import QtQuick
import QtTest
import Augmap.Core

// The tile grid: add on a free cell, Esc + delete on an occupied cell, wheel zoom, arrow keys.
Item {
    id: root
    width: 800
    height: 600

    SessionController {
        id: session
        run.mapperName: "odometry"
        run.speed: 0
    }
    TileGridItem {
        id: grid
        anchors.fill: parent
        snapshot: session.viewMap
        editLayer: session.editLayer
        keepoutLayer: session.keepoutLayer
        onPoseCorrectionRequested: (x, y, theta, stamp) => session.correctPose(x, y, theta, stamp)
        focus: true
    }

    TestCase {
        name: "TileGrid"
        when: windowShown

        // The first item point (scanning a coarse lattice) whose cell satisfies pred(g, h, u).
        function findPoint(pred) {
            for (let y = 20; y < root.height - 20; y += 7) {
                for (let x = 20; x < root.width - 20; x += 7) {
                    const c = grid.cellAtItemPoint(x, y);
                    const g = grid.robotValueAt(c.x, c.y);
                    if (g === -2) continue;
                    if (pred(g, grid.mergedValueAt(c.x, c.y), grid.editValueAt(c.x, c.y)))
                        return {x: x, y: y, cell: c};
                }
            }
            return null;
        }

        function initTestCase() {
            session.startScenario("lab");
            tryVerify(() => session.status.mapUpdates >= 20, 30000, "the lab produced maps");
            session.run.paused = true;
            session.acquireMap();
            tryVerify(() => grid.hasMap);
            grid.fitMap();  // see the whole lab
        }

        function test_1_initialViewIsTenMetres() {
            grid.resetView();
            const cells = 10 / grid.resolution;
            compare(Math.round(grid.scale * cells), Math.min(root.width, root.height));
            // From the lower-left corner of the known area, not of the grid's padding.
            const k = grid.knownArea();
            verify(k.width > 0 && k.width < grid.mapWidth * grid.resolution, "the lab is smaller than its grid");
            fuzzyCompare(grid.viewX, k.x, 1e-9);
            fuzzyCompare(grid.viewY, k.y, 1e-9);
            grid.fitMap();  // back to the whole map for the next tests
        }

        function test_2_clickOnFreeCellAdds() {
            grid.tool = TileGridItem.Add;
            const p = findPoint((g, h, u) => g >= 0 && g < 20 && u === 0);
            verify(p !== null, "a free cell is visible");
            mouseClick(grid, p.x, p.y);
            compare(grid.editValueAt(p.cell.x, p.cell.y), 100);
            compare(session.editLayer.count, 1);
        }

        function test_3_escapeThenClickOnOccupiedDeletes() {
            grid.tool = TileGridItem.Add;
            grid.forceActiveFocus();
            keyClick(Qt.Key_Escape);
            compare(grid.tool, TileGridItem.Delete);
            const p = findPoint((g, h, u) => g >= 80 && u === 0);
            verify(p !== null, "an occupied cell is visible");
            mouseClick(grid, p.x, p.y);
            compare(grid.editValueAt(p.cell.x, p.cell.y), -100);
            // Free cells are left alone by the delete tool.
            const f = findPoint((g, h, u) => g >= 0 && g < 20 && u === 0);
            mouseClick(grid, f.x, f.y);
            compare(grid.editValueAt(f.cell.x, f.cell.y), 0);
        }

        function test_4_dragPaintsAContinuousLine() {
            grid.tool = TileGridItem.Add;
            const before = session.editLayer.count;
            const p = findPoint((g, h, u) => g >= 0 && g < 20 && u === 0);
            mousePress(grid, p.x, p.y);
            mouseMove(grid, p.x + 1, p.y);
            mouseMove(grid, p.x + 40, p.y);
            mouseRelease(grid, p.x + 40, p.y);
            verify(session.editLayer.count > before + 1, "the drag added several cells");
            session.editLayer.undo();  // one stroke, one undo step
            compare(session.editLayer.count, before);
        }

        function test_5_wheelZoomsAboutTheCursor() {
            const s0 = grid.scale;
            const c0 = grid.cellAtItemPoint(200, 150);
            mouseWheel(grid, 200, 150, 0, 120);
            verify(grid.scale > s0);
            const c1 = grid.cellAtItemPoint(200, 150);
            verify(Math.abs(c1.x - c0.x) <= 1 && Math.abs(c1.y - c0.y) <= 1, "the cell under the cursor stays");
            mouseWheel(grid, 200, 150, 0, -120);
            fuzzyCompare(grid.scale, s0, 1e-9);
        }

        function test_6_arrowKeysPan() {
            grid.forceActiveFocus();
            const x0 = grid.viewX, y0 = grid.viewY;
            keyClick(Qt.Key_Right);
            verify(grid.viewX > x0);
            keyClick(Qt.Key_Left);
            fuzzyCompare(grid.viewX, x0, 1e-9);
            keyClick(Qt.Key_Up);
            verify(grid.viewY > y0);
            keyClick(Qt.Key_Down);
            fuzzyCompare(grid.viewY, y0, 1e-9);
        }
    }
}
