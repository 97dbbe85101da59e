// libFuzzer: rosbridge v2 text frames as the server and the client receive them. The input is a
// sequence of frames, one a line (a frame without newlines is still one JSON text), so that
// fragments are reassembled and scans wait for their tf / odometry across frames.
#include "fuzz_rosbridge.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    augmap::fuzz::RosbridgeSession s;
    std::string_view rest = augmap::fuzz::asText(data, size);
    while (!rest.empty()) {
        const std::size_t nl = rest.find('\n');
        augmap::fuzz::textFrame(s, rest.substr(0, nl));
        if (nl == std::string_view::npos) break;
        rest.remove_prefix(nl + 1);
    }
    return 0;
}
