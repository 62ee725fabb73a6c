#pragma once
// How a container bounds the radical cells, Voro++'s rule (its wall_cylinder and wall_sphere): the
// cell of a particle at x is cut by one plane, the container's tangent plane at the point of its
// surface nearest x, and keeps the side holding x. With n the outward unit normal there (x's offset
// from the centre line or point, over the axes the container bounds, normalised) and
// delta = R - (distance from the centre line or point) the distance from x to that plane, the cell is
// its power cell (cut by the box's planes along the non-periodic axes, periodic_sites.hpp) intersected
// with the half-space {y : (y - x) . n <= delta}. In 2D the disk's tangent line, likewise.
//
// The half-space holds the whole (convex) container, so the cells cover the container and a little
// more: each cell overhangs the surface by the part of its power cell between the curved surface and
// its own tangent plane, and the cells' volumes sum to slightly more than the container's volume
// (VoronoiResult::total_volume reports the sum). A particle on the centre line or point (no defined
// normal) is not cut; Voro++ skips the cut when that distance squared is <= 1e-5 in its length units,
// so the two agree except for particles within 0.0032 length units of it.
#include <array>
#include <cstddef>
#include <limits>

#include "core/packing.hpp"

namespace hardpack::voronoi_detail {

struct ContainerCut {
  std::array<double, 3> normal{};                            // outward unit normal (dimension components used)
  double distance = std::numeric_limits<double>::infinity();  // from the centre to the plane; infinity: no cut
};

// Particle i's cut, by the rule above; no cut (infinite distance) without a container.
ContainerCut container_cut(const Packing& packing, std::size_t i);

// Positions relative to the particle's centre. How far point p lies beyond the cut plane (> 0: cut off).
inline double excess(const ContainerCut& cut, const double* p, int dimension) {
  double along = 0;
  for (int k = 0; k < dimension; ++k) along += p[k] * cut.normal[k];
  return along - cut.distance;
}

// 2D: the length of the part of segment [a, b] on the particle's side of the cut line.
double clipped_length(const ContainerCut& cut, const double* a, const double* b);

// 3D: twice the signed area, along unit normal n, of the part of triangle (a, b, c) on the particle's
// side of the cut plane (the triangle's orientation about n gives the sign): ((b - a) x (c - a)) . n
// for a triangle wholly on that side.
double clipped_twice_area(const ContainerCut& cut, const double* a, const double* b, const double* c, const double* n);

}  // namespace hardpack::voronoi_detail
