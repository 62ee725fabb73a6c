#pragma once
// Bond-orientational order: Steinhardt q_l and normalised w_l (3D), and the hexatic psi_n (2D).
// Each takes a weighted neighbour list, so that the same code serves contacts, k nearest neighbours
// and Voronoi neighbours weighted by facet area (Mickel et al. 2013).
#include <cstdint>
#include <vector>

#include "analysis/contact_network.hpp"
#include "analysis/weighted_neighbour_list.hpp"
#include "core/packing.hpp"

namespace hardpack {

// Each contact as a bond in both directions. A contact of a particle with its own image (possible
// only in a box narrower than about two diameters) has no minimum-image direction and is left out.
WeightedNeighbourList contact_neighbours(const ContactNetwork& network);

// The k nearest neighbours of every particle (minimum image along periodic axes; ties by index).
// Throws std::invalid_argument when the box is too small to hold k neighbours within half its
// shortest periodic length.
WeightedNeighbourList nearest_neighbours(const Packing& packing, int k = 12);

// Wigner 3j symbol (j1 j2 j3; m1 m2 m3) for integer arguments, from the Racah formula in long double
// (accurate to round-off for j up to a few tens). Zero when the selection rules fail.
double wigner_3j(int j1, int j2, int j3, int m1, int m2, int m3);

// Windows about the perfect lattices' local order that classify a particle as fcc-like or hcp-like.
struct CrystalWindows {
  // q6 windows (Hanifpour et al. 2015: q6 = 0.57 +- 0.01 and 0.48 +- 0.01 over the 12 nearest neighbours).
  double fcc_q6 = 0.57, hcp_q6 = 0.48, q6_tolerance = 0.01;
  // The joint criterion adds a q4 window about the perfect lattices' q4 (12 nearest neighbours) and
  // the sign of their w4 (fcc -0.159317, hcp +0.134097): amorphous particles often have q6 near 0.48
  // (5.4 % of a jammed LS packing over 12 neighbours), but rarely q4 and w4 like hcp as well (1.1 %).
  double fcc_q4 = 0.190941, hcp_q4 = 0.097222, q4_tolerance = 0.02;
};

struct BondOrderOptions {
  std::vector<int> degrees{4, 6};  // the l values, each in [0, 12]
  CrystalWindows windows;
  // The particles described (1 per particle; empty: all), e.g. the inner region of a walled packing
  // (analysis/wall_profiles.hpp): the others get NaN, their bonds leave the global values, and the
  // fractions are of the region's particles. Their neighbours may lie outside it.
  std::vector<std::uint8_t> region;
};

// With q_lm(i) = sum_j w_ij Y_lm(n_ij) / sum_j w_ij:
//   q_l(i) = sqrt(4 pi / (2l + 1) sum_m |q_lm(i)|^2),
//   w_l(i) = sum_{m1+m2+m3=0} (l l l; m1 m2 m3) q_lm1 q_lm2 q_lm3 / (sum_m |q_lm|^2)^(3/2),
// w_l being NaN where q_l < 1e-10 (it is then the direction of a round-off vector).
// The global values use Q_lm = sum_ij w_ij Y_lm(n_ij) / sum_ij w_ij over every bond (Steinhardt et
// al. 1983), not the mean of the local values.
struct BondOrder {
  std::vector<int> degrees;
  std::vector<std::vector<double>> q, w;  // [degree][particle]; NaN for a particle without neighbours
  std::vector<double> global_q, global_w;  // [degree]
  // Fractions of all particles whose local q6 lies within the windows' q6_tolerance of fcc_q6 / hcp_q6, and the
  // value of w6 where the cumulative distribution of the defined local w6 first reaches 1/2. NaN when
  // 6 is not among the degrees.
  double fcc_fraction, hcp_fraction, w6_half_point;
  // The joint criterion: q6 within q6_tolerance of fcc_q6 / hcp_q6, q4 within q4_tolerance of
  // fcc_q4 / hcp_q4, and w4 < 0 (fcc) / w4 > 0 (hcp). NaN when 4 or 6 is not among the degrees.
  double fcc_fraction_joint, hcp_fraction_joint;

  // The local values of degree l; throws std::invalid_argument when l was not computed.
  const std::vector<double>& local_q(int l) const;
  const std::vector<double>& local_w(int l) const;
};

BondOrder compute_bond_order(const Packing& packing, const WeightedNeighbourList& neighbours,
                             const BondOrderOptions& options = {});

struct HexaticOptions {
  int symmetry = 6;  // n of psi_n
  std::vector<std::uint8_t> region;  // as BondOrderOptions::region
};

// psi_n(i) = sum_j w_ij exp(i n theta_ij) / sum_j w_ij for disks; local = |psi_n(i)| (NaN without
// neighbours), global = |mean over particles with neighbours of psi_n(i)|.
struct HexaticOrder {
  std::vector<double> local;
  double global;
};

HexaticOrder compute_hexatic_order(const Packing& packing, const WeightedNeighbourList& neighbours,
                                   const HexaticOptions& options = {});

}  // namespace hardpack
