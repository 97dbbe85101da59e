import QtQuick
import QtQuick.Controls
import QtQuick.Layouts
import QtCharts
import Augmap.Core

// The run's history as charts over sensor time: Neff (with the particle count), resampling
// events, the scan-match score and, in simulations, F1 of the merged map against the truth.
Window {
    id: plots
    objectName: "plotsWindow"
    required property RunStatus status
    required property int particles
    title: qsTr("augmap — plots")
    width: 720
    height: 680

    // Axis labels are never elided: Qt Charts lays out a hidden window's axes at zero size and
    // kept "..." for every time label after the window opened (seen under Xvfb). The charts share
    // one time axis title (below them) and name their quantity in the chart title: axis titles
    // did not fit beside plots a fifth of the window high ("eve...", "...").

    // Points already copied into the charts.
    property int copied: 0

    function reload() {
        for (const s of [neffSeries, resampleSeries, matchSeries, f1Series]) s.clear();
        copied = 0;
        append();
    }
    function fill(series, points, axisY) {
        for (const p of points) {
            series.append(p.x, p.y);
            if (axisY && p.y > axisY.max) axisY.max = Math.ceil(p.y * 1.1);
        }
    }
    function append() {
        if (status.samples < copied) { reload(); return; }  // a new run, or the history thinned
        fill(neffSeries, status.series("neff", copied), neffAxis);
        fill(resampleSeries, status.series("resamples", copied), resampleAxis);
        fill(matchSeries, status.series("matchScore", copied), matchAxis);
        fill(f1Series, status.series("f1", copied), null);
        copied = status.samples;
        timeAxis.max = Math.max(10, status.runTime);
    }
    onVisibleChanged: if (visible) reload()
    Connections {
        target: plots.status
        enabled: plots.visible
        function onSampled() { plots.append(); }
        function onChanged() { if (plots.status.samples === 0 && plots.copied > 0) plots.reload(); }
    }

    ColumnLayout {
        anchors.fill: parent
        spacing: 0
        ChartView {
            id: neffChart
            objectName: "neffChart"
            Layout.fillWidth: true
            Layout.fillHeight: true
            title: qsTr("Effective sample size Neff (of %1 particles)").arg(plots.particles)
            legend.visible: false
            margins { top: 2; bottom: 2; left: 4; right: 12 }
            antialiasing: true
            ValueAxis { truncateLabels: false; id: timeAxis; min: 0; max: 10 }
            ValueAxis { truncateLabels: false; id: neffAxis; min: 0; max: Math.max(1, plots.particles) }
            LineSeries { id: neffSeries; name: "Neff"; axisX: timeAxis; axisY: neffAxis }
        }
        ChartView {
            objectName: "resampleChart"
            Layout.fillWidth: true
            Layout.fillHeight: true
            title: qsTr("Resampling events (count so far)")
            legend.visible: false
            margins { top: 2; bottom: 2; left: 4; right: 12 }
            ValueAxis { truncateLabels: false; id: resampleTime; min: 0; max: timeAxis.max }
            ValueAxis { truncateLabels: false; id: resampleAxis; min: 0; max: 5 }
            ScatterSeries { id: resampleSeries; name: qsTr("resampling"); markerSize: 7; axisX: resampleTime; axisY: resampleAxis }
        }
        ChartView {
            objectName: "matchChart"
            Layout.fillWidth: true
            Layout.fillHeight: true
            title: qsTr("Scan-match score")
            legend.visible: false
            margins { top: 2; bottom: 2; left: 4; right: 12 }
            antialiasing: true
            ValueAxis { truncateLabels: false; id: matchTime; min: 0; max: timeAxis.max }
            ValueAxis { truncateLabels: false; id: matchAxis; min: 0; max: 10 }
            LineSeries { id: matchSeries; name: qsTr("score"); axisX: matchTime; axisY: matchAxis }
        }
        ChartView {
            objectName: "f1Chart"
            visible: plots.status.hasAccuracy
            Layout.fillWidth: true
            Layout.fillHeight: true
            title: qsTr("F1 of the merged map against the ground truth")
            legend.visible: false
            margins { top: 2; bottom: 2; left: 4; right: 12 }
            antialiasing: true
            ValueAxis { truncateLabels: false; id: f1Time; min: 0; max: timeAxis.max }
            ValueAxis { truncateLabels: false; id: f1Axis; min: 0; max: 1 }
            LineSeries { id: f1Series; name: "F1"; axisX: f1Time; axisY: f1Axis }
        }
        Label {
            objectName: "timeAxisTitle"
            Layout.alignment: Qt.AlignHCenter
            Layout.bottomMargin: 6
            text: qsTr("sensor time (s)")
        }
    }
}
