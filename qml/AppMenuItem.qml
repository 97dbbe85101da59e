import QtQuick
import QtQuick.Controls

// A menu item that shows its action's shortcut right-aligned, greyed like the label when
// disabled.
MenuItem {
    id: item
    readonly property string shortcutText: item.action && item.action.shortcut
                                           ? String(item.action.shortcut) : ""
    readonly property real shortcutGap: 32
    implicitWidth: leftPadding + rightPadding + label.implicitWidth + (indicator ? indicator.width + spacing : 0)
                   + (shortcutText.length > 0 ? shortcutGap + keys.implicitWidth : 0)
                   + (arrow && subMenu ? arrow.width + spacing : 0)
    contentItem: Item {
        implicitHeight: label.implicitHeight
        Label {
            id: label
            anchors.left: parent.left
            anchors.leftMargin: !item.mirrored ? (item.indicator ? item.indicator.width + item.spacing : 0) : 0
            anchors.verticalCenter: parent.verticalCenter
            text: item.text.replace(/&(?!&)/, "")
            font: item.font
            color: item.palette.windowText
            opacity: item.enabled ? 1 : 0.4
        }
        Label {
            id: keys
            objectName: "shortcutLabel"
            anchors.right: parent.right
            anchors.verticalCenter: parent.verticalCenter
            text: item.shortcutText
            opacity: item.enabled ? 0.65 : 0.3
            visible: text.length > 0
        }
    }
}
