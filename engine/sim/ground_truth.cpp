#include "sim/ground_truth.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace augmap {

namespace {

constexpr int kShift = 8;  // fixed-point bits of the polygon vertices handed to OpenCV

// Polygon vertices in fixed-point pixel coordinates (pixel centres at integers; row = grid y).
std::vector<cv::Point> toPixels(const Polygon2d& p, const GridInfo& info) {
    std::vector<cv::Point> out;
    out.reserve(p.size());
    for (const Eigen::Vector2d& v : p) {
        const double px = (v.x() - info.origin_x) / info.resolution - 0.5;
        const double py = (v.y() - info.origin_y) / info.resolution - 0.5;
        out.emplace_back(static_cast<int>(std::lround(px * (1 << kShift))),
                         static_cast<int>(std::lround(py * (1 << kShift))));
    }
    return out;
}

// Fills the polygon and draws its outline, so that slivers thinner than a cell still show.
void rasterize(cv::Mat& mask, const Polygon2d& p, const GridInfo& info) {
    const std::vector<std::vector<cv::Point>> polys{toPixels(p, info)};
    cv::fillPoly(mask, polys, cv::Scalar(255), cv::LINE_8, kShift);
    cv::polylines(mask, polys, true, cv::Scalar(255), 1, cv::LINE_8, kShift);
}

}  // namespace

OccupancyGrid groundTruthMap(const World& world, double resolution,
                             const GroundTruthOptions& options) {
    if (!(resolution > 0.0)) throw std::invalid_argument("ground truth resolution must be > 0");
    const Bounds2d b = world.bounds();
    GridInfo info;
    info.resolution = resolution;
    info.origin_x = std::floor((b.min.x() - options.margin) / resolution) * resolution;
    info.origin_y = std::floor((b.min.y() - options.margin) / resolution) * resolution;
    info.width = std::max(
        1, static_cast<int>(std::ceil((b.max.x() + options.margin - info.origin_x) / resolution)));
    info.height = std::max(
        1, static_cast<int>(std::ceil((b.max.y() + options.margin - info.origin_y) / resolution)));

    cv::Mat occupied = cv::Mat::zeros(info.height, info.width, CV_8UC1);
    for (const Obstacle& o : world.obstacles())
        if (!o.movable && o.blocksRobot(options.robot_height))
            rasterize(occupied, o.footprint, info);

    cv::Mat inside = cv::Mat::zeros(info.height, info.width, CV_8UC1);
    if (world.interior().empty()) {
        Bounds2d wb{{b.max}, {b.min}};
        for (const Obstacle& o : world.obstacles())
            for (const Eigen::Vector2d& v : o.footprint) {
                wb.min = wb.min.cwiseMin(v);
                wb.max = wb.max.cwiseMax(v);
            }
        rasterize(inside, boxPolygon(0.5 * (wb.min + wb.max), wb.max - wb.min, 0.0), info);
    } else {
        for (const Polygon2d& p : world.interior()) rasterize(inside, p, info);
    }

    cv::Mat free_space = inside & ~occupied;
    if (options.reachable_from) {
        const CellIndex seed =
            info.worldToCell(options.reachable_from->x(), options.reachable_from->y());
        cv::Mat reached = cv::Mat::zeros(info.height + 2, info.width + 2, CV_8UC1);
        if (info.contains(seed) && free_space.at<std::uint8_t>(seed.y, seed.x)) {
            cv::Mat work = free_space.clone();
            cv::floodFill(work, reached, cv::Point(seed.x, seed.y), cv::Scalar(255), nullptr,
                          cv::Scalar(0), cv::Scalar(0), 4 | cv::FLOODFILL_MASK_ONLY | (255 << 8));
        }
        free_space = reached(cv::Rect(1, 1, info.width, info.height)).clone();
    }

    OccupancyGrid grid(info, kUnknown);
    std::vector<std::int8_t>& data = grid.mutableData();
    for (int y = 0; y < info.height; ++y) {
        const std::uint8_t* occ = occupied.ptr<std::uint8_t>(y);
        const std::uint8_t* fr = free_space.ptr<std::uint8_t>(y);
        for (int x = 0; x < info.width; ++x) {
            std::int8_t& cell = data[info.index({x, y})];
            if (occ[x])
                cell = 100;
            else if (fr[x])
                cell = 0;
        }
    }
    grid.markAllDirty();
    return grid;
}

}  // namespace augmap
