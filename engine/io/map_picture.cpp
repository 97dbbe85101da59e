#include "io/map_picture.h"

#include <cmath>
#include <stdexcept>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "io/atomic_file.h"
#include "io/io_error.h"
#include "merge/merge_rule.h"

namespace augmap {

namespace {
cv::Vec3b bgr(const unsigned char (&rgb)[3]) {
    return {rgb[2], rgb[1], rgb[0]};
}
}  // namespace

void writeMapPicture(const OccupancyGrid& grid, const std::filesystem::path& file,
                     const EditLayer* edits, int pixels_per_cell) {
    const GridInfo& info = grid.info();
    if (grid.empty()) throw std::invalid_argument("writeMapPicture: the map is empty");
    if (pixels_per_cell < 1 || pixels_per_cell > 64)
        throw std::invalid_argument("writeMapPicture: pixels_per_cell must be 1..64");
    if (static_cast<std::uint64_t>(grid.data().size()) *
            static_cast<std::uint64_t>(pixels_per_cell) *
            static_cast<std::uint64_t>(pixels_per_cell) >
        kMaxIoCells)
        throw std::invalid_argument("writeMapPicture: the picture would exceed " +
                                    std::to_string(kMaxIoCells) + " pixels");
    if (edits && std::abs(edits->resolution() - info.resolution) > 1e-12)
        throw std::invalid_argument(
            "writeMapPicture: edit layer resolution differs from the map's");

    const int w = info.width, h = info.height;
    cv::Mat cells(h, w, CV_8UC3);
    for (int y = 0; y < h; ++y) {
        auto* out = cells.ptr<cv::Vec3b>(h - 1 - y);  // north up: top picture row = last grid row
        for (int x = 0; x < w; ++x) {
            const int v = grid.at(x, y);
            if (v >= kOccupiedThreshold && v <= 100)
                out[x] = bgr(PictureColours::occupied);
            else if (v >= 0 && v < kOccupiedThreshold)
                out[x] = bgr(PictureColours::free);
            else if (v == kEditFree)
                out[x] = bgr(PictureColours::deleted);
            else
                out[x] = bgr(PictureColours::unknown);
        }
    }
    if (edits) {
        for (const auto& [w_cell, value] : edits->cells()) {
            const CellIndex c = info.fromWorldCell(w_cell);
            if (!info.contains(c)) continue;
            cells.at<cv::Vec3b>(h - 1 - c.y, c.x) =
                bgr(value == kEditOccupied  ? PictureColours::added
                    : value == kEditUnknown ? PictureColours::unknown
                                            : PictureColours::deleted);
        }
    }
    cv::Mat picture = cells;
    if (pixels_per_cell > 1) {
        picture = cv::Mat(h * pixels_per_cell, w * pixels_per_cell, CV_8UC3);
        for (int py = 0; py < picture.rows; ++py) {
            const auto* in = cells.ptr<cv::Vec3b>(py / pixels_per_cell);
            auto* out = picture.ptr<cv::Vec3b>(py);
            for (int px = 0; px < picture.cols; ++px) out[px] = in[px / pixels_per_cell];
        }
    }
    std::string ext = file.extension().string();
    if (ext.empty()) throw IoError(file, "no file extension to choose the picture format by");
    std::vector<std::uint8_t> encoded;
    try {
        if (!cv::imencode(ext, picture, encoded))
            throw IoError(file, "cannot encode the picture as " + ext);
    } catch (const cv::Exception& e) {
        throw IoError(file, "cannot encode the picture as " + ext + ": " + e.msg);
    }
    writeFileAtomic(
        file, std::string_view(reinterpret_cast<const char*>(encoded.data()), encoded.size()));
}

}  // namespace augmap
