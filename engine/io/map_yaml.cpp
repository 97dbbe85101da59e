#include "io/map_yaml.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "io/atomic_file.h"

namespace augmap {

namespace fs = std::filesystem;
using Severity = MapIssue::Severity;

namespace {

constexpr std::size_t kMaxYamlBytes = 1 << 20;
// A 16-bit 10000 x 10000 PGM is 200 MB; a larger file is refused before it is read.
constexpr std::size_t kMaxImageBytes = std::size_t{256} << 20;
// What a decoded image may occupy (pixels x channels x bytes per channel), judged from the
// header before OpenCV allocates it: a 10000 x 10000 RGB image fits, an RGBA 16-bit one not.
constexpr std::uint64_t kMaxDecodedImageBytes = std::uint64_t{400} << 20;
constexpr int kFreePixel = 254;
constexpr int kOccupiedPixel = 0;
constexpr int kUnknownPixel = 205;
constexpr double kTrinaryFreeThresh = 0.196;
constexpr double kTrinaryOccupiedThresh = 0.65;

// The shortest decimal text that reads back as exactly d.
std::string formatNumber(double d) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, d);
    return std::string(buf, r.ptr);
}

bool leavesFolder(const fs::path& relative_or_absolute) {
    if (relative_or_absolute.is_absolute()) return true;
    for (const auto& part : relative_or_absolute.lexically_normal())
        if (part == "..") return true;
    return false;
}

