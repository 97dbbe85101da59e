import QtQuick
import QtQuick.Controls
import QtQuick.Layouts
import Augmap.Core

// File > Connect to ROS…: the master's URI and the topic names; OK maps the live robot.
Dialog {
    id: dialog
    required property SessionController session
    required property RosLinkStatus link
    objectName: "connectRosDialog"
    title: qsTr("Connect to ROS")
    modal: true
    standardButtons: Dialog.Ok | Dialog.Cancel
    anchors.centerIn: parent

    onAccepted: session.connectRos(masterField.text, {
        "scan_topic": scanField.text, "odom_topic": odomField.text,
        "map_topic": mapField.text, "edits_topic": editsField.text })

    GridLayout {
        columns: 2
        columnSpacing: 10
        Label { text: qsTr("Master URI") }
        TextField { id: masterField; objectName: "masterField"; text: dialog.link.defaultMasterUri; Layout.preferredWidth: 280 }
        Label { text: qsTr("Laser scans") }
        TextField { id: scanField; objectName: "scanField"; text: "scan"; Layout.fillWidth: true }
        Label { text: qsTr("Odometry (tf odom → base_link, or)") }
        TextField { id: odomField; objectName: "odomField"; text: "odom"; Layout.fillWidth: true }
        Label { text: qsTr("Map for navigation (M)") }
        TextField { id: mapField; objectName: "mapField"; text: "map"; Layout.fillWidth: true }
        Label { text: qsTr("Edits from other UIs") }
        TextField { id: editsField; objectName: "editsField"; text: "Edited_map"; Layout.fillWidth: true }
        Label {
            Layout.columnSpan: 2
            visible: !dialog.link.available
            text: qsTr("This build of augmap has no ROS 1 link.")
            color: "#c62828"
        }
    }
}
