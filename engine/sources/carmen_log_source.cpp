#include "sources/carmen_log_source.h"

#include <zlib.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <stdexcept>
#include <string_view>

namespace augmap {

namespace {

struct ParseError {
    std::string message;
};

std::vector<std::string_view> tokenize(const std::string& line) {
    std::vector<std::string_view> out;
    const char* p = line.data();
    const char* end = p + line.size();
    while (p < end) {
        while (p < end && (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')) ++p;
        const char* b = p;
        while (p < end && !(*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')) ++p;
        if (p > b) out.emplace_back(b, static_cast<std::size_t>(p - b));
    }
    return out;
}

// Reads tokens of one line in order; every failure throws a ParseError naming the field.
class Fields {
public:
    Fields(std::string_view tag, const std::vector<std::string_view>& t) : m_tag(tag), m_t(t) {}

    std::size_t size() const { return m_t.size(); }
    double number(std::size_t i, const char* what) const {
        if (i >= m_t.size()) fail(std::string("truncated line (no ") + what + ")");
        const std::string_view s = m_t[i];
        double v = 0.0;
        const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (ec != std::errc() || ptr != s.data() + s.size())
            fail(std::string("non-numeric ") + what + " '" + std::string(s) + "' (field " +
                 std::to_string(i) + ")");
        if (!std::isfinite(v))
            fail(std::string("non-finite ") + what + " '" + std::string(s) + "' (field " +
                 std::to_string(i) + ")");
        return v;
    }
    std::size_t count(std::size_t i, const char* what) const {
        const double v = number(i, what);
        if (v < 0.0 || v > 100000.0 || v != std::floor(v))
            fail(std::string("bad ") + what + " '" + std::string(m_t[i]) + "'");
        return static_cast<std::size_t>(v);
    }
    [[noreturn]] void fail(const std::string& m) const {
        throw ParseError{std::string(m_tag) + ": " + m};
    }

private:
    std::string_view m_tag;
    const std::vector<std::string_view>& m_t;
};

// Default beam geometry for n beams: 180 deg (270 deg for 1080/1081 beams), ends included.
void beamGeometry(std::size_t n, const CarmenOptions& o, double* start, double* inc) {
    double fov = (n == 1080 || n == 1081) ? 1.5 * std::numbers::pi : std::numbers::pi;
    if (o.fov) fov = *o.fov;
    *inc = n > 1 ? fov / static_cast<double>(n - 1) : 0.0;
    *start = o.start_angle ? *o.start_angle : -fov / 2.0;
}

std::vector<float> readRanges(const Fields& f, std::size_t first, std::size_t n) {
    std::vector<float> r(n);
    for (std::size_t i = 0; i < n; ++i) r[i] = static_cast<float>(f.number(first + i, "range"));
    return r;
}

}  // namespace

CarmenLogSource::CarmenLogSource(const std::string& path, CarmenOptions opts)
    : m_path(path), m_basename(std::filesystem::path(path).filename().string()), m_opts(opts) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw CarmenError(path, "cannot open CARMEN log: no such file");
    m_file_size = static_cast<std::size_t>(std::filesystem::file_size(path, ec));
    gzFile f = gzopen(path.c_str(), "rb");
    if (!f) throw CarmenError(path, "cannot open CARMEN log");
    // 128 KiB of input buffer (zlib adds twice that for output) for a real log; a small file
    // needs no more than its size (each open allocates both: a short log, as in the tests and
    // the fuzzer, spent more time in those allocations than in reading).
    gzbuffer(f, static_cast<unsigned>(std::clamp<std::size_t>(m_file_size, 8192, 1 << 17)));
    m_file = f;
}

CarmenLogSource::~CarmenLogSource() {
    if (m_file) gzclose(static_cast<gzFile>(m_file));
}

bool CarmenLogSource::readLine(std::string& line) {
    line.clear();
    char buf[16384];
    auto* f = static_cast<gzFile>(m_file);
    bool too_long = false, any = false;
    while (gzgets(f, buf, sizeof buf)) {
        any = true;
        const std::size_t n = std::strlen(buf);
        const bool ends = n > 0 && buf[n - 1] == '\n';
        // Past the limit the rest of the line is read and dropped, never kept.
        if (!too_long && line.size() + n > m_opts.max_line_bytes) {
            too_long = true;
            line.clear();
        }
        if (!too_long) line.append(buf, n);
        if (ends) break;
    }
    int err = Z_OK;
    const char* msg = gzerror(f, &err);
    if (err != Z_OK && err != Z_STREAM_END) {
        // Z_BUF_ERROR: the .gz stream ends before its end marker (truncated); Z_DATA_ERROR: a
        // corrupt stream. Neither is the end of the log.
        const std::string why =
            err == Z_BUF_ERROR ? "the file is truncated" : "the file is corrupt";
        throw CarmenError(m_path, why + " (" + (msg ? msg : "zlib error") + "); read up to here",
                          static_cast<int>(m_line_no + (any ? 1 : 0)));
    }
    if (!any) return false;
    ++m_line_no;
    if (too_long) {
        warn("line longer than " + std::to_string(m_opts.max_line_bytes) + " bytes, skipped");
        line.clear();
    }
    return true;
}

void CarmenLogSource::checkMotion(Stream& st, const Pose2D& pose, double& stamp, const char* what) {
    const auto fail = [&](const std::string& m) { throw ParseError{std::string(what) + ": " + m}; };
    if (std::abs(pose.x) > m_opts.max_coordinate || std::abs(pose.y) > m_opts.max_coordinate)
        fail("pose (" + std::to_string(pose.x) + ", " + std::to_string(pose.y) + ") is beyond +-" +
             std::to_string(m_opts.max_coordinate) + " m");
    if (stamp < 0.0 || stamp > m_opts.max_timestamp)
        fail("timestamp " + std::to_string(stamp) + " is outside 0.." +
             std::to_string(m_opts.max_timestamp) + " s");
    if (st.any) {
        const double dt = std::abs(stamp - st.stamp);
        const double d = std::hypot(pose.x - st.pose.x, pose.y - st.pose.y);
        if (d > m_opts.max_speed * dt + m_opts.max_jump_slack)
            fail("odometry jumps " + std::to_string(d) + " m in " + std::to_string(dt) +
                 " s (faster than " + std::to_string(m_opts.max_speed) + " m/s), line skipped");
        if (stamp < st.stamp) {
            if (st.stamp - stamp > m_opts.max_time_backstep)
                warn(std::string(what) + ": timestamp goes back " +
                         std::to_string(st.stamp - stamp) + " s; taken as " +
                         std::to_string(st.stamp),
                     false);
            stamp = st.stamp;
        }
    }
    st.any = true;
    st.stamp = stamp;
    st.pose = pose;
}

void CarmenLogSource::warn(const std::string& what, bool skipped) {
    if (skipped) ++m_skipped;
    if (m_warnings.size() < m_opts.max_warnings)
        m_warnings.push_back(m_basename + ":" + std::to_string(m_line_no) + ": " + what);
}

void CarmenLogSource::parseLine(const std::string& line) {
    const std::vector<std::string_view> t = tokenize(line);
    if (t.empty() || t[0].front() == '#') return;
    const std::string_view tag = t[0];
    const Fields f(tag, t);
    try {
        if (tag == "ODOM") {
            if (t.size() != 10) f.fail("expected 9 fields, got " + std::to_string(t.size() - 1));
            Odometry o;
            o.pose = {f.number(1, "x"), f.number(2, "y"), normalizeAngle(f.number(3, "theta"))};
            o.linear_velocity = f.number(4, "tv");
            o.angular_velocity = f.number(5, "rv");
            o.stamp = f.number(7, "timestamp");
            checkMotion(m_odom_stream, o.pose, o.stamp, "ODOM");
            m_odom_history.push_back(o);
            if (m_opts.emit_odometry) m_queue.push_back({o, false});
            resolvePending(false);
            return;
        }
        if (tag == "FLASER") {
            const std::size_t n = f.count(1, "beam count");
            if (t.size() != n + 11) {
                const long got = static_cast<long>(t.size()) - 11;
                f.fail("expected " + std::to_string(n) + " ranges, got " +
                       std::to_string(std::max(0L, got)));
            }
            LaserScan s;
            s.ranges = readRanges(f, 2, n);
            const std::size_t p = 2 + n;
            for (std::size_t i = 0; i < 3; ++i) (void)f.number(p + i, "laser pose");
            s.odom = {f.number(p + 3, "odom x"), f.number(p + 4, "odom y"),
                      normalizeAngle(f.number(p + 5, "odom theta"))};
            s.stamp = f.number(p + 6, "timestamp");
            checkMotion(m_laser_stream, s.odom, s.stamp, "FLASER");
            beamGeometry(n, m_opts, &s.angle_min, &s.angle_increment);
            s.range_max = static_cast<float>(m_opts.max_range);
            s.laser_offset = m_opts.laser_offset;
            queueScan(std::move(s), false);
            return;
        }
        const bool robot = tag == "ROBOTLASER1";
        const bool raw =
            tag.size() == 9 && tag.substr(0, 8) == "RAWLASER" && tag[8] >= '1' && tag[8] <= '4';
        if (!robot && !raw) return;  // PARAM, NEFF, SYNC, other messages: not ours
        const double start = f.number(2, "start angle");
        const double fov = f.number(3, "field of view");
        const double res = f.number(4, "angular resolution");
        const double max_range = f.number(5, "maximum range");
        const std::size_t n = f.count(8, "beam count");
        if (t.size() < 10 + n) {
            const long got = static_cast<long>(t.size()) - 10;
            f.fail("expected " + std::to_string(n) + " ranges, got " +
                   std::to_string(std::max(0L, got)));
        }
        const std::size_t k = f.count(9 + n, "remission count");
        const std::size_t tail = robot ? 14 : 3;
        if (t.size() != 10 + n + k + tail)
            f.fail("expected " + std::to_string(10 + n + k + tail) + " fields for " +
                   std::to_string(n) + " ranges and " + std::to_string(k) + " remissions, got " +
                   std::to_string(t.size()));
        LaserScan s;
        s.ranges = readRanges(f, 9, n);
        for (std::size_t i = 0; i < k; ++i) (void)f.number(10 + n + i, "remission");
        std::size_t p = 10 + n + k;
        s.angle_min = m_opts.start_angle ? *m_opts.start_angle : start;
        if (m_opts.fov)
            s.angle_increment = n > 1 ? *m_opts.fov / static_cast<double>(n - 1) : 0.0;
        else
            s.angle_increment = res > 0.0 ? res : (n > 1 ? fov / static_cast<double>(n - 1) : 0.0);
        s.range_max = static_cast<float>(m_opts.max_range_override.value_or(max_range));
        bool needs_pose = raw;
        if (robot) {
            const Pose2D laser{f.number(p, "laser x"), f.number(p + 1, "laser y"),
                               normalizeAngle(f.number(p + 2, "laser theta"))};
            s.odom = {f.number(p + 3, "robot x"), f.number(p + 4, "robot y"),
                      normalizeAngle(f.number(p + 5, "robot theta"))};
            for (std::size_t i = 6; i < 11; ++i) (void)f.number(p + i, "velocity field");
            s.laser_offset = s.odom.between(laser);
            p += 11;
        } else {
            s.laser_offset = m_opts.laser_offset;
        }
        s.stamp = f.number(p, "timestamp");
        // RAWLASER poses come from ODOM lines (checked there); only the stamp is checked here.
        checkMotion(m_laser_stream, robot ? s.odom : m_laser_stream.pose, s.stamp,
                    robot ? "ROBOTLASER1" : "RAWLASER");
        queueScan(std::move(s), needs_pose);
        resolvePending(false);
    } catch (const ParseError& e) {
        warn(e.message);
    }
}

void CarmenLogSource::queueScan(LaserScan s, bool needs_pose) {
    if (m_opts.detect_no_return && m_no_return.observe(s.ranges, s.range_max))
        m_warnings.push_back(m_basename + ":" + std::to_string(m_line_no) + ": " +
                             m_no_return.description());  // a warning, not a skipped line
    m_queue.push_back({std::move(s), needs_pose});
    ++m_laser_lines;
}

Pose2D CarmenLogSource::odomAt(double stamp, bool at_end, bool* ok) const {
    *ok = true;
    if (m_odom_history.empty()) {
        *ok = at_end;
        return {};
    }
    // First reading at or after the stamp.
    auto it = std::lower_bound(m_odom_history.begin(), m_odom_history.end(), stamp,
                               [](const Odometry& o, double s) { return o.stamp < s; });
    if (it == m_odom_history.end()) {
        *ok = at_end;
        return m_odom_history.back().pose;
    }
    if (it == m_odom_history.begin()) return it->pose;
    const Odometry& a = *(it - 1);
    const Odometry& b = *it;
    const double dt = b.stamp - a.stamp;
    return interpolate(a.pose, b.pose, dt > 0.0 ? (stamp - a.stamp) / dt : 1.0);
}

void CarmenLogSource::resolvePending(bool at_end) {
    bool any_pending = false;
    for (Pending& p : m_queue) {
        if (!p.needs_pose) continue;
        auto& s = std::get<LaserScan>(p.reading);
        bool ok = false;
        const Pose2D pose = odomAt(s.stamp, at_end, &ok);
        if (ok) {
            s.odom = pose;
            p.needs_pose = false;
        } else {
            any_pending = true;
        }
    }
    // Keep only the odometry still needed for interpolation.
    if (!any_pending)
        while (m_odom_history.size() > 1) m_odom_history.pop_front();
}

void CarmenLogSource::throwNoLaser(const std::string& where) const {
    throw CarmenError(m_path,
                      "not a CARMEN log: no laser lines (FLASER, ROBOTLASER1, RAWLASER1-4) " +
                          where);
}

std::optional<SensorReading> CarmenLogSource::next() {
    std::string line;
    for (;;) {
        // Scans wait for the no-return verdict (read ahead until enough scans were seen).
        const bool held = m_opts.detect_no_return && !m_no_return.settled() && !m_eof &&
                          !m_queue.empty() &&
                          std::holds_alternative<LaserScan>(m_queue.front().reading);
        if (!m_queue.empty() && !m_queue.front().needs_pose && !held) {
            SensorReading r = std::move(m_queue.front().reading);
            m_queue.pop_front();
            if (auto* s = std::get_if<LaserScan>(&r)) m_no_return.apply(s->ranges, s->range_max);
            return r;
        }
        if (m_eof) {
            if (m_queue.empty()) return std::nullopt;
            resolvePending(true);
            continue;
        }
        if (!readLine(line)) {
            m_eof = true;
            if (m_laser_lines == 0) throwNoLaser("in the whole file");
            continue;
        }
        parseLine(line);
        if (m_laser_lines == 0 && m_line_no >= kCarmenProbeLines)
            throwNoLaser("in the first " + std::to_string(kCarmenProbeLines) + " lines");
    }
}

double CarmenLogSource::progress() const {
    if (m_eof) return 1.0;
    if (m_file_size == 0) return 0.0;
    const auto off = gzoffset(static_cast<gzFile>(m_file));
    return off < 0 ? 0.0
                   : std::min(1.0, static_cast<double>(off) / static_cast<double>(m_file_size));
}

std::unique_ptr<SensorSource> openCarmenLog(const std::string& path, CarmenOptions opts) {
    return std::make_unique<CarmenLogSource>(path, opts);
}

std::vector<LaserScan> readCarmenScans(const std::string& path, CarmenOptions opts) {
    opts.emit_odometry = false;
    CarmenLogSource src(path, opts);
    std::vector<LaserScan> out;
    while (auto r = src.next())
        if (auto* s = std::get_if<LaserScan>(&*r)) out.push_back(std::move(*s));
    return out;
}

}  // namespace augmap
