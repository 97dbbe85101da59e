// libFuzzer: rosbridge binary frames (CBOR, typed arrays as tagged byte strings), as the server
// (edits published with compression "cbor") and the client (subscriptions with compression
// "cbor") receive them. The input is a sequence of frames, each behind a 2-byte little-endian
// length, so that scans wait for their tf / odometry across frames.
#include "fuzz_rosbridge.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    augmap::fuzz::RosbridgeSession s;
    std::string_view rest = augmap::fuzz::asText(data, size);
    while (rest.size() >= 2) {
        const std::size_t n = std::min<std::size_t>(
            rest.size() - 2, static_cast<std::uint8_t>(rest[0]) |
                                 static_cast<std::size_t>(static_cast<std::uint8_t>(rest[1])) << 8);
        try {
            augmap::fuzz::readMessages(s, augmap::ros::parseCborFrame(rest.substr(2, n)));
        } catch (const augmap::ros::FrameError&) {
        }
        rest.remove_prefix(2 + n);
    }
    return 0;
}
