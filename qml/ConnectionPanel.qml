import QtQuick
import QtQuick.Controls
import QtQuick.Layouts
import Augmap.Core

// The live robot link's health (ROS 1 or rosbridge): connected or not, message rates, odometry
// age, drops and why, reconnects.
Pane {
    id: panel
    required property RosLinkStatus link
    objectName: "connectionPanel"
    visible: link.active
    padding: 8
    opacity: 0.92

    GridLayout {
        columns: 2
        columnSpacing: 10
        rowSpacing: 2
        Label { objectName: "linkKindLabel"; text: qsTr("%1 link").arg(panel.link.kind); font.bold: true }
        Label {
            objectName: "linkStateLabel"
            text: panel.link.state
            color: panel.link.connected ? "#2e7d32" : "#c62828"
        }
        Label { text: qsTr("Endpoint") }
        Label { objectName: "linkEndpointLabel"; text: panel.link.endpoint }
        Label { text: qsTr("Scan / odom / tf") }
        Label {
            objectName: "linkRatesLabel"
            text: qsTr("%1 / %2 / %3 Hz").arg(panel.link.scanRate.toFixed(1))
                  .arg(panel.link.odomRate.toFixed(1)).arg(panel.link.tfRate.toFixed(1))
        }
        Label { text: qsTr("Last odometry") }
        Label {
            text: panel.link.odometryAge < 0 ? qsTr("none yet") : qsTr("%1 s ago").arg(panel.link.odometryAge.toFixed(1))
            color: panel.link.odometryAge > 1.0 ? "#c62828" : palette.text
        }
        Label { text: qsTr("Scans") }
        Label {
            objectName: "linkScansLabel"
            text: qsTr("%1 received, %2 mapped, %3 dropped").arg(panel.link.scansReceived)
                  .arg(panel.link.scansQueued).arg(panel.link.scansDropped)
        }
        Label { text: qsTr("Reconnects") }
        Label { objectName: "linkReconnectsLabel"; text: String(panel.link.reconnects) }
        Label { text: qsTr("Dropped because"); visible: panel.link.scansDropped > 0 }
        Label { visible: panel.link.scansDropped > 0; text: panel.link.droppedReasons }
    }
}
