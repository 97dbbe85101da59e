#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/sensor_types.h"
#include "sources/link_status.h"

namespace augmap {

// A stream of sensor readings in time order: a simulator, a recorded log or a live robot.
// Every LaserScan it yields carries the odometry pose at its stamp in `odom`.
//
// A pulled source (log, simulator) has a reading whenever asked until its end: next() returning
// nullopt means the end of the stream. A live source (a robot link) is pushed readings by the
// robot in its own time: next() returning nullopt means "nothing yet" until ended() is true;
// the consumer waits with waitForReading() or a ready callback instead of spinning, and plays
// no speed of its own (the clock is the robot's).
class SensorSource {
public:
    virtual ~SensorSource() = default;
    // The next reading; nullopt at the end of the stream, or (live sources) when none is ready.
    virtual std::optional<SensorReading> next() = 0;
    // Fraction of the stream consumed, 0..1 (0 when unknown, as for a live robot).
    virtual double progress() const = 0;
    // Human-readable name (file path, scenario name or robot endpoint).
    virtual std::string description() const = 0;
    // Number of malformed input lines (or refused messages) skipped so far.
    virtual std::size_t skippedLines() const { return 0; }
    // "file:line: what" for each skipped line, oldest first (may be capped).
    virtual const std::vector<std::string>& warnings() const {
        static const std::vector<std::string> none;
        return none;
    }

    // True when readings are pushed by a live robot (see the class comment).
    virtual bool isLive() const { return false; }
    // A live source: true once the stream is over for good (nothing queued, link closed).
    // Pulled sources end at their first nullopt and answer false here.
    virtual bool ended() const { return false; }
    // Blocks until a reading may be ready, the stream ended or `timeout` passed. Pulled sources
    // return at once.
    virtual void waitForReading(std::chrono::milliseconds /*timeout*/) {}
    // Calls `ready` from the producing thread whenever a reading arrives or the stream ends, so an
    // event loop can wake up; an empty function clears it, and once that returned `ready` is not
    // called again. `ready` must only post a wake-up (it may run under the source's lock).
    // Pulled sources never call it.
    virtual void setReadyCallback(std::function<void()> /*ready*/) {}
    // The link's health (connection, message rates, drops) for a live source; nullopt otherwise.
    virtual std::optional<LinkStatus> linkStatus() const { return std::nullopt; }
};

}  // namespace augmap
