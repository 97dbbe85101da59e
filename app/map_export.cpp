#include "map_export.h"

#include "io/map_picture.h"
#include "io/map_yaml.h"
#include "local_path.h"
#include "merge/merger.h"

namespace augmap {

namespace {
void saveMapOrThrow(const OccupancyGrid& g, const std::filesystem::path& yaml) {
    MapSaveOptions o;
    o.trinary_free_max = kOccupiedThreshold - 1;  // augmap's rule: occupied iff >= 60
    o.trinary_occupied_min = kOccupiedThreshold;
    saveMap(g, yaml, o);
}

MergeResult mergeAll(const MapExport::Source& s) {
    Merger merger;
    merger.setEdits(*s.edits);
    return merger.merge(s.robot->toGrid());
}
}  // namespace

MapExport::MapExport(std::function<Source()> source, QObject* parent)
    : QObject(parent), m_source(std::move(source)) {}

bool MapExport::run(const std::function<void(const Source&)>& write) {
    const Source s = m_source();
    if (!s.robot) {
        emit failed(tr("Nothing to export yet: no map has arrived"));
        return false;
    }
    try {
        write(s);
        return true;
    } catch (const std::exception& e) {
        emit failed(QString::fromUtf8(e.what()));
        return false;
    }
}

bool MapExport::exportMergedMap(const QString& pathOrUrl) {
    return run([&](const Source& s) { saveMapOrThrow(mergeAll(s).m, localPath(pathOrUrl)); });
}

bool MapExport::exportRobotMap(const QString& pathOrUrl) {
    return run([&](const Source& s) { saveMapOrThrow(s.robot->toGrid(), localPath(pathOrUrl)); });
}

bool MapExport::exportEditLayer(const QString& pathOrUrl) {
    return run([&](const Source& s) {
        OccupancyGrid u = s.edits->toGrid(s.robot->info());
        for (auto& v : u.mutableData())
            v = v == kEditOccupied ? 100 : v == kEditFree ? 0 : kUnknown;
        saveMapOrThrow(u, localPath(pathOrUrl));
    });
}

bool MapExport::exportKeepoutMask(const QString& pathOrUrl) {
    return run([&](const Source& s) {
        OccupancyGrid k = s.keepout->toGrid(s.robot->info());
        for (auto& v : k.mutableData()) v = v == kEditOccupied ? 100 : 0;
        saveMapOrThrow(k, localPath(pathOrUrl));
    });
}

bool MapExport::exportMapPicture(const QString& pathOrUrl) {
    return run(
        [&](const Source& s) { writeMapPicture(mergeAll(s).h, localPath(pathOrUrl), s.edits); });
}

}  // namespace augmap
