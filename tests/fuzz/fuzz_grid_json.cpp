// libFuzzer: nav_msgs/OccupancyGrid in rosbridge JSON, then Table I with the grid as both G and U
// when it reads.
#include "fuzz_support.h"
#include "io/grid_json.h"
#include "merge/merger.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const augmap::GridMessage m =
            augmap::gridMessageFromJson(augmap::fuzz::asText(data, size), "fuzz.json");
        (void)augmap::gridMessageToJson(m);
        try {
            augmap::Merger merger;
            merger.setEdits(augmap::EditLayer::fromGrid(m.grid));
            (void)merger.merge(m.grid);
        } catch (const augmap::EditError&) {      // not a valid U
        } catch (const std::invalid_argument&) {  // not a valid G
        }
    } catch (const augmap::InputError&) {
    }
    return 0;
}
