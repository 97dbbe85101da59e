#include "cli_check.h"

#include <cstdio>
#include <string>

#include "cli_args.h"
#include "io/map_yaml.h"

namespace augmap::cli {

int runCheck(int argc, char** argv) {
    if (argc != 3 || std::string(argv[2]).rfind("--", 0) == 0)
        throw UsageError("check takes exactly one map YAML");
    const std::filesystem::path yaml = argv[2];
    const std::vector<MapIssue> issues = lintMap(yaml);
    std::size_t errors = 0;
    for (const MapIssue& i : issues) {
        std::fprintf(stderr, "%s\n", i.text().c_str());
        errors += i.severity == MapIssue::Severity::Error;
    }
    if (errors > 0) {
        std::fprintf(stderr,
                     "augmap-cli: %s: %zu error(s), %zu warning(s): nav2 would not load it\n",
                     yaml.c_str(), errors, issues.size() - errors);
        return 2;
    }
    const LoadedMap map = loadMap(yaml);
    const GridInfo& g = map.grid.info();
    std::printf("%s: %d x %d cells at %g m (%g x %g m), origin (%g, %g), %s mode, %zu warning(s)\n",
                yaml.c_str(), g.width, g.height, g.resolution, g.width * g.resolution,
                g.height * g.resolution, g.origin_x, g.origin_y,
                std::string(mapModeName(map.mode)).c_str(), issues.size());
    return 0;
}

}  // namespace augmap::cli
