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
    title: session.sourceName.length > 0 ? qsTr("augmap — %1").arg(session.sourceName) : qsTr("augmap")

    // Set by main.cpp from the command line.
    property string startupScenario: "lab"
    property string startupLog: ""
    property string startupMapper: "rbpf"
    property bool autoStart: true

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
        if (startupLog.length > 0) sessionController.openLog(startupLog);
        else sessionController.startScenario(startupScenario);
        tileGrid.forceActiveFocus();
    }

    menuBar: MenuBar {
        Menu {
            title: qsTr("&File")
            Action { text: qsTr("&Open log…"); shortcut: StandardKey.Open; onTriggered: openDialog.open() }
            Menu {
                id: scenarioMenu
                title: qsTr("&Simulate scenario")
                Instantiator {
                    model: sessionController.scenarios
                    delegate: MenuItem {
                        required property string modelData
                        text: modelData
                        onTriggered: sessionController.startScenario(modelData)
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
        id: tileGrid
        objectName: "tileGrid"
        anchors.fill: parent
        session: sessionController
        focus: true

        Label {
            anchors.centerIn: parent
            visible: !tileGrid.hasMap
            text: sessionController.lastError.length > 0 ? qsTr("No map: %1").arg(sessionController.lastError)
                                                         : qsTr("Waiting for the first map…")
            color: "#555"
        }
    }

    HealthPanel {
        session: sessionController
        anchors.right: parent.right
        anchors.top: parent.top
        anchors.margins: 8
    }

    Rectangle {
        // Legend of the cell colours.
        anchors.left: parent.left
        anchors.bottom: parent.bottom
        anchors.margins: 8
        width: legend.implicitWidth + 16
        height: legend.implicitHeight + 12
        color: "#eeffffff"
        radius: 4
        Row {
            id: legend
            anchors.centerIn: parent
            spacing: 10
            Repeater {
                model: [["#000000", qsTr("occupied")], ["#ffffff", qsTr("free")], ["#9e9e9e", qsTr("unknown")],
                        ["#1565c0", qsTr("added")], ["#ef5350", qsTr("deleted")]]
                delegate: Row {
                    required property var modelData
                    spacing: 4
                    Rectangle { width: 12; height: 12; color: modelData[0]; border.color: "#777"; anchors.verticalCenter: parent.verticalCenter }
                    Label { text: modelData[1] }
                }
            }
        }
    }

    FileDialog {
        id: openDialog
        title: qsTr("Open a CARMEN log")
        nameFilters: [qsTr("CARMEN logs (*.log *.clf *.gz)"), qsTr("All files (*)")]
        onAccepted: sessionController.openLog(selectedFile.toString())
    }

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
