#include "scene/initial_conditions.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <ios>
#include <limits>
#include <numbers>
#include <numeric>
#include <sstream>

#include <boost/random/uniform_real_distribution.hpp>

#include "core/box_fit.hpp"
#include "core/geometry.hpp"
#include "core/random.hpp"

namespace hardpack {

std::vector<double> box_aspect(const Scene& scene) {
  return scene.aspect.empty() ? std::vector<double>(scene.dimension, 1.0) : scene.aspect;
}

std::vector<double> make_relative_radii(const Scene& scene) {
  const SizeDistribution& distribution = scene.distribution;
  const std::size_t count = scene.count;
  std::vector<double> radii(count, 1.0);
  switch (distribution.kind) {
    case SizeDistribution::Kind::monodisperse:
      break;
    case SizeDistribution::Kind::bidisperse: {
      // std::round takes halves away from zero: 50/50 with odd N gives (N + 1) / 2 small ones.
      const auto small = static_cast<std::size_t>(std::round(distribution.fraction_small * static_cast<double>(count)));
      std::fill(radii.begin() + static_cast<std::ptrdiff_t>(small), radii.end(), distribution.ratio);
      break;
    }
    case SizeDistribution::Kind::uniform:
      // Boost's interval is half-open, [1, 1) would never return: width 1 keeps the radii equal.
      if (distribution.width > 1) {
        RandomEngine engine = make_engine(scene.seed, RandomStream::radii);
        boost::random::uniform_real_distribution<double> draw(1.0, distribution.width);
        std::ranges::generate(radii, [&] { return draw(engine); });
      }
      break;
    case SizeDistribution::Kind::list:
      radii = distribution.radii;
      break;
  }
  // Summed in a fixed order, so that the radii are the same on every platform.
  const double mean_diameter = 2.0 * std::accumulate(radii.begin(), radii.end(), 0.0) / static_cast<double>(count);
  for (double& radius : radii) radius /= mean_diameter;
  return radii;
}

namespace {

double particle_volume(const Scene& scene, const std::vector<double>& radii) {
  return std::accumulate(radii.begin(), radii.end(), 0.0,
                         [&](double sum, double r) { return sum + ball_volume(scene.dimension, r); });
}

}  // namespace

bool packing_fraction_follows_from_box(const Scene& scene) {
  const auto& container = scene.boundary.container;
  return !scene.lengths.empty() || (container && container->shape == Container::Shape::sphere);
}

std::vector<double> box_lengths(const Scene& scene, const std::vector<double>& radii, double packing_fraction) {
  if (!scene.lengths.empty()) return scene.lengths;
  if (const auto& container = scene.boundary.container) {
    std::vector<double> lengths(scene.dimension, 2 * container->radius);
    if (container->shape == Container::Shape::cylinder)
      lengths[container->axis] =
          particle_volume(scene, radii) / packing_fraction / (std::numbers::pi * container->radius * container->radius);
    return lengths;
  }
  std::vector<double> lengths = box_aspect(scene);
  const double aspect_volume = std::accumulate(lengths.begin(), lengths.end(), 1.0, std::multiplies<>());
  const double scale = std::pow(particle_volume(scene, radii) / packing_fraction / aspect_volume, 1.0 / scene.dimension);
  for (double& length : lengths) length *= scale;
  return lengths;
}

double box_packing_fraction(const Scene& scene) {
  if (packing_fraction_follows_from_box(scene)) {
    const std::vector<double> radii = make_relative_radii(scene);
    return particle_volume(scene, radii) / scene.boundary.container_volume(box_lengths(scene, radii, 1.0));
  }
  if (scene.protocol == Scene::ProtocolKind::ls) return scene.ls.initial_packing_fraction;
  if (scene.protocol == Scene::ProtocolKind::nve) return scene.nve.packing_fraction;
  if (scene.protocol == Scene::ProtocolKind::soft)
    return scene.soft.initial_packing_fraction > 0 ? scene.soft.initial_packing_fraction
                                                   : (scene.dimension == 2 ? 0.86 : 0.66);
  if (scene.mc.initial_packing_fraction > 0) return scene.mc.initial_packing_fraction;
  return scene.dimension == 2 ? 0.5 : 0.3;
}

void check_box_holds_growth(const Scene& scene) {
  const std::vector<double> radii = make_relative_radii(scene);
  const double packing_fraction = box_packing_fraction(scene);
  std::vector<double> lengths = box_lengths(scene, radii, packing_fraction);
  // Walled axes have no images: only the periodic ones must hold the growth.
  for (int a = 0; a < scene.dimension; ++a)
    if (!scene.boundary.periodic[a]) lengths[a] = std::numeric_limits<double>::infinity();
  const double largest = 2 * *std::ranges::max_element(radii);
  const double needed = largest_reachable_diameter(largest, packing_fraction, scene.dimension);
  const auto shortest = std::ranges::min_element(lengths);
  if (*shortest >= needed) return;
  // The lengths scale as N^(1/d) for a given distribution (and the aspect ratios).
  const double particles_needed =
      std::ceil(static_cast<double>(scene.count) * std::pow(needed / *shortest, scene.dimension));
  std::ostringstream text;
  text.precision(4);
  text << "box.aspect: the box would be " << *shortest << " initial mean diameters along "
       << "xyz"[shortest - lengths.begin()] << ", shorter than the " << needed
       << " that its largest particle (initial diameter " << largest
       << ") can grow to before the packing fraction, from " << packing_fraction
       << " (protocol.initial_packing_fraction), reaches 1: it would overlap its own periodic image. The shortest box "
          "length must be at least "
       << needed << ": a less elongated box.aspect, or about " << std::fixed << std::setprecision(0) << particles_needed
       << " particles or more";
  throw ValidationError(text.str());
}

}  // namespace hardpack
