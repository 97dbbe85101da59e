#pragma once

#include <cstddef>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/input_error.h"
#include "core/pose2d.h"
#include "core/sensor_types.h"
#include "sources/no_return_detector.h"
#include "sources/sensor_source.h"

namespace augmap {

// How a CARMEN log is read. Beam geometry of lines that do not carry it (FLASER) comes from
// the beam count (n beams spread over 180 deg, step pi / (n - 1); 1080/1081 beams over 270 deg)
// unless overridden here.
struct CarmenOptions {
    std::optional<double> fov;                 // override: field of view, radians
    std::optional<double> start_angle;         // override: angle of the first beam, radians
    double max_range = 80.0;                   // FLASER: readings >= this are "no return"
    std::optional<double> max_range_override;  // replaces the range carried by ROBOTLASER/RAWLASER
    Pose2D laser_offset;                       // laser pose on the base when the line carries none
    bool emit_odometry = true;                 // also yield ODOM lines as Odometry readings
    std::size_t max_warnings = 1000;           // warnings kept (skippedLines() counts them all)
    // Finds a fixed "no return" range below the cut (NoReturnDetector) and reads it as no
    // return, with a warning naming the value. Scans are held back until the first verdict.
    bool detect_no_return = true;
    // Hostile or broken logs. A line longer than this is skipped unread (a 1081-beam
    // ROBOTLASER1 line with remissions is about 20 KB).
    std::size_t max_line_bytes = std::size_t{1} << 20;
    // Odometry that moves faster than this between two lines of the same kind is a jump no
    // robot makes: the line is skipped with a warning. max_jump_slack metres are allowed on top
    // (some logs carry stamps rounded to 10 s: two lines then move metres "in 0 s").
    double max_speed = 20.0;         // m/s
    double max_jump_slack = 25.0;    // m
    double max_coordinate = 1e7;     // |x|, |y| of any pose, metres; beyond: line skipped
    double max_timestamp = 1e11;     // seconds; a stamp outside 0..this skips the line
    double max_time_backstep = 1.0;  // s; a stamp going back more than this is warned about
};

// A CARMEN log that cannot be opened (missing, unreadable) or read to its end (a truncated or
// corrupt .gz file; not a CARMEN log). Names the file and the line where reading stopped.
class CarmenError : public InputError {
public:
    using InputError::InputError;
};

// A CARMEN log (plain or gzip) as a SensorSource: FLASER, ROBOTLASER1 and RAWLASER1..4 become
// LaserScans (odom filled; RAWLASER poses interpolated from ODOM lines at the scan stamp), ODOM
// lines Odometry readings. Malformed lines are skipped with a "file:line: message" warning, and
// so are lines longer than max_line_bytes, poses beyond max_coordinate, odometry jumps faster
// than max_speed and stamps outside 0..max_timestamp. Stamps are kept monotonic per stream
// (laser, odometry): one that goes back is raised to the last one (warned when by more than
// max_time_backstep; not a skipped line). next() throws CarmenError when a .gz file turns out
// truncated or corrupt (the readings before it have been delivered), and also CarmenError
// naming the file when it holds no laser line (in its first kCarmenProbeLines lines, or at
// all): it is not a CARMEN log.
inline constexpr std::size_t kCarmenProbeLines = 5000;

class CarmenLogSource final : public SensorSource {
public:
    // Opens `path`; throws std::runtime_error naming the file when it cannot be opened.
    explicit CarmenLogSource(const std::string& path, CarmenOptions opts = {});
    ~CarmenLogSource() override;
    CarmenLogSource(const CarmenLogSource&) = delete;
    CarmenLogSource& operator=(const CarmenLogSource&) = delete;

    std::optional<SensorReading> next() override;
    double progress() const override;
    std::string description() const override { return m_path; }
    std::size_t skippedLines() const override { return m_skipped; }
    // The warnings of skipped lines so far ("mit-csail.clf.gz:123: FLASER: expected ...").
    const std::vector<std::string>& warnings() const override { return m_warnings; }
    // Line number of the last line read (1-based).
    std::size_t lineNumber() const { return m_line_no; }

private:
    struct Pending {
        SensorReading reading;
        bool needs_pose = false;  // a RAWLASER scan waiting for the ODOM after its stamp
    };
    bool readLine(std::string& line);
    void parseLine(const std::string& line);
    void warn(const std::string& what, bool skipped = true);
    [[noreturn]] void throwNoLaser(const std::string& where) const;
    void queueScan(LaserScan s, bool needs_pose);
    // Per stream (laser, odometry): the last accepted stamp and pose.
    struct Stream {
        bool any = false;
        double stamp = 0.0;
        Pose2D pose;
    };
    // Checks a line's pose and stamp against its stream (throws the line's ParseError) and
    // makes the stamp monotonic; commit() records them once the line is accepted.
    void checkMotion(Stream& s, const Pose2D& pose, double& stamp, const char* what);
    void resolvePending(bool at_end);
    Pose2D odomAt(double stamp, bool at_end, bool* ok) const;

    std::string m_path, m_basename;
    CarmenOptions m_opts;
    void* m_file = nullptr;  // gzFile
    std::size_t m_file_size = 0;
    std::size_t m_line_no = 0;
    std::size_t m_skipped = 0;
    bool m_eof = false;
    std::size_t m_laser_lines = 0;  // laser lines parsed (a file with none is not a log)
    std::vector<std::string> m_warnings;
    std::deque<Pending> m_queue;
    std::deque<Odometry> m_odom_history;  // recent ODOM readings for interpolation
    NoReturnDetector m_no_return;
    Stream m_laser_stream, m_odom_stream;
};

// Opens a CARMEN log as a SensorSource; throws std::runtime_error naming the file on failure.
std::unique_ptr<SensorSource> openCarmenLog(const std::string& path, CarmenOptions opts = {});

// Reads every LaserScan of a CARMEN log (convenience for evaluation and tests).
std::vector<LaserScan> readCarmenScans(const std::string& path, CarmenOptions opts = {});

}  // namespace augmap
