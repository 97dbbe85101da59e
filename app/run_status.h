#pragma once

#include <QtQml/qqmlregistration.h>
#include <QObject>
#include <QPointF>
#include <QVariantList>

#include <vector>

#include "map_snapshot.h"

namespace augmap {

// Run status: what the newest snapshot says about the run (time, scans, the mapper's health,
// accuracy in simulations) and its history for the plots. Read-only for QML.
class RunStatus : public QObject {
    Q_OBJECT
    QML_ELEMENT
    QML_UNCREATABLE("RunStatus is owned by SessionController")
    Q_PROPERTY(bool hasLatest READ hasLatest NOTIFY changed)
    Q_PROPERTY(double sensorTime READ sensorTime NOTIFY changed)
    // Seconds since the run's first reading (a CARMEN log's own clock is Unix time).
    Q_PROPERTY(double runTime READ runTime NOTIFY changed)
    Q_PROPERTY(int scansProcessed READ scansProcessed NOTIFY changed)
    Q_PROPERTY(int mapUpdates READ mapUpdates NOTIFY changed)
    Q_PROPERTY(double progress READ progress NOTIFY changed)
    Q_PROPERTY(int particles READ particles NOTIFY changed)
    Q_PROPERTY(double neff READ neff NOTIFY changed)
    Q_PROPERTY(int resamples READ resamples NOTIFY changed)
    Q_PROPERTY(double matchScore READ matchScore NOTIFY changed)
    // Accuracy of the merged map against the scenario's ground truth (when it has one).
    Q_PROPERTY(bool hasAccuracy READ hasAccuracy NOTIFY changed)
    Q_PROPERTY(double f1 READ f1 NOTIFY changed)
    Q_PROPERTY(double precision READ precision NOTIFY changed)
    Q_PROPERTY(double recall READ recall NOTIFY changed)
    Q_PROPERTY(double freeAgreement READ freeAgreement NOTIFY changed)
    // Edit revision that the newest merged map H carries.
    Q_PROPERTY(quint64 latestEditsRevision READ latestEditsRevision NOTIFY changed)
    // Samples in the history (one per snapshot with new scans).
    Q_PROPERTY(int samples READ samples NOTIFY changed)
    // Graph mapper: loop closures in force (removed ones not counted), and of those the
    // operator's.
    Q_PROPERTY(int closures READ closures NOTIFY changed)
    Q_PROPERTY(int manualClosures READ manualClosures NOTIFY changed)

public:
    explicit RunStatus(QObject* parent = nullptr);

    // The newest snapshot; null before the first of a run.
    const MapSnapshotPtr& latest() const { return m_latest; }
    // A new run: forgets the snapshot and the history.
    void clear();
    // Takes the run's newest snapshot.
    void update(MapSnapshotPtr s);

    bool hasLatest() const { return m_latest != nullptr; }
    double sensorTime() const { return m_latest ? m_latest->stamp : 0.0; }
    double runTime() const { return m_latest ? m_latest->stamp - m_latest->start_stamp : 0.0; }
    int scansProcessed() const {
        return m_latest ? static_cast<int>(m_latest->scans_processed) : 0;
    }
    int mapUpdates() const { return m_latest ? static_cast<int>(m_latest->map_updates) : 0; }
    double progress() const { return m_latest ? m_latest->progress : 0.0; }
    int particles() const { return m_latest ? m_latest->health.particles : 0; }
    double neff() const { return m_latest ? m_latest->health.neff : 0.0; }
    int resamples() const { return m_latest ? m_latest->health.resamples : 0; }
    double matchScore() const { return m_latest ? m_latest->health.match_score : 0.0; }
    bool hasAccuracy() const { return m_latest && m_latest->accuracy; }
    double f1() const { return hasAccuracy() ? m_latest->accuracy->f1 : 0.0; }
    double precision() const { return hasAccuracy() ? m_latest->accuracy->precision : 0.0; }
    double recall() const { return hasAccuracy() ? m_latest->accuracy->recall : 0.0; }
    double freeAgreement() const {
        return hasAccuracy() ? m_latest->accuracy->free_agreement : 0.0;
    }
    quint64 latestEditsRevision() const { return m_latest ? m_latest->edits_revision : 0; }
    int samples() const { return static_cast<int>(m_history.size()); }
    int closures() const { return countClosures(false); }
    int manualClosures() const { return countClosures(true); }

    // One plotted quantity over run time, as points (x: seconds since the first reading):
    // "neff", "matchScore", "f1" (simulations), "resamples" (one point per resampling event,
    // y: the event count so far). From sample `from` on (to append to a chart).
    Q_INVOKABLE QVariantList series(const QString& name, int from = 0) const;

signals:
    void changed();
    // A new history sample was added.
    void sampled();

private:
    int countClosures(bool manual_only) const {
        int n = 0;
        if (m_latest)
            for (const LoopClosure& c : m_latest->closures)
                n += c.enabled && (!manual_only || c.kind == ClosureKind::Manual);
        return n;
    }
    struct Sample {
        double t, neff, match, f1;
        int resamples;
        bool has_f1;
    };
    MapSnapshotPtr m_latest;
    std::vector<Sample> m_history;
};

}  // namespace augmap
