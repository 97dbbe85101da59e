// Bytes and encoding time of one /map publication in rosbridge's encodings (JSON, CBOR, PNG) for
// a map_server map (e.g. the MIT CSAIL map augmap-cli writes: 1344 x 1920 cells).
//   bench_rosbridge MAP.yaml [repetitions]
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>

#include <QByteArray>

#include "io/map_yaml.h"
#include "rosbridge/png_compression.h"
#include "rosbridge/ros_messages.h"

namespace {

template <class F>
double millisPer(int n, F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i) f();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
               .count() /
           n;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: bench_rosbridge MAP.yaml [repetitions]\n");
        return 2;
    }
    try {
        const int n = argc > 2 ? std::stoi(argv[2]) : 10;
        const augmap::OccupancyGrid grid = augmap::loadMap(argv[1]).grid;
        using augmap::ros::Json;
        std::string json;
        const double json_ms = millisPer(n, [&] {
            json = augmap::ros::publishGridJsonText("/map", grid, 1.0, 1, "map",
                                                    augmap::ros::Style::Ros1);
        });
        std::vector<std::uint8_t> cbor;
        const double cbor_ms = millisPer(n, [&] {
            cbor = Json::to_cbor(
                Json{{"op", "publish"},
                     {"topic", "/map"},
                     {"msg", augmap::ros::occupancyGridJson(grid, 1.0, 1, "map",
                                                            augmap::ros::Style::Ros1, true)}});
        });
        const QByteArray utf8 = QByteArray::fromStdString(json);
        QString png;
        const double png_ms = millisPer(n, [&] { png = augmap::pngCompressedFrame(utf8); });
        std::printf("map %d x %d (%zu cells), %d repetitions\n", grid.width(), grid.height(),
                    grid.data().size(), n);
        std::printf("%-6s %12s %10s\n", "format", "bytes", "ms");
        std::printf("%-6s %12zu %10.1f\n", "json", json.size(), json_ms);
        std::printf("%-6s %12zu %10.1f\n", "cbor", cbor.size(), cbor_ms);
        std::printf("%-6s %12lld %10.1f   (on top of json)\n", "png",
                    static_cast<long long>(png.size()), png_ms);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_rosbridge: %s\n", e.what());
        return 1;
    }
}
