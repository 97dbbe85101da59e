// Edits must never make localisation worse: the lab scenarios mapped by the particle filter
// with their edit scripts, as `augmap-cli run --scenario S --edits ...` does, scored at the end
// of the run (F1 of M against the ground truth) and by the trajectory error.
#include <QtTest>

#include <cmath>
#include <optional>

#include "edit/edit_script.h"
#include "eval/map_accuracy.h"
#include "eval/trajectory_eval.h"
#include "merge/merger.h"
#include "pipeline/edit_script_player.h"
#include "pipeline/mapping_pipeline.h"
#include "pipeline/source_spec.h"
#include "sources/simulator_source.h"
#include "test_data.h"

using namespace augmap;

namespace {

struct EditedRun {
    double f1_end = 0.0;
    double ate = 0.0;
};

// Maps scenario `name` with the CLI's defaults (30 particles, seed 1) and, if `with_edits`,
// its shipped edit script played at the script's times.
EditedRun runScenario(const std::string& name, bool with_edits) {
    SourceSpec spec;
    spec.location = name;
    spec.threads = 2;
    spec.scenario_dirs = {test::sourcePath("resources/scenarios")};
    std::unique_ptr<MappingPipeline> pipeline = makePipeline(spec);
    const auto* sim = dynamic_cast<const SimulatorSource*>(&pipeline->source());
    std::optional<EditScriptPlayer> player;
    if (with_edits)
        player.emplace(
            loadEditScript(test::sourcePath("resources/scenarios/edits/" + name + ".json")));
    std::optional<double> first;
    bool frame_known = false;
    while (!pipeline->finished()) {
        const std::size_t before = pipeline->scansProcessed();
        std::optional<MapUpdate> u = pipeline->step();
        if (pipeline->scansProcessed() == before) continue;
        if (!first) first = pipeline->stamp();
        if (player && !player->done()) {
            if (!frame_known) {
                player->setScriptToMap(mapFrameInWorld(*sim)->inverse());
                frame_known = true;
            }
            const double elapsed = pipeline->stamp() - *first;
            const EditAction* next = player->nextAction();
            // As the CLI: map edits wait for a publication (they look at the latest G); pose
            // corrections land on the scan they were meant for.
            if (elapsed >= next->t && (u || next->tool == EditTool::Pose) &&
                player->applyDue(*pipeline, u ? u->robot.get() : nullptr, elapsed) > 0)
                u = pipeline->publish();
        }
    }
    const MapUpdate final_update = pipeline->publish();
    Merger nav;
    nav.setEdits(pipeline->merger().edits() ? *pipeline->merger().edits()
                                            : EditLayer(final_update.robot->info().resolution));
    EditedRun r;
    r.f1_end = computeMapAccuracy(nav.merge(*final_update.robot).m, sim->groundTruth(),
                                  *mapFrameInWorld(*sim))
                   .f1;
    std::vector<Pose2D> est, truth;
    for (const TimedPose& p : pipeline->mapper().trajectory()) est.push_back(p.pose);
    for (const TimedPose& p : sim->trueTrajectory()) truth.push_back(p.pose);
    truth.resize(std::min(truth.size(), est.size()));
    est.resize(truth.size());
    r.ate = absoluteTrajectoryError(est, truth).rmse;
    return r;
}

}  // namespace

class TstRbpfEdits : public QObject {
    Q_OBJECT
private slots:
    void forcedFreeWallDoesNotMisleadTheMatch() {
        // lab-glass-skew: the LIDAR sees the west wall rotated by 3 deg; the script erases the
        // skewed copy and draws the true wall. The robot sees the skewed wall again on its way
        // back. When the forced cells counted as observations, matching fought the laser there
        // and drifted: end F1 0.962, ATE 0.040 m with the edits against 0.032 m without.
        const EditedRun edited = runScenario("lab-glass-skew", true);
        const EditedRun plain = runScenario("lab-glass-skew", false);
        qInfo("lab-glass-skew: end F1 with edits %.4f; ATE with edits %.4f m, without %.4f m",
              edited.f1_end, edited.ate, plain.ate);
        QVERIFY2(edited.f1_end >= 0.97, qPrintable(QString::number(edited.f1_end)));
        QVERIFY2(edited.ate <= plain.ate * 1.1 + 0.002,
                 qPrintable(QString("%1 vs %2").arg(edited.ate).arg(plain.ate)));
    }
    void editsNeverWorsenLocalisation_data() {
        QTest::addColumn<QString>("scenario");
        for (const char* s : {"lab", "lab-low-high", "lab-clutter", "lab-slip", "lab-glass-skew"})
            QTest::newRow(s) << QString(s);
    }
    void editsNeverWorsenLocalisation() {
        // Every lab scenario (ctest label bench: ten full runs).
        QFETCH(QString, scenario);
        const EditedRun edited = runScenario(scenario.toStdString(), true);
        const EditedRun plain = runScenario(scenario.toStdString(), false);
        qInfo("%s: end F1 with edits %.4f; ATE with edits %.4f m, without %.4f m",
              qPrintable(scenario), edited.f1_end, edited.ate, plain.ate);
        QVERIFY(edited.f1_end >= 0.97);
        QVERIFY(edited.ate <= plain.ate * 1.1 + 0.002);
    }
};

QTEST_APPLESS_MAIN(TstRbpfEdits)
#include "tst_rbpf_edits.moc"
