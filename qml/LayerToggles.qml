import QtQuick
import QtQuick.Controls
import QtQuick.Layouts
import Augmap.Core

// Layers of the tile grid that can be hidden (as RViz's display checkboxes).
Pane {
    id: toggles
    required property TileGridItem grid
    padding: 4
    background: Rectangle { color: "#ddffffff"; radius: 3 }
    RowLayout {
        spacing: 2
        CheckBox { objectName: "showEditsCheck"; text: qsTr("Edits"); focusPolicy: Qt.NoFocus; checked: toggles.grid.showEdits; onToggled: toggles.grid.showEdits = checked }
        CheckBox { objectName: "showTrajectoryCheck"; text: qsTr("Trajectory"); focusPolicy: Qt.NoFocus; checked: toggles.grid.showTrajectory; onToggled: toggles.grid.showTrajectory = checked }
        CheckBox { objectName: "showScanCheck"; text: qsTr("Scan"); focusPolicy: Qt.NoFocus; checked: toggles.grid.showScan; onToggled: toggles.grid.showScan = checked }
        CheckBox { objectName: "showGridLinesCheck"; text: qsTr("Grid lines"); focusPolicy: Qt.NoFocus; checked: toggles.grid.showGridLines; onToggled: toggles.grid.showGridLines = checked }
        CheckBox { objectName: "showClosuresCheck"; text: qsTr("Closures"); focusPolicy: Qt.NoFocus; checked: toggles.grid.showClosures; onToggled: toggles.grid.showClosures = checked }
        CheckBox { objectName: "showAxesCheck"; text: qsTr("Axes"); focusPolicy: Qt.NoFocus; checked: toggles.grid.showAxes; onToggled: toggles.grid.showAxes = checked }
    }
}
