#include "io/io_error.h"

#include <cstring>
#include <utility>

namespace augmap {

IoError::IoError(std::filesystem::path file, std::string detail, int line, std::string field)
    : InputError(file.string(), std::move(detail), line, std::move(field)),
      m_file(std::move(file)) {}

void IoError::raise(const std::string& file, const std::string& field, const std::string& detail,
                    int line) {
    throw IoError(file, detail, line, field);
}

IoError IoError::fromErrno(std::filesystem::path file, const std::string& detail, int err) {
    return IoError(std::move(file), detail + ": " + std::strerror(err));
}

}  // namespace augmap
