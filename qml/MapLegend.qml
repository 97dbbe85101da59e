import QtQuick
import QtQuick.Controls
import Augmap.Core

// Legend of the cell colours, from MapPalette: the colours the tiles are drawn with.
Rectangle {
    width: legend.implicitWidth + 16
    height: legend.implicitHeight + 12
    color: "#eeffffff"
    radius: 4
    Row {
        id: legend
        anchors.centerIn: parent
        spacing: 10
        Repeater {
            model: [[MapPalette.occupied, qsTr("occupied")], [MapPalette.free, qsTr("free")],
                    [MapPalette.unknown, qsTr("unknown")], [MapPalette.added, qsTr("added")],
                    [MapPalette.deleted, qsTr("deleted")], [MapPalette.forcedUnknown, qsTr("forced unknown")],
                    [MapPalette.keepout, qsTr("keepout")]]
            delegate: Row {
                required property var modelData
                spacing: 4
                Rectangle { width: 12; height: 12; color: modelData[0]; border.color: "#777"; anchors.verticalCenter: parent.verticalCenter }
                Label { text: modelData[1] }
            }
        }
    }
}
