#pragma once

namespace augmap {

// CPU time (user + system) this process has used so far, seconds.
double processCpuSeconds();
// Peak resident set size of this process so far, MiB.
double processPeakRssMiB();

}  // namespace augmap
