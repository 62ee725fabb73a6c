#pragma once
// The pair search of the analyses: every pair of a periodic packing, and every periodic image of a
// pair, closer than a distance or with a relative gap below a bound. A cell list along the axes at
// least twice the range, every image within reach along the thinner ones (slabs, tubes); boxes
// thinner than that along every axis fall back to all pairs through all images within reach.
#include <cstdint>
#include <functional>

#include "core/packing.hpp"

namespace hardpack {

// Throws std::invalid_argument, naming the caller, unless the packing is 2D or 3D with one box length
// per dimension, dimension coordinates per particle, and 32-bit particle indices.
void check_periodic_packing(const Packing& packing, const char* caller);

// Relative gap h = |s| / (r_i + r_j) - 1 of particles i and j at separation s (dimension values).
double relative_gap(const Packing& packing, std::uint32_t i, std::uint32_t j, const double* separation);

// Called once per pair image with i <= j and separation s = x_j - x_i through that image (dimension
// values). When a range is at most half the shortest box length, only minimum images fall within it
// and i < j. A particle within range of its own image (only in a box narrower than the range) is
// visited as i == j, once for each pair of opposite image shifts. Pairs come in no particular order.
using PairVisitor = std::function<void(std::uint32_t i, std::uint32_t j, const double* separation)>;

// Every pair image with |s| < cutoff; cutoff must be positive and finite.
void for_each_pair_within(const Packing& packing, double cutoff, const PairVisitor& visit);

// Every pair image with relative_gap < max_gap; max_gap must be finite and > -1.
void for_each_pair_below_gap(const Packing& packing, double max_gap, const PairVisitor& visit);

}  // namespace hardpack
