import QtQuick
import QtQuick.Controls
import QtQuick.Dialogs
import QtQuick.Layouts
import Augmap.Core

// The augmap main window: the tile grid with its tools, the mapper's health and a status bar.
ApplicationWindow {
    id: window
    objectName: "mainWindow"
    width: 1280
    height: 860
    visible: true
    color: "#546e7a"  // outside the map: clearly not a map colour
    title: session.sourceName.length > 0 ? qsTr("augmap — %1").arg(session.sourceName) : qsTr("augmap")

    // Set by main.cpp from the command line.
    property string startupScenario: "lab"
    property string startupLog: ""
    property string startupMapper: "rbpf"
    property bool autoStart: true

    // merged | robot | side (robot left, merged right) | difference
    property string viewMode: "merged"
    readonly property SessionController session: sessionController
    readonly property TileGridItem grid: tileGrid

    SessionController {
        id: sessionController
        objectName: "session"
        onErrorOccurred: message => errorDialog.open()
    }

    Component.onCompleted: {
        sessionController.mapperName = startupMapper;
        if (!autoStart) return;
        if (sessionController.recoverableEdits > 0) {
            restoreDialog.open();  // it starts the run once the operator has decided
            return;
        }
        if (startupLog.length > 0) sessionController.openLog(startupLog);
        else sessionController.startScenario(startupScenario);
        tileGrid.forceActiveFocus();
    }

    menuBar: MenuBar {
        Menu {
            title: qsTr("&File")
            Action { text: qsTr("&Open log…"); shortcut: StandardKey.Open; onTriggered: openDialog.open() }
            Action { text: qsTr("Open &session…"); shortcut: "Ctrl+Shift+O"; onTriggered: openSessionDialog.open() }
            Action {
                text: qsTr("&Save session");
                shortcut: StandardKey.Save
                enabled: sessionController.hasLatest
                onTriggered: sessionController.sessionFile.length > 0 ? sessionController.saveSession(sessionController.sessionFile)
                                                                      : saveSessionDialog.open()
            }
            Action { text: qsTr("Save session &as…"); enabled: sessionController.hasLatest; onTriggered: saveSessionDialog.open() }
            Menu {
                title: qsTr("&Export")
                enabled: sessionController.hasLatest
                Action { text: qsTr("Merged map (for navigation)…"); onTriggered: exportDialog.ask("merged") }
                Action { text: qsTr("Robot-only map…"); onTriggered: exportDialog.ask("robot") }
                Action { text: qsTr("Edit layer…"); onTriggered: exportDialog.ask("edits") }
                Action { text: qsTr("Keepout mask (nav2 costmap filter)…"); onTriggered: exportDialog.ask("keepout") }
                Action { text: qsTr("Map picture (PNG)…"); onTriggered: exportDialog.ask("picture") }
                Action { text: qsTr("Screenshot of the view (PNG)…"); onTriggered: exportDialog.ask("screenshot") }
            }
            Menu {
                id: scenarioMenu
                title: qsTr("&Simulate scenario")
                Instantiator {
                    model: sessionController.scenarios
                    delegate: MenuItem {
                        id: scenarioItem
                        required property string modelData
                        readonly property string description:
                            sessionController.scenarioDescription(modelData)
                        text: modelData
                        onTriggered: sessionController.startScenario(modelData)
                        ToolTip {  // what the scenario shows, wrapped to a readable width
                            visible: scenarioItem.hovered && scenarioItem.description.length > 0
                            delay: 300
                            text: scenarioItem.description
                            x: scenarioItem.width + 4
                            width: Math.min(implicitWidth, 420)
                        }
                    }
                    onObjectAdded: (index, object) => scenarioMenu.insertItem(index, object)
                    onObjectRemoved: (index, object) => scenarioMenu.removeItem(object)
                }
            }
            MenuSeparator {}
            Action { text: qsTr("&Quit"); shortcut: StandardKey.Quit; onTriggered: Qt.quit() }
        }
        Menu {
            title: qsTr("&Edit")
            Action { text: qsTr("&Undo"); shortcut: "Ctrl+Z"; enabled: sessionController.editLayer.canUndo; onTriggered: sessionController.editLayer.undo() }
            Action { text: qsTr("&Redo"); shortcut: "Ctrl+Shift+Z"; enabled: sessionController.editLayer.canRedo; onTriggered: sessionController.editLayer.redo() }
            MenuSeparator {}
            Action { text: qsTr("Clear all edits"); enabled: sessionController.editLayer.count > 0; onTriggered: sessionController.editLayer.clearAll() }
            Action { text: qsTr("&Send map"); shortcut: "Ctrl+Return"; onTriggered: sessionController.sendMap() }
        }
        Menu {
            title: qsTr("&View")
            Action { text: qsTr("Zoom &in"); shortcut: StandardKey.ZoomIn; onTriggered: tileGrid.zoomIn() }
            Action { text: qsTr("Zoom &out"); shortcut: StandardKey.ZoomOut; onTriggered: tileGrid.zoomOut() }
            Action { text: qsTr("Initial view (10 m)"); shortcut: "Ctrl+0"; onTriggered: tileGrid.resetView() }
            Action { text: qsTr("&Acquire map"); shortcut: "Ctrl+R"; onTriggered: sessionController.acquireMap() }
            Action { text: qsTr("&Live view"); checkable: true; checked: sessionController.liveView; onTriggered: sessionController.liveView = checked }
            MenuSeparator {}
            Action { text: qsTr("Merged map"); checkable: true; checked: window.viewMode === "merged"; onTriggered: window.viewMode = "merged" }
            Action { text: qsTr("Robot map only"); checkable: true; checked: window.viewMode === "robot"; onTriggered: window.viewMode = "robot" }
            Action { text: qsTr("Robot and merged side by side"); checkable: true; checked: window.viewMode === "side"; onTriggered: window.viewMode = "side" }
            Action { text: qsTr("Difference overlay"); shortcut: "Ctrl+D"; checkable: true; checked: window.viewMode === "difference"; onTriggered: window.viewMode = "difference" }
        }
        Menu {
            title: qsTr("&Robot")
            Action { text: sessionController.paused ? qsTr("&Play") : qsTr("&Pause"); shortcut: "Space"; onTriggered: sessionController.paused = !sessionController.paused }
            Action { text: qsTr("Speed 1x"); checkable: true; checked: sessionController.speed === 1; onTriggered: sessionController.speed = 1 }
            Action { text: qsTr("Speed 4x"); checkable: true; checked: sessionController.speed === 4; onTriggered: sessionController.speed = 4 }
            Action { text: qsTr("As fast as possible"); checkable: true; checked: sessionController.speed === 0; onTriggered: sessionController.speed = 0 }
            MenuSeparator {}
            Action { text: qsTr("Particle filter mapper (next run)"); checkable: true; checked: sessionController.mapperName === "rbpf"; onTriggered: sessionController.mapperName = "rbpf" }
            Action { text: qsTr("Odometry-only mapper (next run)"); checkable: true; checked: sessionController.mapperName === "odometry"; onTriggered: sessionController.mapperName = "odometry" }
        }
    }

    header: MapToolBar {
        session: sessionController
        grid: tileGrid
    }

    footer: MapStatusBar {
        session: sessionController
        grid: tileGrid
    }

    TileGridItem {
        id: robotGrid
        objectName: "robotGrid"
        visible: window.viewMode === "side"
        anchors.left: parent.left
        anchors.top: parent.top
        anchors.bottom: parent.bottom
        width: visible ? parent.width / 2 - 1 : 0
        snapshot: sessionController.viewMap
        displayMode: TileGridItem.Robot
        tool: TileGridItem.Pan
        camera: tileGrid.camera  // one camera: both panes show the same area
        showEdits: false
        PaneLabel { text: qsTr("robot map (G)") }
    }
    Rectangle { visible: robotGrid.visible; x: robotGrid.width; width: 2; height: parent.height; color: "#607d8b" }

    TileGridItem {
        id: tileGrid
        objectName: "tileGrid"
        anchors.left: robotGrid.visible ? robotGrid.right : parent.left
        anchors.leftMargin: robotGrid.visible ? 2 : 0
        anchors.right: parent.right
        anchors.top: parent.top
        anchors.bottom: parent.bottom
        snapshot: sessionController.viewMap
        editLayer: sessionController.editLayer
        keepoutLayer: sessionController.keepoutLayer
        focus: true
        displayMode: window.viewMode === "robot" ? TileGridItem.Robot
                     : window.viewMode === "difference" ? TileGridItem.Difference : TileGridItem.Merged

        PaneLabel { visible: robotGrid.visible; text: qsTr("merged map (H)") }
        MapViewOverlay { grid: tileGrid }

        Label {
            anchors.centerIn: parent
            visible: !tileGrid.hasMap
            text: sessionController.lastError.length > 0 ? qsTr("No map: %1").arg(sessionController.lastError)
                                                         : qsTr("Waiting for the first map…")
            color: "#555"
        }
    }
    Connections {
        target: tileGrid
        function onPoseCorrectionRequested(x, y, theta, stamp) { sessionController.correctPose(x, y, theta, stamp); }
    }

    HealthPanel {
        session: sessionController
        anchors.right: parent.right
        anchors.top: parent.top
        anchors.margins: 8
    }

    MapLegend {
        anchors.left: parent.left
        anchors.bottom: parent.bottom
        anchors.margins: 8
    }

    FileDialog {
        id: openDialog
        title: qsTr("Open a CARMEN log")
        nameFilters: [qsTr("CARMEN logs (*.log *.clf *.gz)"), qsTr("All files (*)")]
        onAccepted: sessionController.openLog(selectedFile.toString())
    }

    FileDialog {
        id: openSessionDialog
        title: qsTr("Open a session")
        nameFilters: [qsTr("augmap sessions (*.augmap)"), qsTr("All files (*)")]
        onAccepted: sessionController.openSession(selectedFile.toString())
    }

    FileDialog {
        id: saveSessionDialog
        title: qsTr("Save the session")
        fileMode: FileDialog.SaveFile
        defaultSuffix: "augmap"
        nameFilters: [qsTr("augmap sessions (*.augmap)")]
        onAccepted: sessionController.saveSession(selectedFile.toString())
    }

    FileDialog {
        id: exportDialog
        property string kind: "merged"
        function ask(k) {
            kind = k;
            const png = k === "picture" || k === "screenshot";
            defaultSuffix = png ? "png" : "yaml";
            nameFilters = png ? [qsTr("PNG pictures (*.png)")] : [qsTr("map_server maps (*.yaml)")];
            title = png ? qsTr("Export a picture") : qsTr("Export a map (YAML + image beside it)");
            open();
        }
        fileMode: FileDialog.SaveFile
        onAccepted: {
            const f = selectedFile.toString();
            if (kind === "merged") sessionController.exportMergedMap(f);
            else if (kind === "robot") sessionController.exportRobotMap(f);
            else if (kind === "edits") sessionController.exportEditLayer(f);
            else if (kind === "keepout") sessionController.exportKeepoutMask(f);
            else if (kind === "picture") sessionController.exportMapPicture(f);
            else tileGrid.grabToImage(result => {
                if (!result.saveToFile(selectedFile)) sessionController.notice(qsTr("Could not write %1").arg(f));
            });
        }
    }

    Dialog {
        id: restoreDialog
        objectName: "restoreDialog"
        title: qsTr("augmap did not close cleanly")
        anchors.centerIn: parent
        modal: true
        closePolicy: Popup.NoAutoClose
        standardButtons: Dialog.Yes | Dialog.No
        Label {
            width: Math.min(560, window.width - 80)
            wrapMode: Text.Wrap
            text: qsTr("The last run (%1) ended without saving. %2 edits it had sent to the merger are in the crash journal.\n\nRestore them and map that source again?")
                  .arg(sessionController.recoverableSource).arg(sessionController.recoverableEdits)
        }
        onAccepted: sessionController.restoreJournal()
        onRejected: {
            sessionController.discardJournal();
            if (window.startupLog.length > 0) sessionController.openLog(window.startupLog);
            else sessionController.startScenario(window.startupScenario);
        }
    }

    Connections {
        target: sessionController
        function onNotice(message) { noticeLabel.text = message; noticeTimer.restart(); }
    }
    Label {
        id: noticeLabel
        objectName: "noticeLabel"
        anchors.horizontalCenter: parent.horizontalCenter
        anchors.bottom: parent.bottom
        anchors.bottomMargin: 48
        visible: noticeTimer.running
        padding: 8
        background: Rectangle { color: "#e0323232"; radius: 4 }
        color: "white"
    }
    Timer { id: noticeTimer; interval: 4000 }

    Dialog {
        id: errorDialog
        objectName: "errorDialog"
        title: qsTr("augmap")
        anchors.centerIn: parent
        modal: true
        standardButtons: Dialog.Ok
        Label { text: sessionController.lastError; wrapMode: Text.Wrap; width: Math.min(600, window.width - 80) }
    }
}
