import QtQuick
import Augmap.Core

// What the map view shows over the tiles, besides the tiles' own overlay: scale bar, layer
// toggles and the measuring tool's readout.
Item {
    id: overlay
    required property TileGridItem grid
    anchors.fill: parent

    // Top right: the pane's name label (side by side) has the top-left corner.
    LayerToggles {
        id: toggles
        objectName: "layerToggles"
        grid: overlay.grid
        anchors.right: parent.right
        anchors.top: parent.top
        anchors.rightMargin: 6
        // A pane too narrow for both: the toggles go below the name label.
        anchors.topMargin: overlay.width < implicitWidth + 180 ? 44 : 6
    }
    MeasureReadout {
        grid: overlay.grid
        anchors.horizontalCenter: parent.horizontalCenter
        anchors.top: toggles.bottom
        anchors.topMargin: 6
    }
    ScaleBar {
        objectName: "scaleBar"
        grid: overlay.grid
        anchors.right: parent.right
        anchors.bottom: parent.bottom
        anchors.margins: 8
    }
}
