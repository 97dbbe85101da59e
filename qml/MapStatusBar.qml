import QtQuick
import QtQuick.Controls
import QtQuick.Layouts
import Augmap.Core

// The cell under the cursor in words (index, world position, what the merged and the robot
// map hold there, the operator's edit), run time, scans, the source and its progress. The cell
// text follows the map under a still pointer: a new map, an edit or undo refreshes it.
ToolBar {
    id: bar
    required property SessionController session
    required property TileGridItem grid
    position: ToolBar.Footer

    // Bumped whenever what lies under the pointer may have changed without the pointer moving.
    property int refresh: 0
    Connections {
        target: bar.grid
        function onMapChanged() { ++bar.refresh; }
    }
    Connections {
        target: bar.session
        function onViewSnapshotChanged() { Qt.callLater(() => ++bar.refresh); }
    }
    Connections {
        target: bar.session.editLayer
        function onChanged() { ++bar.refresh; }
    }

    // An occupancy value in words: -1 unknown, 0..100 free / occupied with its probability.
    function occupancyText(v) {
        if (v < 0) return qsTr("unknown");
        return v >= 60 ? qsTr("occupied (%1 %)").arg(v) : qsTr("free (%1 %)").arg(v);
    }
    function editText(u) {
        return u === 100 ? qsTr("added by you") : u === -100 ? qsTr("deleted by you")
             : u === -1 ? qsTr("forced unknown") : "";
    }
    function cellText() {
        bar.refresh;  // a dependency: re-evaluated on refresh
        if (!bar.grid.cursorInside) return qsTr("Cursor outside the map");
        const cx = bar.grid.cursorCellX, cy = bar.grid.cursorCellY;
        const h = bar.grid.mergedValueAt(cx, cy), g = bar.grid.robotValueAt(cx, cy);
        const u = bar.grid.editValueAt(cx, cy);
        if (g === -2) return qsTr("Cursor outside the map");
        let t = qsTr("Cell %1, %2 · x %3 m, y %4 m · merged: %5 · robot: %6")
                .arg(cx).arg(cy).arg(bar.grid.cursorWorldX.toFixed(2)).arg(bar.grid.cursorWorldY.toFixed(2))
                .arg(occupancyText(h === -100 ? 0 : h)).arg(occupancyText(g));
        const e = editText(u);
        return e.length > 0 ? t + " · " + e : t;
    }

    RowLayout {
        anchors.fill: parent
        anchors.leftMargin: 8
        anchors.rightMargin: 8
        spacing: 16
        Label {
            objectName: "cursorLabel"
            Layout.preferredWidth: 560
            elide: Text.ElideRight
            text: bar.cellText()
        }
        Label {
            objectName: "timeLabel"
            text: qsTr("t = %1 s").arg(bar.session.status.runTime.toFixed(1))
        }
        Label {
            objectName: "scansLabel"
            text: qsTr("%1 scans, %2 maps").arg(bar.session.status.scansProcessed).arg(bar.session.status.mapUpdates)
        }
        Label {  // the session's rosbridge server: where it listens and for how many
            objectName: "rosbridgeLabel"
            visible: bar.session.bridge.serving || bar.session.bridge.error.length > 0
            text: bar.session.bridge.serving
                  ? qsTr("rosbridge %1 · %2 clients").arg(bar.session.bridge.url).arg(bar.session.bridge.clients)
                  : qsTr("rosbridge: %1").arg(bar.session.bridge.error)
            color: bar.session.bridge.serving ? palette.windowText : "#c62828"
        }
        Label {
            objectName: "sourceLabel"
            Layout.fillWidth: true
            horizontalAlignment: Text.AlignRight
            elide: Text.ElideLeft
            text: bar.session.lastError.length > 0 ? bar.session.lastError
                  : (bar.session.run.finished ? qsTr("%1: finished").arg(bar.session.run.sourceName) : bar.session.run.sourceName)
            color: bar.session.lastError.length > 0 ? "#c62828" : palette.windowText
        }
        ProgressBar {
            objectName: "progressBar"
            Layout.preferredWidth: 120
            from: 0
            to: 1
            value: bar.session.status.progress
            ToolTip.visible: progressHover.hovered
            ToolTip.text: qsTr("%1 % of the source").arg(Math.round(bar.session.status.progress * 100))
            HoverHandler { id: progressHover }
        }
    }
}
