#include "io/io_error.h"

#include <cstring>
#include <utility>

namespace augmap {

namespace {
std::string formatMessage(const std::filesystem::path& file, const std::string& detail, int line) {
    std::string out = file.string();
    if (line > 0) {
        out += ':';
        out += std::to_string(line);
    }
    out += ": ";
    out += detail;
    return out;
}
}  // namespace

IoError::IoError(std::filesystem::path file, std::string detail, int line)
    : std::runtime_error(formatMessage(file, detail, line)),
      m_file(std::move(file)),
      m_detail(std::move(detail)),
      m_line(line) {}

IoError IoError::fromErrno(std::filesystem::path file, const std::string& detail, int err) {
    return IoError(std::move(file), detail + ": " + std::strerror(err));
}

}  // namespace augmap
