// libFuzzer: simulator scenario files.
#include "fuzz_support.h"
#include "sim/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto path = augmap::fuzz::writeInput("scenario.json", augmap::fuzz::asText(data, size));
    try {
        (void)augmap::loadScenario(path.string());
    } catch (const augmap::InputError&) {
    }
    return 0;
}
