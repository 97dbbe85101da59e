#include "io/edit_journal.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string_view>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "merge/merge_rule.h"

namespace augmap {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kHeaderKey = "augmap_edit_journal";
constexpr int kJournalVersion = 1;

std::uint32_t crcOf(std::string_view s) {
    return static_cast<std::uint32_t>(crc32(crc32(0L, Z_NULL, 0),
                                            reinterpret_cast<const Bytef*>(s.data()),
                                            static_cast<uInt>(s.size())));
}

// "<crc32 as 8 hex digits> <payload>\n"
std::string frame(const std::string& payload) {
    char crc[9];
    std::snprintf(crc, sizeof crc, "%08x", crcOf(payload));
    std::string line(crc, 8);
    line += ' ';
    line += payload;
    line += '\n';
    return line;
}

// The payload of a framed line, or an error message.
bool unframe(std::string_view line, std::string_view& payload, std::string& error) {
    if (line.size() < 10 || line[8] != ' ') {
        error = "not a journal record (no checksum)";
        return false;
    }
    std::uint32_t crc = 0;
    for (int i = 0; i < 8; ++i) {
        const char c = line[static_cast<std::size_t>(i)];
        const int d = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
        if (d < 0) {
            error = "not a journal record (bad checksum field)";
            return false;
        }
        crc = (crc << 4) | static_cast<std::uint32_t>(d);
    }
    payload = line.substr(9);
    if (crcOf(payload) != crc) {
        error = "checksum mismatch (corrupt record)";
        return false;
    }
    return true;
}

std::string headerLine(double resolution, std::uint64_t first_seq) {
    return frame(
        json{{kHeaderKey, kJournalVersion}, {"resolution", resolution}, {"first_seq", first_seq}}
            .dump());
}

bool parseRecord(std::string_view payload, JournalRecord& rec, std::string& error) {
    const json j = json::parse(payload.begin(), payload.end(), nullptr, false);
    if (j.is_discarded() || !j.is_object()) {
        error = "record is not a JSON object";
        return false;
    }
    const auto seq = j.find("seq");
    const auto t = j.find("t");
    const auto c = j.find("c");
    if (seq == j.end() || !seq->is_number_unsigned() || t == j.end() || !t->is_number() ||
        c == j.end() || !c->is_array()) {
        error = "record lacks seq, t or c";
        return false;
    }
    rec.seq = seq->get<std::uint64_t>();
    rec.sensor_time = t->get<double>();
    rec.changes.clear();
    rec.changes.reserve(c->size());
    for (const json& e : *c) {
        if (!e.is_array() || e.size() != 3 || !e[0].is_number_integer() ||
            !e[1].is_number_integer() || !e[2].is_number_integer() ||
            !isValidEdit(e[2].get<int>())) {
            error = "record holds a change that is not [x, y, 0 | 100 | -100 | -1]";
            return false;
        }
        rec.changes.push_back({{e[0].get<std::int64_t>(), e[1].get<std::int64_t>()},
                               static_cast<std::int8_t>(e[2].get<int>())});
    }
    return true;
}

// Cuts a failed append off again. If even that fails, the partial line has no newline or a bad
// checksum and replay() leaves it out.
// Whether `text` (a file without a complete line) is the start of a journal header as
// headerLine() writes it: up to 8 hex digits of CRC, a space, then the start of the JSON.
bool isTornHeader(std::string_view text) {
    std::size_t i = 0;
    while (i < text.size() && i < 8 && std::isxdigit(static_cast<unsigned char>(text[i]))) ++i;
    if (i == text.size()) return true;
    if (text[i] != ' ') return false;
    const std::string_view rest = text.substr(i + 1);
    const std::string start = std::string("{\"") + kHeaderKey + "\"";
    const std::size_t n = std::min(rest.size(), start.size());
    return rest.substr(0, n) == std::string_view(start).substr(0, n);
}

bool cutBack(int fd, std::uint64_t size) {
    return ::ftruncate(fd, static_cast<off_t>(size)) == 0;
}

}  // namespace

