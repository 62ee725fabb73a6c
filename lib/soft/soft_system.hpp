#pragma once
// Energy, forces and virial of soft spheres (soft_potential.hpp) in a periodic box, 2D or 3D, on a
// Verlet list. The list holds every pair image whose surface gap |s| - sigma_ij was below the skin
// when it was built, found by the analyses' pair search (analysis/pair_search.hpp), with the image
// shift that brings j next to i. It is rebuilt when a particle has moved more than skin / 2 since the
// last build: until then no pair can close the skin between two builds, so no overlap is missed.
// Positions given to evaluate() are unwrapped (they follow the particles across the box); a build
// wraps them into the box for the search and records each pair's shift in whole box lengths.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/packing.hpp"
#include "soft/soft_potential.hpp"

namespace hardpack::soft {

struct SoftEvaluation {
  double energy = 0;              // sum over overlapping pairs of V
  double virial = 0;              // sum over overlapping pairs of r_ij f_ij (f > 0 repulsive)
  std::size_t overlapping_pairs = 0;
};

// A listed pair image closer than its contact distance: s = x_j - x_i + shift, r = |s| < sigma.
// i == j for a particle overlapping its own image (a box shorter than sigma).
struct OverlappingPair {
  std::uint32_t i, j;
  double sigma, r;
  double separation[3];  // the first `dimension` entries
};

class SoftSystem {
 public:
  // The packing's dimension, box and radii; skin > 0 is an absolute length. Throws
  // std::invalid_argument for a packing that is not periodic 2D/3D (analysis/pair_search.hpp) or a
  // bad potential.
  SoftSystem(const Packing& packing, const SoftPotential& potential, double skin);

  // Energy and virial at positions (particle-major, dimension per particle, any images); forces
  // (resized to match) receive -grad V.
  SoftEvaluation evaluate(const std::vector<double>& positions, std::vector<double>& forces);

  // A bound on the largest eigenvalue of the Hessian of V at positions (Gershgorin: the largest sum
  // over a particle's overlapping pairs of 2 (k_radial + k_tangential), with k_radial = d2V/dr2 =
  // (alpha - 1) (epsilon / sigma^2) u^(alpha - 2) and k_tangential = f / r). Zero without overlaps.
  double stiffness_bound(const std::vector<double>& positions);

  // Every overlapping pair image at positions, in list order.
  std::vector<OverlappingPair> overlapping_pairs(const std::vector<double>& positions);

  // P = virial / (d V_box): the virial pressure of O'Hern et al.
  double pressure(const SoftEvaluation& evaluation) const;

  std::size_t list_builds() const { return builds_; }
  std::size_t listed_pairs() const { return pairs_.size(); }

 private:
  struct ListedPair {
    std::uint32_t i, j;
    double sigma;
    double shift[3];  // s_ij = x_j - x_i + shift
  };

  bool list_is_stale(const std::vector<double>& positions) const;
  void build_list(const std::vector<double>& positions);
  template <int Dim, class PairVisitor>
  void for_each_overlap(const std::vector<double>& positions, PairVisitor&& visit) const;
  template <int Dim>
  SoftEvaluation evaluate_in(const std::vector<double>& positions, std::vector<double>& forces) const;

  Packing packing_;  // box, radii, and the wrapped positions of the last build
  SoftPotential potential_;
  double skin_;
  std::vector<double> built_at_;  // unwrapped positions of the last build
  std::vector<ListedPair> pairs_;
  std::size_t builds_ = 0;
};

}  // namespace hardpack::soft
