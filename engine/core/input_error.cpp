#include "core/input_error.h"

#include <utility>

namespace augmap {

namespace {
std::string formatMessage(const std::string& file, const std::string& detail, int line,
                          const std::string& field) {
    std::string out = file.empty() ? std::string("input") : file;
    if (line > 0) out += ':' + std::to_string(line);
    // A detail that already starts with the field ("info.width is missing") is not repeated.
    if (!field.empty() && detail.compare(0, field.size(), field) != 0) out += ": " + field;
    out += ": ";
    out += detail;
    return out;
}
}  // namespace

InputError::InputError(std::string file, std::string detail, int line, std::string field)
    : std::runtime_error(formatMessage(file, detail, line, field)),
      m_file(std::move(file)),
      m_detail(std::move(detail)),
      m_field(std::move(field)),
      m_line(line) {}

}  // namespace augmap
