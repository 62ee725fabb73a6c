#pragma once
// Pair statistics of periodic packings: the radial distribution function g(r), the cumulative
// coordination Z(r), its power-law rise above contact and its derivative dZ/dr. One compute(), plain
// array results. (Hanifpour et al.'s g_z and Z_g are analysis/modified_radial_distribution.hpp.)
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/packing.hpp"

namespace hardpack {

// The unit of pair distances: r itself, or r / sigma_ij with sigma_ij = r_i + r_j (for polydisperse
// packings; a histogram of d_ij / sigma_ij puts every contact at 1).
enum class PairDistance { absolute, contact };

struct RadialDistributionOptions {
  PairDistance distance = PairDistance::absolute;
  // Histogram range [0, range) in the chosen unit; 0 takes the largest allowed: half the shortest box
  // length, divided by the largest sigma_ij for PairDistance::contact.
  double range = 0;
  std::size_t bins = 400;
  // Z(x) = Z_m + gamma (x - 1)^alpha is fitted on x = r / d in (1, fit_upper], sampled at fit_points
  // evenly spaced points from the exact pair distances (not the histogram).
  double fit_upper = 1.3;
  std::size_t fit_points = 300;
};

struct PowerLawFit {
  double z_m, gamma, alpha;
  double rms_residual;  // root mean square of Z - fit over the sample points
};

// Least squares fit of z = z_m + gamma (x - 1)^alpha to points with x >= 1: a grid over alpha in
// [0.02, 3] with linear least squares for z_m and gamma at each alpha, refined by Brent's method.
PowerLawFit fit_coordination_power_law(std::span<const double> x, std::span<const double> z);

// x = r / d, where d is the contact distance: 2 <r> for PairDistance::absolute (the diameter, for
// monodisperse packings), 1 for PairDistance::contact.
//   g(x): pairs per bin over the ideal-gas count, sum_{i<j} s_ij^dim * (ball volume of the shell) / V
//         with s_ij = 1 (absolute) or sigma_ij (contact);
//   Z(x): mean number of neighbours closer than x, 2 (pairs closer than x) / N;
//   dZ/dx: 2 (pairs in the bin) / (N * bin width in units of d), at bin centres; it peaks at contact
//   in a jammed packing, where Z jumps by the contact number (Hanifpour et al.'s Fig. 4).
struct RadialDistribution {
  double contact_distance;              // d, in the chosen unit
  std::vector<double> edges;            // bins + 1 edges, in the chosen unit
  std::vector<double> centres;          // bins centres, in the chosen unit
  std::vector<std::uint64_t> counts;    // pairs per bin
  std::vector<double> g;                // per bin
  std::vector<double> coordination;     // Z at edges[k + 1], per bin
  std::vector<double> coordination_density;  // dZ/dx, per bin
  PowerLawFit fit;  // NaN when fewer than three sample points lie in range
};

RadialDistribution compute_radial_distribution(const Packing& packing, const RadialDistributionOptions& options = {});

}  // namespace hardpack
