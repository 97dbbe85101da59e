#pragma once

// Shared by the libFuzzer targets: inputs that parsers read from files go through a file of
// this process's own (libFuzzer runs one input at a time per process).

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace augmap::fuzz {

// A folder of this process's own, created once: in /dev/shm when there is one (tmpfs: the
// readers' open, read and fsync cost no disk I/O, which made up much of an input's time), else
// under the temp folder. The readers see ordinary regular files either way.
inline const std::filesystem::path& scratch() {
    static const std::filesystem::path dir = [] {
        std::error_code ec;
        const std::filesystem::path shm = "/dev/shm";
        const auto base = std::filesystem::is_directory(shm, ec) && ::access("/dev/shm", W_OK) == 0
                              ? shm
                              : std::filesystem::temp_directory_path();
        auto d = base / ("augmap-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        return d;
    }();
    return dir;
}

// Writes bytes to scratch()/name and returns the path.
inline std::filesystem::path writeInput(const std::string& name, std::string_view bytes) {
    const auto p = scratch() / name;
    std::ofstream(p, std::ios::binary | std::ios::trunc)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return p;
}

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

}  // namespace augmap::fuzz
