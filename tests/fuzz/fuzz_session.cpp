// libFuzzer: a saved session (robot map, edits, trajectory, settings), written back when it reads.
#include "fuzz_support.h"
#include "io/session.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const augmap::Session s =
            augmap::sessionFromJson(augmap::fuzz::asText(data, size), "fuzz.augmap");
        (void)augmap::sessionToJson(s);
    } catch (const augmap::InputError&) {
    }
    return 0;
}
