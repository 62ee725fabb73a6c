#include "voronoi/pair_free_volume.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "analysis/survival_curve.hpp"

namespace hardpack {

PairFreeVolumeResult pair_free_volume(const Packing& packing, const VoronoiResult& voronoi, int survival_points,
                                      std::span<const std::uint8_t> cells) {
  const int d = packing.dimension;
  if (voronoi.face_offsets.size() != packing.size() + 1 || voronoi.dimension != d ||
      !(cells.empty() || cells.size() == packing.size()))
    throw std::invalid_argument("pair free volume: the tessellation is not of this packing");
  PairFreeVolumeResult result;
  result.samples.reserve(voronoi.faces.size());
  for (std::size_t i = 0; i < packing.size(); ++i) {
    if (!cells.empty() && !cells[i]) continue;
    for (std::size_t f = voronoi.face_offsets[i]; f < voronoi.face_offsets[i + 1]; ++f) {
      const double* separation = voronoi.face_separation(f);
      double squared = 0;
      for (int k = 0; k < d; ++k) squared += separation[k] * separation[k];
      const double contact = packing.radii[i] + packing.radii[voronoi.faces[f].neighbour];
      result.samples.push_back(std::pow(std::sqrt(squared) / contact, d) - 1);
    }
  }
  SurvivalCurve curve = survival_curve(result.samples, survival_points);
  result.omega = std::move(curve.x);
  result.survival = std::move(curve.survival);
  result.mean = curve.mean;
  return result;
}

}  // namespace hardpack
