import QtQuick
import QtQuick.Controls

// A compact toolbar button with a text label and a tooltip.
ToolButton {
    id: control
    property string tip: ""
    focusPolicy: Qt.NoFocus
    ToolTip.visible: hovered && tip.length > 0
    ToolTip.delay: 600
    ToolTip.text: tip
}
