#pragma once
// The jamming certificate's cost, Markdown table on stdout: by linear algebra first against the linear
// programs alone, on LS packings made in this run and on packing files.
#include <string>
#include <vector>

namespace hardpack::bench {

// quick: N = 250 instead of 1000, and no N = 1e4 packing. packing_files: also certified, each at the
// contact tolerance it records (else the certificate's default).
void print_certify_benchmark(bool quick, const std::vector<std::string>& packing_files);

}  // namespace hardpack::bench
