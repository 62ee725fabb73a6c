#include "voronoi/voronoi_neighbours.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/geometry.hpp"

namespace hardpack {

WeightedNeighbourList voronoi_neighbours(const Packing& packing, const VoronoiResult& voronoi,
                                         const VoronoiNeighbourOptions& options) {
  const int d = packing.dimension;
  if (voronoi.face_offsets.size() != packing.size() + 1 || voronoi.dimension != d)
    throw std::invalid_argument("voronoi neighbours: the tessellation is not of this packing");
  WeightedNeighbourList list;
  list.offsets.assign(voronoi.face_offsets.begin(), voronoi.face_offsets.end());
  list.neighbours.reserve(voronoi.faces.size());
  if (options.area_weights) list.weights.reserve(voronoi.faces.size());
  for (std::size_t i = 0; i < packing.size(); ++i) {
    for (std::size_t f = voronoi.face_offsets[i]; f < voronoi.face_offsets[i + 1]; ++f) {
      const std::uint32_t j = voronoi.faces[f].neighbour;
      // The separation across the face against the minimum image, to round-off in the box length.
      const double* separation = voronoi.face_separation(f);
      std::array<double, 3> image{};
      for (int k = 0; k < d; ++k) image[k] = packing.position(j)[k] - packing.position(i)[k];
      packing.boundary.minimum_image(packing.box, image.data());
      for (int k = 0; k < d; ++k) {
        if (j == i || std::abs(image[k] - separation[k]) > 1e-9 * packing.box[k])
          throw std::invalid_argument("voronoi neighbours: the face between particles " + std::to_string(i) +
                                      " and " + std::to_string(j) +
                                      " is not across their minimum image; the box is too small");
      }
      list.neighbours.push_back(j);
      if (options.area_weights) list.weights.push_back(voronoi.faces[f].area);
    }
  }
  return list;
}

}  // namespace hardpack
