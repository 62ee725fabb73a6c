#pragma once
// What walls do to a packing's structure: the inner region away from them, and the packing fraction
// and coordination against height and against the distance from a container's axis or centre
// (core/boundary.hpp for the walls).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "analysis/contact_network.hpp"
#include "core/packing.hpp"

namespace hardpack {

// The particles whose centre is at least `margin` from every wall (Boundary::clearance >= margin):
// 1 per particle inside. Every particle of a periodic packing is inside.
std::vector<std::uint8_t> inner_region(const Packing& packing, double margin);

// The volume of the points at least `margin` from every wall: along each planar-walled axis
// L - 2 margin, along a periodic one L; a cylinder's cross-section pi (R - margin)^2, a sphere's
// 4/3 pi (R - margin)^3 (a disk's pi (R - margin)^2); 0 when the margin leaves nothing.
double inner_region_volume(const Packing& packing, double margin);

struct InnerRegion {
  double margin = 0;
  std::vector<std::uint8_t> inside;
  std::size_t particles = 0;
  double volume = 0;
  // The volume of the particles whose centres lie inside over the region's volume: an unbiased
  // estimate of a homogeneous packing's phi (each particle counted whole, where its centre is).
  double packing_fraction = 0;
  double mean_coordination = 0;  // pair contacts per inside particle (NaN when none)
};
InnerRegion measure_inner_region(const Packing& packing, const ContactNetwork& network, double margin);

// Bins of a profile: [lower[k], upper[k]).
struct Profile {
  std::vector<double> lower, upper;
  std::vector<double> packing_fraction;  // see height_profile and radial_profile
  std::vector<std::size_t> particles;    // centres in the bin
  std::vector<double> mean_coordination; // pair contacts per particle centred in the bin (NaN when none)
  std::vector<double> wall_contacts;     // wall contacts per particle centred in the bin (NaN when none)
};

// The volume of a ball (disk) of radius r centred at c between the planes (lines) at a and b along
// one axis, exact: pi [r^2 t - t^3 / 3] (3D) or [t sqrt(r^2 - t^2) + r^2 asin(t / r)] (2D) over
// t = x - c within [a, b] and [c - r, c + r].
double ball_slab_volume(int dimension, double r, double c, double a, double b);

// Along `axis`, bins of width `bin_width` from 0 to L (the last one narrower if L is not a multiple):
// in each, the exact volume of every particle between the bin's planes (ball_slab_volume, through
// the periodic images along a periodic axis) over the volume the boundary leaves between them (the
// box's cross-section, a cylinder's pi R^2 along its axis, a sphere's slab). Throws
// std::invalid_argument for an axis across a cylinder (its slabs are not what this divides by).
Profile height_profile(const Packing& packing, const ContactNetwork& network, int axis, double bin_width);

// Against the distance rho from a container's axis (cylinder) or centre (sphere), bins of width
// `bin_width` from 0 to R: the volume of the particles centred in each bin (each counted whole) over
// the bin's shell volume, pi (rho_2^2 - rho_1^2) L_axis (cylinder), 4/3 pi (rho_2^3 - rho_1^3)
// (sphere), pi (rho_2^2 - rho_1^2) (disk). Throws std::invalid_argument without a container.
Profile radial_profile(const Packing& packing, const ContactNetwork& network, double bin_width);

}  // namespace hardpack
