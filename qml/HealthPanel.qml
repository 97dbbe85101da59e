import QtQuick
import QtQuick.Controls
import QtQuick.Layouts
import Augmap.Core

// The mapper's health, live, as a strip under the map (it never covers the map): mapper,
// particles, Neff, resampling events, scan-match score, F1 against the truth in simulations,
// and the edit counts. Every field keeps a fixed width, so nothing moves as numbers grow.
ToolBar {
    id: panel
    objectName: "healthPanel"
    required property SessionController session
    readonly property RunStatus status: session.status
    signal plotsRequested()
    position: ToolBar.Footer

    component Field: RowLayout {
        id: field
        property string name
        property string value
        property string widest: "00000.0"
        property color valueColor: palette.windowText
        property alias valueObjectName: valueLabel.objectName
        spacing: 4
        Label { text: field.name; opacity: 0.7 }
        Label {
            id: valueLabel
            text: field.value
            color: field.valueColor
            font.bold: true
            Layout.preferredWidth: Math.ceil(metrics.advanceWidth) + 2
            horizontalAlignment: Text.AlignRight
            TextMetrics { id: metrics; font: valueLabel.font; text: field.widest }
        }
    }

    RowLayout {
        anchors.fill: parent
        anchors.leftMargin: 8
        anchors.rightMargin: 8
        spacing: 18
        Field {
            name: qsTr("Mapper")
            // The running mapper (the one chosen for the next run before any run).
            value: panel.session.run.mapperLabel(panel.session.run.runMapperName.length > 0
                                                 ? panel.session.run.runMapperName : panel.session.run.mapperName)
            widest: qsTr("particle filter")
            valueObjectName: "mapperLabel"
        }
        Field { name: qsTr("Particles"); value: panel.status.particles; widest: "0000" }
        Field {
            visible: panel.session.run.runTakesClosures
            name: qsTr("Closures")
            value: qsTr("%1 (%2 mine)").arg(panel.status.closures).arg(panel.status.manualClosures)
            widest: "0000 (000 mine)"
            valueObjectName: "closuresLabel"
        }
        Field {
            name: qsTr("Neff")
            value: panel.status.neff.toFixed(1)
            widest: "0000.0"
            valueObjectName: "neffLabel"
            valueColor: panel.status.particles > 1 && panel.status.neff < panel.status.particles / 2
                        ? "#c62828" : palette.windowText
        }
        Field { name: qsTr("Resamples"); value: panel.status.resamples; widest: "000000" }
        Field { name: qsTr("Match score"); value: panel.status.matchScore.toFixed(1); widest: "000000.0" }
        Field {
            visible: panel.status.hasAccuracy
            name: qsTr("F1 vs truth")
            value: qsTr("%1 (P %2, R %3)").arg(panel.status.f1.toFixed(3))
                   .arg(panel.status.precision.toFixed(2)).arg(panel.status.recall.toFixed(2))
            widest: "0.000 (P 0.00, R 0.00)"
            valueObjectName: "f1Label"
        }
        Field {
            name: qsTr("Edits")
            value: qsTr("%1 (%2 unsent)").arg(panel.session.editLayer.count).arg(panel.session.editLayer.pendingCount)
            widest: "000000 (000000 unsent)"
            valueObjectName: "editsLabel"
        }
        Item { Layout.fillWidth: true }
        ToolButton {
            objectName: "plotsButton"
            text: qsTr("Plots…")
            focusPolicy: Qt.NoFocus
            onClicked: panel.plotsRequested()
        }
    }
}
