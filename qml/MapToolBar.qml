import QtQuick
import QtQuick.Controls
import QtQuick.Layouts
import Augmap.Core

// Map acquisition, editing tools, zoom and playback: one row that fits 1280 px. Tools and
// view buttons are icons with their name and shortcut in the tooltip; the buttons take their
// text, shortcut, icon and state from the shared actions.
ToolBar {
    id: bar
    required property SessionController session
    required property TileGridItem grid
    // The window's actions; a toolbar on its own (a test) makes its own.
    property AppActions actions: null
    readonly property AppActions acts: actions ? actions : ownActions.item

    Loader {
        id: ownActions
        active: !bar.actions
        sourceComponent: AppActions { session: bar.session; grid: bar.grid }
    }

    component IconButton: ToolButtonText {
        display: AbstractButton.IconOnly
        icon.width: 20
        icon.height: 20
        icon.color: "transparent"  // the icons' own colours (they match the map's)
        implicitWidth: icon.width + leftPadding + rightPadding
        tip: bar.acts ? bar.acts.tip(action ? action.text.replace("&", "") : "", action) : ""
    }

    RowLayout {
        id: row
        objectName: "toolRow"
        anchors.fill: parent
        spacing: 2

        ToolButtonText {
            objectName: "acquireButton"
            action: bar.acts.acquire
            text: qsTr("Acquire map")
            tip: bar.acts.tip(qsTr("Pull the latest merged map into the view"), action)
        }
        ToolButtonText {
            objectName: "sendButton"
            action: bar.acts.send
            widestText: qsTr("Send map (%1)").arg(88888)
            tip: bar.acts.tip(qsTr("Send the edit layer to the merger"), action)
            highlighted: bar.session.editLayer.pendingCount > 0
        }
        CheckBox {
            objectName: "liveCheck"
            action: bar.acts.live
            text: qsTr("Live")
            focusPolicy: Qt.NoFocus
            ToolTip.visible: hovered
            ToolTip.delay: 600
            ToolTip.text: qsTr("Show every new map as it arrives")
        }
        CheckBox {
            objectName: "autoSyncCheck"
            action: bar.acts.autoSync
            text: qsTr("Auto-sync")
            focusPolicy: Qt.NoFocus
            ToolTip.visible: hovered
            ToolTip.delay: 600
            ToolTip.text: qsTr("Send edits to the merger as they are made")
        }
        ToolSeparator {}

        IconButton { objectName: "panTool"; action: bar.acts.panTool
                     tip: bar.acts.tip(qsTr("Pan: drag to move the view (right or middle drag always pans)"), action) }
        IconButton { objectName: "addTool"; action: bar.acts.addTool
                     tip: bar.acts.tip(qsTr("Add tile: click or drag on free cells to mark them occupied"), action) }
        IconButton { objectName: "deleteTool"; action: bar.acts.deleteTool
                     tip: bar.acts.tip(qsTr("Delete tile: click or drag on occupied cells to mark them free"), action) }
        IconButton { objectName: "lineTool"; action: bar.acts.lineTool
                     tip: bar.acts.tip(qsTr("Line: drag a wall or glass pane (width: the brush)"), action) }
        IconButton { objectName: "rectTool"; action: bar.acts.rectTool
                     tip: bar.acts.tip(qsTr("Rect: drag a table or shelf (Shift: outline only)"), action) }
        IconButton { objectName: "eraseTool"; action: bar.acts.eraseTool
                     tip: bar.acts.tip(qsTr("Erase: drag over chairs, ghosts or noise; the robot's obstacles there become free"), action) }
        IconButton { objectName: "revertTool"; action: bar.acts.revertTool
                     tip: bar.acts.tip(qsTr("Revert: drag over cells to drop your edits there"), action) }
        IconButton { objectName: "poseTool"; action: bar.acts.poseTool
                     tip: bar.acts.tip(qsTr("Pose: press where the robot really is, drag towards its heading"), action) }
        IconButton { objectName: "keepoutTool"; action: bar.acts.keepoutTool
                     tip: bar.acts.tip(qsTr("Keepout: paint a keepout zone for nav2 (Shift-drag erases)"), action) }
        IconButton { objectName: "unknownTool"; action: bar.acts.unknownTool
                     tip: bar.acts.tip(qsTr("Unknown: paint cells back to unknown, whatever the robot saw (ghost rooms, what was seen through glass)"), action) }
        IconButton { objectName: "measureTool"; action: bar.acts.measureTool
                     tip: bar.acts.tip(qsTr("Measure: drag to measure a distance and its direction"), action) }
        IconButton { objectName: "closureTool"; action: bar.acts.closureTool
                     visible: bar.session.run.runTakesClosures
                     tip: bar.acts.tip(qsTr("Loop closure (graph mapper): drag a place of the path onto where it belongs; click a closure line to remove it"), action) }
        ComboBox {
            id: brushBox
            objectName: "brushBox"
            focusPolicy: Qt.NoFocus
            readonly property var radii: [0, 0.05, 0.1, 0.25, 0.5]
            model: [qsTr("1 cell"), qsTr("r 5 cm"), qsTr("r 10 cm"), qsTr("r 25 cm"), qsTr("r 50 cm")]
            currentIndex: Math.max(0, radii.indexOf(bar.grid.brushRadius))
            onActivated: index => bar.grid.brushRadius = radii[index]
            // Wide enough for the widest entry and the arrow: no "r 25 cr".
            TextMetrics { id: widestBrush; font: brushBox.font; text: qsTr("r 50 cm") }
            implicitWidth: Math.ceil(widestBrush.advanceWidth) + leftPadding + rightPadding + 4
            ToolTip.visible: hovered
            ToolTip.delay: 600
            ToolTip.text: qsTr("Brush size of Add, Delete, Line and Keepout")
        }
        ToolSeparator {}
        IconButton { objectName: "undoButton"; action: bar.acts.undo }
        IconButton { objectName: "redoButton"; action: bar.acts.redo }
        ToolSeparator {}
        IconButton { objectName: "zoomOutButton"; action: bar.acts.zoomOut
                     tip: bar.acts.tip(qsTr("Zoom out (also -)"), action) }
        IconButton { objectName: "zoomInButton"; action: bar.acts.zoomIn
                     tip: bar.acts.tip(qsTr("Zoom in (also +)"), action) }
        ToolButtonText {
            objectName: "resetViewButton"
            action: bar.acts.resetView
            tip: bar.acts.tip(qsTr("Initial view: 10 m x 10 m from the map's lower-left corner"), action)
        }
        ToolButtonText {
            objectName: "fitButton"
            action: bar.acts.fit
            text: qsTr("Fit")
            tip: bar.acts.tip(qsTr("Show the whole map"), action)
        }
        ToolSeparator {}
        IconButton {
            objectName: "playButton"
            action: bar.acts.playPause
            tip: bar.acts.tip(qsTr("Pause or resume the robot"), action)
        }
        ComboBox {
            objectName: "speedBox"
            focusPolicy: Qt.NoFocus
            model: [qsTr("1x"), qsTr("4x"), qsTr("Max")]
            readonly property var speeds: [1, 4, 0]
            currentIndex: Math.max(0, speeds.indexOf(bar.session.run.speed))
            onActivated: index => bar.session.run.speed = speeds[index]
            implicitWidth: 76
            ToolTip.visible: hovered
            ToolTip.delay: 600
            ToolTip.text: qsTr("Playback speed")
        }
        Item { Layout.fillWidth: true }
    }
}
