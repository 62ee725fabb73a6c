#pragma once
// Whether particles fit their box along its periodic axes (walls are the boundary's: a particle
// between them is checked by Boundary::penetrates). Along a periodic axis of length L a particle of diameter
// sigma is at distance L from its own image, so it overlaps itself when sigma > L. A packing whose
// largest diameter exceeds its shortest box length by more than round-off (relative
// box_fit_round_off) is no hard-particle packing: the packing readers refuse it (io/packing_json,
// interop/format_dispatch), so that the analyses' pair search, whose image search grows as
// (sigma / L)^d per pair, never meets one from a file.
#include <cstddef>
#include <optional>
#include <string>

#include "core/packing.hpp"

namespace hardpack {

inline constexpr double box_fit_round_off = 1e-9;

// The largest particle and the shortest periodic box length, when the one does not fit the other.
struct BoxMisfit {
  std::size_t particle = 0;
  double diameter = 0;
  int axis = 0;  // 0, 1, 2 for x, y, z
  double length = 0;
};

// Needs one box length per dimension and at least one particle.
std::optional<BoxMisfit> find_box_misfit(const Packing& packing);

// "particle 7 (diameter 2000) is wider than the box along z (length 5.6): it would overlap its own
// periodic image", with `where` (e.g. "line 12") after the particle's index when not empty.
std::string describe_box_misfit(const BoxMisfit& misfit, const std::string& where = "");

// The first particle (in index order) that crosses a wall of the packing's boundary by more than
// `tolerance` of its radius (relative gap below -tolerance, core/boundary.hpp), with the wall it
// crosses: the packing readers refuse it. box_fit_round_off for hard particles; a larger tolerance
// for packings relaxed with soft contacts (convert --overlap-tolerance, a packing file's
// wall_overlap_tolerance).
struct WallCrossing {
  std::size_t particle = 0;
  WallContact wall;
};
std::optional<WallCrossing> find_wall_crossing(const Packing& packing, double tolerance = box_fit_round_off);

// The deepest overlap of a particle with a wall, as a fraction of its radius (minus the most negative
// relative gap; 0 when no particle overlaps a wall): what a packing file's wall_overlap_tolerance
// must be for the packing to read back.
double deepest_wall_overlap(const Packing& packing);

// "particle 7 (radius 0.5) crosses the wall z_low (relative gap -0.2)", with `where` as above.
std::string describe_wall_crossing(const Packing& packing, const WallCrossing& crossing, const std::string& where = "");

// The largest diameter that a particle of diameter sigma_0 in a box at packing fraction phi_0 can
// reach when every diameter grows by the same factor s, as in LS and MC growth: the packing fraction
// phi_0 s^d of particles that overlap nobody, themselves included, stays below 1, so
// s < (1 / phi_0)^(1/d). A box whose shortest length is at least this keeps every particle off its
// own images for the whole run.
double largest_reachable_diameter(double initial_diameter, double initial_packing_fraction, int dimension);

}  // namespace hardpack
