#pragma once
// Enumeration accuracy and speed on 6 bidisperse disks, Markdown tables on stdout: MC against the
// number of iterations, LS against the stop pressure (against an LS reference at p = 1e12 measured in
// this run), and trials/s against the targets.
namespace hardpack::bench {

// quick: fewer trials (40 instead of 500 in the reference and each MC or LS row).
void print_enumeration_benchmark(bool quick);

}  // namespace hardpack::bench
