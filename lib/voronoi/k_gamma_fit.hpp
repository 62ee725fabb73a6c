#pragma once
// k-Gamma fit of the cell-volume distribution (Aste and Di Matteo, Phys. Rev. E 77, 021309 (2008)):
// the volumes W of the Voronoi cells of a granular packing follow
//   f(W) = k^k / Gamma(k) (W - W_min)^(k-1) / (<W> - W_min)^k exp(-k (W - W_min) / (<W> - W_min)),
// with k of about 12 for random close packings. The estimator is the method of moments,
//   k = (<W> - W_min)^2 / var(W),
// with var the unbiased sample variance; for independent samples its standard error is
// sqrt(2 k (k + 1) / n) (delta method on the first two moments of a Gamma variable). Cells of a
// packing are correlated, so this error is a lower bound there.
//
// W_min, by option:
// - smallest_possible_cell (default): the smallest cell any equal-sphere packing allows, the regular
//   dodecahedron circumscribing the sphere, (W_min = 5.5503 r^3 = 0.6938 d^3, the dodecahedral bound
//   of Hales and McLaughlin), as Aste and Di Matteo use; in 2D the regular hexagon, 2 sqrt(3) r^2.
//   Equal radii only.
// - sample_minimum: the smallest cell of the sample (biased: it grows towards the bound with n).
// - given: given_minimum.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/packing.hpp"
#include "voronoi/radical_voronoi.hpp"

namespace hardpack {

struct KGammaOptions {
  enum class Minimum { smallest_possible_cell, sample_minimum, given };
  Minimum minimum = Minimum::smallest_possible_cell;
  double given_minimum = 0;
};

struct KGammaResult {
  double k = 0;                // +inf when the volumes are equal to round-off (1e-12 relative spread)
  double k_error = 0;          // sqrt(2 k (k + 1) / n)
  double scale = 0;            // theta = var(W) / (<W> - W_min): W - W_min ~ Gamma(k, theta); 0 where k = +inf
  double minimum_volume = 0;   // W_min used
  double mean_volume = 0;      // <W>, volumes a round-off below W_min taken as W_min
  double volume_variance = 0;  // var(W), unbiased
  std::size_t cells = 0;       // n: the cells used (hidden particles' empty cells left out)
};

// The smallest cell volume an equal-sphere (disk) packing allows: regular dodecahedron (hexagon) of inradius r.
double smallest_possible_cell(int dimension, double radius);

// Volumes at most this far below W_min, relative to |W_min|, are round-off and count as W_min: a
// lattice of smallest possible cells (touching disks on the triangular lattice) attains the bound,
// and its tessellation returns some cells a few ulps below it.
inline constexpr double k_gamma_minimum_tolerance = 1e-9;

// The fit of given volumes with a given W_min. Throws std::invalid_argument if a volume lies below
// W_min by more than the tolerance (or is NaN).
KGammaResult fit_k_gamma(const std::vector<double>& volumes, double minimum_volume);

// The k-Gamma density f(W) of a fit with finite k; 0 below W_min.
double k_gamma_density(const KGammaResult& fit, double volume);

class KGammaFit {
 public:
  explicit KGammaFit(KGammaOptions options = {}) : options_(options) {}
  // `cells`: 1 per particle whose cell is used (e.g. analysis/wall_profiles.hpp's inner region); empty: all.
  const KGammaResult& compute(const Packing& packing, const VoronoiResult& voronoi, std::span<const std::uint8_t> cells = {});
  const KGammaResult& result() const { return result_; }

 private:
  KGammaOptions options_;
  KGammaResult result_;
};

}  // namespace hardpack
