import QtQuick
import QtQuick.Controls
import Augmap.Core

// Every operator action, defined once: the menus, the toolbar and the keyboard share these
// objects (text, shortcut, icon, enabled and checked state). Actions that need a window-level
// dialog ask for it through a signal.
QtObject {
    id: acts
    required property SessionController session
    required property TileGridItem grid

    signal openLogRequested()
    signal openSessionRequested()
    signal saveAsRequested()
    signal exportRequested(string kind)
    signal quitRequested()
    signal plotsRequested()

    // "Text (Shortcut)" for tooltips.
    function tip(text, action) {
        return action && action.shortcut ? qsTr("%1 (%2)").arg(text).arg(String(action.shortcut)) : text;
    }
    function icon(name) { return "qrc:/qt/qml/Augmap/Ui/icons/" + name + ".svg"; }

    // File
    readonly property Action openLog: Action {
        text: qsTr("&Open log…"); shortcut: "Ctrl+O"; icon.source: acts.icon("open")
        onTriggered: acts.openLogRequested()
    }
    readonly property Action openSession: Action {
        text: qsTr("Open &session…"); shortcut: "Ctrl+Shift+O"
        onTriggered: acts.openSessionRequested()
    }
    readonly property Action save: Action {
        text: qsTr("&Save session"); shortcut: "Ctrl+S"; icon.source: acts.icon("save")
        enabled: acts.session.status.hasLatest
        onTriggered: acts.session.sessionFile.length > 0 ? acts.session.saveSession(acts.session.sessionFile)
                                                         : acts.saveAsRequested()
    }
    readonly property Action saveAs: Action {
        text: qsTr("Save session &as…"); shortcut: "Ctrl+Shift+S"
        enabled: acts.session.status.hasLatest
        onTriggered: acts.saveAsRequested()
    }
    readonly property Action quit: Action {
        text: qsTr("&Quit"); shortcut: "Ctrl+Q"
        onTriggered: acts.quitRequested()
    }

    // Edit
    readonly property Action undo: Action {
        text: qsTr("&Undo"); shortcut: "Ctrl+Z"; icon.source: acts.icon("undo")
        enabled: acts.session.editLayer.canUndo
        onTriggered: acts.session.editLayer.undo()
    }
    readonly property Action redo: Action {
        text: qsTr("&Redo"); shortcut: "Ctrl+Shift+Z"; icon.source: acts.icon("redo")
        enabled: acts.session.editLayer.canRedo
        onTriggered: acts.session.editLayer.redo()
    }
    readonly property Action clearEdits: Action {
        text: qsTr("Clear all edits")
        enabled: acts.session.editLayer.count > 0
        onTriggered: acts.session.editLayer.clearAll()
    }
    readonly property Action send: Action {
        text: acts.session.editLayer.pendingCount > 0
              ? qsTr("Send map (%1)").arg(acts.session.editLayer.pendingCount) : qsTr("Send map")
        shortcut: "Ctrl+Return"
        onTriggered: acts.session.sendMap()
    }
    readonly property Action acquire: Action {
        text: qsTr("&Acquire map"); shortcut: "Ctrl+R"
        enabled: acts.session.status.hasLatest && !acts.session.viewIsLatest
        onTriggered: acts.session.acquireMap()
    }
    readonly property Action live: Action {
        text: qsTr("&Live"); checkable: true; checked: acts.session.liveView
        onTriggered: acts.session.liveView = checked
    }
    readonly property Action autoSync: Action {
        text: qsTr("Auto-s&ync"); checkable: true; checked: acts.session.autoSync
        onTriggered: acts.session.autoSync = checked
    }

    // Tools: one exclusive group, single-key shortcuts.
    readonly property ActionGroup toolGroup: ActionGroup { exclusive: true }
    component ToolAction: Action {
        required property int tool
        required property string iconName
        checkable: true
        checked: acts.grid.tool === tool
        icon.source: acts.icon(iconName)
        ActionGroup.group: acts.toolGroup
        onTriggered: acts.grid.tool = tool
    }
    readonly property Action panTool: ToolAction { text: qsTr("&Pan"); shortcut: "H"; tool: TileGridItem.Pan; iconName: "pan" }
    readonly property Action addTool: ToolAction { text: qsTr("&Add tile"); shortcut: "A"; tool: TileGridItem.Add; iconName: "add" }
    readonly property Action deleteTool: ToolAction { text: qsTr("&Delete tile"); shortcut: "D"; tool: TileGridItem.Delete; iconName: "delete" }
    readonly property Action lineTool: ToolAction { text: qsTr("&Line"); shortcut: "L"; tool: TileGridItem.Line; iconName: "line" }
    readonly property Action rectTool: ToolAction { text: qsTr("&Rect"); shortcut: "R"; tool: TileGridItem.Rect; iconName: "rect" }
    readonly property Action eraseTool: ToolAction { text: qsTr("&Erase"); shortcut: "E"; tool: TileGridItem.Erase; iconName: "erase" }
    readonly property Action revertTool: ToolAction { text: qsTr("Re&vert"); shortcut: "V"; tool: TileGridItem.Revert; iconName: "revert" }
    readonly property Action poseTool: ToolAction { text: qsTr("P&ose"); shortcut: "P"; tool: TileGridItem.Pose; iconName: "pose" }
    readonly property Action keepoutTool: ToolAction { text: qsTr("&Keepout"); shortcut: "K"; tool: TileGridItem.Keepout; iconName: "keepout" }
    readonly property Action unknownTool: ToolAction { text: qsTr("&Unknown"); shortcut: "U"; tool: TileGridItem.Unknown; iconName: "unknown" }
    readonly property Action measureTool: ToolAction { text: qsTr("&Measure"); shortcut: "M"; tool: TileGridItem.Measure; iconName: "measure" }
    readonly property Action closureTool: ToolAction { text: qsTr("Loop &closure"); shortcut: "C"; tool: TileGridItem.Closure; iconName: "closure" }

    // View
    readonly property Action zoomIn: Action {
        text: qsTr("Zoom &in"); shortcut: "Ctrl++"; icon.source: acts.icon("zoom-in")
        onTriggered: acts.grid.zoomIn()
    }
    readonly property Action zoomOut: Action {
        text: qsTr("Zoom &out"); shortcut: "Ctrl+-"; icon.source: acts.icon("zoom-out")
        onTriggered: acts.grid.zoomOut()
    }
    readonly property Action resetView: Action {
        text: qsTr("10 m"); shortcut: "Ctrl+0"
        onTriggered: acts.grid.resetView()
    }
    readonly property Action fit: Action {
        text: qsTr("&Fit"); shortcut: "Ctrl+9"
        onTriggered: acts.grid.fitMap()
    }
    readonly property ActionGroup viewGroup: ActionGroup { exclusive: true }
    component ViewAction: Action {
        required property int mode
        checkable: true
        checked: acts.session.viewMode === mode
        ActionGroup.group: acts.viewGroup
        onTriggered: acts.session.viewMode = mode
    }
    readonly property Action viewMerged: ViewAction { text: qsTr("Merged map"); shortcut: "Ctrl+1"; mode: SessionController.Merged }
    readonly property Action viewRobot: ViewAction { text: qsTr("Robot map only"); shortcut: "Ctrl+2"; mode: SessionController.Robot }
    readonly property Action viewSide: ViewAction { text: qsTr("Robot and merged side by side"); shortcut: "Ctrl+3"; mode: SessionController.SideBySide }
    readonly property Action viewDifference: ViewAction { text: qsTr("Difference overlay"); shortcut: "Ctrl+D"; mode: SessionController.Difference }
    readonly property Action plots: Action {
        text: qsTr("&Plots…"); shortcut: "Ctrl+P"
        onTriggered: acts.plotsRequested()
    }

    // Robot
    readonly property Action playPause: Action {
        text: acts.session.run.paused ? qsTr("&Play") : qsTr("&Pause"); shortcut: "Space"
        icon.source: acts.icon(acts.session.run.paused ? "play" : "pause")
        onTriggered: acts.session.run.paused = !acts.session.run.paused
    }
    readonly property ActionGroup speedGroup: ActionGroup { exclusive: true }
    component SpeedAction: Action {
        required property real factor
        checkable: true
        checked: acts.session.run.speed === factor
        ActionGroup.group: acts.speedGroup
        onTriggered: acts.session.run.speed = factor
    }
    readonly property Action speed1: SpeedAction { text: qsTr("Speed 1x"); factor: 1 }
    readonly property Action speed4: SpeedAction { text: qsTr("Speed 4x"); factor: 4 }
    readonly property Action speedMax: SpeedAction { text: qsTr("As fast as possible"); factor: 0 }
    // The mapper of the next run: one action per kind the engine names (session.run.mapperNames),
    // made by the Robot menu's Instantiator.
    readonly property ActionGroup mapperGroup: ActionGroup { exclusive: true }
    component MapperAction: Action {
        required property string kind
        text: qsTr("%1 mapper (next run)").arg(acts.session.run.mapperLabel(kind))
        checkable: true
        checked: acts.session.run.mapperName === kind
        ActionGroup.group: acts.mapperGroup
        onTriggered: acts.session.run.mapperName = kind
    }
    readonly property Component mapperAction: Component { MapperAction {} }
}
