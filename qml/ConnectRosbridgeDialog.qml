import QtQuick
import QtQuick.Controls
import QtQuick.Layouts
import Augmap.Core

// File > Connect to rosbridge…: a robot's rosbridge server (ROS 1 or ROS 2, told from its
// messages) and the topic names; OK maps the live robot and sends M back on the map topic.
Dialog {
    id: dialog
    required property SessionController session
    objectName: "connectRosbridgeDialog"
    title: qsTr("Connect to rosbridge")
    modal: true
    standardButtons: Dialog.Ok | Dialog.Cancel
    anchors.centerIn: parent

    // The last connection's values, else the defaults.
    function remembered(name, fallback) {
        const t = dialog.session.bridge.connectTopics;
        return t && t[name] !== undefined ? t[name] : fallback;
    }
    onAboutToShow: {
        urlField.text = session.bridge.connectUrl;
        scanField.text = remembered("scan_topic", "/scan");
        odomField.text = remembered("odom_topic", "/odom");
        tfField.text = remembered("tf_topic", "/tf");
        tfStaticField.text = remembered("tf_static_topic", "/tf_static");
        mapField.text = remembered("map_topic", "/map");
    }
    // The topic names as SessionController.connectRosbridge takes them.
    function topics() {
        return { "scan_topic": scanField.text, "odom_topic": odomField.text,
                 "tf_topic": tfField.text, "tf_static_topic": tfStaticField.text,
                 "map_topic": mapField.text, "style": styleBox.currentValue };
    }
    onAccepted: session.connectRosbridge(urlField.text, topics())

    GridLayout {
        columns: 2
        columnSpacing: 10
        Label { text: qsTr("Server URL") }
        TextField { id: urlField; objectName: "urlField"; text: "ws://127.0.0.1:9090"; Layout.preferredWidth: 280 }
        Label { text: qsTr("Laser scans") }
        TextField { id: scanField; objectName: "scanField"; text: "/scan"; Layout.fillWidth: true }
        Label { text: qsTr("Odometry (or tf odom → base_link)") }
        TextField { id: odomField; objectName: "odomField"; text: "/odom"; Layout.fillWidth: true }
        Label { text: qsTr("tf") }
        TextField { id: tfField; objectName: "tfField"; text: "/tf"; Layout.fillWidth: true }
        Label { text: qsTr("tf (static)") }
        TextField { id: tfStaticField; objectName: "tfStaticField"; text: "/tf_static"; Layout.fillWidth: true }
        Label { text: qsTr("Map for navigation (M), empty: none") }
        TextField { id: mapField; objectName: "mapField"; text: "/map"; Layout.fillWidth: true }
        Label { text: qsTr("Message style") }
        ComboBox {
            id: styleBox
            objectName: "styleBox"
            textRole: "text"
            valueRole: "value"
            model: [{ text: qsTr("As the robot speaks (auto)"), value: "auto" },
                    { text: qsTr("ROS 1"), value: "ros1" }, { text: qsTr("ROS 2"), value: "ros2" }]
            Layout.fillWidth: true
        }
    }
}
