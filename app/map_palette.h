#pragma once

#include <QtQml/qqmlregistration.h>
#include <QColor>
#include <QObject>

#include "tile_image.h"

namespace augmap {

// The map's colours for QML (the legend), read from the same constants the tiles are coloured
// with (tile_image.h), so the legend and the map cannot drift apart.
class MapPalette : public QObject {
    Q_OBJECT
    QML_ELEMENT
    QML_SINGLETON
    Q_PROPERTY(QColor occupied READ occupied CONSTANT)
    Q_PROPERTY(QColor free READ free CONSTANT)
    Q_PROPERTY(QColor unknown READ unknown CONSTANT)
    Q_PROPERTY(QColor added READ added CONSTANT)
    Q_PROPERTY(QColor deleted READ deleted CONSTANT)
    Q_PROPERTY(QColor forcedUnknown READ forcedUnknown CONSTANT)
    // A free cell in the keepout zone (the zone tints whatever lies under it).
    Q_PROPERTY(QColor keepout READ keepout CONSTANT)

public:
    using QObject::QObject;
    static QColor occupied() { return QColor::fromRgb(palette::kOccupied); }
    static QColor free() { return QColor::fromRgb(palette::kFree); }
    static QColor unknown() { return QColor::fromRgb(palette::kUnknown); }
    static QColor added() { return QColor::fromRgb(palette::kAdded); }
    static QColor deleted() { return QColor::fromRgb(palette::kDeleted); }
    static QColor forcedUnknown() { return QColor::fromRgb(palette::kForcedUnknown); }
    static QColor keepout() { return QColor::fromRgb(keepoutTint(palette::kFree)); }
};

}  // namespace augmap
