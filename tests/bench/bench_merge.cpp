// Time of one Merger::merge (Table I over every cell, then the edited cells) on a 4000 x 4000
// map, without edits and with 5000 and 100000 edited cells; best of 10.
//   build/tests/bench/bench_merge
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>

#include "core/process_stats.h"
#include "merge/merger.h"

using namespace augmap;

namespace {
template <class F>
double bestMs(F f) {
    double best = 1e300;
    for (int r = 0; r < 10; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        f();
        best = std::min(
            best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                      .count());
    }
    return best;
}
}  // namespace

int main() {
    augmap::keepLargeBlocksInHeap();
    const int n = 4000;
    OccupancyGrid g(GridInfo{0.05, -100.0, -100.0, n, n}, kUnknown);
    auto& d = g.mutableData();
    std::mt19937 rng(1);
    for (auto& v : d) v = static_cast<std::int8_t>(static_cast<int>(rng() % 102) - 1);
    {  // warm up the allocator: later merges reuse the memory instead of faulting it in
        Merger warm;
        warm.setEdits(EditLayer(0.05));
        for (int i = 0; i < 3; ++i) (void)warm.merge(g);
    }
    for (const std::size_t edits : {std::size_t(0), std::size_t(5000), std::size_t(100000)}) {
        EditLayer u(0.05);
        while (u.size() < edits)
            u.set({static_cast<std::int64_t>(rng() % n) - 2000,
                   static_cast<std::int64_t>(rng() % n) - 2000},
                  rng() % 2 ? kEditOccupied : kEditFree);
        Merger m;
        m.setEdits(u);
        std::size_t sink = 0;
        const double ms = bestMs([&] { sink += m.merge(g).edited.size(); });
        std::printf("merge %d x %d, %6zu edited cells: %7.2f ms (%zu)\n", n, n, edits, ms,
                    sink / 10);
    }
    return 0;
}
