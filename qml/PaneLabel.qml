import QtQuick
import QtQuick.Controls

// The name of a map pane (side-by-side view): white on a dark plate, readable on any map colour.
Label {
    objectName: "paneLabel"
    anchors.left: parent.left
    anchors.top: parent.top
    anchors.margins: 6
    padding: 4
    leftPadding: 8
    rightPadding: 8
    color: "white"
    font.bold: true
    background: Rectangle { color: "#d0263238"; radius: 3 }
}
