import QtQuick
import QtTest
import Augmap.Core
import Augmap.Test

// What the map view draws, checked on its pixels (software renderer, offscreen), fed with
// synthetic snapshots: cell colours from the palette, the forced-unknown tool, keepout undo,
// side-by-side panes on one camera, grid lines after a wheel zoom, framing of the known area,
// only changed tiles re-uploaded, display modes, layers, measuring, tool keys.
Item {
    id: root
    width: 800
    height: 400

    // A fresh session per test, only for its edit layer and keepout zone.
    property SessionController session: null
    Component { id: sessionComponent; SessionController {} }
    SyntheticMap { id: maps }
    MapCamera { id: sharedCamera }

    TileGridItem {
        id: robotPane
        x: 0
        width: 400
        height: 400
        camera: sharedCamera
        displayMode: TileGridItem.Robot
        tool: TileGridItem.Pan
        showEdits: false
    }
    TileGridItem {
        id: grid
        x: 400
        width: 400
        height: 400
        camera: sharedCamera
        editLayer: root.session ? root.session.editLayer : null
        keepoutLayer: root.session ? root.session.keepoutLayer : null
        focus: true
    }

    TestCase {
        name: "MapView"
        when: windowShown

        // 400 x 240 cells at 5 cm; known area x 100..299, y 60..179; walls at x = 100, 139, 179,
        // ..., y = 60, 99, 139, 179.
        property var map: null
        readonly property var freeCell: ({x: 120, y: 80})
        readonly property var wallCell: ({x: 139, y: 80})
        readonly property var unknownCell: ({x: 95, y: 80})

        function init() {
            map = maps.rooms(400, 240, 0.05, -5.0, -3.0);
            robotPane.snapshot = map;
            grid.snapshot = map;
            root.session = createTemporaryObject(sessionComponent, root);
            grid.showGridLines = true;
            grid.showEdits = true;
            grid.displayMode = TileGridItem.Merged;
            grid.fitMap();
            settle(robotPane);
            settle(grid);
        }

        // Every tile of `pane` drawn as its map and edits are now (tiles are coloured in a
        // thread pool and arrive a few frames later).
        function settle(pane) {
            tryCompare(pane, "tilesPending", 0, 5000);  // grabImage renders what is synced
        }
        // The colour drawn at the centre of cell c of `pane`.
        function colourAt(pane, c) {
            settle(pane);
            const p = pane.itemPointOfCell(c.x, c.y);
            const img = grabImage(pane);
            return img.pixel(Math.floor(p.x), Math.floor(p.y));
        }
        function sameColour(a, b) {
            return Math.abs(a.r - b.r) < 0.02 && Math.abs(a.g - b.g) < 0.02 && Math.abs(a.b - b.b) < 0.02;
        }
        function zoomOn(c, scale) {
            grid.zoomAt(scale / grid.scale, 200, 200);
            const p = grid.itemPointOfCell(c.x, c.y);
            grid.panBy(p.x - 200, p.y - 200);
            waitForRendering(grid);
        }

        function test_cellColoursFromThePalette() {
            zoomOn(freeCell, 6);
            verify(sameColour(colourAt(grid, freeCell), MapPalette.free), "free cell " + colourAt(grid, freeCell));
            verify(sameColour(colourAt(grid, wallCell), MapPalette.occupied), "wall cell");
            verify(sameColour(colourAt(grid, unknownCell), MapPalette.unknown), "padding is unknown");
            grid.tool = TileGridItem.Add;
            zoomOn(freeCell, 6);
            const p = grid.itemPointOfCell(freeCell.x, freeCell.y);
            mouseClick(grid, p.x, p.y);
            compare(grid.editValueAt(freeCell.x, freeCell.y), 100);
            tryVerify(() => sameColour(colourAt(grid, freeCell), MapPalette.added), 2000, "added cell is blue");
        }

        // Defect 6: the forced-unknown tool puts -1 on free and wall cells alike, drawn as such.
        function test_forcedUnknownTool() {
            grid.tool = TileGridItem.Unknown;
            zoomOn(freeCell, 6);
            for (const c of [freeCell, wallCell]) {
                const p = grid.itemPointOfCell(c.x, c.y);
                mouseClick(grid, p.x, p.y);
                compare(grid.editValueAt(c.x, c.y), -1);
            }
            tryVerify(() => sameColour(colourAt(grid, freeCell), MapPalette.forcedUnknown), 2000);
            verify(sameColour(colourAt(grid, wallCell), MapPalette.forcedUnknown));
            session.editLayer.undo();
            compare(grid.editValueAt(wallCell.x, wallCell.y), 0);
            compare(grid.editValueAt(freeCell.x, freeCell.y), -1);
        }

        // Defect 7: a keepout stroke is undone by the edit layer's Undo (the toolbar's button).
        function test_keepoutStrokeUndoable() {
            grid.tool = TileGridItem.Keepout;
            zoomOn(freeCell, 6);
            verify(!session.editLayer.canUndo);
            const p = grid.itemPointOfCell(freeCell.x, freeCell.y);
            mouseClick(grid, p.x, p.y);
            compare(session.keepoutLayer.count, 1);
            verify(session.editLayer.canUndo, "Undo is enabled after a keepout stroke");
            tryVerify(() => sameColour(colourAt(grid, freeCell), MapPalette.keepout), 2000);
            session.editLayer.undo();
            compare(session.keepoutLayer.count, 0);
            tryVerify(() => sameColour(colourAt(grid, freeCell), MapPalette.free), 2000);
            session.editLayer.redo();
            compare(session.keepoutLayer.count, 1);
        }

        // Defect 4: the two panes share one camera, so they show the same area from the start
        // and after any zoom or pan, pixel for pixel.
        function test_sideBySidePanesAligned() {
            mouseWheel(grid, 123, 77, 0, 240);
            grid.panBy(31, -17);
            settle(robotPane);
            settle(grid);
            compare(robotPane.scale, grid.scale);
            const a = grabImage(robotPane), b = grabImage(grid);
            let compared = 0;
            for (let y = 5; y < 400; y += 23)
                for (let x = 5; x < 400; x += 19) {
                    verify(sameColour(a.pixel(x, y), b.pixel(x, y)), "pixel " + x + ", " + y + " differs");
                    ++compared;
                }
            verify(compared > 300);
            const pa = robotPane.itemPointOfCell(wallCell.x, wallCell.y), pb = grid.itemPointOfCell(wallCell.x, wallCell.y);
            compare(pa.x, pb.x);
            compare(pa.y, pb.y);
        }

        // Defect 10: grid lines show right after a wheel zoom, the pointer held still.
        function test_gridLinesAfterWheelZoom() {
            grid.tool = TileGridItem.Pan;  // no brush outline under the pointer
            zoomOn(freeCell, 5);
            verify(!grid.gridLinesVisible);
            const p = grid.itemPointOfCell(freeCell.x, freeCell.y);
            mouseMove(grid, p.x, p.y);
            waitForRendering(grid);
            mouseWheel(grid, p.x, p.y, 0, 360);  // 5 * 1.25^3 = 9.8 px per cell
            verify(grid.gridLinesVisible);
            settle(grid);
            // A free cell's border is drawn darker than its centre.
            const q = grid.itemPointOfCell(freeCell.x, freeCell.y);
            const img = grabImage(grid);
            verify(sameColour(img.pixel(Math.floor(q.x), Math.floor(q.y)), MapPalette.free));
            let line = false;
            const left = q.x - grid.scale / 2;
            for (let dx = -2; dx <= 2 && !line; ++dx)
                line = !sameColour(img.pixel(Math.floor(left + dx), Math.floor(q.y)), MapPalette.free);
            verify(line, "a grid line on the cell's left border");
            grid.showGridLines = false;
            waitForRendering(grid);
            const off = grabImage(grid);
            for (let dx = -2; dx <= 2; ++dx)
                verify(sameColour(off.pixel(Math.floor(left + dx), Math.floor(q.y)), MapPalette.free), "grid lines hidden");
        }

        // Defect 10: Fit and "10 m" frame the known area, not the padded grid.
        function test_framingTheKnownArea() {
            const k = grid.knownArea();
            fuzzyCompare(k.x, -5.0 + 100 * 0.05, 1e-9);
            fuzzyCompare(k.y, -3.0 + 60 * 0.05, 1e-9);
            fuzzyCompare(k.width, 200 * 0.05, 1e-9);
            fuzzyCompare(k.height, 120 * 0.05, 1e-9);
            grid.fitMap();
            fuzzyCompare(grid.scale, 400 / 200, 1e-9);  // 200 known cells across 400 px
            settle(grid);
            // The view's left and right edges lie on the known area's walls, not in grey padding.
            const img = grabImage(grid);
            verify(sameColour(img.pixel(1, 200), MapPalette.occupied));
            verify(sameColour(img.pixel(398, 200), MapPalette.occupied));
            grid.resetView();
            fuzzyCompare(grid.viewX, k.x, 1e-9);
            fuzzyCompare(grid.viewY, k.y, 1e-9);
            compare(Math.round(grid.scale * 10 / 0.05), 400);
        }

        // Only the tiles whose cells changed are made and uploaded again.
        function test_onlyDirtyTilesReuploaded() {
            const big = maps.rooms(1024, 1024, 0.05, 0.0, 0.0);  // 4 x 4 tiles of 256
            grid.snapshot = big;
            robotPane.snapshot = big;
            grid.zoomAt(0.39 / grid.scale, 0, 0);
            grid.viewX = 0;
            grid.viewY = 0;  // the whole grid in view
            settle(grid);
            const before = grid.tileUploads;
            grid.snapshot = maps.withCell(big, 300, 300, 100);  // one cell of tile (1, 1)
            waitForRendering(grid);
            tryCompare(grid, "tileUploads", before + 1, 2000);
            // One edit inside a tile: that tile only.
            grid.tool = TileGridItem.Add;
            grid.applyToolAt(grid.itemPointOfCell(700, 700).x, grid.itemPointOfCell(700, 700).y);
            waitForRendering(grid);
            tryCompare(grid, "tileUploads", before + 2, 2000);
            settle(grid);
            wait(100);
            compare(grid.tileUploads, before + 2);
        }

        // Display modes change what is drawn: Robot leaves the edits out, Difference fades
        // agreement and shows disagreement.
        function test_displayModesDraw() {
            grid.tool = TileGridItem.Add;
            zoomOn(freeCell, 6);
            const p = grid.itemPointOfCell(freeCell.x, freeCell.y);
            mouseClick(grid, p.x, p.y);
            grid.displayMode = TileGridItem.Robot;
            tryVerify(() => sameColour(colourAt(grid, freeCell), MapPalette.free), 2000, "robot map: no edits");
            grid.displayMode = TileGridItem.Difference;
            tryVerify(() => sameColour(colourAt(grid, freeCell), MapPalette.added), 2000);
            const wall = colourAt(grid, wallCell);  // agreement, faded: light grey, not black
            verify(wall.r > 0.5 && wall.r < 0.9, "faded wall " + wall);
            grid.showEdits = false;
            tryVerify(() => sameColour(colourAt(grid, freeCell), Qt.rgba(1, 1, 1, 1)), 2000, "edits hidden");
        }

        function test_measureTool() {
            grid.tool = TileGridItem.Measure;
            zoomOn(freeCell, 4);
            const a = grid.itemPointOfCell(freeCell.x, freeCell.y);
            const b = grid.itemPointOfCell(freeCell.x + 30, freeCell.y + 40);  // 1.5 m, 2 m
            mouseDrag(grid, a.x, a.y, b.x - a.x, b.y - a.y);
            verify(grid.hasMeasure);
            fuzzyCompare(grid.measureDistance, 2.5, 0.06);
            fuzzyCompare(grid.measureAngle, Math.atan2(2, 1.5) * 180 / Math.PI, 1.5);
            compare(session.editLayer.count, 0);  // measuring never edits
        }

        // The grid has no tool keys of its own: a tool's key is its action's shortcut
        // (AppActions.qml; tst_tools.qml presses them). Here, without actions, a letter leaves
        // the tool alone while the view keys still work.
        function test_noToolKeysOfItsOwn() {
            grid.forceActiveFocus();
            grid.tool = TileGridItem.Add;
            for (const k of [Qt.Key_U, Qt.Key_M, Qt.Key_D, Qt.Key_L, Qt.Key_H, Qt.Key_Escape])
                keyClick(k);
            compare(grid.tool, TileGridItem.Add);
            const x0 = grid.viewX;
            keyClick(Qt.Key_Right);
            verify(grid.viewX > x0);
        }

        function test_poseIsARequest() {
            grid.tool = TileGridItem.Pose;
            const spy = createTemporaryObject(signalSpy, root, {target: grid, signalName: "poseCorrectionRequested"});
            mouseDrag(grid, 200, 200, 40, 0);
            compare(spy.count, 1);
            fuzzyCompare(spy.signalArguments[0][2], 0, 1e-6);  // dragged along +x
            compare(spy.signalArguments[0][3], 12.5);          // the shown map's time
        }
    }
    Component { id: signalSpy; SignalSpy {} }
}
