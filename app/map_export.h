#pragma once

#include <QtQml/qqmlregistration.h>
#include <QObject>

#include <functional>
#include <memory>

#include "grid/tiled_grid.h"
#include "merge/edit_layer.h"

namespace augmap {

// Export: the five map_server / picture exports of the current map. Each writes atomically
// (the image beside the YAML) and reports a failure through failed() with the file named.
class MapExport : public QObject {
    Q_OBJECT
    QML_ELEMENT
    QML_UNCREATABLE("MapExport is owned by SessionController")

public:
    // What is exported: the robot's map G, the operator's whole edit layer U (sent or not:
    // what they see) and the keepout zone.
    struct Source {
        std::shared_ptr<const TiledGrid> robot;  // null: no map yet
        const EditLayer* edits = nullptr;
        const EditLayer* keepout = nullptr;
    };

    MapExport(std::function<Source()> source, QObject* parent = nullptr);

    // map_server YAML + image. The merged map is M, what goes to navigation; the edit layer is
    // written as its own map (added cells occupied, deleted cells free, the rest unknown); the
    // keepout mask is a nav2 costmap-filter mask with the map's origin and resolution (keepout
    // occupied, the rest free). Paths or file:// URLs; false on failure.
    Q_INVOKABLE bool exportMergedMap(const QString& yamlPathOrUrl);
    Q_INVOKABLE bool exportRobotMap(const QString& yamlPathOrUrl);
    Q_INVOKABLE bool exportEditLayer(const QString& yamlPathOrUrl);
    Q_INVOKABLE bool exportKeepoutMask(const QString& yamlPathOrUrl);
    // The merged map as a picture (PNG), edits coloured.
    Q_INVOKABLE bool exportMapPicture(const QString& pngPathOrUrl);

signals:
    void failed(QString message);

private:
    bool run(const std::function<void(const Source&)>& write);
    std::function<Source()> m_source;
};

}  // namespace augmap
