#pragma once
// The deposition benchmark (hardpack bench deposition), a Markdown row on stdout: N spheres poured
// with e = 0.5 until settled (the deposition protocol, protocols/deposition_run.hpp) in a box of the
// deposition test's geometry scaled by cross-section: 0.05 <d>^2 of floor per particle (10 x 10 for
// N = 2000), 70 <d> high, periodic sides. CPU seconds, collisions, wall contacts, settled, bulk phi,
// and beside it the engine table's periodic NVE row at the same N, measured in the same run before and
// after the deposition (deposition / NVE against their geometric mean; after / before: the machine's drift).
#include <cstddef>

namespace hardpack::bench {

// Progress (collisions, collisions per CPU second, kinetic energy) goes to stderr every 30 CPU seconds.
void print_deposition_benchmark(std::size_t particles);

}  // namespace hardpack::bench
