#pragma once

namespace augmap::cli {

// `augmap-cli merge --robot G.json --edits U.json --out-m M.json --out-h H.json`:
// Table I cell by cell on rosbridge nav_msgs/OccupancyGrid JSON. Returns the exit code.
int runMerge(int argc, char** argv);

}  // namespace augmap::cli
