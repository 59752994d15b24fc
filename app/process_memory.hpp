#pragma once
// What this process holds in memory: for the demo's soak scenario and the scaling benchmark.

namespace motorka::app {

long residentKiB();  // resident set size now (/proc/self/statm)
// The resident size once the heap has handed its free pages back (malloc_trim): what the process
// holds, not what it once held and freed.
long trimmedResidentKiB();
// For a sequence of frames read back: main() fixes glibc's trim threshold, which also fixes its
// mmap threshold at 128 KiB, and every frame read back (1.4 MB at 600x600) would then be a
// mapping of its own, faulted in page by page and unmapped once its PNG is written (a quarter of
// capture's cost). Blocks up to 32 MiB come from the heap instead, and are used again. Not for the
// demo: a window resized again and again would leave its old sizes' blocks in the heap.
void keepFramesInHeap();

}  // namespace motorka::app
