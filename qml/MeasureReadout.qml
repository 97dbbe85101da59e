import QtQuick
import QtQuick.Controls
import Augmap.Core

// The measuring tool's result: length and direction of the dragged segment.
Label {
    required property TileGridItem grid
    objectName: "measureReadout"
    visible: grid.hasMeasure
    text: qsTr("%1 m at %2°").arg(grid.measureDistance.toFixed(2)).arg(grid.measureAngle.toFixed(1))
    padding: 6
    color: "white"
    font.bold: true
    background: Rectangle { color: "#e0ad1457"; radius: 3 }
}
