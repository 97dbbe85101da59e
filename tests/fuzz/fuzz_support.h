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

// A folder of this process's own under the temp folder, created once.
inline const std::filesystem::path& scratch() {
    static const std::filesystem::path dir = [] {
        auto d =
            std::filesystem::temp_directory_path() / ("augmap-fuzz-" + std::to_string(::getpid()));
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
