// libFuzzer: edit scripts, and every parsed action applied to a small map (the tools must stay
// bounded by the map whatever the shape).
#include <nlohmann/json.hpp>

#include "edit/edit_script.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto path = augmap::fuzz::writeInput("edits.json", augmap::fuzz::asText(data, size));
    try {
        const augmap::EditScript s = augmap::loadEditScript(path.string());
        augmap::OccupancyGrid robot(augmap::GridInfo{0.1, -2.0, -3.0, 60, 40}, 0);
        robot.set({5, 5}, 100);
        augmap::EditLayer layer(0.1);
        for (const augmap::EditAction& a : s.actions)
            for (const augmap::EditChange& c :
                 augmap::actionChanges(a, robot, layer, {0.5, -1.0, 0.3}))
                layer.apply(c);
    } catch (const augmap::InputError&) {
    }
    return 0;
}
