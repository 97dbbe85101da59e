#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "core/input_error.h"
#include "grid/map_limits.h"

namespace augmap {

// The largest grid any reader accepts (width * height), so that a corrupt or hostile file cannot
// make it allocate gigabytes: the map limit (grid/map_limits.h).
inline constexpr std::uint64_t kMaxIoCells = kMaxMapCells;

// A file could not be read or written, or its content is invalid. what() reads
// "<file>:<line>: <detail>" (line left out when unknown), e.g.
// "map.yaml:3: origin must have 3 values [x, y, yaw]".
class IoError : public InputError {
public:
    // line is 1-based; 0 means "no line" (the error concerns the whole file); field names the
    // value inside the file as a JSON pointer (e.g. "/info/width"), empty when none.
    IoError(std::filesystem::path file, std::string detail, int line = 0, std::string field = {});

    // An error from a failed system call: detail followed by ": " and strerror(err).
    static IoError fromErrno(std::filesystem::path file, const std::string& detail, int err);

    // Throws IoError(file, detail, line, field): how the typed JSON reader (core/json_fields.h)
    // reports a bad field of a file io/ reads, as json_fields::Source{file, &IoError::raise}.
    [[noreturn]] static void raise(const std::string& file, const std::string& field,
                                   const std::string& detail, int line);

    const std::filesystem::path& file() const { return m_file; }

private:
    std::filesystem::path m_file;
};

}  // namespace augmap
