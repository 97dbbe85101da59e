import QtQuick
import Augmap.Core

// What the map view shows over the tiles, besides the tiles' own overlay: scale bar, layer
// toggles and the measuring tool's readout.
Item {
    id: overlay
    required property TileGridItem grid
    anchors.fill: parent

    LayerToggles {
        grid: overlay.grid
        anchors.horizontalCenter: parent.horizontalCenter
        anchors.top: parent.top
        anchors.topMargin: 6
    }
    MeasureReadout {
        grid: overlay.grid
        anchors.horizontalCenter: parent.horizontalCenter
        anchors.top: parent.top
        anchors.topMargin: 48
    }
    ScaleBar {
        objectName: "scaleBar"
        grid: overlay.grid
        anchors.right: parent.right
        anchors.bottom: parent.bottom
        anchors.margins: 8
    }
}
