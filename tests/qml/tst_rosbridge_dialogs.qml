import QtQuick
import QtTest

// File > Serve rosbridge… and File > Connect to rosbridge… in the real Main.qml: the dialogs'
// fields reach RosbridgeService.serve / SessionController.connectRosbridge, and the status bar
// and the connection panel show what they started.
Item {
    id: root
    width: 100
    height: 100

    property var window: null

    TestCase {
        name: "RosbridgeDialogs"
        when: windowShown

        function init() {
            const component = Qt.createComponent("qrc:/qt/qml/Augmap/Ui/Main.qml");
            compare(component.status, Component.Ready, component.errorString());
            root.window = component.createObject(null, {startupMapper: "odometry", autoStart: false});
            verify(root.window);
        }
        function cleanup() {
            root.window.session.bridge.stopServing();
            root.window.close();
            root.window.destroy();
            root.window = null;
        }

        function test_serveDialog() {
            const session = root.window.session;
            const dialog = findChild(root.window, "serveRosbridgeDialog");
            verify(dialog);
            dialog.open();
            tryVerify(() => dialog.opened);
            compare(findChild(dialog.contentItem, "addressField").text, "127.0.0.1");
            findChild(dialog.contentItem, "portField").text = "0";  // any free port
            dialog.accept();
            tryVerify(() => session.bridge.serving, 5000, session.bridge.error);
            verify(/^ws:\/\/127\.0\.0\.1:[1-9][0-9]*$/.test(session.bridge.url), session.bridge.url);
            compare(session.bridge.port, 0);
            const label = findChild(root.window.footer, "rosbridgeLabel");
            verify(label && label.visible);
            verify(label.text.indexOf(session.bridge.url) >= 0, label.text);
            verify(label.text.indexOf("0 clients") >= 0, label.text);
            // Unticked: stops serving.
            dialog.open();
            tryVerify(() => dialog.opened);
            findChild(dialog.contentItem, "serveBox").checked = false;
            dialog.accept();
            tryVerify(() => !session.bridge.serving);
            verify(!label.visible);
        }

        function test_connectDialog() {
            const session = root.window.session;
            const dialog = findChild(root.window, "connectRosbridgeDialog");
            verify(dialog);
            dialog.open();
            tryVerify(() => dialog.opened);
            // Nothing listens on port 1: the link keeps trying, the panel says so.
            findChild(dialog.contentItem, "urlField").text = "ws://127.0.0.1:1";
            findChild(dialog.contentItem, "scanField").text = "/front/scan";
            findChild(dialog.contentItem, "mapField").text = "";
            dialog.accept();
            tryCompare(session.run, "sourceName", "ws://127.0.0.1:1", 10000);
            compare(session.bridge.connectUrl, "ws://127.0.0.1:1");
            compare(session.bridge.connectTopics["scan_topic"], "/front/scan");
            compare(session.bridge.connectTopics["map_topic"], "");
            compare(session.bridge.connectTopics["odom_topic"], "/odom");
            compare(session.bridge.connectTopics["style"], "auto");
            const panel = findChild(root.window.contentItem, "connectionPanel");
            verify(panel);
            tryVerify(() => panel.visible, 5000);
            tryCompare(findChild(panel, "linkKindLabel"), "text", "rosbridge link", 5000);
            compare(findChild(panel, "linkEndpointLabel").text, "ws://127.0.0.1:1");
            verify(!panel.link.connected);
            // Opened again, it offers what was connected to.
            dialog.open();
            tryVerify(() => dialog.opened);
            compare(findChild(dialog.contentItem, "scanField").text, "/front/scan");
            compare(findChild(dialog.contentItem, "urlField").text, "ws://127.0.0.1:1");
            dialog.reject();
            session.run.stop();
        }
    }
}
