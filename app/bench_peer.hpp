#pragma once
// The peer workload (`motorka bench --mesh`): one mesh spinning at 36 degrees per second about y,
// framed to its bounding sphere, offscreen with a D32 depth buffer and no readback, drawn indexed;
// the shading scenes of vkmark and glmark2, so that motorka can be compared with them.
#include "bench_command.hpp"

namespace motorka::app {

int runPeer(const GlobalOptions& global, const BenchOptions& options);

}  // namespace motorka::app
