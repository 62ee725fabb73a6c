#include "certify/rigid_motion_gauge.hpp"

#include <cmath>

#include "certify/collective_jamming.hpp"

namespace hardpack {
namespace {

std::array<double, 3> cross(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double norm(const std::array<double, 3>& a) { return std::hypot(a[0], a[1], a[2]); }

std::array<double, 3> scaled(const std::array<double, 3>& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }

// Offset of particle i from the container's centre line or point, over the axes it bounds.
std::array<double, 3> container_offset(const Packing& packing, std::uint32_t i) {
  std::array<double, 3> offset{0, 0, 0};
  for (int a = 0; a < packing.dimension; ++a)
    if (packing.boundary.container_bounds(a)) offset[a] = packing.position(i)[a] - packing.box[a] / 2;
  return offset;
}

// The member maximising score(i) (the first on ties); score >= 0.
template <class Score>
std::uint32_t best_member(const std::vector<std::uint8_t>& member, Score score) {
  std::uint32_t best = 0;
  double best_score = -1;
  for (std::uint32_t i = 0; i < member.size(); ++i)
    if (member[i] && score(i) > best_score) best = i, best_score = score(i);
  return best;
}

}  // namespace

RigidMotionGauge pin_particle(int dimension, std::uint32_t particle) {
  RigidMotionGauge gauge;
  gauge.pinned = particle;
  for (int a = 0; a < dimension; ++a) {
    std::array<double, 3> axis{0, 0, 0};
    axis[a] = 1;
    gauge.fixed.push_back({particle, axis});
  }
  return gauge;
}

RigidMotionGauge rigid_motion_gauge(const Packing& packing, const std::vector<std::uint8_t>& member,
                                    const std::vector<int>& coordination) {
  const int d = packing.dimension;
  const Boundary& boundary = packing.boundary;
  const std::uint32_t p = most_coordinated(member, coordination);
  if (boundary.fully_periodic(d)) return pin_particle(d, p);
  RigidMotionGauge gauge;
  gauge.pinned = p;
  for (int a = 0; a < d; ++a) {
    if (!boundary.periodic[a] || boundary.container_bounds(a)) continue;
    std::array<double, 3> axis{0, 0, 0};
    axis[a] = 1;
    gauge.fixed.push_back({p, axis});
  }
  if (!boundary.container) return gauge;
  const std::uint32_t q = best_member(member, [&](std::uint32_t i) { return norm(container_offset(packing, i)); });
  const std::array<double, 3> rho = container_offset(packing, q);
  const double length = norm(rho);
  if (!(length > 0)) return gauge;  // every member on the centre: no lever to hold a rotation by
  const std::array<double, 3> radial = scaled(rho, 1 / length);
  if (d == 2) {
    gauge.fixed.push_back({q, {-radial[1], radial[0], 0}});
  } else if (boundary.container->shape == Container::Shape::cylinder) {
    std::array<double, 3> axis{0, 0, 0};
    axis[boundary.container->axis] = 1;
    gauge.fixed.push_back({q, cross(axis, radial)});
  } else {
    // Two directions perpendicular to rho_q: the cross product with the axis least aligned with it, then with that.
    std::array<double, 3> least{0, 0, 0};
    int k = 0;
    for (int a = 1; a < 3; ++a)
      if (std::abs(radial[a]) < std::abs(radial[k])) k = a;
    least[k] = 1;
    std::array<double, 3> first = cross(radial, least);
    first = scaled(first, 1 / norm(first));
    gauge.fixed.push_back({q, first});
    gauge.fixed.push_back({q, cross(radial, first)});
    const std::uint32_t s =
        best_member(member, [&](std::uint32_t i) { return norm(cross(radial, container_offset(packing, i))); });
    const std::array<double, 3> lever = cross(radial, container_offset(packing, s));
    if (norm(lever) > 0) gauge.fixed.push_back({s, scaled(lever, 1 / norm(lever))});
  }
  return gauge;
}

}  // namespace hardpack
