// What the worker's snapshots carry: for each publication of a headless run through
// MapperWorker (its own thread, as fast as it goes), the bytes of G and H tiles that are not
// shared with the previous snapshot, against the size of the whole grids.
//   build/tests/bench/bench_snapshots [scenario | CARMEN log file] [rbpf|odometry]
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QThread>

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <vector>

#include "core/process_stats.h"
#include "mapper_worker.h"

using namespace augmap;

int main(int argc, char** argv) {
    augmap::keepLargeBlocksInHeap();
    QCoreApplication app(argc, argv);
    qRegisterMetaType<MapSnapshotPtr>();
    qRegisterMetaType<SourceSpecPtr>();
    auto spec = std::make_shared<SourceSpec>();
    spec->location = argc > 1 ? argv[1] : "building";
    if (QFileInfo::exists(QString::fromStdString(spec->location)) &&
        !spec->location.ends_with(".json"))
        spec->kind = SourceSpec::Kind::CarmenLog;
    spec->mapper = mapperKindFromName(argc > 2 ? argv[2] : "rbpf")
                       .value_or(SourceSpec::MapperKind::ParticleFilter);
    spec->scenario_dirs = defaultScenarioDirs(QCoreApplication::applicationDirPath().toStdString());

    QThread thread;
    auto* worker = new MapperWorker;
    worker->moveToThread(&thread);
    QObject::connect(&thread, &QThread::finished, worker, &QObject::deleteLater);
    std::vector<double> carried, full;  // per snapshot, bytes of G + H
    std::size_t same_g = 0, snapshots = 0;
    MapSnapshotPtr prev;
    QObject::connect(worker, &MapperWorker::snapshotReady, &app, [&](MapSnapshotPtr s) {
        const TiledGrid* pg = prev ? prev->robot.get() : nullptr;
        const TiledGrid* ph = prev ? prev->merged.get() : nullptr;
        if (prev) {  // the first snapshot carries everything by definition
            carried.push_back(
                static_cast<double>(s->robot->bytesNotIn(pg) + s->merged->bytesNotIn(ph)));
            full.push_back(2.0 * static_cast<double>(s->merged->info().cellCount()));
            same_g += s->robot.get() == pg;
        }
        ++snapshots;
        prev = std::move(s);
    });
    QObject::connect(worker, &MapperWorker::runFinished, &app, [&] { app.quit(); });
    QObject::connect(worker, &MapperWorker::failed, &app, [&](const QString& m) {
        std::fprintf(stderr, "failed: %s\n", qPrintable(m));
        app.exit(1);
    });
    thread.start();
    QMetaObject::invokeMethod(worker, [worker] { worker->setSpeed(0.0); });
    QMetaObject::invokeMethod(worker, [worker, spec] { worker->start(spec); });
    QElapsedTimer clock;
    clock.start();
    const int rc = app.exec();
    thread.quit();
    thread.wait();
    if (rc != 0 || carried.empty()) return rc ? rc : 1;

    std::vector<double> share(carried.size());
    for (std::size_t i = 0; i < carried.size(); ++i) share[i] = carried[i] / full[i];
    std::vector<double> sorted = share;
    std::sort(sorted.begin(), sorted.end());
    const double mean_bytes =
        std::accumulate(carried.begin(), carried.end(), 0.0) / static_cast<double>(carried.size());
    const double total_full = std::accumulate(full.begin(), full.end(), 0.0);
    const double total_carried = std::accumulate(carried.begin(), carried.end(), 0.0);
    std::printf("%s, %s mapper: %zu snapshots in %.1f s, final map %d x %d cells (%d tiles)\n",
                spec->location.c_str(), mapperKindName(spec->mapper).c_str(), snapshots,
                static_cast<double>(clock.elapsed()) * 1e-3, prev->merged->width(),
                prev->merged->height(), prev->merged->tilesX() * prev->merged->tilesY());
    std::printf("G reused whole: %zu of %zu snapshots\n", same_g, carried.size());
    std::printf(
        "carried per snapshot (G + H): mean %.0f kB; share of the whole grids: median "
        "%.1f %%, p90 %.1f %%, max %.1f %%; over the run %.1f %%\n",
        mean_bytes / 1024.0, 100.0 * sorted[sorted.size() / 2],
        100.0 * sorted[sorted.size() * 9 / 10], 100.0 * sorted.back(),
        100.0 * total_carried / total_full);
    return 0;
}
