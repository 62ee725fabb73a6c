#pragma once
// The free-volume-like parameter of a pair distance (Liu, Li, Baule & Makse, Soft Matter 11, 6492
// (2015), Sec. 3, after eqn (10) and Fig. 4(e-h)):
//   omega^r = (r / 2 r_p)^3 - 1,
// r the distance between two particles' centres and 2 r_p their contact distance. The paper's spheres
// are equal; for unequal ones 2 r_p is read as r_i + r_j, the contact distance of the pair, and in 2D
// the exponent is d = 2, as in omega^s = (l / r)^d - 1. The paper plots the ICDF P_>(omega^r) beside
// P_>(omega^s) as the pair-correlation (g_2) counterpart of the orientational free volume.
//
// Pairs: the paper does not say which; a distribution over all pairs would not be normalisable, so
// hardpack takes the radical Voronoi neighbours (every listed face of every cell, VoronoiResult::faces:
// each pair once from either side, which leaves the distribution unchanged). These are the pairs whose
// separation bounds the cell along their bond: for equal spheres the face lies at r/2, so omega^r of a
// neighbour is omega^s in its direction whenever the bond's midpoint is on the cell's boundary.
#include <cstdint>
#include <span>
#include <vector>

#include "core/packing.hpp"
#include "voronoi/radical_voronoi.hpp"

namespace hardpack {

struct PairFreeVolumeResult {
  std::vector<double> samples;   // omega^r per face, in the order of VoronoiResult::faces
  std::vector<double> omega;     // abscissae of the P_> curve, evenly spaced from the smallest to the largest sample
  std::vector<double> survival;  // P_>(omega^r): fraction of the samples above omega
  double mean = 0;               // mean of the samples; NaN without faces
};

// `voronoi` must be this packing's tessellation. Throws std::invalid_argument for survival_points < 2.
// `cells`: 1 per particle whose faces are sampled (e.g. analysis/wall_profiles.hpp's inner region); empty: all.
PairFreeVolumeResult pair_free_volume(const Packing& packing, const VoronoiResult& voronoi, int survival_points = 201,
                                      std::span<const std::uint8_t> cells = {});

}  // namespace hardpack
