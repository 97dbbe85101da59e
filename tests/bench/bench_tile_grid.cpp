// Frame time of the tile grid on a 4000 x 4000 cell map: the first frame that shows the whole
// view once the map is given, then while panning (and while the map keeps changing a few tiles
// at a time, as during live mapping). Run in a real window:
//   xvfb-run -a -s "-screen 0 1600x1000x24" build/tests/bench/bench_tile_grid [frames]
#include <QElapsedTimer>
#include <QGuiApplication>
#include <QQuickWindow>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <numeric>
#include <random>
#include <vector>

#include "core/process_stats.h"
#include "tile_grid_item.h"

using namespace augmap;

namespace {

// A 4000 x 4000 map at 5 cm (200 m x 200 m): free rooms, walls every 5 m, unknown outside.
std::shared_ptr<OccupancyGrid> makeBigMap(int n) {
    auto g = std::make_shared<OccupancyGrid>(GridInfo{0.05, -100.0, -100.0, n, n}, kUnknown);
    auto& d = g->mutableData();
    for (int y = 50; y < n - 50; ++y)
        for (int x = 50; x < n - 50; ++x) {
            const bool wall = x % 100 < 2 || y % 100 < 2;
            const bool door = (x % 100 > 40 && x % 100 < 60) || (y % 100 > 40 && y % 100 < 60);
            d[static_cast<std::size_t>(y) * n + x] =
                wall && !door ? 100 : static_cast<std::int8_t>((x * 7 + y) % 20);
        }
    return g;
}

// CPU time of the calling thread.
double threadCpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

struct Stats {
    double mean = 0, p50 = 0, p95 = 0, max = 0;
};

Stats stats(std::vector<double> v) {
    Stats s;
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    s.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
    s.p50 = v[v.size() / 2];
    s.p95 = v[std::min(v.size() - 1, v.size() * 95 / 100)];
    s.max = v.back();
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    augmap::keepLargeBlocksInHeap();
    qputenv("QSG_RENDER_LOOP", "basic");  // frames in lock step with this thread: measurable
    QGuiApplication app(argc, argv);
    const int frames = argc > 1 ? std::max(50, std::atoi(argv[1])) : 600;
    const int n = 4000;

    QQuickWindow window;
    window.resize(1280, 800);
    auto* grid = new TileGridItem(window.contentItem());
    grid->setSize(QSizeF(1280, 800));

    std::shared_ptr<OccupancyGrid> robot = makeBigMap(n);
    auto snap = std::make_shared<MapSnapshot>();
    snap->robot = std::make_shared<const TiledGrid>(*robot);
    snap->merged = snap->robot;
    snap->trajectory = std::make_shared<const std::vector<TimedPose>>();
    snap->map_updates = 1;

    // Phase 1: the window comes up empty (GL context, shaders: the app's window is up before a
    // map arrives). Phase 2, timed from the moment the map is given: frames until every tile in
    // view is drawn (tiles are coloured in the thread pool, so frames go on meanwhile).
    QElapsedTimer clock, since_show;
    std::vector<double> pan_ms, live_ms;
    double startup_ms = 0, first_tiles_ms = 0, first_frame_ms = 0;
    // CPU time over the first frame: the whole process (pool included) and this thread (which
    // renders too, with the basic render loop). On a loaded machine these, not the wall time,
    // say what the frame costs.
    double cpu_at_map = 0, thread_at_map = 0, first_frame_cpu_ms = 0, first_frame_thread_ms = 0;
    int first_frame_uploads = 0, first_frame_index = 0;
    int frame = -1;  // the empty window's frame
    double last = 0;
    std::mt19937 rng(1);
    std::size_t updates = 1;
    bool shown = false;

    QObject::connect(&window, &QQuickWindow::frameSwapped, &app, [&] {
        const double now = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
        if (frame < 0) {
            startup_ms = static_cast<double>(since_show.nsecsElapsed()) * 1e-6;
            frame = 0;
            clock.start();
            cpu_at_map = processCpuSeconds();
            thread_at_map = threadCpuSeconds();
            grid->setSnapshot(MapSnapshotRef(snap));
            grid->setViewScale(1.0);  // 1 px per cell: the whole 1280 x 800 view is busy
            return;
        }
        if (!shown) {
            if (first_tiles_ms == 0 && grid->tileUploads() > 0) first_tiles_ms = now;
            if (grid->tilesPendingInView() > 0) {
                ++first_frame_index;  // a frame with part of the view (the item asks for more)
                return;
            }
            shown = true;
            first_frame_ms = now;
            first_frame_cpu_ms = (processCpuSeconds() - cpu_at_map) * 1e3;
            first_frame_thread_ms = (threadCpuSeconds() - thread_at_map) * 1e3;
            first_frame_uploads = grid->tileUploads();
        } else if (frame <= frames) {
            (frame <= frames / 2 ? pan_ms : live_ms).push_back(now - last);
        }
        last = now;
        ++frame;
        if (frame > frames) {
            QTimer::singleShot(0, &app, &QCoreApplication::quit);
            return;
        }
        grid->panBy(7, 3 * std::sin(frame * 0.05));
        if (frame > frames / 2 && frame % 5 == 0) {
            // Live mapping: a new H with 3 changed tiles, as the robot sees new cells. (The
            // worker thread makes the tiled snapshot; here it is made in the frame, as a cost.)
            auto next = std::make_shared<MapSnapshot>(*snap);
            for (int k = 0; k < 3; ++k) {
                const int cx = static_cast<int>(rng() % n), cy = static_cast<int>(rng() % n);
                robot->mutableData()[static_cast<std::size_t>(cy) * n + cx] = 100;
            }
            next->robot = std::make_shared<const TiledGrid>(*robot, snap->robot.get());
            next->merged = next->robot;
            next->map_updates = ++updates;
            snap = next;
            grid->setSnapshot(MapSnapshotRef(next));
        }
    });

    since_show.start();
    window.show();
    app.exec();

    const Stats p = stats(pan_ms), l = stats(live_ms);
    std::printf("tile grid, %d x %d cells, 1280 x 800 view, scene graph: %s\n", n, n,
                window.rendererInterface()->graphicsApi() == QSGRendererInterface::Software
                    ? "software"
                    : "rhi");
    std::printf("window start-up (empty frame, before the map): %.1f ms\n", startup_ms);
    std::printf("map given -> first tiles drawn: %.1f ms\n", first_tiles_ms);
    std::printf(
        "first frame (map given -> every tile in view drawn, %d frames before; %d of 256 "
        "tiles uploaded): %.1f ms\n",
        first_frame_index, first_frame_uploads, first_frame_ms);
    std::printf(
        "  CPU time over it: %.1f ms in all (thread pool included), %.1f ms on the GUI and "
        "render thread\n",
        first_frame_cpu_ms, first_frame_thread_ms);
    std::printf(
        "show -> map drawn (as the rows before 2026-12-18 measured, the window start-up "
        "included): %.1f ms\n",
        startup_ms + first_frame_ms);
    std::printf("panning:            %zu frames, mean %.2f ms, p50 %.2f, p95 %.2f, max %.2f ms\n",
                pan_ms.size(), p.mean, p.p50, p.p95, p.max);
    std::printf("panning + live map: %zu frames, mean %.2f ms, p50 %.2f, p95 %.2f, max %.2f ms\n",
                live_ms.size(), l.mean, l.p50, l.p95, l.max);
    std::printf("tile uploads: %d in all\n", grid->tileUploads());
    return 0;
}
