#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/sensor_types.h"

namespace augmap {

// A stream of sensor readings in time order: a simulator, a recorded log or a live robot.
// Every LaserScan it yields carries the odometry pose at its stamp in `odom`.
class SensorSource {
public:
    virtual ~SensorSource() = default;
    // The next reading, or nullopt at the end of the stream.
    virtual std::optional<SensorReading> next() = 0;
    // Fraction of the stream consumed, 0..1 (0 when unknown).
    virtual double progress() const = 0;
    // Human-readable name (file path or scenario name).
    virtual std::string description() const = 0;
    // Number of malformed input lines skipped so far.
    virtual std::size_t skippedLines() const { return 0; }
    // "file:line: what" for each skipped line, oldest first (may be capped).
    virtual const std::vector<std::string>& warnings() const {
        static const std::vector<std::string> none;
        return none;
    }
};

}  // namespace augmap
