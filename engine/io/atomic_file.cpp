#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

namespace augmap {

namespace fs = std::filesystem;

namespace {

fs::path folderOf(const fs::path& p) {
    const fs::path parent = p.parent_path();
    return parent.empty() ? fs::path(".") : parent;
}

// A name in p's folder that is hidden and unlikely to collide: ".<name>.<tag>-<random>".
fs::path siblingName(const fs::path& p, const char* tag) {
    static std::atomic<std::uint64_t> counter{0};
    thread_local std::mt19937_64 rng{std::random_device{}()};
    char suffix[40];
    std::snprintf(suffix, sizeof suffix, "%016llx%04x", static_cast<unsigned long long>(rng()),
                  static_cast<unsigned>(counter.fetch_add(1) & 0xffffu));
    std::string name(".");
    name += p.filename().string();
    name += '.';
    name += tag;
    name += '-';
    name += suffix;
    return folderOf(p) / name;
}

void checkTarget(const fs::path& p) {
    if (p.empty() || !p.has_filename() || p.filename() == "." || p.filename() == "..")
        throw IoError(p, "not a file name");
}

void syncFolder(const fs::path& folder) {
    // Best effort: makes the rename durable. Some file systems refuse fsync on a folder; the
    // new file is complete and in place either way, so a failure here is not reported.
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

// Whether `name` is one of our temporaries for `target`: ".<target>.tmp-" and 20 hex digits.
bool isOurTemp(const std::string& name, const std::string& target) {
    const std::string prefix = "." + target + ".tmp-";
    if (name.size() != prefix.size() + 20 || name.compare(0, prefix.size(), prefix) != 0)
        return false;
    return std::all_of(name.begin() + static_cast<std::ptrdiff_t>(prefix.size()), name.end(),
                       [](unsigned char c) { return std::isxdigit(c) != 0; });
}

// Removes temporaries of `target` left by a writer that was killed (kill -9, power loss): ours
// by name, older than a minute, and not locked (a live writer holds a lock on its temporary).
void removeStaleTemps(const fs::path& target) {
    std::error_code ec;
    const std::string name = target.filename().string();
    const auto now = fs::file_time_type::clock::now();
    for (fs::directory_iterator it(folderOf(target), ec), end; !ec && it != end; it.increment(ec)) {
        const std::string entry = it->path().filename().string();
        if (!isOurTemp(entry, name)) continue;
        std::error_code tec;
        const auto mtime = fs::last_write_time(it->path(), tec);
        if (tec || now - mtime < std::chrono::minutes(1)) continue;
        const int fd = ::open(it->path().c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
        if (fd < 0) continue;
        if (::flock(fd, LOCK_EX | LOCK_NB) == 0) ::unlink(it->path().c_str());
        ::close(fd);
    }
}

// A temporary file beside its target; removed on destruction unless released. It is locked
// (flock) while open, so that removeStaleTemps() of another writer leaves it alone.
class TempFile {
public:
    explicit TempFile(fs::path target) : m_target(std::move(target)) {
        checkTarget(m_target);
        removeStaleTemps(m_target);
        for (int attempt = 0; attempt < 100; ++attempt) {
            m_temp = siblingName(m_target, "tmp");
            m_fd = ::open(m_temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
            if (m_fd >= 0) {
                ::flock(m_fd, LOCK_EX);
                return;
            }
            if (errno != EEXIST) {
                const int err = errno;
                m_temp.clear();
                throw IoError::fromErrno(
                    m_target, "cannot create a temporary file in " + folderOf(m_target).string(),
                    err);
            }
        }
        m_temp.clear();
        throw IoError(m_target, "cannot find a free temporary file name");
    }
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;
    TempFile(TempFile&& o) noexcept
        : m_target(std::move(o.m_target)), m_temp(std::move(o.m_temp)), m_fd(o.m_fd) {
        o.m_temp.clear();
        o.m_fd = -1;
    }
    ~TempFile() {
        if (m_fd >= 0) ::close(m_fd);
        if (!m_temp.empty()) ::unlink(m_temp.c_str());
    }

    const fs::path& target() const { return m_target; }
    const fs::path& temp() const { return m_temp; }

    // Writes all bytes, copies the target's permissions if it exists, fsyncs and closes.
    void writeAndClose(std::string_view bytes) {
        std::size_t done = 0;
        while (done < bytes.size()) {
            const ssize_t n = ::write(m_fd, bytes.data() + done, bytes.size() - done);
            if (n < 0) {
                if (errno == EINTR) continue;
                throw IoError::fromErrno(m_target, "cannot write", errno);
            }
            done += static_cast<std::size_t>(n);
        }
        struct stat st {};
        if (::stat(m_target.c_str(), &st) == 0 && S_ISREG(st.st_mode))
            ::fchmod(m_fd, st.st_mode & 07777);
        if (::fsync(m_fd) != 0) throw IoError::fromErrno(m_target, "cannot flush to disk", errno);
        const int fd = m_fd;
        m_fd = -1;
        if (::close(fd) != 0) throw IoError::fromErrno(m_target, "cannot close", errno);
    }
    // The temporary now is the target: do not remove it.
    void release() { m_temp.clear(); }

private:
    fs::path m_target;
    fs::path m_temp;
    int m_fd = -1;
};

// A hard link (or copy) of an existing target, removed on destruction unless restored.
class Backup {
public:
    explicit Backup(const fs::path& target) : m_target(target) {
        struct stat st {};
        if (::lstat(target.c_str(), &st) != 0) {
            if (errno == ENOENT) return;  // nothing to keep: rollback removes the new file
            throw IoError::fromErrno(target, "cannot inspect the existing file", errno);
        }
        m_existed = true;
        for (int attempt = 0; attempt < 100; ++attempt) {
            m_backup = siblingName(target, "bak");
            if (::link(target.c_str(), m_backup.c_str()) == 0) return;
            if (errno == EEXIST) continue;
            // No hard links here (e.g. FAT, or a directory): fall back to a copy.
            std::error_code ec;
            if (fs::copy_file(target, m_backup, fs::copy_options::none, ec)) return;
            m_backup.clear();
            throw IoError(target, "cannot back up the existing file: " + ec.message());
        }
        m_backup.clear();
        throw IoError(target, "cannot find a free backup file name");
    }
    Backup(const Backup&) = delete;
    Backup& operator=(const Backup&) = delete;
    Backup(Backup&& o) noexcept
        : m_target(std::move(o.m_target)), m_backup(std::move(o.m_backup)), m_existed(o.m_existed) {
        o.m_backup.clear();
    }
    ~Backup() {
        if (!m_backup.empty()) ::unlink(m_backup.c_str());
    }
    // Puts the old file back (or removes the new one if there was none). Best effort.
    void restore() {
        if (!m_existed) {
            ::unlink(m_target.c_str());
        } else if (!m_backup.empty() && ::rename(m_backup.c_str(), m_target.c_str()) == 0) {
            m_backup.clear();
        }
    }

private:
    fs::path m_target;
    fs::path m_backup;
    bool m_existed = false;
};

void renameInto(TempFile& t) {
    if (::rename(t.temp().c_str(), t.target().c_str()) != 0)
        throw IoError::fromErrno(t.target(), "cannot replace", errno);
    t.release();
}

}  // namespace

void writeFileAtomic(const fs::path& path, std::string_view bytes) {
    TempFile t(path);
    t.writeAndClose(bytes);
    renameInto(t);
    syncFolder(folderOf(path));
}

void writeFilesAtomic(std::span<const PendingFile> files) {
    std::set<fs::path> seen;
    for (const PendingFile& f : files)
        if (!seen.insert(fs::absolute(f.path).lexically_normal()).second)
            throw std::invalid_argument("writeFilesAtomic: " + f.path.string() + " appears twice");
    if (files.size() == 1) {
        writeFileAtomic(files[0].path, files[0].bytes);
        return;
    }
    std::vector<TempFile> temps;
    temps.reserve(files.size());
    for (const PendingFile& f : files) {
        temps.emplace_back(f.path);
        temps.back().writeAndClose(f.bytes);
    }
    std::vector<Backup> backups;
    backups.reserve(files.size());
    for (const PendingFile& f : files) backups.emplace_back(f.path);
    for (std::size_t i = 0; i < temps.size(); ++i) {
        try {
            renameInto(temps[i]);
        } catch (...) {
            for (std::size_t j = 0; j < i; ++j) backups[j].restore();
            throw;
        }
    }
    std::set<fs::path> folders;
    for (const PendingFile& f : files) folders.insert(folderOf(f.path));
    for (const fs::path& folder : folders) syncFolder(folder);
}

std::string readFileBytes(const fs::path& path, std::size_t max_bytes) {
    // O_NONBLOCK: opening a FIFO must not wait for a writer (it is refused just below).
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) throw IoError::fromErrno(path, "cannot open", errno);
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0) throw IoError::fromErrno(path, "cannot inspect", errno);
    if (S_ISDIR(st.st_mode)) throw IoError(path, "is a folder, not a file");
    // /dev/zero, a FIFO, a socket: no size to check up front, and possibly endless.
    if (!S_ISREG(st.st_mode)) throw IoError(path, "is not a regular file");
    if (static_cast<std::uint64_t>(st.st_size) > max_bytes)
        throw IoError(path, "file is too large (" + std::to_string(st.st_size) +
                                " bytes, the limit is " + std::to_string(max_bytes) + ")");
    std::string out;
    out.reserve(static_cast<std::size_t>(st.st_size));
    char buf[1 << 16];
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw IoError::fromErrno(path, "cannot read", errno);
        }
        if (n == 0) break;
        if (out.size() + static_cast<std::size_t>(n) > max_bytes)
            throw IoError(
                path, "file is too large (the limit is " + std::to_string(max_bytes) + " bytes)");
        out.append(buf, static_cast<std::size_t>(n));
    }
    return out;
}

}  // namespace augmap
