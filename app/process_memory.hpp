#pragma once
// What this process holds in memory: for the demo's soak scenario and the scaling benchmark.

namespace motorka::app {

long residentKiB();  // resident set size now (/proc/self/statm)
// The resident size once the heap has handed its free pages back (malloc_trim): what the process
// holds, not what it once held and freed.
long trimmedResidentKiB();

}  // namespace motorka::app
