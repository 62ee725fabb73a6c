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
// for every particle once the skin is thick enough; widen_skin_needed() says how thick, per axis.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/packing.hpp"
#include "voronoi/container_cut.hpp"

namespace hardpack::voronoi_detail {

// Per axis (the first `dimension` entries used): the sites are those inside [-skin_a, L_a + skin_a).
using Skin = std::array<double, 3>;

struct PeriodicSites {
  int dimension = 3;
  std::vector<double> box;
  std::array<bool, 3> periodic{true, true, true};
  Skin skin{};
  // Along each non-periodic axis, the particles' lowest and highest coordinate: every site's coordinate
  // there lies in this range or one of its mirror images.
  std::array<double, 3> low{}, high{};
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
PeriodicSites make_periodic_sites(const Packing& packing, const Skin& skin);

// Raises `needed`, per axis, to the skin from which a vertex of the diagram, at `centre` with power
// `power` (squared orthosphere radius |c - p|^2 - w, equal for all its sites), can no longer be cut off
// by a site left out. Such a site has weight <= max_weight, so it cannot conflict with the vertex once
// its squared distance to it is at least reach^2 = power + max_weight. A site left out along axis j lies
// beyond the widened box there, at least skin_j + depth_j from the centre along j (depth_j: the centre's
// distance to the nearer of the box's planes), and along every other axis k at least the centre's
// distance d_k to the coordinates sites can have there (0 along a periodic axis; along a non-periodic
// one the particles' range and its mirror images): the vertex is safe once
// skin_j >= sqrt(reach^2 - sum_{k != j} d_k^2) - depth_j. (Without walls every d_k is 0.)
void widen_skin_needed(const PeriodicSites& sites, const double* centre, double power, Skin& needed);

}  // namespace hardpack::voronoi_detail