std::string lowerExtension(const fs::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

// Collects issues; error() records and remembers the first error for the IoError.
class Issues {
public:
    explicit Issues(std::vector<MapIssue>& out) : m_out(out) {}
    void warn(const fs::path& file, std::string message, int line = 0) {
        m_out.push_back({Severity::Warning, file, line, std::move(message)});
    }
    void error(const fs::path& file, std::string message, int line = 0) {
        m_out.push_back({Severity::Error, file, line, std::move(message)});
    }
    bool hasError() const {
        return std::any_of(m_out.begin(), m_out.end(),
                           [](const MapIssue& i) { return i.severity == Severity::Error; });
    }
    // Throws an IoError for the first error, if any.
    void throwIfError() const {
        for (const MapIssue& i : m_out)
            if (i.severity == Severity::Error) throw IoError(i.file, i.message, i.line);
    }
    // Records the error and throws it at once.
    [[noreturn]] void fatal(const fs::path& file, std::string message, int line = 0) {
        error(file, message, line);
        throw IoError(file, std::move(message), line);
    }

private:
    std::vector<MapIssue>& m_out;
};

int lineOf(const YAML::Node& n) {
    const YAML::Mark m = n.Mark();
    return m.line >= 0 ? m.line + 1 : 0;
}

// --- Image header sniffing: refuse huge images before decoding them. ---

// An image's size from its header, and the most bytes per pixel it can decode to.
struct ImageHeader {
    std::uint64_t width = 0, height = 0;
    std::uint64_t bytes_per_pixel = 1;
};

std::optional<ImageHeader> pngSize(std::string_view b) {
    static constexpr unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (b.size() < 26 || std::memcmp(b.data(), sig, 8) != 0 || b.substr(12, 4) != "IHDR")
        return std::nullopt;
    const auto be32 = [&](std::size_t o) {
        std::uint64_t v = 0;
        for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(b[o + i]);
        return v;
    };
    const auto depth = static_cast<unsigned char>(b[24]);
    const auto colour = static_cast<unsigned char>(b[25]);
    // Grey 1, grey+alpha 2, RGB and palette 3 (OpenCV expands palettes), RGBA 4 channels.
    const std::uint64_t channels = colour == 0 ? 1 : colour == 4 ? 2 : colour == 6 ? 4 : 3;
    return ImageHeader{be32(16), be32(20), channels * (depth > 8 ? 2 : 1)};
}

// Windows BMP: BITMAPINFOHEADER (or a later one) width and height at bytes 18 and 22 (the height
// may be negative: top-down rows); OpenCV decodes to at most 4 channels of 8 bits.
std::optional<ImageHeader> bmpSize(std::string_view b) {
    if (b.size() < 26 || b[0] != 'B' || b[1] != 'M') return std::nullopt;
    const auto le32 = [&](std::size_t o) {
        std::uint32_t v = 0;
        for (std::size_t i = 4; i-- > 0;) v = (v << 8) | static_cast<unsigned char>(b[o + i]);
        return static_cast<std::int32_t>(v);
    };
    const auto magnitude = [](std::int32_t v) {
        return v < 0 ? static_cast<std::uint64_t>(-static_cast<std::int64_t>(v))
                     : static_cast<std::uint64_t>(v);
    };
    return ImageHeader{magnitude(le32(18)), magnitude(le32(22)), 4};
}

std::optional<ImageHeader> pnmSize(std::string_view b) {
    if (b.size() < 3 || b[0] != 'P' || b[1] < '1' || b[1] > '6') return std::nullopt;
    std::size_t i = 2;
    std::uint64_t v[2] = {0, 0};
    for (std::uint64_t& out : v) {
        for (;;) {  // skip white space and comments
            while (i < b.size() && std::isspace(static_cast<unsigned char>(b[i]))) ++i;
            if (i < b.size() && b[i] == '#') {
                while (i < b.size() && b[i] != '\n') ++i;
                continue;
            }
            break;
        }
        if (i >= b.size() || !std::isdigit(static_cast<unsigned char>(b[i]))) return std::nullopt;
        while (i < b.size() && std::isdigit(static_cast<unsigned char>(b[i]))) {
            out = out * 10 + static_cast<std::uint64_t>(b[i] - '0');
            if (out > (std::uint64_t{1} << 40)) return ImageHeader{out, out, 6};
            ++i;
        }
    }
    // Bitmaps 1 byte, grey up to 2 (16 bits), colour up to 6 bytes per pixel.
    const std::uint64_t bpp = b[1] == '1' || b[1] == '4' ? 1 : b[1] == '2' || b[1] == '5' ? 2 : 6;
    return ImageHeader{v[0], v[1], bpp};
}

// --- Loading ---

struct YamlFields {
    std::string image;
    int image_line = 0;
    double resolution = 0.0;
    double origin[3] = {0.0, 0.0, 0.0};
    int origin_line = 0;
    bool negate = false;
    int negate_line = 0;
    double free_thresh = 0.0;
    int free_line = 0;
    double occupied_thresh = 0.0;
    int occupied_line = 0;
    MapMode mode = MapMode::Trinary;
};

YamlFields readYamlFields(const fs::path& yaml, Issues& issues) {
    const std::string text = readFileBytes(yaml, kMaxYamlBytes);
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        issues.fatal(yaml, "invalid YAML: " + e.msg, e.mark.line >= 0 ? e.mark.line + 1 : 0);
    }
    if (!root.IsMap())
        issues.fatal(yaml,
                     "is not a map_server YAML (expected a mapping with image, resolution, "
                     "origin, ...)");
    YamlFields f;
    static const std::set<std::string> known = {"image", "resolution",  "origin",         "negate",
                                                "mode",  "free_thresh", "occupied_thresh"};
    std::map<std::string, int> seen;  // key -> line of its first appearance
    for (const auto& kv : root) {
        const std::string key = kv.first.Scalar();
        const int line = lineOf(kv.first);
        if (const auto [it, fresh] = seen.emplace(key, line); !fresh)
            issues.error(yaml,
                         key + " appears twice (first on line " + std::to_string(it->second) + ")",
                         line);
        else if (!known.count(key))
            issues.warn(yaml, "unknown key '" + key + "' is ignored", line);
    }
    const auto number = [&](const char* key, double& out, int& line) {
        const YAML::Node n = root[key];
        if (!n.IsDefined() || n.IsNull()) {
            issues.error(yaml, std::string(key) + " is missing");
            return false;
        }
        line = lineOf(n);
        if (!n.IsScalar() || !YAML::convert<double>::decode(n, out) || !std::isfinite(out)) {
            issues.error(yaml, std::string(key) + " must be a number", line);
            return false;
        }
        return true;
    };

    const YAML::Node image = root["image"];
    if (!image.IsDefined() || image.IsNull()) {
        issues.error(yaml, "image is missing");
    } else if (!image.IsScalar() || image.Scalar().empty()) {
        issues.error(yaml, "image must be a file name", lineOf(image));
    } else {
        f.image = image.Scalar();
        f.image_line = lineOf(image);
    }

    int res_line = 0;
    if (number("resolution", f.resolution, res_line) && !(f.resolution > 0.0))
        issues.error(yaml, "resolution must be positive, not " + formatNumber(f.resolution),
                     res_line);

    const YAML::Node origin = root["origin"];
    if (!origin.IsDefined() || origin.IsNull()) {
        issues.error(yaml, "origin is missing (expected [x, y, yaw])");
    } else {
        f.origin_line = lineOf(origin);
        if (!origin.IsSequence() || origin.size() != 3) {
            issues.error(yaml,
                         "origin must have 3 values [x, y, yaw]" +
                             (origin.IsSequence() ? ", not " + std::to_string(origin.size())
                                                  : std::string()),
                         f.origin_line);
        } else {
            for (std::size_t i = 0; i < 3; ++i) {
                if (!origin[i].IsScalar() ||
                    !YAML::convert<double>::decode(origin[i], f.origin[i]) ||
                    !std::isfinite(f.origin[i])) {
                    issues.error(yaml, "origin values must be numbers [x, y, yaw]", f.origin_line);
                    break;
                }
            }
        }
    }

    const YAML::Node negate = root["negate"];
    if (!negate.IsDefined() || negate.IsNull()) {
        issues.error(yaml, "negate is missing (0 or 1)");
    } else {
        f.negate_line = lineOf(negate);
        int as_int = 0;
        bool as_bool = false;
        if (negate.IsScalar() && YAML::convert<int>::decode(negate, as_int))
            f.negate = as_int != 0;
        else if (negate.IsScalar() && YAML::convert<bool>::decode(negate, as_bool))
            f.negate = as_bool;
        else
            issues.error(yaml, "negate must be 0 or 1", f.negate_line);
    }

    const bool have_free = number("free_thresh", f.free_thresh, f.free_line);
    const bool have_occ = number("occupied_thresh", f.occupied_thresh, f.occupied_line);

    const YAML::Node mode = root["mode"];
    if (mode.IsDefined() && !mode.IsNull()) {
        const auto m = mode.IsScalar() ? parseMapMode(mode.Scalar()) : std::nullopt;
        if (!m)
            issues.error(yaml, "mode must be trinary, scale or raw", lineOf(mode));
        else
            f.mode = *m;
    }

    if (have_free && (f.free_thresh < 0.0 || f.free_thresh > 1.0))
        issues.warn(yaml, "free_thresh " + formatNumber(f.free_thresh) + " is outside [0, 1]",
                    f.free_line);
    if (have_occ && (f.occupied_thresh < 0.0 || f.occupied_thresh > 1.0))
        issues.warn(yaml,
                    "occupied_thresh " + formatNumber(f.occupied_thresh) + " is outside [0, 1]",
                    f.occupied_line);
    if (have_free && have_occ && f.free_thresh >= f.occupied_thresh) {
        const std::string msg = "free_thresh " + formatNumber(f.free_thresh) +
                                " is not below occupied_thresh " + formatNumber(f.occupied_thresh);
        if (f.mode == MapMode::Scale)
            issues.error(yaml, msg + " (scale mode divides by their difference)", f.free_line);
        else
            issues.warn(yaml, msg, f.free_line);
    }
    if (f.negate && f.mode == MapMode::Raw)
        issues.warn(yaml, "negate is ignored in raw mode (nav2 reads raw grey levels as they are)",
                    f.negate_line);
    if (f.origin[2] != 0.0)
        issues.warn(yaml,
                    "origin yaw is " + formatNumber(f.origin[2]) +
                        " rad; augmap grids are axis-aligned, the map is used unrotated",
                    f.origin_line);
    return f;
}

