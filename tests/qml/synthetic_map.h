#pragma once

// Synthetic map snapshots for the QML tests: known cells without waiting on the simulator.
#include <QObject>

#include <memory>

#include "map_snapshot_ref.h"

namespace augmap {

class SyntheticMap : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;

    // A width x height grid at `resolution` with its origin at (ox, oy): unknown padding round a
    // known area [w/4, 3w/4) x [h/4, 3h/4) of free cells, walled on its border and every 40
    // cells. A short trajectory, the robot in the middle, a few scan hits.
    Q_INVOKABLE augmap::MapSnapshotRef rooms(int width, int height, double resolution, double ox,
                                             double oy) {
        OccupancyGrid g(GridInfo{resolution, ox, oy, width, height}, kUnknown);
        const int x0 = width / 4, x1 = 3 * width / 4, y0 = height / 4, y1 = 3 * height / 4;
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) {
                const bool wall = x == x0 || x == x1 - 1 || y == y0 || y == y1 - 1 ||
                                  (x - x0) % 40 == 39 || (y - y0) % 40 == 39;
                g.set(x, y, wall ? 100 : 0);
            }
        auto s = std::make_shared<MapSnapshot>();
        s->robot = std::make_shared<const TiledGrid>(g);
        s->merged = s->robot;  // H = G: no edits merged yet
        const double cx = ox + width / 2 * resolution, cy = oy + height / 2 * resolution;
        s->pose = {cx, cy, 0.0};
        s->trajectory = std::make_shared<const std::vector<TimedPose>>(
            std::vector<TimedPose>{{0.0, {cx - 1.0, cy, 0.0}}, {1.0, {cx, cy, 0.0}}});
        s->scan_points = {{static_cast<float>(cx + 0.5), static_cast<float>(cy)}};
        s->map_updates = ++m_updates;
        s->stamp = 12.5;
        return MapSnapshotRef(std::move(s));
    }

    // `base` with robot cell (x, y) set to `value` (H = G); unchanged tiles are shared.
    Q_INVOKABLE augmap::MapSnapshotRef withCell(const augmap::MapSnapshotRef& base, int x, int y,
                                                int value) {
        const MapSnapshot& b = *base.get();
        OccupancyGrid g(b.robot->info(), kUnknown);
        for (int yy = 0; yy < g.info().height; ++yy)
            for (int xx = 0; xx < g.info().width; ++xx) g.set(xx, yy, b.robot->at(xx, yy));
        g.set(x, y, static_cast<std::int8_t>(value));
        auto s = std::make_shared<MapSnapshot>(b);
        s->robot = std::make_shared<const TiledGrid>(g, b.robot.get());
        s->merged = s->robot;
        s->map_updates = ++m_updates;
        return MapSnapshotRef(std::move(s));
    }

    // `base` with one more loop closure (a graph mapper's) between world points (x0, y0) and
    // (x1, y1): automatic or the operator's, enabled or removed. Ids count from 1.
    Q_INVOKABLE augmap::MapSnapshotRef withClosure(const augmap::MapSnapshotRef& base, double x0,
                                                   double y0, double x1, double y1, bool manual,
                                                   bool enabled) {
        auto s = std::make_shared<MapSnapshot>(*base.get());
        LoopClosure c;
        c.id = static_cast<int>(s->closures.size()) + 1;
        c.from_pose = {x0, y0, 0.0};
        c.to_pose = {x1, y1, 0.0};
        c.kind = manual ? ClosureKind::Manual : ClosureKind::Automatic;
        c.enabled = enabled;
        s->closures.push_back(c);
        s->map_updates = ++m_updates;
        return MapSnapshotRef(std::move(s));
    }

private:
    std::size_t m_updates = 0;
};

}  // namespace augmap
