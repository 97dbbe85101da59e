#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace augmap {

// The largest grid any reader accepts (width * height), so that a corrupt or hostile file cannot
// make it allocate gigabytes.
inline constexpr std::uint64_t kMaxIoCells = 100'000'000;

// A file could not be read or written, or its content is invalid. what() reads
// "<file>:<line>: <detail>" (line left out when unknown), e.g.
// "map.yaml:3: origin must have 3 values [x, y, yaw]".
class IoError : public std::runtime_error {
public:
    // line is 1-based; 0 means "no line" (the error concerns the whole file).
    IoError(std::filesystem::path file, std::string detail, int line = 0);

    // An error from a failed system call: detail followed by ": " and strerror(err).
    static IoError fromErrno(std::filesystem::path file, const std::string& detail, int err);

    const std::filesystem::path& file() const { return m_file; }
    int line() const { return m_line; }
    // The message without the "<file>:<line>: " prefix.
    const std::string& detail() const { return m_detail; }

private:
    std::filesystem::path m_file;
    std::string m_detail;
    int m_line;
};

}  // namespace augmap
