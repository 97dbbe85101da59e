#pragma once

namespace augmap {

// CPU time (user + system) this process has used so far, seconds.
double processCpuSeconds();
// Peak resident set size of this process so far, MiB.
double processPeakRssMiB();

// Keeps blocks up to 256 MiB (grids up to 16000 x 16000 cells) in the heap instead of mapping
// each one from the kernel. Every map publication allocates new G, H and M arrays of the map's
// size; with glibc's default (a block of the size last freed is still mapped afresh) each of them
// page-faults its whole size in again. Call first thing in main(); no effect outside glibc.
void keepLargeBlocksInHeap();

}  // namespace augmap
