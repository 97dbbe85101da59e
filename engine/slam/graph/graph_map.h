#pragma once

#include <cstdint>
#include <memory>
#include <set>
#include <unordered_map>
#include <vector>

#include "core/pose2d.h"
#include "grid/grid_info.h"
#include "grid/occupancy_grid.h"
#include "slam/graph/likelihood_field.h"

namespace augmap {

// A node's scan in the robot frame: laser origin and beam end points (hit = an obstacle; the
// others were cropped at the drawing range and only clear the cells they pass).
struct NodeScan {
    Point2 laser;
    std::vector<Point2> ends;
    std::vector<std::uint8_t> hit;
    std::vector<Point2> match;  // the hits used for matching
};

// G of the graph mapper: hit and pass counts per world cell, summed over the nodes' scans drawn
// at their poses. A node that moved is taken out at its old pose and drawn at its new one
// (integer counts: exactly reversible, so the result equals a full redraw). Rendering re-makes
// only the tiles whose counts changed, over a geometry that only grows in whole tiles, so the
// tiles the snapshot path compares stay equal where nothing moved. Forced cells (the operator's
// edits, world-anchored) override the counts.
class GraphMap {
public:
    static constexpr int kTile = 64;
    GraphMap(double resolution, double occ_thresh);

    // Adds (sign +1) or removes (sign -1) the scan drawn at `pose`.
    void draw(const NodeScan& s, const Pose2D& pose, int sign);
    // Replaces the forced cells (value >= 60 occupied, else free).
    void setForced(std::unordered_map<WorldCell, std::int8_t, WorldCellHash> forced);
    const std::unordered_map<WorldCell, std::int8_t, WorldCellHash>& forced() const {
        return m_forced;
    }
    // The map; tiles not changed since the last call are not recomputed.
    OccupancyGrid render() const;
    // Tiles recomputed by the last render() (diagnostics, tests).
    std::size_t lastRenderedTiles() const { return m_last_rendered; }
    double resolution() const { return m_res; }

private:
    struct Tile {
        std::vector<std::uint32_t> hits, visits;
        Tile() : hits(kTile * kTile, 0), visits(kTile * kTile, 0) {}
    };
    static std::int64_t key(std::int64_t tx, std::int64_t ty) {
        return (tx << 32) ^ static_cast<std::uint32_t>(ty);
    }
    Tile& tileFor(std::int64_t tx, std::int64_t ty);
    void touch(std::int64_t tx, std::int64_t ty);
    std::int8_t value(const Tile* t, int local) const;

    double m_res, m_thr;
    std::unordered_map<std::int64_t, std::unique_ptr<Tile>> m_tiles;
    std::unordered_map<WorldCell, std::int8_t, WorldCellHash> m_forced;
    std::int64_t m_x0 = 0, m_y0 = 0, m_x1 = 0, m_y1 = 0;  // tile extent [x0, x1) x [y0, y1)
    mutable std::set<std::pair<std::int64_t, std::int64_t>> m_dirty;
    mutable OccupancyGrid m_cache;
    mutable std::size_t m_last_rendered = 0;
};

}  // namespace augmap
