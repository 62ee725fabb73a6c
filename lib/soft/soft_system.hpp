#pragma once
// Energy, forces and virial of soft spheres (soft_potential.hpp) in the packing's boundary
// (core/boundary.hpp), 2D or 3D, on a Verlet list. The list holds every pair image whose surface gap |s| - sigma_ij was below the skin
// when it was built, found by the analyses' pair search (analysis/pair_search.hpp), with the image
// shift that brings j next to i. It is rebuilt when a particle has moved more than skin / 2 since the
// last build: until then no pair can close the skin between two builds, so no overlap is missed.
// Positions given to evaluate() are unwrapped (they follow the particles across the box); a build
// wraps them into the box along the periodic axes (Boundary::wrap) for the search, which folds only
// those axes, and records each pair's shift in whole box lengths.
//
// Walls (the planes of each walled axis and the container's surface, Boundary::wall_contacts): a
// particle of radius r whose centre is at distance h < r from a wall has the energy
// V_w = (epsilon / alpha) (1 - h / r)^alpha and is pushed along the wall's inward normal by
// -dV_w/dh = (epsilon / r) (1 - h / r)^(alpha - 1): the pair potential with the wall as a particle of
// infinite radius (sigma_iw = r_i, the distance h in place of the pair's r). h may be negative (a
// centre past the wall): the push keeps growing. The list also holds the particles within r + skin of
// a wall at its build.
// Gravity (optional): a force g on every particle along minus the last axis, which must be walled,
// energy g x_last (the deposition protocol's rule: equal masses m = 1).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/packing.hpp"
#include "soft/soft_potential.hpp"

namespace hardpack::soft {

struct SoftEvaluation {
  double energy = 0;                // elastic: sum over overlapping pairs of V and over wall contacts of V_w
  double gravitational_energy = 0;  // sum of g x_last (0 without gravity)
  // Sum over overlapping pairs of r_ij f_ij and over wall contacts of h_i f_iw (f > 0 repulsive): the
  // trace of sum over contacts of branch vector (centre to centre, centre to wall) times force.
  double virial = 0;
  std::size_t overlapping_pairs = 0;
  std::size_t wall_contacts = 0;
  // Per wall id (core/boundary.hpp: 2a, 2a + 1 the planes of axis a, container_wall the container),
  // the sum of the magnitudes of the wall's pushes.
  std::array<double, container_wall + 1> wall_forces{};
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
  // The packing's dimension, box, boundary and radii; skin > 0 is an absolute length; gravity >= 0.
  // Throws std::invalid_argument for bad arrays (analysis/pair_search.hpp) or boundary
  // (check_boundary), a particle centre outside the walls or the container (naming it), gravity along
  // a periodic last axis, or a bad potential.
  SoftSystem(const Packing& packing, const SoftPotential& potential, double skin, double gravity = 0);

  // Energy and virial at positions (particle-major, dimension per particle, any images); forces
  // (resized to match) receive -grad V.
  SoftEvaluation evaluate(const std::vector<double>& positions, std::vector<double>& forces);

  // A bound on the largest eigenvalue of the Hessian of V at positions: the largest sum over a
  // particle's overlapping pairs of 2 k_radial, k_radial = d2V/dr2 = (alpha - 1) (epsilon / sigma^2)
  // u^(alpha - 2), plus over its wall contacts k_radial (sigma = r_i) + f / (the container's radius -
  // h), 0 for a plane. A pair's block is k_radial n n^T - (f / r) (I - n n^T) with f > 0 (repulsion),
  // so the Hessian is below the radial parts' sum, whose largest eigenvalue block Gershgorin bounds
  // by that sum (a container's tangential term f / |x| is positive and counted). Zero without overlaps.
  double stiffness_bound(const std::vector<double>& positions);

  // Every overlapping pair image at positions, in list order.
  std::vector<OverlappingPair> overlapping_pairs(const std::vector<double>& positions);

  // P = virial / (d V), V the volume available to the particles (Boundary::container_volume): the
  // virial pressure of O'Hern et al., with the wall contacts' term.
  double pressure(const SoftEvaluation& evaluation) const;
  // Per wall id, wall_forces / the wall's area (Boundary::wall_area); 0 for an id that is no wall.
  std::array<double, container_wall + 1> wall_pressures(const SoftEvaluation& evaluation) const;

  std::size_t list_builds() const { return builds_; }
  std::size_t listed_pairs() const { return pairs_.size(); }

 private:
  // 12 bytes, so that the list of 3D N = 1e4 (~1e5 pairs) stays in a core's cache with the positions
  // and forces; sigma_ij comes from the radii.
  struct ListedPair {
    std::uint32_t i, j;
    std::int8_t image[3];  // s_ij = x_j - x_i + image[a] box[a]
  };

  bool list_is_stale(const std::vector<double>& positions) const;
  template <int Dim, class WallVisitor>
  void for_each_wall_overlap(const std::vector<double>& positions, WallVisitor&& visit) const;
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
  std::vector<std::uint32_t> near_walls_;  // particles within r + skin of a wall at the last build
  double gravity_ = 0;
  std::size_t builds_ = 0;
};

}  // namespace hardpack::soft
