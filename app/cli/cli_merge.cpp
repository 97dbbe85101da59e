#include "cli_merge.h"

#include <cstdio>
#include <string>

#include "cli_args.h"
#include "io/atomic_file.h"
#include "io/grid_json.h"
#include "merge/merger.h"

namespace augmap::cli {

int runMerge(int argc, char** argv) {
    const Args args(argc, argv, 2, {"robot", "edits", "out-m", "out-h"}, {});
    const std::string robot_path = args.required("robot");
    const std::string edits_path = args.required("edits");
    const std::string out_m = args.required("out-m");
    const std::string out_h = args.required("out-h");
    if (out_m == out_h) throw UsageError("--out-m and --out-h must be different files");

    const GridMessage g = readGridJson(robot_path);
    const GridMessage u = readGridJson(edits_path);
    if (auto bad = findInvalidOccupancy(g.grid))
        throw IoError(robot_path, "robot map value " + std::to_string(bad->value) + " at cell (" +
                                      std::to_string(bad->cell.x) + ", " +
                                      std::to_string(bad->cell.y) + ") (data[" +
                                      std::to_string(bad->index) + "]) is outside -1..100");
    const GridInfo& gi = g.grid.info();
    const GridInfo& ui = u.grid.info();
    if (gi.width != ui.width || gi.height != ui.height)
        throw IoError(edits_path, "size " + std::to_string(ui.width) + " x " +
                                      std::to_string(ui.height) +
                                      " does not match the robot map's " +
                                      std::to_string(gi.width) + " x " + std::to_string(gi.height));
    if (!gi.sameGeometry(ui))
        throw IoError(edits_path, "resolution or origin differs from the robot map's");
    EditLayer layer(gi.resolution);
    try {
        layer = EditLayer::fromGrid(u.grid);
    } catch (const EditError& e) {
        throw IoError(edits_path, e.what());
    }
    Merger merger;
    merger.setEdits(std::move(layer));
    const MergeResult r = merger.merge(g.grid, false);

    GridMessage m = g, h = g;
    m.grid = r.m;
    h.grid = r.h;
    const std::string mj = gridMessageToJson(m), hj = gridMessageToJson(h);
    const PendingFile files[] = {{out_m, mj}, {out_h, hj}};
    writeFilesAtomic(files);
    std::fprintf(stderr, "merged %d x %d cells, %zu edited: wrote %s and %s\n", gi.width, gi.height,
                 r.edited_count, out_m.c_str(), out_h.c_str());
    return 0;
}

}  // namespace augmap::cli
