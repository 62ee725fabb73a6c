#pragma once
// The CGAL side of the radical tessellation, behind hardpack's own types: one translation unit per
// dimension builds the regular triangulation of the periodic sites and reads the particles' power
// cells off its dual (and, in 3D when asked, its tetrahedra), cut by the container when there is one
// (container_cut.hpp): the faces' areas are clipped to the cut, and the cut itself adds a face whose
// area follows from the closed surface's vector area, sum_F A_F n_F = 0.
#include <cstdint>
#include <vector>

#include "voronoi/periodic_sites.hpp"
#include "voronoi/radical_voronoi.hpp"

namespace hardpack::voronoi_detail {

struct PowerCells {
  std::vector<double> volume;               // per particle; 0 when hidden
  std::vector<std::uint8_t> hidden;         // per particle: 1 if its power cell is empty
  // Faces of particle i: faces[first_face[i] + k] for k < face_count[i]. Every dual face, zero-area
  // ones included, unsorted; particles in any order.
  std::vector<std::uint32_t> first_face;
  std::vector<std::uint32_t> face_count;
  std::vector<VoronoiFace> faces;
  std::vector<double> face_separations;     // per face, dimension values: neighbour's site - particle's centre
  // Per face: -1 against a particle (or its periodic image), else the wall it lies on (core/boundary.hpp's
  // id): a box plane (against a mirror image) or the container's cut (container_cut.hpp), whose
  // separation is then that of a mirror image across the cut plane, 2 delta n.
  std::vector<std::int8_t> face_walls;
  std::vector<DelaunayTetrahedron> tetrahedra;  // 3D, when options.tetrahedra: each periodic one once
  // Per axis, the smallest skin that certifies every diagram vertex on a particle's cell (see
  // widen_skin_needed()); +inf when a particle's cell is unbounded. The cells are right when
  // certified(skin_needed, sites).
  Skin skin_needed{};
};

inline bool certified(const Skin& needed, const PeriodicSites& sites) {
  for (int k = 0; k < sites.dimension; ++k)
    if (needed[k] > sites.skin[k]) return false;
  return true;
}

PowerCells power_cells_2d(const PeriodicSites& sites, const VoronoiOptions& options);
PowerCells power_cells_3d(const PeriodicSites& sites, const VoronoiOptions& options);

}  // namespace hardpack::voronoi_detail
