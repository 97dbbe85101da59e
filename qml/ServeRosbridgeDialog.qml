import QtQuick
import QtQuick.Controls
import QtQuick.Layouts
import Augmap.Core

// File > Serve rosbridge…: where the session's rosbridge server listens (127.0.0.1 unless an
// address is given; port 0 picks a free one). Web pages, Unity and Foxglove get /map,
// /map_to_unity, /map_robot and the stream being mapped, and send /Edited_map.
Dialog {
    id: dialog
    required property RosbridgeService bridge
    objectName: "serveRosbridgeDialog"
    title: qsTr("Serve rosbridge")
    modal: true
    standardButtons: Dialog.Ok | Dialog.Cancel
    anchors.centerIn: parent

    onAboutToShow: {
        addressField.text = bridge.address;
        portField.text = String(bridge.port);
        serveBox.checked = true;
    }
    // What OK does, with the fields' values (the tests call it too).
    function apply() {
        if (serveBox.checked) bridge.serve(addressField.text, parseInt(portField.text));
        else bridge.stopServing();
    }
    onAccepted: apply()

    GridLayout {
        columns: 2
        columnSpacing: 10
        CheckBox {
            id: serveBox
            objectName: "serveBox"
            Layout.columnSpan: 2
            text: qsTr("Serve the session over rosbridge (websocket)")
            checked: true
        }
        Label { text: qsTr("Address") }
        TextField {
            id: addressField
            objectName: "addressField"
            enabled: serveBox.checked
            text: dialog.bridge.address
            Layout.preferredWidth: 220
            ToolTip.visible: hovered
            ToolTip.text: qsTr("127.0.0.1: this computer only; 0.0.0.0: every network")
        }
        Label { text: qsTr("Port") }
        TextField {
            id: portField
            objectName: "portField"
            enabled: serveBox.checked
            text: String(dialog.bridge.port)
            validator: IntValidator { bottom: 0; top: 65535 }
            Layout.preferredWidth: 100
        }
        Label {
            Layout.columnSpan: 2
            objectName: "serveStateLabel"
            text: dialog.bridge.serving ? qsTr("Serving %1 (%2 clients)").arg(dialog.bridge.url).arg(dialog.bridge.clients)
                  : dialog.bridge.error.length > 0 ? dialog.bridge.error : qsTr("Not serving")
            color: dialog.bridge.error.length > 0 ? "#c62828" : palette.text
        }
    }
}
