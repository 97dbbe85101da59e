#include "slam/gmapping_params.h"

#include <cmath>
#include <stdexcept>

namespace augmap {

namespace {

enum class Range { Any, NonNegative, Positive, AtLeastOne, Fraction, MinusOneOrNonNegative };

struct Descriptor {
    const char* name;
    double GMappingParams::*d = nullptr;
    int GMappingParams::*i = nullptr;
    Range range;
    const char* description;
};

constexpr Descriptor kParams[] = {
    {"particles", nullptr, &GMappingParams::particles, Range::AtLeastOne, "number of particles"},
    {"linearUpdate", &GMappingParams::linearUpdate, nullptr, Range::NonNegative,
     "metres travelled before a scan is processed"},
    {"angularUpdate", &GMappingParams::angularUpdate, nullptr, Range::NonNegative,
     "radians turned before a scan is processed"},
    {"temporalUpdate", &GMappingParams::temporalUpdate, nullptr, Range::MinusOneOrNonNegative,
     "seconds between processed scans (-1 = off)"},
    {"resampleThreshold", &GMappingParams::resampleThreshold, nullptr, Range::Fraction,
     "resample when Neff < resampleThreshold * particles"},
    {"sigma", &GMappingParams::sigma, nullptr, Range::Positive, "scan matcher endpoint sigma"},
    {"kernelSize", nullptr, &GMappingParams::kernelSize, Range::NonNegative,
     "scan matcher search window half-size, cells"},
    {"lstep", &GMappingParams::lstep, nullptr, Range::Positive, "scan matcher linear step, m"},
    {"astep", &GMappingParams::astep, nullptr, Range::Positive, "scan matcher angular step, rad"},
    {"iterations", nullptr, &GMappingParams::iterations, Range::NonNegative,
     "scan matcher step refinements"},
    {"lsigma", &GMappingParams::lsigma, nullptr, Range::Positive, "beam likelihood sigma"},
    {"ogain", &GMappingParams::ogain, nullptr, Range::Positive,
     "gain smoothing the likelihood when weighting"},
    {"lskip", nullptr, &GMappingParams::lskip, Range::NonNegative,
     "beams skipped between matched beams"},
    {"srr", &GMappingParams::srr, nullptr, Range::NonNegative,
     "odometry error: translation from translation"},
    {"srt", &GMappingParams::srt, nullptr, Range::NonNegative,
     "odometry error: rotation from translation"},
    {"str", &GMappingParams::str, nullptr, Range::NonNegative,
     "odometry error: translation from rotation"},
    {"stt", &GMappingParams::stt, nullptr, Range::NonNegative,
     "odometry error: rotation from rotation"},
    {"delta", &GMappingParams::delta, nullptr, Range::Positive, "map resolution, m per cell"},
    {"maxUrange", &GMappingParams::maxUrange, nullptr, Range::Positive,
     "usable laser range, m (beams cropped)"},
    {"maxRange", &GMappingParams::maxRange, nullptr, Range::NonNegative,
     "beams at or beyond are ignored, m (0 = the scan's range_max)"},
    {"xmin", &GMappingParams::xmin, nullptr, Range::Any, "initial map extent, m"},
    {"ymin", &GMappingParams::ymin, nullptr, Range::Any, "initial map extent, m"},
    {"xmax", &GMappingParams::xmax, nullptr, Range::Any, "initial map extent, m"},
    {"ymax", &GMappingParams::ymax, nullptr, Range::Any, "initial map extent, m"},
    {"llsamplerange", &GMappingParams::llsamplerange, nullptr, Range::NonNegative,
     "proposal sampling linear range, m"},
    {"llsamplestep", &GMappingParams::llsamplestep, nullptr, Range::Positive,
     "proposal sampling linear step, m"},
    {"lasamplerange", &GMappingParams::lasamplerange, nullptr, Range::NonNegative,
     "proposal sampling angular range, rad"},
    {"lasamplestep", &GMappingParams::lasamplestep, nullptr, Range::Positive,
     "proposal sampling angular step, rad"},
    {"minimumScore", &GMappingParams::minimumScore, nullptr, Range::NonNegative,
     "scan matches scoring at or below are not trusted"},
    {"occ_thresh", &GMappingParams::occ_thresh, nullptr, Range::Fraction,
     "occupancy fraction shown as occupied"},
};

const Descriptor& find(std::string_view name) {
    for (const Descriptor& d : kParams)
        if (name == d.name) return d;
    throw std::invalid_argument("unknown GMapping parameter '" + std::string(name) + "'");
}

void checkRange(const Descriptor& d, double v) {
    auto bad = [&](const char* why) {
        throw std::invalid_argument("GMapping parameter '" + std::string(d.name) +
                                    "' = " + std::to_string(v) + ": " + why);
    };
    if (!std::isfinite(v)) bad("not a finite number");
    if (d.i && (v != std::floor(v) || std::abs(v) > 1e6)) bad("must be an integer");
    switch (d.range) {
        case Range::Any:
            break;
        case Range::NonNegative:
            if (v < 0.0) bad("must be >= 0");
            break;
        case Range::Positive:
            if (v <= 0.0) bad("must be > 0");
            break;
        case Range::AtLeastOne:
            if (v < 1.0) bad("must be >= 1");
            break;
        case Range::Fraction:
            if (v < 0.0 || v > 1.0) bad("must be in [0, 1]");
            break;
        case Range::MinusOneOrNonNegative:
            if (v < 0.0 && v != -1.0) bad("must be -1 (off) or >= 0");
            break;
    }
}

}  // namespace

void setGMappingParam(GMappingParams& p, std::string_view name, double value) {
    const Descriptor& d = find(name);
    checkRange(d, value);
    if (d.i)
        p.*(d.i) = static_cast<int>(value);
    else
        p.*(d.d) = value;
}

double getGMappingParam(const GMappingParams& p, std::string_view name) {
    const Descriptor& d = find(name);
    return d.i ? static_cast<double>(p.*(d.i)) : p.*(d.d);
}

std::vector<GMappingParamInfo> listGMappingParams(const GMappingParams& p) {
    std::vector<GMappingParamInfo> out;
    for (const Descriptor& d : kParams)
        out.push_back({d.name, d.i ? static_cast<double>(p.*(d.i)) : p.*(d.d), d.i != nullptr,
                       d.description});
    return out;
}

void validateGMappingParams(const GMappingParams& p) {
    for (const Descriptor& d : kParams)
        checkRange(d, d.i ? static_cast<double>(p.*(d.i)) : p.*(d.d));
    if (!(p.xmin < p.xmax) || !(p.ymin < p.ymax))
        throw std::invalid_argument("GMapping parameters: xmin < xmax and ymin < ymax required");
}

}  // namespace augmap
