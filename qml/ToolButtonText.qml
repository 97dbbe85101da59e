import QtQuick
import QtQuick.Controls

// A compact toolbar button with a tooltip. A label that changes (a count) keeps the width of
// `widestText`, so the toolbar does not re-flow and move the buttons under the pointer.
ToolButton {
    id: control
    property string tip: ""
    property string widestText: ""
    focusPolicy: Qt.NoFocus
    ToolTip.visible: hovered && tip.length > 0
    ToolTip.delay: 600
    ToolTip.text: tip

    TextMetrics {
        id: widest
        font: control.font
        text: control.widestText
    }
    implicitWidth: Math.max(implicitBackgroundWidth + leftInset + rightInset,
                            Math.max(implicitContentWidth, Math.ceil(widest.advanceWidth))
                            + leftPadding + rightPadding)
}
