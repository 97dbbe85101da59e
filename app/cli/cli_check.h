#pragma once

namespace augmap::cli {

// `augmap-cli check MAP.yaml`: loads a map_server map as nav2's map_server would and prints the
// lint findings, one per line ("map.yaml:3: warning: ..."), then a summary on stdout. Exit code
// 0 when the map loads (warnings allowed), 2 when it has an error (nav2 would refuse it).
int runCheck(int argc, char** argv);

}  // namespace augmap::cli
