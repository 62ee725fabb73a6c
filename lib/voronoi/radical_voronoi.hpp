#pragma once
// Radical (Laguerre, power) tessellation of a packing: the power diagram of the centres with weights
// r_i^2, in 2D and 3D. Per particle: cell volume (area in 2D), local packing fraction, reduced free
// volume and the faces (edges in 2D) with their neighbours, its wall faces, and on request (3D) the
// tetrahedra of the dual regular triangulation. One compute(), plain array results.
//
// The packing's boundary (core/boundary.hpp) bounds the cells, as Voro++'s container_poly with the
// same periodic flags, the box as its bounds and wall_cylinder / wall_sphere for a container: along a
// periodic axis the cells are periodic; along a non-periodic one they are cut by the box's planes
// x_a = 0 and x_a = L_a (periodic_sites.hpp); a container cuts each cell by its own tangent plane
// (container_cut.hpp). Periodic and planar-walled cells tile the box; cells cut by a container cover it
// and overhang it slightly, so their volumes sum to a little more than the container's.
//
// A particle whose power cell is empty (a "hidden" point; possible only when spheres overlap, e.g. a
// small sphere inside a large one) has volume 0, no faces, and NaN local packing fraction and reduced
// free volume.
#include <array>
#include <cstdint>
#include <vector>

#include "core/packing.hpp"

namespace hardpack {

struct VoronoiOptions {
  // inexact: exact predicates, power centres in floating point (CGAL Epick).
  // exact: exact predicates and power centres computed exactly, then rounded (CGAL Epeck; slower).
  enum class Kernel { inexact, exact };
  Kernel kernel = Kernel::inexact;
  // A face whose area is at most this times (box volume / N)^((d-1)/d) is not listed (its volume share
  // still counts): degenerate inputs (FCC, BCC, square lattice) produce zero-area dual faces, which the
  // inexact kernel computes as round-off sized instead of exactly zero.
  double face_area_tolerance = 1e-10;
  // 3D: also list the tetrahedra of the regular (weighted Delaunay) triangulation (VoronoiResult::tetrahedra).
  bool tetrahedra = false;
};

struct VoronoiFace {
  std::uint32_t neighbour;  // particle index on the other side (may be the particle itself in a tiny box)
  double area;              // facet area in 3D, edge length in 2D
};

// A face of a cell on a wall: a box plane of a non-periodic axis or the container's cut plane.
struct VoronoiWallFace {
  int wall;                       // core/boundary.hpp's id: 2a, 2a + 1 the planes of axis a, container_wall
  double area;                    // facet area in 3D, edge length in 2D
  std::array<double, 3> normal;   // outward unit normal of the face's plane (dimension components used)
  double distance;                // from the particle's centre to that plane
};

// A tetrahedron of the regular triangulation, dual to a vertex of the tessellation: four particles
// whose cells meet at a point. The corners are the centres of the periodic images that form it (edges
// are plain differences, even across the boundary); corner 0 lies in the box; positively oriented,
// (c1 - c0) . ((c2 - c0) x (c3 - c0)) > 0. Degenerate inputs (FCC octahedra, SC cubes: five or more
// cospherical sites) are split into tetrahedra by CGAL's symbolic perturbation.
struct DelaunayTetrahedron {
  std::array<std::uint32_t, 4> particles;
  std::array<std::array<double, 3>, 4> corners;
};

struct VoronoiResult {
  int dimension = 3;
  std::vector<double> volume;                  // cell volume W_i (area in 2D); 0 for a hidden particle
  std::vector<double> local_packing_fraction;  // V_g,i / W_i (V_g the particle's own volume); NaN if hidden
  std::vector<double> reduced_free_volume;     // omega_i = (W_i - V_g,i) / V_g,i (Song-Wang-Makse); NaN if hidden
  std::vector<std::uint32_t> face_offsets;     // CSR, size N + 1: faces of i are [face_offsets[i], face_offsets[i+1])
  std::vector<VoronoiFace> faces;              // sorted by neighbour within each particle; walls are not listed here
  // Per face, `dimension` values: the vector from the particle's centre to the centre of the neighbour's
  // image across the face (the face lies on their radical plane).
  std::vector<double> face_separations;
  // CSR, size N + 1, and the wall faces of each cell (none in a periodic box), in increasing wall id.
  std::vector<std::uint32_t> wall_face_offsets;
  std::vector<VoronoiWallFace> wall_faces;
  // 3D with VoronoiOptions::tetrahedra: each periodic one once; with walls, only those whose corners
  // are particles or their periodic images (none is a mirror image across a wall).
  std::vector<DelaunayTetrahedron> tetrahedra;
  // sum of W_i: the box volume up to round-off (periodic or planar walls); with a container slightly
  // more than the container's volume (the cells overhang it).
  double total_volume = 0;
  double mean_reduced_free_volume = 0;         // (sum W - sum V_g) / sum V_g; = 1/phi - 1 when the cells tile the box

  std::uint32_t face_count(std::size_t i) const { return face_offsets[i + 1] - face_offsets[i]; }
  std::uint32_t wall_face_count(std::size_t i) const { return wall_face_offsets[i + 1] - wall_face_offsets[i]; }
  const double* face_separation(std::size_t face) const { return face_separations.data() + face * dimension; }
};

class RadicalVoronoi {
 public:
  explicit RadicalVoronoi(VoronoiOptions options = {}) : options_(options) {}
  const VoronoiResult& compute(const Packing& packing);
  const VoronoiResult& result() const { return result_; }

 private:
  VoronoiOptions options_;
  VoronoiResult result_;
};

}  // namespace hardpack
