#pragma once

namespace swarmtrack {

// Memory of this process, for the speed and memory figures of
// `swarmtrack reconstruct --stats` and the benchmark suite. Linux: read from
// /proc/self/status; elsewhere getrusage, or 0.

// Peak resident memory in MiB (VmHWM), since the start or the last
// RestartPeakResidentMiB().
double PeakResidentMiB();
// Resident memory now in MiB (VmRSS); 0 when unknown.
double ResidentMiB();
// Returns freed heap to the system and restarts the peak at the current
// resident size, so the next PeakResidentMiB() is the peak of what follows.
// Returns the resident memory after that.
double RestartPeakResidentMiB();

}  // namespace swarmtrack
