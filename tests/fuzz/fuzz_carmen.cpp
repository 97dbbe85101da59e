// libFuzzer: the CARMEN log reader (plain and gzip: a .gz header in the input is read as such).
#include "fuzz_support.h"
#include "grid/map_limits.h"
#include "sources/carmen_log_source.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto path = augmap::fuzz::writeInput("log.clf", augmap::fuzz::asText(data, size));
    augmap::CarmenOptions opts;
    opts.max_line_bytes = 1 << 16;
    try {
        augmap::CarmenLogSource src(path.string(), opts);
        while (src.next()) {
        }
    } catch (const augmap::InputError&) {
    }
    return 0;
}
