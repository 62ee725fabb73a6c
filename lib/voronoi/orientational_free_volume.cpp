#include "voronoi/orientational_free_volume.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include <boost/random/uniform_on_sphere.hpp>

#include "analysis/survival_curve.hpp"
#include "core/random.hpp"

namespace hardpack {

double cell_boundary_distance(const Packing& packing, const VoronoiResult& voronoi, std::size_t i,
                              const double* direction) {
  const int d = packing.dimension;
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double nearest = std::numeric_limits<double>::infinity();
  if (voronoi.face_count(i) == 0) return nan;
  for (std::size_t f = voronoi.face_offsets[i]; f < voronoi.face_offsets[i + 1]; ++f) {
    const double* separation = voronoi.face_separation(f);
    double squared = 0, along = 0;
    for (int k = 0; k < d; ++k) {
      squared += separation[k] * separation[k];
      along += separation[k] * direction[k];
    }
    const double distance = std::sqrt(squared);
    const double r_i = packing.radii[i], r_j = packing.radii[voronoi.faces[f].neighbour];
    const double height = (squared + r_i * r_i - r_j * r_j) / (2 * distance);
    if (!(height > 0)) return nan;  // the centre is not inside its cell
    if (along > 0) nearest = std::min(nearest, height * distance / along);
  }
  for (std::size_t f = voronoi.wall_face_offsets[i]; f < voronoi.wall_face_offsets[i + 1]; ++f) {
    const VoronoiWallFace& wall = voronoi.wall_faces[f];
    double along = 0;
    for (int k = 0; k < d; ++k) along += wall.normal[k] * direction[k];
    if (along > 0) nearest = std::min(nearest, wall.distance / along);
  }
  return nearest;
}

OrientationalFreeVolume::OrientationalFreeVolume(OrientationalFreeVolumeOptions options) : options_(options) {
  if (options_.directions < 1) throw std::invalid_argument("orientational free volume: directions must be >= 1");
  if (options_.survival_points < 2)
    throw std::invalid_argument("orientational free volume: survival_points must be >= 2");
}

const OrientationalFreeVolumeResult& OrientationalFreeVolume::compute(const Packing& packing,
                                                                      const VoronoiResult& voronoi,
                                                                      std::span<const std::uint8_t> cells) {
  const int d = packing.dimension;
  if (voronoi.face_offsets.size() != packing.size() + 1 || voronoi.dimension != d ||
      !(cells.empty() || cells.size() == packing.size()))
    throw std::invalid_argument("orientational free volume: the tessellation is not of this packing");
  OrientationalFreeVolumeResult result;
  result.samples.reserve(packing.size() * options_.directions);
  boost::random::uniform_on_sphere<double> uniform_direction(d);
  for (std::size_t i = 0; i < packing.size(); ++i) {
    if (!cells.empty() && !cells[i]) {
      result.samples.insert(result.samples.end(), options_.directions, std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    // Monte Carlo over directions: the particle's own stream.
    RandomEngine engine = make_engine(options_.seed, RandomStream::directions, i);
    for (int m = 0; m < options_.directions; ++m) {
      const std::vector<double> direction = uniform_direction(engine);
      const double l = cell_boundary_distance(packing, voronoi, i, direction.data());
      result.samples.push_back(std::pow(l / packing.radii[i], d) - 1);
    }
  }

  SurvivalCurve curve = survival_curve(result.samples, options_.survival_points);
  result.omega = std::move(curve.x);
  result.survival = std::move(curve.survival);
  result.mean = curve.mean;
  result_ = std::move(result);
  return result_;
}

}  // namespace hardpack
