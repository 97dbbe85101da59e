// libFuzzer: a map_server YAML and its image. The input is the YAML, then a line "%%IMAGE%%",
// then the image bytes (written as img.pgm beside the YAML).
#include "fuzz_support.h"
#include "io/map_yaml.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view all = augmap::fuzz::asText(data, size);
    const std::size_t cut = all.find("%%IMAGE%%\n");
    const std::string_view yaml = all.substr(0, cut);
    const std::string_view image =
        cut == std::string_view::npos ? std::string_view() : all.substr(cut + 10);
    augmap::fuzz::writeInput("img.pgm", image);
    const auto path = augmap::fuzz::writeInput("map.yaml", yaml);
    // lintMap runs the whole of loadMap's reading (loadInto) and lists what loadMap would throw;
    // calling both read every input twice for no code of its own.
    (void)augmap::lintMap(path);
    return 0;
}