// The occupancy value nav2 gives a pixel of brightness `shade` (0 black .. 1 white); the scale
// mode's "not fully opaque -> unknown" rule is applied by the caller.
std::int8_t classify(const YamlFields& f, double shade) {
    const double occ = f.negate ? shade : 1.0 - shade;
    switch (f.mode) {
        case MapMode::Trinary:
            if (f.occupied_thresh < occ) return 100;
            if (occ < f.free_thresh) return 0;
            return kUnknown;
        case MapMode::Scale:
            if (f.occupied_thresh < occ) return 100;
            if (occ < f.free_thresh) return 0;
            return static_cast<std::int8_t>(
                std::rint((occ - f.free_thresh) / (f.occupied_thresh - f.free_thresh) * 100.0));
        case MapMode::Raw: {
            const double v = std::round(shade * 255.0);
            return v >= 0.0 && v <= 100.0 ? static_cast<std::int8_t>(v) : kUnknown;
        }
    }
    return kUnknown;
}

cv::Mat decodeImage(const fs::path& image, Issues& issues) {
    std::error_code ec;
    if (!fs::exists(image, ec)) issues.fatal(image, "image file does not exist");
    const std::string bytes = readFileBytes(image, kMaxImageBytes);
    // Only formats whose header gives the size are decoded: OpenCV would otherwise allocate
    // whatever a 100-byte header claims before it finds the data missing.
    auto size = pngSize(bytes);
    if (!size) size = pnmSize(bytes);
    if (!size) size = bmpSize(bytes);
    if (!size)
        issues.fatal(image,
                     "cannot decode the image: unsupported image format (PGM / PPM, PNG or BMP "
                     "expected)");
    const auto [w, h, bpp] = *size;
    if (w > (std::uint64_t{1} << 31) || h > (std::uint64_t{1} << 31) || w * h > kMaxIoCells)
        issues.fatal(image, "image is " + std::to_string(w) + " x " + std::to_string(h) +
                                " pixels, more than the limit of " + std::to_string(kMaxIoCells));
    if (w * h * bpp > kMaxDecodedImageBytes)
        issues.fatal(image, "image is " + std::to_string(w) + " x " + std::to_string(h) +
                                " pixels of up to " + std::to_string(bpp) +
                                " bytes: decoded it would exceed the limit of " +
                                std::to_string(kMaxDecodedImageBytes >> 20) + " MiB");
    cv::Mat img;
    try {
        const cv::Mat buf(1, static_cast<int>(bytes.size()), CV_8U,
                          const_cast<char*>(bytes.data()));
        img = cv::imdecode(buf, cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception& e) {
        issues.fatal(image, "cannot decode the image: " + e.msg);
    }
    if (img.empty())
        issues.fatal(image, "cannot decode the image (corrupt, truncated or not an image)");
    if (static_cast<std::uint64_t>(img.cols) * static_cast<std::uint64_t>(img.rows) > kMaxIoCells)
        issues.fatal(image, "image is " + std::to_string(img.cols) + " x " +
                                std::to_string(img.rows) + " pixels, more than the limit of " +
                                std::to_string(kMaxIoCells));
    if (img.depth() != CV_8U && img.depth() != CV_16U)
        issues.fatal(image, "unsupported pixel depth (8- or 16-bit grey or colour expected)");
    if (img.channels() > 4) issues.fatal(image, "unsupported number of channels");
    return img;
}

template <class T>
void convertPixels(const cv::Mat& img, const YamlFields& f, OccupancyGrid& grid,
                   std::vector<std::uint64_t>& histogram, bool& translucent) {
    const int ch = img.channels();
    const bool has_alpha = ch == 2 || ch == 4;
    const bool alpha_in_grey = has_alpha && f.mode == MapMode::Trinary;
    const std::uint64_t maxval = sizeof(T) == 1 ? 255 : 65535;
    const std::uint64_t n = alpha_in_grey ? 4 : 3;
    // One table entry per possible channel sum.
    std::vector<std::int8_t> lut(static_cast<std::size_t>(n * maxval + 1));
    for (std::size_t s = 0; s < lut.size(); ++s)
        lut[s] = classify(f, static_cast<double>(s) / static_cast<double>(n * maxval));
    histogram.assign(lut.size(), 0);
    auto& data = grid.mutableData();
    const int w = img.cols, h = img.rows;
    for (int y = 0; y < h; ++y) {
        const T* row = img.ptr<T>(y);
        std::int8_t* out = data.data() + static_cast<std::size_t>(h - 1 - y) * w;
        for (int x = 0; x < w; ++x) {
            const T* px = row + static_cast<std::ptrdiff_t>(x) * ch;
            std::uint64_t sum =
                ch >= 3 ? std::uint64_t{px[0]} + px[1] + px[2] : 3 * std::uint64_t{px[0]};
            const std::uint64_t alpha = has_alpha ? px[ch - 1] : maxval;
            if (alpha != maxval) translucent = true;
            if (alpha_in_grey) sum += alpha;
            ++histogram[sum];
            out[x] = (f.mode == MapMode::Scale && alpha != maxval) ? kUnknown : lut[sum];
        }
    }
}

LoadedMap loadInto(const fs::path& yaml, std::vector<MapIssue>& out) {
    Issues issues(out);
    const YamlFields f = readYamlFields(yaml, issues);
    issues.throwIfError();

    fs::path image = f.image;
    if (image.is_absolute())
        issues.warn(yaml,
                    "image path '" + f.image +
                        "' is absolute (it leaves the YAML's folder; the map breaks when moved)",
                    f.image_line);
    else if (leavesFolder(image))
        issues.warn(yaml, "image path '" + f.image + "' leaves the YAML's folder", f.image_line);
    if (image.is_relative()) image = yaml.parent_path() / image;

    const cv::Mat img = decodeImage(image, issues);
    GridInfo info;
    info.resolution = f.resolution;
    info.origin_x = f.origin[0];
    info.origin_y = f.origin[1];
    info.width = img.cols;
    info.height = img.rows;
    if (const std::string error = info.geometryError(); !error.empty())
        issues.fatal(yaml, "map geometry: " + error, f.origin_line);
    LoadedMap result;
    result.grid = OccupancyGrid(info, kUnknown);
    std::vector<std::uint64_t> histogram;
    bool translucent = false;
    if (img.depth() == CV_8U)
        convertPixels<std::uint8_t>(img, f, result.grid, histogram, translucent);
    else
        convertPixels<std::uint16_t>(img, f, result.grid, histogram, translucent);
    result.grid.markAllDirty();

    const int ch = img.channels();
    if (ch == 2 || ch == 4) {
        switch (f.mode) {
            case MapMode::Trinary:
                issues.warn(image,
                            "image has an alpha channel: in trinary mode nav2 averages it into "
                            "the grey level, so opaque pixels load lighter (opaque 205 loads as "
                            "free)");
                break;
            case MapMode::Scale:
                if (translucent)
                    issues.warn(image,
                                "image has an alpha channel: pixels that are not fully opaque "
                                "load as unknown");
                break;
            case MapMode::Raw:
                issues.warn(image, "image has an alpha channel, which raw mode ignores");
                break;
        }
    }
    if (f.mode == MapMode::Trinary) {
        // Grey levels that land between the thresholds, other than the unknown grey itself.
        const double maxval = img.depth() == CV_8U ? 255.0 : 65535.0;
        const double n = (ch == 2 || ch == 4) ? 4.0 : 3.0;
        const double unknown_shade = (f.negate ? 255.0 - kUnknownPixel : kUnknownPixel) / 255.0;
        std::uint64_t odd = 0, unknown_grey = 0;
        std::vector<int> examples;
        std::int8_t unknown_grey_value = kUnknown;
        for (std::size_t s = 0; s < histogram.size(); ++s) {
            if (!histogram[s]) continue;
            const double shade = static_cast<double>(s) / (n * maxval);
            const std::int8_t v = classify(f, shade);
            if (std::abs(shade - unknown_shade) < 1e-9) {
                unknown_grey += histogram[s];
                unknown_grey_value = v;
            } else if (v == kUnknown) {
                odd += histogram[s];
                if (examples.size() < 5)
                    examples.push_back(static_cast<int>(std::lround(shade * 255.0)));
            }
        }
        if (odd) {
            std::string levels;
            for (int e : examples) levels += (levels.empty() ? "" : ", ") + std::to_string(e);
            issues.warn(image, std::to_string(odd) + " pixels with grey levels other than " +
                                   std::to_string(f.negate ? 255 - kUnknownPixel : kUnknownPixel) +
                                   " (e.g. " + levels +
                                   ") lie between the thresholds and load as unknown");
        }
        if (unknown_grey && unknown_grey_value != kUnknown)
            issues.warn(image, std::to_string(unknown_grey) + " pixels of the unknown grey " +
                                   std::to_string(f.negate ? 255 - kUnknownPixel : kUnknownPixel) +
                                   " load as " + (unknown_grey_value == 0 ? "free" : "occupied") +
                                   " with free_thresh " + formatNumber(f.free_thresh) +
                                   " / occupied_thresh " + formatNumber(f.occupied_thresh) +
                                   " (use free_thresh <= 0.196 to keep them unknown)");
    }
    result.yaw = f.origin[2];
    result.mode = f.mode;
    result.free_thresh = f.free_thresh;
    result.occupied_thresh = f.occupied_thresh;
    result.negate = f.negate;
    result.image = image;
    return result;
}

// --- Saving ---

struct SavePlan {
    fs::path image;         // where the image goes
    std::string yaml_name;  // the image as written in the YAML (relative to its folder)
    std::string format;     // ".pgm" or ".png"
    double free_thresh;
    double occupied_thresh;
};

SavePlan planSave(const OccupancyGrid& grid, const fs::path& yaml, const MapSaveOptions& o,
                  Issues& issues) {
    SavePlan p;
    const bool scale = o.mode == MapMode::Scale;
    p.free_thresh = o.free_thresh.value_or(scale ? 0.0 : kTrinaryFreeThresh);
    p.occupied_thresh = o.occupied_thresh.value_or(scale ? 1.0 : kTrinaryOccupiedThresh);
    if (o.image.empty()) {
        p.image = yaml;
        p.image.replace_extension(scale ? ".png" : ".pgm");
    } else {
        p.image = o.image.is_relative() ? yaml.parent_path() / o.image : o.image;
    }
    p.format = lowerExtension(p.image);
    const fs::path folder = yaml.parent_path().empty() ? fs::path(".") : yaml.parent_path();
    const fs::path image_folder =
        p.image.parent_path().empty() ? fs::path(".") : p.image.parent_path();
    fs::path rel = fs::absolute(image_folder)
                       .lexically_normal()
                       .lexically_relative(fs::absolute(folder).lexically_normal()) /
                   p.image.filename();
    rel = rel.lexically_normal();
    p.yaml_name = rel.empty() ? p.image.filename().string() : rel.string();

    if (yaml.filename().empty()) issues.error(yaml, "not a file name");
    if (fs::absolute(p.image).lexically_normal() == fs::absolute(yaml).lexically_normal())
        issues.error(yaml, "the image would overwrite the YAML itself");
    if (p.format != ".pgm" && p.format != ".png")
        issues.error(p.image, "unsupported image format '" + p.format + "' (use .pgm or .png)");
    if (scale && p.format != ".png")
        issues.error(p.image, "scale mode needs a PNG image: unknown cells are transparent");
    if (leavesFolder(rel))
        issues.warn(yaml, "image '" + p.yaml_name + "' is outside the YAML's folder");

    const GridInfo& g = grid.info();
    if (grid.empty() || g.width <= 0 || g.height <= 0)
        issues.error(yaml, "the map is empty (no cells to write)");
    if (static_cast<std::uint64_t>(std::max(g.width, 0)) *
            static_cast<std::uint64_t>(std::max(g.height, 0)) >
        kMaxIoCells)
        issues.error(yaml, "the map has more than " + std::to_string(kMaxIoCells) + " cells");
    if (!std::isfinite(g.origin_x) || !std::isfinite(g.origin_y) || !std::isfinite(o.yaw) ||
        !(g.resolution > 0.0) || !std::isfinite(g.resolution))
        issues.error(yaml, "resolution, origin and yaw must be finite numbers");
    if (o.yaw != 0.0)
        issues.warn(yaml, "yaw " + formatNumber(o.yaw) +
                              " rad is written to origin; augmap's grid itself is axis-aligned");

    const auto thresh_ok = [&](const char* name, double t) {
        if (!std::isfinite(t) || t < 0.0 || t > 1.0) {
            issues.error(yaml, std::string(name) + " " + formatNumber(t) + " is outside [0, 1]");
            return false;
        }
        return true;
    };
    const bool ok_free = thresh_ok("free_thresh", p.free_thresh);
    const bool ok_occ = thresh_ok("occupied_thresh", p.occupied_thresh);
    if (ok_free && ok_occ && p.free_thresh >= p.occupied_thresh)
        issues.error(yaml, "free_thresh " + formatNumber(p.free_thresh) +
                               " is not below occupied_thresh " + formatNumber(p.occupied_thresh));

    std::uint64_t out_of_range = 0;
    for (std::int8_t v : grid.data())
        if (v < -1 || v > 100) ++out_of_range;
    if (out_of_range)
        issues.warn(yaml, std::to_string(out_of_range) +
                              " cells have values outside -1..100 and are written as unknown");

    if (o.mode == MapMode::Trinary) {
        if (o.trinary_free_max < 0 || o.trinary_occupied_min > 100 ||
            o.trinary_free_max >= o.trinary_occupied_min)
            issues.error(yaml, "trinary cell thresholds must satisfy 0 <= free max (" +
                                   std::to_string(o.trinary_free_max) + ") < occupied min (" +
                                   std::to_string(o.trinary_occupied_min) + ") <= 100");
        // The three pixel levels must reload as what they stand for.
        const auto occ_of = [&](int pixel) {
            const double shade = (o.negate ? 255 - pixel : pixel) / 255.0;
            return o.negate ? shade : 1.0 - shade;
        };
        if (!(occ_of(kFreePixel) < p.free_thresh))
            issues.error(yaml, "free_thresh " + formatNumber(p.free_thresh) +
                                   " makes free pixels reload as not free");
        if (!(p.occupied_thresh < occ_of(kOccupiedPixel)))
            issues.error(yaml, "occupied_thresh " + formatNumber(p.occupied_thresh) +
                                   " makes occupied pixels reload as not occupied");
        const double u = occ_of(kUnknownPixel);
        if (u < p.free_thresh || p.occupied_thresh < u)
            issues.error(yaml, "thresholds " + formatNumber(p.free_thresh) + " / " +
                                   formatNumber(p.occupied_thresh) +
                                   " make unknown pixels (205, p = 0.196) reload as known; use "
                                   "free_thresh <= 0.196");
        std::uint64_t between = 0;
        for (std::int8_t v : grid.data())
            if (v > o.trinary_free_max && v < o.trinary_occupied_min) ++between;
        if (between)
            issues.warn(yaml, std::to_string(between) + " cells with values " +
                                  std::to_string(o.trinary_free_max + 1) + ".." +
                                  std::to_string(o.trinary_occupied_min - 1) +
                                  " are written as unknown (205)");
    }
    if (o.mode == MapMode::Raw && o.negate)
        issues.warn(yaml, "negate is ignored in raw mode; the grey levels are the cell values");
    return p;
}

cv::Mat renderImage(const OccupancyGrid& grid, const MapSaveOptions& o) {
    const int w = grid.width(), h = grid.height();
    const auto& data = grid.data();
    const auto grey = [&](int level) {
        return static_cast<std::uint8_t>(o.negate ? 255 - level : level);
    };
    if (o.mode == MapMode::Scale) {
        cv::Mat img(h, w, CV_8UC4);
        for (int y = 0; y < h; ++y) {
            const std::int8_t* in = data.data() + static_cast<std::size_t>(h - 1 - y) * w;
            auto* out = img.ptr<cv::Vec4b>(y);
            for (int x = 0; x < w; ++x) {
                const int v = in[x];
                if (v < 0 || v > 100) {
                    out[x] = cv::Vec4b(128, 128, 128, 0);
                } else {
                    const auto g = grey(static_cast<int>(std::lround((100 - v) * 255.0 / 100.0)));
                    out[x] = cv::Vec4b(g, g, g, 255);
                }
            }
        }
        return img;
    }
    std::array<std::uint8_t, 256> lut{};
    for (int v = -128; v < 128; ++v) {
        int level;
        if (o.mode == MapMode::Raw)
            level = (v < 0 || v > 100) ? 255 : v;
        else if (v < 0 || v > 100)
            level = kUnknownPixel;
        else if (v <= o.trinary_free_max)
            level = kFreePixel;
        else if (v >= o.trinary_occupied_min)
            level = kOccupiedPixel;
        else
            level = kUnknownPixel;
        lut[static_cast<std::uint8_t>(v)] =
            o.mode == MapMode::Raw ? static_cast<std::uint8_t>(level) : grey(level);
    }
    cv::Mat img(h, w, CV_8UC1);
    for (int y = 0; y < h; ++y) {
        const std::int8_t* in = data.data() + static_cast<std::size_t>(h - 1 - y) * w;
        std::uint8_t* out = img.ptr<std::uint8_t>(y);
        for (int x = 0; x < w; ++x) out[x] = lut[static_cast<std::uint8_t>(in[x])];
    }
    return img;
}

std::string yamlScalar(const std::string& s) {
    YAML::Emitter e;
    e << s;
    return e.c_str();
}

}  // namespace

