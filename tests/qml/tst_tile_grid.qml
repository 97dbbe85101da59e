import QtQuick
import QtTest
import Augmap.Core
import Augmap.Test

// The tile grid on a known synthetic map (no simulator): the initial 10 m view, add on a free
// cell, delete on an occupied cell (free cells left alone), a drag paints a continuous line,
// wheel zoom about the cursor, arrow keys; edits checked in the layer and on the drawn pixels.
Item {
    id: root
    width: 800
    height: 600

    // A fresh session per test, only for its edit layer and keepout zone (no run is started).
    property SessionController session: null
    Component { id: sessionComponent; SessionController {} }
    SyntheticMap { id: maps }

    TileGridItem {
        id: grid
        anchors.fill: parent
        editLayer: root.session ? root.session.editLayer : null
        keepoutLayer: root.session ? root.session.keepoutLayer : null
        focus: true
    }

    TestCase {
        name: "TileGrid"
        when: windowShown

        // 600 x 400 cells at 5 cm from (-10, -8): known area x 150..449, y 100..299, walls on
        // its border and at x = 189, 229, ..., y = 139, 179, ...; unknown padding round it.
        function init() {
            root.session = createTemporaryObject(sessionComponent, root);
            grid.snapshot = maps.rooms(600, 400, 0.05, -10.0, -8.0);
            grid.tool = TileGridItem.Add;
            grid.brushRadius = 0;
            grid.fitMap();
            settle();
        }

        function settle() {
            tryCompare(grid, "tilesPending", 0, 5000);  // grabImage renders what is synced
        }
        function colourAt(c) {
            settle();
            const p = grid.itemPointOfCell(c.x, c.y);
            return grabImage(grid).pixel(Math.floor(p.x), Math.floor(p.y));
        }
        function sameColour(a, b) {
            return Math.abs(a.r - b.r) < 0.02 && Math.abs(a.g - b.g) < 0.02 && Math.abs(a.b - b.b) < 0.02;
        }
        function pointOf(c) {
            const p = grid.itemPointOfCell(c.x, c.y);
            return {x: p.x, y: p.y};
        }

        function test_initialViewIsTenMetres() {
            grid.resetView();
            const cells = 10 / grid.resolution;
            compare(Math.round(grid.scale * cells), Math.min(root.width, root.height));
            // From the lower-left corner of the known area, not of the grid's padding.
            const k = grid.knownArea();
            fuzzyCompare(k.x, -10.0 + 150 * 0.05, 1e-9);
            fuzzyCompare(k.y, -8.0 + 100 * 0.05, 1e-9);
            fuzzyCompare(grid.viewX, k.x, 1e-9);
            fuzzyCompare(grid.viewY, k.y, 1e-9);
            // The bottom-left item pixel is the known area's corner: a wall, not grey padding.
            settle();
            const img = grabImage(grid);
            verify(sameColour(img.pixel(1, root.height - 2), MapPalette.occupied));
            verify(sameColour(img.pixel(root.width - 2, root.height - 10), MapPalette.free), "a room, not padding");
        }

        function test_clickOnFreeCellAdds() {
            const c = {x: 170, y: 120};
            verify(sameColour(colourAt(c), MapPalette.free));
            const p = pointOf(c);
            mouseClick(grid, p.x, p.y);
            compare(grid.editValueAt(c.x, c.y), 100);
            compare(session.editLayer.count, 1);
            verify(sameColour(colourAt(c), MapPalette.added), "drawn as an added cell");
        }

        function test_deleteOnOccupiedCellOnly() {
            grid.tool = TileGridItem.Delete;
            const wall = {x: 189, y: 120}, free = {x: 170, y: 120};
            compare(grid.robotValueAt(wall.x, wall.y), 100);
            let p = pointOf(wall);
            mouseClick(grid, p.x, p.y);
            compare(grid.editValueAt(wall.x, wall.y), -100);
            verify(sameColour(colourAt(wall), MapPalette.deleted), "drawn as a deleted cell");
            // Free cells are left alone by the delete tool.
            p = pointOf(free);
            mouseClick(grid, p.x, p.y);
            compare(grid.editValueAt(free.x, free.y), 0);
            compare(session.editLayer.count, 1);
            verify(sameColour(colourAt(free), MapPalette.free));
        }

        function test_dragPaintsAContinuousLine() {
            // Zoomed in so that a fast drag jumps several cells between two mouse moves.
            grid.zoomAt(6 / grid.scale, root.width / 2, root.height / 2);
            const a = {x: 160, y: 150};
            const pa = pointOf(a);
            grid.panBy(pa.x - 100, pa.y - 300);
            const p = pointOf(a);
            mousePress(grid, p.x, p.y);
            mouseMove(grid, p.x + 1, p.y);
            mouseMove(grid, p.x + 120, p.y);  // 20 cells in one move
            mouseRelease(grid, p.x + 120, p.y);
            for (let x = a.x; x <= a.x + 20; ++x)
                compare(grid.editValueAt(x, a.y), 100, "cell " + x + " of the line");
            compare(session.editLayer.count, 21);
            verify(sameColour(colourAt({x: a.x + 10, y: a.y}), MapPalette.added));
            session.editLayer.undo();  // one stroke, one undo step
            compare(session.editLayer.count, 0);
            verify(sameColour(colourAt({x: a.x + 10, y: a.y}), MapPalette.free));
        }

        function test_wheelZoomsAboutTheCursor() {
            const s0 = grid.scale;
            const c0 = grid.cellAtItemPoint(200, 150);
            mouseWheel(grid, 200, 150, 0, 120);
            verify(grid.scale > s0);
            const c1 = grid.cellAtItemPoint(200, 150);
            verify(Math.abs(c1.x - c0.x) <= 1 && Math.abs(c1.y - c0.y) <= 1, "the cell under the cursor stays");
            mouseWheel(grid, 200, 150, 0, -120);
            fuzzyCompare(grid.scale, s0, 1e-9);
        }

        function test_arrowKeysPan() {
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
