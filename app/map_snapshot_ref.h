#pragma once

#include <QtQml/qqmlregistration.h>
#include <QObject>

#include "map_snapshot.h"

namespace augmap {

// A map snapshot as a QML value: what a view is given to draw (SessionController::viewMap, a
// test's synthetic map). Holds the immutable snapshot; copying it copies a pointer.
class MapSnapshotRef {
    Q_GADGET
    QML_VALUE_TYPE(mapSnapshot)
    Q_PROPERTY(bool valid READ valid CONSTANT)
    Q_PROPERTY(int mapUpdates READ mapUpdates CONSTANT)

public:
    MapSnapshotRef() = default;
    explicit MapSnapshotRef(MapSnapshotPtr s) : m_snapshot(std::move(s)) {}

    const MapSnapshotPtr& get() const { return m_snapshot; }
    bool valid() const { return m_snapshot != nullptr; }
    int mapUpdates() const { return m_snapshot ? static_cast<int>(m_snapshot->map_updates) : 0; }
    friend bool operator==(const MapSnapshotRef& a, const MapSnapshotRef& b) {
        return a.m_snapshot == b.m_snapshot;
    }

private:
    MapSnapshotPtr m_snapshot;
};

}  // namespace augmap
