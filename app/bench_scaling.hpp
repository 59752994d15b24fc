#pragma once
// `motorka bench --scaling`: what the engine's costs grow with. Two sweeps of scene files that the
// bench writes: the object count (1 to 100,000 spheres of one shared mesh, the triangles held
// near a fixed total) and the triangle count (10k to 10M in one sphere); and a view that sees 1%
// of 10,000 objects against a scene of only what it sees. Per point: load time, first frame,
// frame time (GPU and wall, medians) and resident memory; a JSON, a Markdown table and plots.
#include "bench_command.hpp"

namespace motorka::app {

int runScaling(const GlobalOptions& global, const BenchOptions& options);

}  // namespace motorka::app
