#include "eval/map_accuracy.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace augmap {

namespace {

enum : std::uint8_t { kCellUnknown = 0, kCellFree = 1, kCellOccupied = 2 };

std::uint8_t classify(std::int8_t v) {
    if (v >= kOccupiedThreshold) return kCellOccupied;
    if (v >= 0 || v == -100) return kCellFree;
    return kCellUnknown;
}

// World-frame bounds of the map's corners after the map -> truth transform.
void mapBounds(const GridInfo& m, const Pose2D& t, double& x0, double& y0, double& x1, double& y1) {
    x0 = y0 = std::numeric_limits<double>::infinity();
    x1 = y1 = -std::numeric_limits<double>::infinity();
    for (const double cx : {m.origin_x, m.maxX()})
        for (const double cy : {m.origin_y, m.maxY()}) {
            const Pose2D p = t.compose({cx, cy, 0.0});
            x0 = std::min(x0, p.x);
            y0 = std::min(y0, p.y);
            x1 = std::max(x1, p.x);
            y1 = std::max(y1, p.y);
        }
}

cv::Mat grow(const cv::Mat& mask, int cells) {
    if (cells <= 0) return mask.clone();
    cv::Mat out;
    const cv::Mat kernel =
        cv::getStructuringElement(cv::MORPH_RECT, {2 * cells + 1, 2 * cells + 1});
    cv::dilate(mask, out, kernel);
    return out;
}

}  // namespace

MapAccuracy computeMapAccuracy(const OccupancyGrid& map, const OccupancyGrid& ground_truth,
                               const Pose2D& map_in_truth, const AccuracyOptions& opts) {
    if (map.empty() || ground_truth.empty())
        throw std::invalid_argument("computeMapAccuracy: empty grid");
    if (opts.tolerance_cells < 0 || opts.seen_margin_cells < 0)
        throw std::invalid_argument("computeMapAccuracy: negative tolerance or margin");
    const GridInfo& gi = ground_truth.info();
    const GridInfo& mi = map.info();
    const double r = gi.resolution;

    // The evaluation lattice: the truth's, extended in whole cells to cover the map too.
    double bx0, by0, bx1, by1;
    mapBounds(mi, map_in_truth, bx0, by0, bx1, by1);
    const int pad_l = std::max(0, static_cast<int>(std::ceil((gi.origin_x - bx0) / r)));
    const int pad_b = std::max(0, static_cast<int>(std::ceil((gi.origin_y - by0) / r)));
    const int pad_r = std::max(0, static_cast<int>(std::ceil((bx1 - gi.maxX()) / r)));
    const int pad_t = std::max(0, static_cast<int>(std::ceil((by1 - gi.maxY()) / r)));
    GridInfo ei = gi;
    ei.origin_x -= pad_l * r;
    ei.origin_y -= pad_b * r;
    ei.width += pad_l + pad_r;
    ei.height += pad_b + pad_t;

    cv::Mat truth(ei.height, ei.width, CV_8UC1, cv::Scalar(kCellUnknown));
    for (int y = 0; y < gi.height; ++y)
        for (int x = 0; x < gi.width; ++x)
            truth.at<std::uint8_t>(y + pad_b, x + pad_l) = classify(ground_truth.at(x, y));

    // The map on the lattice: each cell takes the map value at its centre, and every occupied map
    // cell also marks the cell its centre falls in, so thin walls survive any resampling.
    cv::Mat pred(ei.height, ei.width, CV_8UC1, cv::Scalar(kCellUnknown));
    const Pose2D truth_to_map = map_in_truth.inverse();
    for (int y = 0; y < ei.height; ++y)
        for (int x = 0; x < ei.width; ++x) {
            const Pose2D p = truth_to_map.compose({ei.cellCenterX(x), ei.cellCenterY(y), 0.0});
            const CellIndex c = mi.worldToCell(p.x, p.y);
            if (mi.contains(c)) pred.at<std::uint8_t>(y, x) = classify(map.at(c));
        }
    for (int y = 0; y < mi.height; ++y)
        for (int x = 0; x < mi.width; ++x) {
            if (classify(map.at(x, y)) != kCellOccupied) continue;
            const Pose2D p = map_in_truth.compose({mi.cellCenterX(x), mi.cellCenterY(y), 0.0});
            const CellIndex c = ei.worldToCell(p.x, p.y);
            if (ei.contains(c)) pred.at<std::uint8_t>(c.y, c.x) = kCellOccupied;
        }

    const cv::Mat pred_occ = pred == kCellOccupied;
    const cv::Mat truth_occ = truth == kCellOccupied;
    const cv::Mat known = pred != kCellUnknown;
    const cv::Mat truth_occ_near = grow(truth_occ, opts.tolerance_cells);
    const cv::Mat pred_occ_near = grow(pred_occ, opts.tolerance_cells);
    const cv::Mat seen = grow(known, opts.seen_margin_cells);

    MapAccuracy a;
    const auto count = [](const cv::Mat& m) {
        return static_cast<std::size_t>(cv::countNonZero(m));
    };
    a.predicted_occupied = count(pred_occ);
    a.true_positives = count(pred_occ & truth_occ_near);
    const cv::Mat gt_seen = truth_occ & seen;
    a.gt_occupied_seen = count(gt_seen);
    a.gt_recalled = count(gt_seen & pred_occ_near);
    const cv::Mat judged = known & (truth != kCellUnknown);
    const cv::Mat pred_free = (pred == kCellFree) & judged;
    const cv::Mat truth_free = (truth == kCellFree) & judged;
    a.free_both = count(pred_free & truth_free);
    a.free_either = count(pred_free | truth_free);
    a.seen_cells = count(known);

    const auto ratio = [](std::size_t n, std::size_t d) {
        return d == 0 ? 1.0 : static_cast<double>(n) / static_cast<double>(d);
    };
    a.precision = ratio(a.true_positives, a.predicted_occupied);
    a.recall = ratio(a.gt_recalled, a.gt_occupied_seen);
    a.f1 = a.precision + a.recall > 0.0 ? 2.0 * a.precision * a.recall / (a.precision + a.recall)
                                        : 0.0;
    a.free_agreement = ratio(a.free_both, a.free_either);
    return a;
}

}  // namespace augmap
