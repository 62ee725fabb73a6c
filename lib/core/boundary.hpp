#pragma once
// What bounds a packing: per axis, periodic or hard planar walls, and optionally a container inside
// the box. One definition of each geometric rule (clearance, penetration, wall contacts, the
// container's volume, the minimum image), called by the scene, the readers, the analyses and the
// converters.
//
// The box is [0, L_a) along each axis a, its lengths held by the caller (Packing::box): every
// function takes them as `box`, one length per dimension (2 or 3). Along a periodic axis positions
// wrap and separations take their minimum image. A non-periodic (walled) axis has hard planar walls
// at x_a = 0 and x_a = L_a, and separations along it are never folded.
//
// A container is centred on the box centre (L_a / 2 along the axes it bounds):
// - cylinder (3D only): the points within `radius` of the line through the box centre along `axis`.
//   It bounds the two other axes. Along its own axis the box's periodicity applies: periodic (an
//   infinite tube) or walled (a closed can, floor at 0, lid at L_axis).
// - sphere (a disk in 2D): the points within `radius` of the box centre. It bounds every axis.
// The axes a container bounds must be non-periodic and it must fit the box (2 radius <= L_a along
// each of them); then the box's own planes along those axes lie outside the container and are not
// walls. The walls are therefore: the two planes of each walled axis the container does not bound,
// and the container's surface.
#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include <boost/container/static_vector.hpp>

#include "core/geometry.hpp"

namespace hardpack {

struct Container {
  enum class Shape { cylinder, sphere };
  Shape shape = Shape::sphere;
  int axis = 2;       // cylinder: 0, 1, 2 for x, y, z; unused for a sphere
  double radius = 0;  // > 0
  bool operator==(const Container&) const = default;
};

// Wall ids: 2a is the plane x_a = 0, 2a + 1 the plane x_a = L_a, container_wall the container.
inline constexpr int container_wall = 6;
// "x_low", "x_high", ..., "z_high", "container".
std::string wall_name(int wall);

// A wall that a particle touches: the inward unit normal (from the wall into the packing: the
// direction of the wall's push on the particle) at the point of the wall nearest the particle's
// centre, and the relative gap h = clearance / r - 1 (the wall counterpart of a pair's
// |s| / (r_i + r_j) - 1, so the same contact tolerance applies).
struct WallContact {
  int wall = 0;
  std::array<double, 3> normal{};  // dimension components used
  double relative_gap = 0;
};
// At most one per walled axis side plus the container: a particle can touch both planes of a thin axis.
using WallContacts = boost::container::static_vector<WallContact, 7>;

// The point of the container's surface nearest a point x inside: the inward unit normal there (from x's
// offset to the centre line or point, over the axes the container bounds) and the distance from x to
// it, radius - (distance from the centre line or point).
struct ContainerSurfacePoint {
  std::array<double, 3> inward_normal{};  // dimension components used
  double distance = 0;
};

struct Boundary {
  std::array<bool, 3> periodic{true, true, true};  // per axis; the first `dimension` entries are used
  std::optional<Container> container;

  // Periodic along every axis and no container: every packing made before walls existed.
  bool fully_periodic(int dimension) const;
  // Whether the container bounds axis a (a cylinder its two transverse axes, a sphere every axis).
  bool container_bounds(int axis) const;
  // Whether the planes x_a = 0 and x_a = L_a are walls: a non-periodic axis the container does not bound.
  bool has_planar_walls(int axis) const;

  // Distance from point x to the nearest wall, positive inside, negative outside (beyond a plane
  // or out of the container); +infinity when there is no wall. Plane walls of axis a: min(x_a,
  // L_a - x_a); cylinder: radius - (distance from its axis); sphere: radius - |x - centre|.
  double clearance(std::span<const double> box, const double* x) const;
  // Whether a particle of radius r at x overlaps a wall by more than `tolerance` relative to r:
  // clearance < r (1 - tolerance). tolerance = 0 is the exact test.
  bool penetrates(std::span<const double> box, const double* x, double r, double tolerance) const;
  // The walls whose relative gap to a particle of radius r at x, clearance_wall / r - 1, is below
  // max_gap (each wall separately, in increasing wall id). A particle on the cylinder's or sphere's
  // centre has no defined normal and touches the container only if r >= radius (refused by
  // check_boundary for any particle that fits): it is then given none.
  WallContacts wall_contacts(std::span<const double> box, const double* x, double r, double max_gap) const;
  // The container's surface point nearest x (the container wall of wall_contacts); none without a
  // container or for x on its centre line or point, where the normal is not defined.
  std::optional<ContainerSurfacePoint> nearest_container_point(std::span<const double> box, const double* x) const;

  // The volume available to the particles: the box volume, or the container's (pi R^2 L_axis for a
  // cylinder, 4/3 pi R^3 for a sphere, pi R^2 for a disk). The packing fraction's denominator.
  double container_volume(std::span<const double> box) const;
  // The area of wall `wall` (a wall id): a plane of axis a, the cross-section of the particles' volume,
  // container_volume / L_a (the product of the other box lengths, or pi R^2 for the end of a
  // cylinder along a); the container, 2 pi R L_axis for a cylinder, 4 pi R^2 for a sphere, 2 pi R for
  // a disk. Force per area on a wall is its pressure.
  double wall_area(std::span<const double> box, int wall) const;
  // Separation s (dimension values, in place) folded to its minimum image along the periodic axes
  // only; along a walled axis it is left as it is. Inline: the pair searches call it per pair.
  void minimum_image(std::span<const double> box, double* separation) const {
    for (std::size_t a = 0; a < box.size(); ++a)
      if (periodic[a]) separation[a] = hardpack::minimum_image(separation[a], box[a]);
  }
  // Position x (in place) wrapped into [0, L_a) along the periodic axes only.
  void wrap(std::span<const double> box, double* x) const {
    for (std::size_t a = 0; a < box.size(); ++a)
      if (periodic[a]) x[a] = wrap_into_box(x[a], box[a]);
  }
  // The rigid-body motions the boundary leaves free (zero modes of any frictionless packing in it):
  // a translation along each periodic axis the container does not bound, and the rotations the
  // container is symmetric under (a cylinder: 1, about its axis; a sphere: 1 in 2D, 3 in 3D). d in a
  // periodic box.
  int free_rigid_motions(int dimension) const;

  bool operator==(const Boundary&) const = default;
};

// Throws std::invalid_argument, saying what is wrong, unless the box has 2 or 3 positive finite
// lengths and the container (if any) is a cylinder in 3D with axis 0, 1 or 2, or a sphere, with a
// positive finite radius, non-periodic along every axis it bounds and fitting the box there
// (2 radius <= L_a).
void check_boundary(const Boundary& boundary, std::span<const double> box);

}  // namespace hardpack
