#pragma once

#include <stdexcept>

namespace augmap::cli {

// A run that started but could not finish (e.g. the output folder cannot be written): exit 1.
class RunFailure : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// `augmap-cli run ...`: maps a scenario or a CARMEN log headless. Returns the exit code.
int runRun(int argc, char** argv);
// `augmap-cli params`: prints the mapper parameters with their defaults.
int runParams();

}  // namespace augmap::cli
