import QtQuick
import QtQuick.Controls
import QtQuick.Layouts
import Augmap.Core

// Map acquisition, editing tools, zoom and playback.
ToolBar {
    id: bar
    required property SessionController session
    required property TileGridItem grid

    // Wraps onto a second row when the window is narrow.
    Flow {
        id: flow
        width: parent.width
        spacing: 2

        ToolButtonText {
            objectName: "acquireButton"
            text: qsTr("Acquire map")
            tip: qsTr("Pull the latest merged map into the view")
            enabled: bar.session.hasLatest && !bar.session.viewIsLatest
            onClicked: bar.session.acquireMap()
        }
        ToolButtonText {
            objectName: "sendButton"
            text: bar.session.editLayer.pendingCount > 0
                  ? qsTr("Send map (%1)").arg(bar.session.editLayer.pendingCount) : qsTr("Send map")
            widestText: qsTr("Send map (%1)").arg(88888)
            tip: qsTr("Send the edit layer to the merger")
            highlighted: bar.session.editLayer.pendingCount > 0
            onClicked: bar.session.sendMap()
        }
        CheckBox {
            objectName: "liveCheck"
            text: qsTr("Live")
            focusPolicy: Qt.NoFocus
            checked: bar.session.liveView
            onToggled: bar.session.liveView = checked
            ToolTip.visible: hovered
            ToolTip.text: qsTr("Show every new map as it arrives")
        }
        CheckBox {
            objectName: "autoSyncCheck"
            text: qsTr("Auto-sync")
            focusPolicy: Qt.NoFocus
            checked: bar.session.autoSync
            onToggled: bar.session.autoSync = checked
            ToolTip.visible: hovered
            ToolTip.text: qsTr("Send edits to the merger as they are made")
        }
        ToolSeparator {}

        ButtonGroup { id: tools }
        ToolButtonText {
            objectName: "panTool"
            text: qsTr("Pan")
            tip: qsTr("Drag to move the view (right or middle drag always pans)")
            checkable: true
            ButtonGroup.group: tools
            checked: bar.grid.tool === TileGridItem.Pan
            onClicked: bar.grid.tool = TileGridItem.Pan
        }
        ToolButtonText {
            objectName: "addTool"
            text: qsTr("Add tile")
            tip: qsTr("Click or drag on free cells to mark them occupied")
            checkable: true
            ButtonGroup.group: tools
            checked: bar.grid.tool === TileGridItem.Add
            onClicked: bar.grid.tool = TileGridItem.Add
        }
        ToolButtonText {
            objectName: "deleteTool"
            text: qsTr("Delete tile")
            tip: qsTr("Click or drag on occupied cells to mark them free (Esc)")
            checkable: true
            ButtonGroup.group: tools
            checked: bar.grid.tool === TileGridItem.Delete
            onClicked: bar.grid.tool = TileGridItem.Delete
        }
        ToolButtonText {
            objectName: "lineTool"
            text: qsTr("Line")
            tip: qsTr("Drag a wall or glass pane (width: the brush)")
            checkable: true
            ButtonGroup.group: tools
            checked: bar.grid.tool === TileGridItem.Line
            onClicked: bar.grid.tool = TileGridItem.Line
        }
        ToolButtonText {
            objectName: "rectTool"
            text: qsTr("Rect")
            tip: qsTr("Drag a table or shelf (Shift: outline only)")
            checkable: true
            ButtonGroup.group: tools
            checked: bar.grid.tool === TileGridItem.Rect
            onClicked: bar.grid.tool = TileGridItem.Rect
        }
        ToolButtonText {
            objectName: "eraseTool"
            text: qsTr("Erase")
            tip: qsTr("Drag over chairs, ghosts or noise: the robot's obstacles there become free")
            checkable: true
            ButtonGroup.group: tools
            checked: bar.grid.tool === TileGridItem.Erase
            onClicked: bar.grid.tool = TileGridItem.Erase
        }
        ToolButtonText {
            objectName: "revertTool"
            text: qsTr("Revert")
            tip: qsTr("Drag over cells to drop your edits there (back to the robot's map)")
            checkable: true
            ButtonGroup.group: tools
            checked: bar.grid.tool === TileGridItem.Revert
            onClicked: bar.grid.tool = TileGridItem.Revert
        }
        ToolButtonText {
            objectName: "poseTool"
            text: qsTr("Pose")
            tip: qsTr("Correct the robot's pose: press where it really is, drag towards its heading")
            checkable: true
            ButtonGroup.group: tools
            checked: bar.grid.tool === TileGridItem.Pose
            onClicked: bar.grid.tool = TileGridItem.Pose
        }
        ToolButtonText {
            objectName: "unknownTool"
            text: qsTr("Unknown")
            tip: qsTr("Paint cells back to unknown, whatever the robot saw: ghost rooms, what was seen through glass (U)")
            checkable: true
            ButtonGroup.group: tools
            checked: bar.grid.tool === TileGridItem.Unknown
            onClicked: bar.grid.tool = TileGridItem.Unknown
        }
        ToolButtonText {
            objectName: "measureTool"
            text: qsTr("Measure")
            tip: qsTr("Drag to measure a distance and its direction (M)")
            checkable: true
            ButtonGroup.group: tools
            checked: bar.grid.tool === TileGridItem.Measure
            onClicked: bar.grid.tool = TileGridItem.Measure
        }
        ComboBox {
            objectName: "brushBox"
            focusPolicy: Qt.NoFocus
            implicitWidth: 92
            readonly property var radii: [0, 0.05, 0.1, 0.25, 0.5]
            model: [qsTr("1 cell"), qsTr("r 5 cm"), qsTr("r 10 cm"), qsTr("r 25 cm"), qsTr("r 50 cm")]
            currentIndex: Math.max(0, radii.indexOf(bar.grid.brushRadius))
            onActivated: index => bar.grid.brushRadius = radii[index]
            ToolTip.visible: hovered
            ToolTip.text: qsTr("Brush size")
        }
        ToolButtonText {
            objectName: "keepoutTool"
            text: qsTr("Keepout")
            tip: qsTr("Paint a keepout zone for nav2's costmap filter (Shift-drag erases)")
            checkable: true
            ButtonGroup.group: tools
            checked: bar.grid.tool === TileGridItem.Keepout
            onClicked: bar.grid.tool = TileGridItem.Keepout
        }
        ToolSeparator {}
        ToolButtonText {
            objectName: "undoButton"
            text: qsTr("Undo")
            tip: qsTr("Undo the last edit (Ctrl+Z)")
            enabled: bar.session.editLayer.canUndo
            onClicked: bar.session.editLayer.undo()
        }
        ToolButtonText {
            objectName: "redoButton"
            text: qsTr("Redo")
            tip: qsTr("Redo (Ctrl+Shift+Z)")
            enabled: bar.session.editLayer.canRedo
            onClicked: bar.session.editLayer.redo()
        }
        ToolSeparator {}
        ToolButtonText {
            objectName: "zoomOutButton"
            text: "\u2212"
            tip: qsTr("Zoom out (-)")
            onClicked: bar.grid.zoomOut()
        }
        ToolButtonText {
            objectName: "zoomInButton"
            text: "+"
            tip: qsTr("Zoom in (+)")
            onClicked: bar.grid.zoomIn()
        }
        ToolButtonText {
            objectName: "resetViewButton"
            text: qsTr("10 m")
            tip: qsTr("Initial view: 10 m x 10 m from the map's lower-left corner")
            onClicked: bar.grid.resetView()
        }
        ToolButtonText {
            objectName: "fitButton"
            text: qsTr("Fit")
            tip: qsTr("Show the whole map")
            onClicked: bar.grid.fitMap()
        }
        ToolSeparator {}
        ToolButtonText {
            objectName: "playButton"
            text: bar.session.paused ? qsTr("Play") : qsTr("Pause")
            widestText: qsTr("Pause")
            tip: qsTr("Pause or resume the robot (Space)")
            onClicked: bar.session.paused = !bar.session.paused
        }
        ComboBox {
            objectName: "speedBox"
            focusPolicy: Qt.NoFocus
            model: [qsTr("1x"), qsTr("4x"), qsTr("Max")]
            readonly property var speeds: [1, 4, 0]
            currentIndex: speeds.indexOf(bar.session.speed) >= 0 ? speeds.indexOf(bar.session.speed) : 0
            onActivated: index => bar.session.speed = speeds[index]
            implicitWidth: 80
        }
        ProgressBar {
            objectName: "progressBar"
            width: 120
            anchors.verticalCenter: undefined
            from: 0
            to: 1
            value: bar.session.progress
            ToolTip.visible: hovered
            ToolTip.text: qsTr("%1 % of the source").arg(Math.round(bar.session.progress * 100))
            HoverHandler {}
        }
    }
}
