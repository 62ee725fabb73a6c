#pragma once
// The weighted sites of a power diagram whose cells are a bounded packing's radical cells: every
// particle plus its images inside the box widened by a skin on every side. Along a periodic axis the
// images are the periodic translates. Along a non-periodic axis they are the mirror images across its
// planes x_a = 0 and x_a = L_a, repeated (the group the two reflections generate: 2kL + x and 2kL - x):
// a particle and its mirror image have equal weights, so their radical plane is the wall, and inside
// the slab 0 < x_a < L_a every particle is nearer (in power) than any image of itself across it, so the
// cells of the particles are their power cells cut by the box's planes. Every non-periodic axis is
// mirrored, the axes a container bounds included: the box's planes there bound cells only outside the
// container (see container_cut.hpp). The non-periodic power diagram of these sites has the right cell
// for every particle once the skin is thick enough; skin_needed() says how thick.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/packing.hpp"
#include "voronoi/container_cut.hpp"

namespace hardpack::voronoi_detail {

struct PeriodicSites {
  int dimension = 3;
  std::vector<double> box;
  double skin = 0;                      // the sites are those inside [-skin, L + skin) on every axis
  std::size_t particles = 0;            // sites [0, particles) are the particles themselves, in order
  std::vector<double> coordinates;      // size() * dimension, site-major
  std::vector<double> weights;          // r^2 of the site's particle
  std::vector<std::uint32_t> particle;  // the particle each site is an image of
  // Per site: -1 for a particle or a periodic image of one; for a mirror image, the wall
  // (core/boundary.hpp's id) of the box plane it lies beyond (the first such axis). A face against a
  // mirror image lies on that plane.
  std::vector<std::int8_t> wall;
  // Per particle when the packing has a container, else empty: the plane that cuts its cell.
  std::vector<ContainerCut> cuts;
  double max_weight = 0;
  double largest_box = 0;

  std::size_t size() const { return particle.size(); }
  const double* position(std::size_t site) const { return coordinates.data() + site * dimension; }
};

// Positions are wrapped along the periodic axes; along the others they must lie strictly inside the
// box (the caller checks).
PeriodicSites make_periodic_sites(const Packing& packing, double skin);

// The skin from which a vertex of the diagram, at `centre` with power `power` (squared orthosphere
// radius |c - p|^2 - w, equal for all its sites), can no longer be cut off by a site left out: every
// site left out lies outside the widened box and has weight <= max_weight, so it cannot conflict with
// the vertex once its distance to the vertex is at least sqrt(power + max_weight).
inline double skin_needed(const PeriodicSites& sites, const double* centre, double power) {
  // Round-off allowance on the certificate, relative to the distances involved.
  constexpr double margin = 1e-9;
  double depth = centre[0];  // distance from the centre to the outside of the box
  for (int k = 0; k < sites.dimension; ++k) depth = std::min({depth, centre[k], sites.box[k] - centre[k]});
  const double reach = std::sqrt(std::max(0.0, power + sites.max_weight));
  return reach * (1 + margin) + margin * sites.largest_box - depth;
}

}  // namespace hardpack::voronoi_detail
