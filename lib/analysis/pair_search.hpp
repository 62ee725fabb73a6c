#pragma once
// The pair search of the analyses, the certificate and the jamming finish: every pair of a packing,
// and every periodic image of a pair (along its periodic axes only: a walled axis has no images,
// so no pair meets through a wall; packing.boundary), closer than a distance, with a relative gap below a
// bound, or with a surface gap below a bound that may grow with the pair's contact distance.
//
// Cell lists by size class, so that wide size distributions stay linear in N: a particle's reach is
// the largest separation at which it can be in range of a particle no larger than itself, and the
// particles are classed by the binary exponent of their reach (class k: reaches within a factor 2,
// below those of class k - 1). Each class has its own grid. An axis at least twice as long as the
// class's largest reach is wide: there a pair in range has one image in range, the minimum one, and
// the grid has cells at least as wide as that reach (at most about 2 cells per member). An axis
// shorter than twice that reach is thin (a slab, a tube; only a periodic axis can be thin): the grid has one cell along it and pairs
// meet through every image within reach along it, a particle with its own images included. A pair
// meets in the grid of its larger member's class, in the same or an adjacent cell: a particle looks
// for its partners in the grids of its own and every coarser class, 3^d cells each. Only a class thin
// along every axis has no grid: it pairs its members with every particle of its own and every finer
// class through all images within reach instead.
#include <cstdint>
#include <functional>

#include "core/packing.hpp"

namespace hardpack {

// Throws std::invalid_argument, naming the caller, unless the packing is 2D or 3D with one box length
// per dimension, dimension coordinates per particle, and 32-bit particle indices.
void check_packing_arrays(const Packing& packing, const char* caller);

// check_packing_arrays, and periodic along every axis without a container: for the callers whose
// rule assumes a periodic box (radial distributions, soft spheres), which refuse walls saying so
// rather than answer as if the box were periodic.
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

// A bound on a pair's surface gap |s| - (r_i + r_j) that grows with its contact distance: below
// absolute + relative (r_i + r_j).
struct SurfaceGapBound {
  double absolute = 0;  // a length, finite and >= 0
  double relative = 0;  // finite, > -1
};

// Every pair image whose surface gap is below the bound.
void for_each_pair_below_surface_gap(const Packing& packing, const SurfaceGapBound& bound, const PairVisitor& visit);

}  // namespace hardpack