void JournalReplay::applyTo(EditLayer& layer) const {
    if (std::abs(layer.resolution() - resolution) > 1e-12)
        throw EditError("journal resolution differs from the edit layer's");
    for (const JournalRecord& r : records)
        for (const EditChange& c : r.changes) layer.apply(c);
}

JournalReplay EditJournal::replay(const fs::path& path) {
    const std::string text = readFileBytes(path);
    JournalReplay out;
    std::size_t pos = 0;
    int line_no = 0;
    bool have_header = false;
    std::uint64_t last_seq = 0;
    while (pos < text.size()) {
        const std::size_t nl = text.find('\n', pos);
        ++line_no;
        if (nl == std::string::npos) {  // no newline: the write was cut off
            out.torn_tail = true;
            break;
        }
        const std::string_view line(text.data() + pos, nl - pos);
        pos = nl + 1;
        out.valid_bytes = pos;
        std::string_view payload;
        std::string error;
        if (!have_header) {
            json h;
            if (unframe(line, payload, error)) h = json::parse(payload, nullptr, false);
            if (!h.is_object() || !h.contains(kHeaderKey) || !h[kHeaderKey].is_number_integer() ||
                !h.contains("resolution") || !h["resolution"].is_number() ||
                !h.contains("first_seq") || !h["first_seq"].is_number_unsigned() ||
                h["first_seq"].get<std::uint64_t>() == 0)
                throw IoError(path, "is not an augmap edit journal (bad header)", 1);
            if (h[kHeaderKey].get<int>() > kJournalVersion)
                throw IoError(
                    path,
                    "journal version " + h[kHeaderKey].dump() + " is newer than this augmap reads",
                    1);
            out.resolution = h["resolution"].get<double>();
            if (!(out.resolution > 0.0) || !std::isfinite(out.resolution))
                throw IoError(path, "journal resolution must be positive", 1);
            last_seq = h["first_seq"].get<std::uint64_t>() - 1;
            have_header = true;
            continue;
        }
        JournalRecord rec;
        if (!unframe(line, payload, error) || !parseRecord(payload, rec, error)) {
            out.corrupt.push_back({line_no, error});
            continue;
        }
        if (rec.seq <= last_seq) {
            out.corrupt.push_back({line_no, "sequence number " + std::to_string(rec.seq) +
                                                " does not follow " + std::to_string(last_seq)});
            continue;
        }
        last_seq = rec.seq;
        out.records.push_back(std::move(rec));
    }
    out.next_seq = last_seq + 1;
    return out;
}

EditJournal::EditJournal(const fs::path& path, double resolution)
    : m_path(path), m_resolution(resolution) {
    if (!(resolution > 0.0) || !std::isfinite(resolution))
        throw std::invalid_argument("EditJournal: resolution must be positive");
    std::error_code ec;
    const bool exists = fs::exists(path, ec);
    if (exists) {
        m_recovered = replay(path);
        // No complete line: a crash while the header was written, or some other file that
        // happens to hold no newline. Only the former is started afresh.
        if (m_recovered.valid_bytes == 0 && !isTornHeader(readFileBytes(path, 4096)))
            throw IoError(path, "is not an augmap edit journal (it would be replaced)", 1);
    }
    if (!exists || m_recovered.valid_bytes == 0) {
        // New, or only a torn header from a crash at creation: start afresh.
        m_recovered = JournalReplay{};
        m_recovered.resolution = resolution;
        writeFileAtomic(path, headerLine(resolution, 1));
    } else if (std::abs(m_recovered.resolution - resolution) > 1e-12) {
        throw IoError(path, "journal resolution " + std::to_string(m_recovered.resolution) +
                                " differs from the session's " + std::to_string(resolution));
    }
    m_next_seq = m_recovered.next_seq;
    openForAppend();
    if (m_recovered.torn_tail) {
        if (::ftruncate(m_fd, static_cast<off_t>(m_recovered.valid_bytes)) != 0 ||
            ::fsync(m_fd) != 0) {
            const int err = errno;
            closeFd();
            throw IoError::fromErrno(path, "cannot cut off the torn last record", err);
        }
        m_size = m_recovered.valid_bytes;
    }
}