std::string_view mapModeName(MapMode mode) {
    switch (mode) {
        case MapMode::Trinary:
            return "trinary";
        case MapMode::Scale:
            return "scale";
        case MapMode::Raw:
            return "raw";
    }
    return "trinary";
}

std::optional<MapMode> parseMapMode(std::string_view name) {
    if (name == "trinary") return MapMode::Trinary;
    if (name == "scale") return MapMode::Scale;
    if (name == "raw") return MapMode::Raw;
    return std::nullopt;
}

std::string MapIssue::text() const {
    std::string out = file.string();
    if (line > 0) {
        out += ':';
        out += std::to_string(line);
    }
    out += severity == Severity::Error ? ": error: " : ": warning: ";
    out += message;
    return out;
}

LoadedMap loadMap(const fs::path& yaml) {
    std::vector<MapIssue> issues;
    LoadedMap m = loadInto(yaml, issues);
    m.issues = std::move(issues);
    return m;
}

std::vector<MapIssue> lintMap(const fs::path& yaml) {
    std::vector<MapIssue> issues;
    try {
        loadInto(yaml, issues);
    } catch (const IoError& e) {
        // Errors raised through Issues are already listed; others (unreadable files) are not.
        const bool listed = std::any_of(issues.begin(), issues.end(), [&](const MapIssue& i) {
            return i.severity == Severity::Error && i.message == e.detail();
        });
        if (!listed) issues.push_back({Severity::Error, e.file(), e.line(), e.detail()});
    }
    return issues;
}

