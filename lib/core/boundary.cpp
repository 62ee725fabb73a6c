#include "core/boundary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "core/geometry.hpp"
#include "core/number_format.hpp"

namespace hardpack {
namespace {

// The container's distance from its centre line or point to x (over the axes it bounds), with the
// offset x - centre along those axes (zero elsewhere).
double distance_from_centre(const Boundary& boundary, std::span<const double> box, const double* x,
                            std::array<double, 3>& offset) {
  double squared = 0;
  for (std::size_t a = 0; a < box.size(); ++a) {
    offset[a] = boundary.container_bounds(static_cast<int>(a)) ? x[a] - box[a] / 2 : 0.0;
    squared += offset[a] * offset[a];
  }
  return std::sqrt(squared);
}

std::string axis_name(int axis) { return std::string(1, static_cast<char>('x' + axis)); }

}  // namespace

std::string wall_name(int wall) {
  if (wall == container_wall) return "container";
  return axis_name(wall / 2) + (wall % 2 == 0 ? "_low" : "_high");
}

bool Boundary::fully_periodic(int dimension) const {
  if (container) return false;
  for (int a = 0; a < dimension; ++a)
    if (!periodic[a]) return false;
  return true;
}

bool Boundary::container_bounds(int axis) const {
  if (!container) return false;
  return container->shape == Container::Shape::sphere || axis != container->axis;
}

bool Boundary::has_planar_walls(int axis) const { return !periodic[axis] && !container_bounds(axis); }

double Boundary::clearance(std::span<const double> box, const double* x) const {
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < box.size(); ++a)
    if (has_planar_walls(static_cast<int>(a))) nearest = std::min({nearest, x[a], box[a] - x[a]});
  if (container) {
    std::array<double, 3> offset{};
    nearest = std::min(nearest, container->radius - distance_from_centre(*this, box, x, offset));
  }
  return nearest;
}

bool Boundary::penetrates(std::span<const double> box, const double* x, double r, double tolerance) const {
  return clearance(box, x) < r * (1 - tolerance);
}

WallContacts Boundary::wall_contacts(std::span<const double> box, const double* x, double r, double max_gap) const {
  WallContacts contacts;
  for (std::size_t a = 0; a < box.size(); ++a) {
    if (!has_planar_walls(static_cast<int>(a))) continue;
    const double gaps[2] = {x[a] / r - 1, (box[a] - x[a]) / r - 1};
    for (int side = 0; side < 2; ++side) {
      if (!(gaps[side] < max_gap)) continue;
      WallContact& contact = contacts.emplace_back();
      contact.wall = static_cast<int>(2 * a) + side;
      contact.normal[a] = side == 0 ? 1.0 : -1.0;
      contact.relative_gap = gaps[side];
    }
  }
  if (const auto nearest = nearest_container_point(box, x)) {
    const double gap = nearest->distance / r - 1;
    if (gap < max_gap) {
      WallContact& contact = contacts.emplace_back();
      contact.wall = container_wall;
      contact.normal = nearest->inward_normal;
      contact.relative_gap = gap;
    }
  }
  return contacts;
}

std::optional<ContainerSurfacePoint> Boundary::nearest_container_point(std::span<const double> box,
                                                                       const double* x) const {
  if (!container) return std::nullopt;
  std::array<double, 3> offset{};
  const double from_centre = distance_from_centre(*this, box, x, offset);
  if (!(from_centre > 0)) return std::nullopt;
  ContainerSurfacePoint point;
  for (std::size_t a = 0; a < box.size(); ++a) point.inward_normal[a] = -offset[a] / from_centre;
  point.distance = container->radius - from_centre;
  return point;
}

double Boundary::wall_area(std::span<const double> box, int wall) const {
  if (wall == container_wall) {
    const double r = container->radius;
    if (container->shape == Container::Shape::cylinder) return 2 * std::numbers::pi * r * box[container->axis];
    return box.size() == 2 ? 2 * std::numbers::pi * r : 4 * std::numbers::pi * r * r;
  }
  return container_volume(box) / box[static_cast<std::size_t>(wall / 2)];  // the cross-section the particles reach
}

double Boundary::container_volume(std::span<const double> box) const {
  if (!container) {
    double volume = 1;
    for (double length : box) volume *= length;
    return volume;
  }
  const double r = container->radius;
  if (container->shape == Container::Shape::cylinder) return std::numbers::pi * r * r * box[container->axis];
  return ball_volume(static_cast<int>(box.size()), r);
}

int Boundary::free_rigid_motions(int dimension) const {
  int free = 0;
  for (int a = 0; a < dimension; ++a) free += periodic[a] && !container_bounds(a);
  if (container) free += container->shape == Container::Shape::cylinder || dimension == 2 ? 1 : 3;
  return free;
}

void check_boundary(const Boundary& boundary, std::span<const double> box) {
  const int d = static_cast<int>(box.size());
  if (d != 2 && d != 3) throw std::invalid_argument("the box needs 2 or 3 lengths");
  for (int a = 0; a < d; ++a)
    if (!(box[a] > 0) || !std::isfinite(box[a]))
      throw std::invalid_argument("the box length along " + axis_name(a) + " must be positive and finite");
  if (!boundary.container) return;
  const Container& container = *boundary.container;
  const bool cylinder = container.shape == Container::Shape::cylinder;
  if (cylinder && d != 3) throw std::invalid_argument("a cylinder needs a 3D box (a 2D container is a sphere: a disk)");
  if (cylinder && (container.axis < 0 || container.axis >= d))
    throw std::invalid_argument("the cylinder's axis must be 0, 1 or 2 (x, y, z)");
  if (!(container.radius > 0) || !std::isfinite(container.radius))
    throw std::invalid_argument("the container's radius must be positive and finite");
  for (int a = 0; a < d; ++a) {
    if (!boundary.container_bounds(a)) continue;
    if (boundary.periodic[a])
      throw std::invalid_argument("the container bounds the box along " + axis_name(a) + ", which must then be walled");
    if (2 * container.radius > box[a])
      throw std::invalid_argument("the container (diameter " + format_number("%.10g", 2 * container.radius) +
                                  ") is larger than the box along " + axis_name(a) + " (length " +
                                  format_number("%.10g", box[a]) + ")");
  }
}

}  // namespace hardpack
