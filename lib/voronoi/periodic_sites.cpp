#include "voronoi/periodic_sites.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/geometry.hpp"

namespace hardpack::voronoi_detail {

namespace {

// One coordinate of an image along one axis: the wall it lies beyond (-1 for the particle's own
// coordinate and its periodic translates) and whether it is the particle's own coordinate.
struct AxisImage {
  double coordinate;
  int wall;
  bool own;
};

// Every periodic translate of coordinate x inside [-skin, L + skin).
std::vector<AxisImage> periodic_images(double x, double length, double skin) {
  std::vector<AxisImage> images;
  const int reach = static_cast<int>(std::ceil(skin / length)) + 1;
  for (int n = -reach; n <= reach; ++n) {
    const double image = x + n * length;
    if (image >= -skin && image < length + skin) images.push_back({image, -1, n == 0});
  }
  return images;
}

// Every image of x (0 < x < L) under the reflections in the planes 0 and L of axis a, 2kL + x and
// 2kL - x, inside [-skin, L + skin).
std::vector<AxisImage> mirror_images(double x, double length, double skin, int axis) {
  std::vector<AxisImage> images;
  const int reach = static_cast<int>(std::ceil(skin / length)) + 1;
  for (int k = -reach; k <= reach; ++k)
    for (const double image : {2 * k * length + x, 2 * k * length - x}) {
      if (!(image >= -skin && image < length + skin)) continue;
      const bool own = k == 0 && image == x;
      images.push_back({image, own ? -1 : 2 * axis + (image > 0 ? 1 : 0), own});
    }
  return images;
}

// The distance from coordinate x to the coordinates sites can have along non-periodic axis k: the
// particles' range [lo, hi] and its nearest mirror images [-hi, -lo] and [2L - hi, 2L - lo] (for x in
// [0, L] the others are farther); x outside [0, L] (round-off on a cell vertex) is clamped and the
// clamp subtracted, which keeps the bound conservative.
double distance_to_site_coordinates(const PeriodicSites& sites, int k, double x) {
  const double length = sites.box[k], lo = sites.low[k], hi = sites.high[k];
  const double clamped = std::clamp(x, 0.0, length);
  const auto gap = [&](double a, double b) { return std::max({0.0, a - clamped, clamped - b}); };
  const double nearest = std::min({gap(lo, hi), gap(-hi, -lo), gap(2 * length - hi, 2 * length - lo)});
  return std::max(0.0, nearest - std::abs(x - clamped));
}

}  // namespace

void widen_skin_needed(const PeriodicSites& sites, const double* centre, double power, Skin& needed) {
  // Round-off allowance on the certificate, relative to the distances involved.
  constexpr double margin = 1e-9;
  const int d = sites.dimension;
  std::array<double, 3> squared_gap{};  // d_k^2
  double total_squared_gap = 0;
  for (int k = 0; k < d; ++k) {
    if (sites.periodic[k]) continue;
    const double gap = distance_to_site_coordinates(sites, k, centre[k]);
    squared_gap[k] = gap * gap;
    total_squared_gap += squared_gap[k];
  }
  for (int j = 0; j < d; ++j) {
    const double depth = std::min(centre[j], sites.box[j] - centre[j]);
    const double others = total_squared_gap - squared_gap[j];
    const double reach = std::sqrt(std::max(0.0, power + sites.max_weight - others));
    needed[j] = std::max(needed[j], reach * (1 + margin) + margin * sites.largest_box - depth);
  }
}

PeriodicSites make_periodic_sites(const Packing& packing, const Skin& skin) {
  const int d = packing.dimension;
  const Boundary& boundary = packing.boundary;
  PeriodicSites sites;
  sites.dimension = d;
  sites.box = packing.box;
  sites.periodic = boundary.periodic;
  sites.skin = skin;
  sites.particles = packing.size();

  const auto add_site = [&](std::uint32_t i, const std::array<double, 3>& x, int wall) {
    sites.coordinates.insert(sites.coordinates.end(), x.begin(), x.begin() + d);
    sites.weights.push_back(packing.radii[i] * packing.radii[i]);
    sites.particle.push_back(i);
    sites.wall.push_back(static_cast<std::int8_t>(wall));
  };

  std::vector<std::array<double, 3>> wrapped(packing.size());
  for (std::uint32_t i = 0; i < packing.size(); ++i) {
    for (int k = 0; k < d; ++k) wrapped[i][k] = packing.position(i)[k];
    boundary.wrap(packing.box, wrapped[i].data());
    add_site(i, wrapped[i], -1);
  }
  // Images: the Cartesian product of the per-axis images, the particle itself excluded.
  const AxisImage unused{0, -1, true};
  for (std::uint32_t i = 0; i < packing.size(); ++i) {
    std::array<std::vector<AxisImage>, 3> images{std::vector{unused}, std::vector{unused}, std::vector{unused}};
    for (int k = 0; k < d; ++k)
      images[k] = boundary.periodic[k] ? periodic_images(wrapped[i][k], packing.box[k], skin[k])
                                       : mirror_images(wrapped[i][k], packing.box[k], skin[k], k);
    for (const AxisImage& x : images[0])
      for (const AxisImage& y : images[1])
        for (const AxisImage& z : images[2]) {
          if (x.own && y.own && z.own) continue;
          const std::array<AxisImage, 3> axis_image{x, y, z};
          std::array<double, 3> image{};
          int wall = -1;
          for (int k = 0; k < d; ++k) {
            image[k] = axis_image[k].coordinate;
            if (wall < 0) wall = axis_image[k].wall;
          }
          add_site(i, image, wall);
        }
  }
  for (int k = 0; k < d; ++k) {
    if (boundary.periodic[k] || packing.size() == 0) continue;
    const auto [lowest, highest] = std::minmax_element(wrapped.begin(), wrapped.end(),
                                                       [k](const auto& a, const auto& b) { return a[k] < b[k]; });
    sites.low[k] = (*lowest)[k];
    sites.high[k] = (*highest)[k];
  }
  if (boundary.container) {
    sites.cuts.reserve(packing.size());
    for (std::uint32_t i = 0; i < packing.size(); ++i) sites.cuts.push_back(container_cut(packing, i));
  }
  sites.largest_box = *std::max_element(packing.box.begin(), packing.box.end());
  sites.max_weight = sites.weights.empty() ? 0.0 : *std::max_element(sites.weights.begin(), sites.weights.end());
  return sites;
}

}  // namespace hardpack::voronoi_detail