std::vector<MapIssue> lintMapSave(const OccupancyGrid& grid, const fs::path& yaml,
                                  const MapSaveOptions& options) {
    std::vector<MapIssue> out;
    Issues issues(out);
    planSave(grid, yaml, options, issues);
    return out;
}

std::vector<MapIssue> saveMap(const OccupancyGrid& grid, const fs::path& yaml,
                              const MapSaveOptions& options) {
    std::vector<MapIssue> out;
    Issues issues(out);
    const SavePlan plan = planSave(grid, yaml, options, issues);
    issues.throwIfError();

    const cv::Mat img = renderImage(grid, options);
    std::vector<std::uint8_t> encoded;
    try {
        const std::vector<int> params = plan.format == ".pgm"
                                            ? std::vector<int>{cv::IMWRITE_PXM_BINARY, 1}
                                            : std::vector<int>{cv::IMWRITE_PNG_COMPRESSION, 6};
        if (!cv::imencode(plan.format, img, encoded, params))
            throw IoError(plan.image, "cannot encode the image");
    } catch (const cv::Exception& e) {
        throw IoError(plan.image, "cannot encode the image: " + e.msg);
    }

    const GridInfo& g = grid.info();
    std::ostringstream y;
    y << "image: " << yamlScalar(plan.yaml_name) << "\n"
      << "mode: " << mapModeName(options.mode) << "\n"
      << "resolution: " << formatNumber(g.resolution) << "\n"
      << "origin: [" << formatNumber(g.origin_x) << ", " << formatNumber(g.origin_y) << ", "
      << formatNumber(options.yaw) << "]\n"
      << "negate: " << (options.negate ? 1 : 0) << "\n"
      << "occupied_thresh: " << formatNumber(plan.occupied_thresh) << "\n"
      << "free_thresh: " << formatNumber(plan.free_thresh) << "\n";
    const std::string yaml_text = y.str();
    const std::string_view image_bytes(reinterpret_cast<const char*>(encoded.data()),
                                       encoded.size());
    // The image first, the YAML that refers to it last.
    const PendingFile files[] = {{plan.image, image_bytes}, {yaml, yaml_text}};
    writeFilesAtomic(files);
    return out;
}

}  // namespace augmap
