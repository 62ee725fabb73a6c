// 3D power cells, and the tetrahedra, from CGAL's Regular_triangulation_3. The only translation unit
// with CGAL's 3D headers.
// GCC reports a false -Wmaybe-uninitialized inside CGAL's interval-filter point conversion.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <Eigen/Geometry>  // cross product
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

#include "voronoi/power_cells.hpp"

namespace hardpack::voronoi_detail {

namespace {

using Point = Eigen::Vector3d;

// Vertices carry their site and a scratch face index used while one cell is assembled; cells carry
// their power centre (NaN when not on a particle's cell). Hidden points are not needed afterwards:
// they are discarded, and an empty container replaces the default per-cell list that would hold them.
struct VertexInfo {
  std::uint32_t site = 0;
  std::int32_t face = -1;
};

template <class K>
using RegularTriangulation = CGAL::Regular_triangulation_3<
    K, CGAL::Triangulation_data_structure_3<
           CGAL::Triangulation_vertex_base_with_info_3<VertexInfo, K, CGAL::Regular_triangulation_vertex_base_3<K>>,
           CGAL::Regular_triangulation_cell_base_3<K, CGAL::Triangulation_cell_base_with_info_3<Point, K>,
                                                   CGAL::Discard_hidden_points,
                                                   std::array<typename K::Weighted_point_3, 0>>>>;

// In a positively oriented cell, the local index m such that cell->neighbor(m) is the next cell
// counter-clockwise about the edge from local vertex a to local vertex b (right-handed about b - a).
// With k < l the other two indices: if (a, b, k, l) is an even permutation, turning counter-clockwise
// from the half-plane through k reaches the one through l, and crossing facet (a, b, l) leaves through
// the facet opposite k.
constexpr std::array<std::array<int, 4>, 4> make_next_around_edge() {
  std::array<std::array<int, 4>, 4> next{};
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) {
      if (a == b) continue;
      int others[2], count = 0;
      for (int m = 0; m < 4; ++m)
        if (m != a && m != b) others[count++] = m;
      const int order[4] = {a, b, others[0], others[1]};
      int inversions = 0;
      for (int x = 0; x < 4; ++x)
        for (int y = x + 1; y < 4; ++y) inversions += order[x] > order[y];
      next[a][b] = inversions % 2 == 0 ? others[0] : others[1];
    }
  return next;
}
constexpr auto next_around_edge = make_next_around_edge();

// A constructed coordinate as the double nearest its exact value (the exact kernel's approximations
// can be loose; rounding the exact value also makes coincident power centres bitwise equal).
template <class FT>
double rounded(const FT& x) {
  if constexpr (std::is_same_v<FT, double>) {
    return x;
  } else {
    return CGAL::to_double(x.exact());
  }
}

template <class WeightedPoint>
Point position(const WeightedPoint& p) {
  return Point(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

// Each periodic tetrahedron of the triangulation once: the copy whose key corner, the one with the
// smallest particle index (ties, between images of one particle, by lexicographic position: a rule
// every translated copy agrees on), is a particle itself rather than an image. That copy is on the
// particle's certified cell, hence right. A tetrahedron with a mirror image among its corners
// (periodic_sites.hpp) belongs to the walls' reflection, not to the packing, and is left out.
template <class Triangulation>
std::vector<DelaunayTetrahedron> periodic_tetrahedra(const Triangulation& triangulation, const PeriodicSites& sites) {
  std::vector<DelaunayTetrahedron> tetrahedra;
  for (auto c : triangulation.finite_cell_handles()) {
    std::array<std::uint32_t, 4> site;
    std::array<Point, 4> corner;
    bool mirrored = false;
    for (int m = 0; m < 4; ++m) {
      site[m] = c->vertex(m)->info().site;
      corner[m] = position(c->vertex(m)->point());
      mirrored = mirrored || sites.wall[site[m]] >= 0;
    }
    if (mirrored) continue;
    const auto key_order = [&](int a, int b) {
      const std::uint32_t pa = sites.particle[site[a]], pb = sites.particle[site[b]];
      if (pa != pb) return pa < pb;
      return std::lexicographical_compare(corner[a].begin(), corner[a].end(), corner[b].begin(), corner[b].end());
    };
    int key = 0;
    for (int m = 1; m < 4; ++m)
      if (key_order(m, key)) key = m;
    if (site[key] >= sites.particles) continue;
    // Key corner first by an even permutation (two swaps), which keeps the orientation.
    std::array<int, 4> order{0, 1, 2, 3};
    if (key != 0) {
      std::swap(order[0], order[key]);
      const int a = key == 1 ? 2 : 1, b = key == 3 ? 2 : 3;
      std::swap(order[a], order[b]);
    }
    DelaunayTetrahedron t;
    for (int m = 0; m < 4; ++m) {
      t.particles[m] = sites.particle[site[order[m]]];
      for (int k = 0; k < 3; ++k) t.corners[m][k] = corner[order[m]][k];
    }
    tetrahedra.push_back(t);
  }
  return tetrahedra;
}

template <class K>
PowerCells power_cells(const PeriodicSites& sites, bool with_tetrahedra) {
  using Triangulation = RegularTriangulation<K>;
  using WeightedPoint = typename K::Weighted_point_3;
  const std::size_t n = sites.particles;

  std::vector<std::pair<WeightedPoint, VertexInfo>> input;
  input.reserve(sites.size());
  for (std::uint32_t s = 0; s < sites.size(); ++s) {
    const double* x = sites.position(s);
    input.emplace_back(WeightedPoint(typename K::Point_3(x[0], x[1], x[2]), sites.weights[s]), VertexInfo{s});
  }
  Triangulation triangulation(input.begin(), input.end());  // range insertion sorts spatially

  PowerCells cells;
  cells.volume.assign(n, 0.0);
  cells.hidden.assign(n, 1);
  cells.first_face.assign(n, 0);
  cells.face_count.assign(n, 0);
  const auto is_particle = [&](typename Triangulation::Vertex_handle v) {
    return !triangulation.is_infinite(v) && v->info().site < n;
  };
  const auto on_particle = [&](typename Triangulation::Cell_handle c) {
    return is_particle(c->vertex(0)) || is_particle(c->vertex(1)) || is_particle(c->vertex(2)) ||
           is_particle(c->vertex(3));
  };

  // A particle's cell is unbounded when its vertex is on the convex hull.
  std::vector<typename Triangulation::Cell_handle> star;
  triangulation.incident_cells(triangulation.infinite_vertex(), std::back_inserter(star));
  for (const auto& c : star) {
    if (on_particle(c)) {
      cells.skin_needed.fill(std::numeric_limits<double>::infinity());
      return cells;
    }
  }

  // Power centres of the tetrahedra on a particle's cell, and the skin they need.
  for (auto c : triangulation.finite_cell_handles()) {
    if (!on_particle(c)) {
      c->info() = Point::Constant(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    const auto dual = triangulation.dual(c);
    c->info() = Point(rounded(dual.x()), rounded(dual.y()), rounded(dual.z()));
    const auto& corner = c->vertex(0)->point();
    const double power = (c->info() - position(corner)).squaredNorm() - CGAL::to_double(corner.weight());
    widen_skin_needed(sites, c->info().data(), power, cells.skin_needed);
  }
  if (!certified(cells.skin_needed, sites)) return cells;
  if (with_tetrahedra) cells.tetrahedra = periodic_tetrahedra(triangulation, sites);

  // Each Delaunay edge (i, j) is dual to the face of i's cell on the radical plane of i and j, whose
  // corners are the power centres of the tetrahedra around the edge. Its area is accumulated cell by
  // cell over i's star: each tetrahedron adds the triangle (p_i, its centre, the next centre
  // counter-clockwise about the edge), projected on the edge direction. The cell volume is the sum of
  // the pyramids from p_i over its faces, with signed heights: p_i can lie outside its own cell.
  // With a container cut, each triangle is also clipped to the particle's side of the cut plane (a
  // signed fan stays a signed decomposition when intersected with a half-space), and those areas are
  // used when a corner of the cell lies beyond the plane.
  struct Face {
    typename Triangulation::Vertex_handle neighbour;
    Point separation;  // from p_i to the neighbour's site
    Point normal;      // unit vector along it
    double height;     // signed distance from p_i to the radical plane along the normal
    double twice_area = 0;
    double clipped_twice_area = 0;
  };
  std::vector<Face> faces;
  cells.faces.reserve(16 * n);  // about 14.3 faces per cell in a random packing
  cells.face_separations.reserve(48 * n);
  cells.face_walls.reserve(16 * n);
  // Vertices in storage order, which follows the spatially sorted insertion: neighbouring work stays
  // in cache, unlike particle order.
  for (auto v : triangulation.finite_vertex_handles()) {
    const std::uint32_t i = v->info().site;
    if (i >= n) continue;
    cells.hidden[i] = 0;
    const Point p_i = position(v->point());
    const double w_i = CGAL::to_double(v->point().weight());
    star.clear();
    triangulation.incident_cells(v, std::back_inserter(star));
    faces.clear();
    const ContainerCut* cut = sites.cuts.empty() || !std::isfinite(sites.cuts[i].distance) ? nullptr : &sites.cuts[i];
    bool cut_off = false;  // whether a corner of the cell lies beyond the cut plane
    for (const auto& cell : star) {
      const int a = cell->index(v);
      const Point corner = cell->info() - p_i;
      cut_off = cut_off || (cut && excess(*cut, corner.data(), 3) > 0);
      for (int b = 0; b < 4; ++b) {
        if (b == a) continue;
        const auto neighbour = cell->vertex(b);
        std::int32_t& face = neighbour->info().face;
        if (face < 0) {
          face = static_cast<std::int32_t>(faces.size());
          const Point separation = position(neighbour->point()) - p_i;
          const double distance = separation.norm();
          const double w_j = CGAL::to_double(neighbour->point().weight());
          faces.push_back(
              {neighbour, separation, separation / distance, (distance * distance + w_i - w_j) / (2 * distance)});
        }
        const Point next = cell->neighbor(next_around_edge[a][b])->info() - p_i;
        Face& f = faces[face];
        f.twice_area += corner.cross(next).dot(f.normal);
        if (cut) {
          const Point foot = f.height * f.normal;  // p_i projected on the face's plane
          f.clipped_twice_area += clipped_twice_area(*cut, foot.data(), corner.data(), next.data(), f.normal.data());
        }
      }
    }
    double volume = 0;
    double cut_area = 0;  // -sum_F A_F n_F . n_cut: the closed surface's vector area vanishes
    cells.first_face[i] = static_cast<std::uint32_t>(cells.faces.size());
    for (const Face& face : faces) {
      const double area = 0.5 * (cut_off ? face.clipped_twice_area : face.twice_area);
      volume += area * face.height / 3;
      if (cut_off) cut_area -= area * (face.normal.x() * cut->normal[0] + face.normal.y() * cut->normal[1] +
                                       face.normal.z() * cut->normal[2]);
      cells.faces.push_back({sites.particle[face.neighbour->info().site], area});
      cells.face_separations.insert(cells.face_separations.end(), face.separation.begin(), face.separation.end());
      cells.face_walls.push_back(sites.wall[face.neighbour->info().site]);
      face.neighbour->info().face = -1;
    }
    if (cut_off) {
      volume += cut_area * cut->distance / 3;
      cells.faces.push_back({i, cut_area});
      for (int k = 0; k < 3; ++k) cells.face_separations.push_back(2 * cut->distance * cut->normal[k]);
      cells.face_walls.push_back(container_wall);
    }
    cells.volume[i] = volume;
    cells.face_count[i] = static_cast<std::uint32_t>(cells.faces.size()) - cells.first_face[i];
  }
  return cells;
}

}  // namespace

PowerCells power_cells_3d(const PeriodicSites& sites, const VoronoiOptions& options) {
  return options.kernel == VoronoiOptions::Kernel::exact ? power_cells<CGAL::Epeck>(sites, options.tetrahedra)
                                                         : power_cells<CGAL::Epick>(sites, options.tetrahedra);
}

}  // namespace hardpack::voronoi_detail
