import QtQuick
import QtQuick.Controls
import QtQuick.Layouts
import Augmap.Core

// Cursor cell (index, world position, value), sensor time and scans processed.
ToolBar {
    id: bar
    required property SessionController session
    required property TileGridItem grid
    position: ToolBar.Footer

    function valueText(h, g, u) {
        if (g === -2) return "";
        const robot = g < 0 ? qsTr("unknown") : g;
        const edit = u === 100 ? qsTr(", added") : (u === -100 ? qsTr(", deleted") : "");
        return qsTr("H %1 (robot %2%3)").arg(h).arg(robot).arg(edit);
    }

    RowLayout {
        anchors.fill: parent
        anchors.leftMargin: 8
        anchors.rightMargin: 8
        spacing: 16
        Label {
            objectName: "cursorLabel"
            Layout.preferredWidth: 420
            text: bar.grid.cursorInside
                  ? qsTr("cell (%1, %2)  x %3 m  y %4 m  %5")
                        .arg(bar.grid.cursorCellX).arg(bar.grid.cursorCellY)
                        .arg(bar.grid.cursorWorldX.toFixed(2)).arg(bar.grid.cursorWorldY.toFixed(2))
                        .arg(bar.valueText(bar.grid.cursorValue, bar.grid.cursorRobotValue, bar.grid.cursorEdit))
                  : qsTr("cursor outside the map")
        }
        Label {
            objectName: "timeLabel"
            text: qsTr("t = %1 s").arg(bar.session.runTime.toFixed(1))
        }
        Label {
            objectName: "scansLabel"
            text: qsTr("%1 scans, %2 maps").arg(bar.session.scansProcessed).arg(bar.session.mapUpdates)
        }
        Label {
            text: bar.grid.hasMap ? qsTr("%1 x %2 cells @ %3 m").arg(bar.grid.mapWidth).arg(bar.grid.mapHeight).arg(bar.grid.resolution) : ""
        }
        Label {
            Layout.fillWidth: true
            horizontalAlignment: Text.AlignRight
            elide: Text.ElideLeft
            text: bar.session.lastError.length > 0 ? bar.session.lastError
                  : (bar.session.finished ? qsTr("%1: finished").arg(bar.session.sourceName) : bar.session.sourceName)
            color: bar.session.lastError.length > 0 ? "#c62828" : palette.text
        }
    }
}
