import QtQuick
import QtQuick.Controls
import QtQuick.Dialogs
import QtQuick.Layouts
import Augmap.Core

// The augmap main window: the tile grid with its tools, the mapper's health and a status bar.
ApplicationWindow {
    id: window
    objectName: "mainWindow"
    // No taller or wider than the screen (a 1280 x 800 screen showed no status bar at 860).
    width: Math.min(1280, Screen.desktopAvailableWidth)
    height: Math.min(860, Screen.desktopAvailableHeight)
    visible: true
    color: "#546e7a"  // outside the map: clearly not a map colour
    // "*" marks edits not saved in a session file, as editors do.
    title: (sessionController.unsavedEdits ? "*" : "")
           + (sessionController.run.sourceName.length > 0 ? qsTr("%1 — augmap").arg(sessionController.run.sourceName)
                                                          : qsTr("augmap"))

    // Set by main.cpp from the command line.
    property string startupScenario: "lab"
    property string startupLog: ""
    property string startupMapper: ""  // empty: the one chosen last (settings)
    property bool autoStart: true

    // What the view shows (SessionController.ViewMode; kept in QSettings and the session).
    readonly property int viewMode: sessionController.viewMode
    readonly property SessionController session: sessionController
    readonly property TileGridItem grid: tileGrid
    readonly property AppActions actions: appActions

    SessionController {
        id: sessionController
        objectName: "session"
        onErrorOccurred: message => errorDialog.open()
    }

    AppActions {
        id: appActions
        session: sessionController
        grid: tileGrid
        onOpenLogRequested: openDialog.open()
        onOpenSessionRequested: openSessionDialog.open()
        onSaveAsRequested: window.askSaveSession(false)
        onExportRequested: kind => window.askExport(kind)
        onQuitRequested: window.close()
        onPlotsRequested: {
            plotsLoader.active = true;
            plotsLoader.item.show();
            plotsLoader.item.raise();
        }
    }

    Component.onCompleted: {
        if (startupMapper.length > 0) sessionController.run.mapperName = startupMapper;
        if (!autoStart) return;
        if (sessionController.journal.recoverableEdits > 0) {
            restoreDialog.open();  // it starts the run once the operator has decided
            return;
        }
        if (startupLog.length > 0) sessionController.openLog(startupLog);
        else sessionController.startScenario(startupScenario);
        tileGrid.forceActiveFocus();
    }

    // Quitting with edits not saved asks first: save, discard or cancel.
    property bool closeConfirmed: false
    onClosing: close => {
        if (closeConfirmed || !sessionController.unsavedEdits) return;
        close.accepted = false;
        quitDialog.open();
    }
    function quitNow() {
        closeConfirmed = true;
        window.close();
    }

    menuBar: MenuBar {
        AppMenu {
            title: qsTr("&File")
            AppMenuItem { action: appActions.openLog }
            AppMenuItem { action: appActions.openSession }
            AppMenuItem { action: Action { text: qsTr("Connect to &ROS…"); onTriggered: connectRosDialog.open() } }
            AppMenuItem { action: Action { text: qsTr("Connect to ros&bridge…"); onTriggered: connectRosbridgeDialog.open() } }
            AppMenuItem { action: Action { text: qsTr("Ser&ve rosbridge…"); onTriggered: serveRosbridgeDialog.open() } }
            AppMenuItem { action: appActions.save }
            AppMenuItem { action: appActions.saveAs }
            AppMenu {
                title: qsTr("&Export")
                enabled: sessionController.status.hasLatest
                Action { text: qsTr("Merged map (for navigation)…"); onTriggered: window.askExport("merged") }
                Action { text: qsTr("Robot-only map…"); onTriggered: window.askExport("robot") }
                Action { text: qsTr("Edit layer…"); onTriggered: window.askExport("edits") }
                Action { text: qsTr("Keepout mask (nav2 costmap filter)…"); onTriggered: window.askExport("keepout") }
                Action { text: qsTr("Map picture (PNG)…"); onTriggered: window.askExport("picture") }
                Action { text: qsTr("Screenshot of the view (PNG)…"); onTriggered: window.askExport("screenshot") }
            }
            AppMenu {
                id: scenarioMenu
                title: qsTr("S&imulate scenario")
                Instantiator {
                    model: sessionController.scenarios
                    delegate: AppMenuItem {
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
            AppMenuItem { action: appActions.quit }
        }
        AppMenu {
            title: qsTr("&Edit")
            AppMenuItem { action: appActions.undo }
            AppMenuItem { action: appActions.redo }
            MenuSeparator {}
            AppMenuItem { action: appActions.clearEdits }
            AppMenuItem { action: appActions.send }
            AppMenuItem { action: appActions.autoSync }
        }
        AppMenu {
            title: qsTr("&Tools")
            AppMenuItem { action: appActions.panTool }
            AppMenuItem { action: appActions.addTool }
            AppMenuItem { action: appActions.deleteTool }
            AppMenuItem { action: appActions.lineTool }
            AppMenuItem { action: appActions.rectTool }
            AppMenuItem { action: appActions.eraseTool }
            AppMenuItem { action: appActions.revertTool }
            AppMenuItem { action: appActions.poseTool }
            AppMenuItem { action: appActions.keepoutTool }
            AppMenuItem { action: appActions.unknownTool }
            AppMenuItem { action: appActions.measureTool }
            AppMenuItem { action: appActions.closureTool }
        }
        AppMenu {
            title: qsTr("&View")
            AppMenuItem { action: appActions.zoomIn }
            AppMenuItem { action: appActions.zoomOut }
            AppMenuItem { action: appActions.resetView; text: qsTr("Initial view (10 m)") }
            AppMenuItem { action: appActions.fit; text: qsTr("Fit the map") }
            MenuSeparator {}
            AppMenuItem { action: appActions.acquire }
            AppMenuItem { action: appActions.live; text: qsTr("&Live view") }
            MenuSeparator {}
            AppMenuItem { action: appActions.viewMerged }
            AppMenuItem { action: appActions.viewRobot }
            AppMenuItem { action: appActions.viewSide }
            AppMenuItem { action: appActions.viewDifference }
            MenuSeparator {}
            AppMenuItem { action: appActions.plots }
        }
        AppMenu {
            id: robotMenu
            title: qsTr("&Robot")
            AppMenuItem { action: appActions.playPause }
            AppMenuItem { action: appActions.speed1 }
            AppMenuItem { action: appActions.speed4 }
            AppMenuItem { action: appActions.speedMax }
            MenuSeparator {}
            Instantiator {
                model: sessionController.run.mapperNames
                delegate: AppMenuItem {
                    required property string modelData
                    objectName: "mapperItem_" + modelData
                    action: appActions.mapperAction.createObject(appActions, {kind: modelData})  // owned by appActions
                }
                onObjectAdded: (index, object) => robotMenu.insertItem(robotMenu.count, object)
                onObjectRemoved: (index, object) => robotMenu.removeItem(object)
            }
        }
    }

    header: MapToolBar {
        session: sessionController
        grid: tileGrid
        actions: appActions
    }

    footer: Column {
        HealthPanel {
            width: window.width
            session: sessionController
            onPlotsRequested: appActions.plots.trigger()
        }
        MapStatusBar {
            width: window.width
            session: sessionController
            grid: tileGrid
        }
    }

    TileGridItem {
        id: robotGrid
        objectName: "robotGrid"
        visible: window.viewMode === SessionController.SideBySide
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
        // Esc on the map: the paper's key for Delete tile, the same action as its shortcut D.
        Keys.onEscapePressed: appActions.deleteTool.trigger()
        displayMode: window.viewMode === SessionController.Robot ? TileGridItem.Robot
                     : window.viewMode === SessionController.Difference ? TileGridItem.Difference : TileGridItem.Merged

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
        function onClosureRequested(stamp, px, py, pt, wx, wy, wt) { sessionController.addClosure(stamp, px, py, pt, wx, wy, wt); }
        function onClosureRemovalRequested(id) { sessionController.removeClosure(id); }
    }

    RosLinkStatus { id: rosLink }
    ConnectionPanel {
        link: rosLink
        anchors.right: parent.right
        anchors.top: parent.top
        anchors.margins: 8
    }
    ConnectRosDialog { id: connectRosDialog; session: sessionController; link: rosLink }
    ConnectRosbridgeDialog { id: connectRosbridgeDialog; session: sessionController }
    ServeRosbridgeDialog { id: serveRosbridgeDialog; bridge: sessionController.bridge }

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

    // Save dialogs: a path field, Enter saves, an existing file is replaced only when confirmed.
    property string lastFolder: ""
    property bool quitAfterSave: false
    function baseName() {
        const src = sessionController.run.sourceName;
        const name = src.substring(src.lastIndexOf("/") + 1).replace(/(\.(log|clf|gz|json))+$/, "");
        return name.length > 0 ? name : "augmap";
    }
    function askSaveSession(thenQuit) {
        quitAfterSave = thenQuit;
        const f = sessionController.sessionFile;
        saveSessionDialog.openIn(f.length > 0 ? f.substring(0, f.lastIndexOf("/")) : lastFolder,
                                 f.length > 0 ? f.substring(f.lastIndexOf("/") + 1) : baseName() + ".augmap");
    }
    function askExport(kind) {
        const png = kind === "picture" || kind === "screenshot";
        exportDialog.kind = kind;
        exportDialog.defaultSuffix = png ? "png" : "yaml";
        exportDialog.filterLabel = png ? qsTr("PNG picture") : qsTr("map_server map: the YAML and its image beside it");
        exportDialog.title = png ? qsTr("Export a picture") : qsTr("Export a map");
        const suffix = {merged: "-merged", robot: "-robot", edits: "-edits", keepout: "-keepout",
                        picture: "-map", screenshot: "-view"}[kind];
        exportDialog.openIn(lastFolder, baseName() + suffix + "." + exportDialog.defaultSuffix);
    }

    SaveFileDialog {
        id: saveSessionDialog
        objectName: "saveSessionDialog"
        title: qsTr("Save the session")
        folder: sessionController.documentsFolder
        defaultSuffix: "augmap"
        filterLabel: qsTr("augmap session (robot map, edits, keepout, trajectory, settings)")
        onFileChosen: path => {
            window.lastFolder = folder;
            if (sessionController.saveSession(path) && window.quitAfterSave) window.quitNow();
        }
        onRejected: window.quitAfterSave = false
    }

    SaveFileDialog {
        id: exportDialog
        objectName: "exportDialog"
        property string kind: "merged"
        folder: sessionController.documentsFolder
        acceptText: qsTr("Export")
        onFileChosen: path => {
            window.lastFolder = folder;
            const e = sessionController.exporter;
            if (kind === "merged") e.exportMergedMap(path);
            else if (kind === "robot") e.exportRobotMap(path);
            else if (kind === "edits") e.exportEditLayer(path);
            else if (kind === "keepout") e.exportKeepoutMask(path);
            else if (kind === "picture") e.exportMapPicture(path);
            else tileGrid.grabToImage(result => {
                if (!result.saveToFile(path)) sessionController.notice(qsTr("Could not write %1").arg(path));
            });
        }
    }

    Dialog {
        id: quitDialog
        objectName: "quitDialog"
        title: qsTr("Save the session before quitting?")
        anchors.centerIn: parent
        width: 560
        modal: true
        standardButtons: Dialog.Save | Dialog.Discard | Dialog.Cancel
        Label {
            width: 520
            wrapMode: Text.Wrap
            text: qsTr("%1 edits (%2 not sent to the merger) are not saved in a session file. Without saving they are lost.")
                  .arg(sessionController.editLayer.count).arg(sessionController.editLayer.pendingCount)
        }
        onAccepted: {
            if (sessionController.sessionFile.length > 0) {
                if (sessionController.saveSession(sessionController.sessionFile)) window.quitNow();
            } else {
                window.askSaveSession(true);
            }
        }
        onDiscarded: {
            sessionController.discardEdits();
            close();
            window.quitNow();
        }
    }

    // Made on first use: the charts cost start-up time and memory when nobody looks at them.
    Loader {
        id: plotsLoader
        active: false
        sourceComponent: PlotsWindow {
            status: sessionController.status
            particles: sessionController.status.particles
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
            text: qsTr("The last run (%1) ended without saving. %2 cells it had edited and sent to the merger are in the crash journal.\n\nRestore them and map that source again?")
                  .arg(sessionController.journal.recoverableSource).arg(sessionController.journal.recoverableEdits)
        }
        onAccepted: sessionController.restoreJournal()
        onRejected: {
            sessionController.journal.discardRecovered();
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
