#pragma once

namespace augmap::cli {

// `augmap-cli ros ...`: a ROS 1 node mapping a live robot (slam_gmapping + the paper's merger);
// on SIGINT / SIGTERM it writes the output folder and returns 0. Returns the exit code.
int runRos(int argc, char** argv);

}  // namespace augmap::cli
