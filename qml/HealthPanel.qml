import QtQuick
import QtQuick.Controls
import QtQuick.Layouts
import Augmap.Core

// The mapper's health, live: particles, Neff, resampling events, scan-match score.
Pane {
    id: panel
    required property SessionController session
    padding: 8
    opacity: 0.92

    GridLayout {
        columns: 2
        columnSpacing: 10
        rowSpacing: 2
        Label { text: qsTr("Mapper"); font.bold: true }
        Label { objectName: "mapperLabel"; text: panel.session.mapperName }
        Label { text: qsTr("Particles") }
        Label { text: panel.session.particles }
        Label { text: qsTr("Neff") }
        Label {
            objectName: "neffLabel"
            text: panel.session.neff.toFixed(1)
            color: panel.session.particles > 1 && panel.session.neff < panel.session.particles / 2 ? "#c62828" : palette.text
        }
        Label { text: qsTr("Resamples") }
        Label { text: panel.session.resamples }
        Label { text: qsTr("Match score") }
        Label { text: panel.session.matchScore.toFixed(1) }
        Label { text: qsTr("F1 vs truth"); visible: panel.session.hasAccuracy }
        Label {
            objectName: "f1Label"
            visible: panel.session.hasAccuracy
            text: qsTr("%1 (P %2, R %3)").arg(panel.session.f1.toFixed(3))
                  .arg(panel.session.precision.toFixed(2)).arg(panel.session.recall.toFixed(2))
        }
        Label { text: qsTr("Free agreement"); visible: panel.session.hasAccuracy }
        Label { visible: panel.session.hasAccuracy; text: panel.session.freeAgreement.toFixed(3) }
        Label { text: qsTr("Edits") }
        Label { text: qsTr("%1 (%2 unsent)").arg(panel.session.editLayer.count).arg(panel.session.editLayer.pendingCount) }
    }
}
