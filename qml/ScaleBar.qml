import QtQuick
import QtQuick.Controls
import Augmap.Core

// A scale bar for the tile grid: a round length (1, 2 or 5 x 10^k m) about 100 px long.
Item {
    id: bar
    required property TileGridItem grid
    readonly property real metresPerPixel: grid.resolution > 0 ? grid.resolution / grid.scale : 0
    readonly property real length: {
        if (metresPerPixel <= 0) return 0;
        const target = 100 * metresPerPixel;
        const p = Math.pow(10, Math.floor(Math.log(target) / Math.LN10));
        const steps = [5, 2, 1];
        for (let i = 0; i < steps.length; ++i)
            if (steps[i] * p <= target) return steps[i] * p;
        return p;
    }
    readonly property real pixels: metresPerPixel > 0 ? length / metresPerPixel : 0
    readonly property string text: length >= 1 ? qsTr("%1 m").arg(+length.toPrecision(3))
                                               : qsTr("%1 cm").arg(+(length * 100).toPrecision(3))
    visible: grid.hasMap && pixels > 0
    implicitWidth: Math.max(pixels, caption.implicitWidth) + 16
    implicitHeight: caption.implicitHeight + 18

    Rectangle { anchors.fill: parent; color: "#ddffffff"; radius: 3 }
    Label {
        id: caption
        objectName: "scaleBarText"
        anchors.horizontalCenter: parent.horizontalCenter
        anchors.top: parent.top
        anchors.topMargin: 2
        text: bar.text
    }
    Rectangle {
        objectName: "scaleBarLine"
        x: (parent.width - bar.pixels) / 2
        anchors.bottom: parent.bottom
        anchors.bottomMargin: 5
        width: bar.pixels
        height: 3
        color: "#212121"
    }
}
