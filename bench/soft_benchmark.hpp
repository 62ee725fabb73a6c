#pragma once
// The soft-sphere benchmark (hardpack bench soft), Markdown tables on stdout: hardpack's FIRE beside
// LAMMPS's (Debian's lmp: min_style fire, harmonic pair from pair_style table) on the same start,
// potential and force tolerance, and the jamming onset by bisection at N = 1000 (and 1e4).
namespace hardpack::bench {

// quick: N = 1000 minimisations and no onset at N = 1e4; large: also the N = 1e4 onset.
void print_soft_benchmark(bool quick, bool large);

}  // namespace hardpack::bench
