import QtQuick
import QtTest
import Augmap.Core
import Augmap.Ui

// "Send map" delivers exactly the edited cells to the merger, and the next H carries them.
Item {
    id: root
    width: 1100
    height: 700

    SessionController {
        id: session
        run.mapperName: "odometry"
        run.speed: 0
        liveView: false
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
        name: "SendMap"
        when: windowShown

        // Up to n cells of the shown map whose robot value satisfies pred, spread out, on screen.
        function cells(pred, n) {
            const out = [];
            for (let cy = 1; cy < grid.mapHeight && out.length < n; cy += 3)
                for (let cx = 1; cx < grid.mapWidth && out.length < n; cx += 3) {
                    const g = grid.robotValueAt(cx, cy);
                    if (!pred(g) || grid.editValueAt(cx, cy) !== 0) continue;
                    const p = grid.itemPointOfCell(cx, cy);
                    if (p.x < 2 || p.y < 2 || p.x > grid.width - 2 || p.y > grid.height - 2) continue;
                    const c = grid.cellAtItemPoint(p.x, p.y);
                    if (c.x === cx && c.y === cy && !out.some(o => Math.abs(o.x - p.x) < 4 && Math.abs(o.y - p.y) < 4))
                        out.push({x: p.x, y: p.y, c: c});
                }
            return out;
        }

        function test_sendDeliversExactlyTheEdits() {
            session.startScenario("lab");
            tryVerify(() => session.status.mapUpdates >= 40, 30000);
            session.run.paused = true;
            mouseClick(findChild(toolbar, "acquireButton"));
            tryVerify(() => grid.hasMap && session.viewIsLatest);
            grid.fitMap();

            grid.tool = TileGridItem.Add;
            const added = cells(g => g >= 0 && g < 20, 5);
            compare(added.length, 5);
            for (const p of added) mouseClick(grid, p.x, p.y);
            grid.tool = TileGridItem.Delete;
            const deleted = cells(g => g >= 80, 3);
            compare(deleted.length, 3);
            for (const p of deleted) mouseClick(grid, p.x, p.y);
            compare(session.editLayer.count, 8);
            compare(session.editLayer.pendingCount, 8);

            // The toolbar keeps its layout while labels change (no button moves under the
            // pointer): the same x for Play / Pause whatever the count on Send.
            const send = findChild(toolbar, "sendButton");
            const play = findChild(toolbar, "playButton");
            const sendWidth = send.width, playX = play.x, playY = play.y;
            verify(send.text.indexOf("(8)") > 0, send.text);
            const revision = session.editLayer.revision;
            mouseClick(send);
            compare(session.lastSentCount, 8);
            compare(session.editLayer.pendingCount, 0);
            compare(send.text, "Send map");
            compare(send.width, sendWidth);
            session.run.paused = false;
            verify(String(play.icon.source).indexOf("pause") >= 0, play.icon.source);
            compare(play.x, playX);
            compare(play.y, playY);
            session.run.paused = true;
            tryCompare(session, "acknowledgedRevision", revision, 5000);
            for (const p of added) compare(session.sentEditAt(p.c.x, p.c.y), 100);
            for (const p of deleted) compare(session.sentEditAt(p.c.x, p.c.y), -100);
            // A cell nobody touched was not sent.
            const untouched = cells(g => g >= 0 && g < 20, 1)[0];
            compare(session.sentEditAt(untouched.c.x, untouched.c.y), 0);

            // The merger's next H holds them: acquire it.
            tryVerify(() => session.status.latestEditsRevision >= session.acknowledgedRevision && !session.viewIsLatest, 5000);
            mouseClick(findChild(toolbar, "acquireButton"));
            tryVerify(() => session.viewIsLatest);
            for (const p of added) compare(grid.mergedValueAt(p.c.x, p.c.y), 100);
            for (const p of deleted) compare(grid.mergedValueAt(p.c.x, p.c.y), -100);
            let edited = 0;
            for (let cy = 0; cy < grid.mapHeight; ++cy)
                for (let cx = 0; cx < grid.mapWidth; ++cx)
                    if (grid.mergedValueAt(cx, cy) === -100) ++edited;
            compare(edited, 3);
        }
    }
}
