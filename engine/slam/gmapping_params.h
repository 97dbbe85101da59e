#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "grid/grid_info.h"

namespace augmap {

// Parameters of the RBPF mapper, named and defaulted as slam_gmapping's ROS parameters.
struct GMappingParams {
    int particles = 30;              // number of particles
    double linearUpdate = 1.0;       // metres travelled before a scan is processed
    double angularUpdate = 0.5;      // radians turned before a scan is processed
    double temporalUpdate = -1.0;    // seconds between processed scans (-1 = off)
    double resampleThreshold = 0.5;  // resample when Neff < resampleThreshold * particles
    double sigma = 0.05;             // scan matcher: endpoint matching sigma (score)
    int kernelSize = 1;              // scan matcher: search window half-size, cells
    double lstep = 0.05;             // scan matcher: initial linear step, metres
    double astep = 0.05;             // scan matcher: initial angular step, radians
    int iterations = 5;              // scan matcher: step refinements
    double lsigma = 0.075;           // likelihood sigma of a beam
    double ogain = 3.0;              // gain smoothing the likelihood when weighting
    int lskip = 0;                   // beams skipped between matched beams
    double srr = 0.1;                // odometry error: translation from translation
    double srt = 0.2;                // odometry error: rotation from translation
    double str = 0.1;                // odometry error: translation from rotation
    double stt = 0.2;                // odometry error: rotation from rotation
    double delta = kDefaultResolution;  // map resolution, metres per cell
    double maxUrange = 80.0;         // usable laser range: beams are cropped here
    double maxRange = 0.0;           // beams at or beyond are ignored (0 = the scan's range_max)
    double xmin = -100.0;            // initial map extent, metres (map frame)
    double ymin = -100.0;
    double xmax = 100.0;
    double ymax = 100.0;
    double llsamplerange = 0.01;   // proposal sampling: linear range, metres
    double llsamplestep = 0.01;    // proposal sampling: linear step
    double lasamplerange = 0.005;  // proposal sampling: angular range, radians
    double lasamplestep = 0.005;   // proposal sampling: angular step
    double minimumScore = 0.0;     // scan matches scoring at or below are not trusted
    double occ_thresh = 0.25;      // occupancy fraction at which a cell shows as occupied
};

// One parameter: its name, current value and a one-line description.
struct GMappingParamInfo {
    std::string name;
    double value = 0.0;
    bool integer = false;
    std::string description;
};

// Sets parameter `name` to `value`; throws std::invalid_argument on an unknown name or a value
// out of range (non-finite, non-integral for an integer parameter, non-positive step, ...).
void setGMappingParam(GMappingParams& p, std::string_view name, double value);

// Value of parameter `name`; throws std::invalid_argument on an unknown name.
double getGMappingParam(const GMappingParams& p, std::string_view name);

// Every parameter with its value in `p`, in declaration order.
std::vector<GMappingParamInfo> listGMappingParams(const GMappingParams& p = {});

// Checks the whole set (extent ordered, sample steps positive, ...); throws std::invalid_argument.
void validateGMappingParams(const GMappingParams& p);

}  // namespace augmap
