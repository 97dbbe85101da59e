import QtQuick
import QtTest
import Augmap.Core

// Loads the real Main.qml offscreen and clicks through Acquire / add / Send.
Item {
    id: root
    width: 100
    height: 100

    property var window: null

    TestCase {
        name: "MainSmoke"
        when: windowShown

        function test_acquireAddSend() {
            const component = Qt.createComponent("qrc:/qt/qml/Augmap/Ui/Main.qml");
            compare(component.status, Component.Ready, component.errorString());
            root.window = component.createObject(null, {startupMapper: "odometry", autoStart: false});
            verify(root.window);
            const session = findChild(root.window.contentItem, "session") || root.window.session;
            const grid = root.window.grid;
            verify(session && grid);
            session.run.speed = 0;
            session.liveView = false;
            session.startScenario("lab");
            tryVerify(() => session.status.hasLatest, 30000);
            tryVerify(() => grid.hasMap, 5000);
            tryVerify(() => session.status.mapUpdates >= 10, 30000);
            session.run.paused = true;

            const acquire = findChild(root.window.header, "acquireButton");
            const send = findChild(root.window.header, "sendButton");
            const addTool = findChild(root.window.header, "addTool");
            verify(acquire && send && addTool);
            mouseClick(acquire);
            tryVerify(() => session.viewIsLatest);
            grid.fitMap();
            mouseClick(addTool);
            let p = null;
            for (let y = 40; y < grid.height - 40 && !p; y += 9)
                for (let x = 40; x < grid.width - 40 && !p; x += 9) {
                    const c = grid.cellAtItemPoint(x, y);
                    const g = grid.robotValueAt(c.x, c.y);
                    if (g >= 0 && g < 20) p = {x: x, y: y, c: c};
                }
            verify(p !== null);
            mouseClick(grid, p.x, p.y);
            compare(grid.editValueAt(p.c.x, p.c.y), 100);
            mouseClick(send);
            tryCompare(session, "acknowledgedRevision", session.editLayer.revision, 5000);
            tryVerify(() => session.status.latestEditsRevision >= session.acknowledgedRevision && !session.viewIsLatest, 5000);
            mouseClick(acquire);
            tryVerify(() => grid.mergedValueAt(p.c.x, p.c.y) === 100, 5000);
            // The status bar follows the cursor.
            mouseMove(grid, p.x + 1, p.y);
            mouseMove(grid, p.x, p.y);
            const label = findChild(root.window.footer, "cursorLabel");
            tryVerify(() => label.text.indexOf("Cell " + p.c.x + ", " + p.c.y + " ") >= 0, 3000, label.text);
            root.window.close();
            root.window.destroy();
        }

        // Side by side, the merged pane's name is not covered by the layer toggles, and the
        // window fits the screen (at 860 px on an 800 px screen the status bar was cut off).
        function test_sideBySideLabelsAndWindowFit() {
            const component = Qt.createComponent("qrc:/qt/qml/Augmap/Ui/Main.qml");
            const w = component.createObject(null, {startupMapper: "odometry", autoStart: false});
            verify(w);
            verify(w.height <= Math.max(w.screen.desktopAvailableHeight, 1), "height " + w.height);
            verify(w.width <= Math.max(w.screen.desktopAvailableWidth, 1), "width " + w.width);
            for (const width of [1280, 900]) {
            w.width = width;
            w.session.viewMode = SessionController.SideBySide;
            const grid = w.grid;
            const label = findChild(grid, "paneLabel"), toggles = findChild(grid, "layerToggles");
            verify(label && toggles);
            tryVerify(() => label.visible && toggles.visible && label.width > 0 && toggles.width > 0);
            const a = label.mapToItem(w.contentItem, 0, 0), b = toggles.mapToItem(w.contentItem, 0, 0);
            const apart = a.x + label.width <= b.x || b.x + toggles.width <= a.x
                          || a.y + label.height <= b.y || b.y + toggles.height <= a.y;
            verify(apart, width + " px: label " + a.x + "+" + label.width + " toggles " + b.x + "+" + toggles.width);
            }
            w.close();
            w.destroy();
        }
    }
}