EditJournal::EditJournal(EditJournal&& o) noexcept
    : m_path(std::move(o.m_path)),
      m_resolution(o.m_resolution),
      m_fd(o.m_fd),
      m_size(o.m_size),
      m_next_seq(o.m_next_seq),
      m_recovered(std::move(o.m_recovered)) {
    o.m_fd = -1;
}

EditJournal& EditJournal::operator=(EditJournal&& o) noexcept {
    if (this != &o) {
        closeFd();
        m_path = std::move(o.m_path);
        m_resolution = o.m_resolution;
        m_fd = o.m_fd;
        m_size = o.m_size;
        m_next_seq = o.m_next_seq;
        m_recovered = std::move(o.m_recovered);
        o.m_fd = -1;
    }
    return *this;
}

EditJournal::~EditJournal() {
    closeFd();
}

void EditJournal::closeFd() {
    if (m_fd >= 0) ::close(m_fd);
    m_fd = -1;
}

void EditJournal::openForAppend() {
    m_fd = ::open(m_path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (m_fd < 0) throw IoError::fromErrno(m_path, "cannot open the journal for appending", errno);
    struct stat st {};
    if (::fstat(m_fd, &st) != 0) {
        const int err = errno;
        closeFd();
        throw IoError::fromErrno(m_path, "cannot inspect the journal", err);
    }
    m_size = static_cast<std::uint64_t>(st.st_size);
}

std::uint64_t EditJournal::append(double sensor_time, std::span<const EditChange> changes) {
    if (!std::isfinite(sensor_time))
        throw std::invalid_argument("EditJournal::append: sensor time must be finite");
    json c = json::array();
    for (const EditChange& e : changes) {
        if (!isValidEdit(e.value))
            throw std::invalid_argument("EditJournal::append: edit value " +
                                        std::to_string(e.value) + " is not one of " +
                                        std::string(kEditValuesText));
        c.push_back({e.cell.x, e.cell.y, e.value});
    }
    if (m_fd < 0) throw IoError(m_path, "journal is closed");
    const std::uint64_t seq = m_next_seq;
    const std::string line =
        frame(json{{"seq", seq}, {"t", sensor_time}, {"c", std::move(c)}}.dump());
    std::size_t done = 0;
    while (done < line.size()) {
        const ssize_t n = ::write(m_fd, line.data() + done, line.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            const int err = errno;
            cutBack(m_fd, m_size);
            throw IoError::fromErrno(m_path, "cannot append to the journal", err);
        }
        done += static_cast<std::size_t>(n);
    }
    if (::fdatasync(m_fd) != 0) {
        const int err = errno;
        cutBack(m_fd, m_size);
        throw IoError::fromErrno(m_path, "cannot flush the journal to disk", err);
    }
    m_size += line.size();
    m_next_seq = seq + 1;
    return seq;
}

void EditJournal::rotate(bool keep_previous) {
    if (keep_previous) {
        // Keep the old journal under another name; the journal itself stays in place until the
        // atomic replacement below, so a failure leaves it usable.
        fs::path previous = m_path;
        previous += ".1";
        std::error_code ec;
        fs::remove(previous, ec);
        if (::link(m_path.c_str(), previous.c_str()) != 0 &&
            !fs::copy_file(m_path, previous, fs::copy_options::overwrite_existing, ec))
            throw IoError(previous, "cannot keep the previous journal: " + ec.message());
    }
    writeFileAtomic(m_path, headerLine(m_resolution, m_next_seq));
    closeFd();
    openForAppend();
}

}  // namespace augmap
