#include "io/io_error.h"

#include <cstring>
#include <utility>

namespace augmap {

IoError::IoError(std::filesystem::path file, std::string detail, int line, std::string field)
    : InputError(file.string(), std::move(detail), line, std::move(field)),
      m_file(std::move(file)) {}

IoError IoError::fromErrno(std::filesystem::path file, const std::string& detail, int err) {
    return IoError(std::move(file), detail + ": " + std::strerror(err));
}

}  // namespace augmap
