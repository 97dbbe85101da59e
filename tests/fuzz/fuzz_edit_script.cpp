// libFuzzer: edit scripts, and every parsed action applied to a small map (the tools must stay
// bounded by the map whatever the shape).
#include <nlohmann/json.hpp>

#include "edit/edit_script.h"
#include "fuzz_support.h"

namespace {
// The robot map the actions are applied to: read only, so made once.
const augmap::OccupancyGrid& robotMap() {
    static const augmap::OccupancyGrid robot = [] {
        augmap::OccupancyGrid g(augmap::GridInfo{0.1, -2.0, -3.0, 60, 40}, 0);
        g.set({5, 5}, 100);
        return g;
    }();
    return robot;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto path = augmap::fuzz::writeInput("edits.json", augmap::fuzz::asText(data, size));
    try {
        const augmap::EditScript s = augmap::loadEditScript(path.string());
        augmap::EditLayer layer(0.1);
        for (const augmap::EditAction& a : s.actions)
            for (const augmap::EditChange& c :
                 augmap::actionChanges(a, robotMap(), layer, {0.5, -1.0, 0.3}))
                layer.apply(c);
    } catch (const augmap::InputError&) {
    }
    return 0;
}
