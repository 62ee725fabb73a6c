// 2D power cells from CGAL's Regular_triangulation_2. The only translation unit with CGAL's 2D headers.
// GCC reports a false -Wmaybe-uninitialized inside CGAL's interval-filter point conversion.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

#include "voronoi/power_cells.hpp"

namespace hardpack::voronoi_detail {

namespace {

using Point = Eigen::Vector2d;

// Vertices carry their site index, triangles their power centre (NaN when not on a particle's cell).
template <class K>
using RegularTriangulation = CGAL::Regular_triangulation_2<
    K, CGAL::Triangulation_data_structure_2<
           CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K, CGAL::Regular_triangulation_vertex_base_2<K>>,
           CGAL::Triangulation_face_base_with_info_2<Point, K, CGAL::Regular_triangulation_face_base_2<K>>>>;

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
  return Point(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
}

template <class K>
PowerCells power_cells(const PeriodicSites& sites) {
  using Triangulation = RegularTriangulation<K>;
  using WeightedPoint = typename K::Weighted_point_2;
  const std::size_t n = sites.particles;

  std::vector<std::pair<WeightedPoint, std::uint32_t>> input;
  input.reserve(sites.size());
  for (std::uint32_t s = 0; s < sites.size(); ++s) {
    const double* x = sites.position(s);
    input.emplace_back(WeightedPoint(typename K::Point_2(x[0], x[1]), sites.weights[s]), s);
  }
  Triangulation triangulation(input.begin(), input.end());  // range insertion sorts spatially

  PowerCells cells;
  cells.volume.assign(n, 0.0);
  cells.hidden.assign(n, 1);
  cells.first_face.assign(n, 0);
  cells.face_count.assign(n, 0);
  const auto is_particle = [&](typename Triangulation::Vertex_handle v) {
    return !triangulation.is_infinite(v) && v->info() < n;
  };

  // Power centres of the triangles on a particle's cell, and the skin they need. A particle's cell is
  // unbounded when its vertex is on the convex hull.
  for (auto f = triangulation.all_faces_begin(); f != triangulation.all_faces_end(); ++f) {
    if (!is_particle(f->vertex(0)) && !is_particle(f->vertex(1)) && !is_particle(f->vertex(2))) {
      f->info() = Point::Constant(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    if (triangulation.is_infinite(f)) {
      cells.skin_needed.fill(std::numeric_limits<double>::infinity());
      return cells;
    }
    const auto dual = triangulation.weighted_circumcenter(f);
    f->info() = Point(rounded(dual.x()), rounded(dual.y()));
    const auto& corner = f->vertex(0)->point();
    const double power = (f->info() - position(corner)).squaredNorm() - CGAL::to_double(corner.weight());
    widen_skin_needed(sites, f->info().data(), power, cells.skin_needed);
  }
  if (!certified(cells.skin_needed, sites)) return cells;

  cells.faces.reserve(7 * n);  // 6 edges per cell on average
  cells.face_separations.reserve(14 * n);
  cells.face_walls.reserve(7 * n);
  std::vector<double> clipped_lengths;  // per edge of the current cell, with a container cut
  // Each edge (i, j) of the triangulation is dual to the edge of i's cell on the radical line of i and
  // j, between the power centres of the two triangles on it. The cell area is the sum of the triangles
  // from p_i over its edges, with signed heights: p_i can lie outside its own cell. Vertices go in
  // storage order, which follows the spatially sorted insertion: neighbouring work stays in cache.
  // With a container cut, each edge is also clipped to the particle's side of the cut line, and those
  // lengths are used when a corner of the cell lies beyond the line.
  for (auto it = triangulation.finite_vertices_begin(); it != triangulation.finite_vertices_end(); ++it) {
    const typename Triangulation::Vertex_handle v = it;
    const std::uint32_t i = v->info();
    if (i >= n) continue;
    cells.hidden[i] = 0;
    const Point p_i = position(v->point());
    const double w_i = CGAL::to_double(v->point().weight());
    cells.first_face[i] = static_cast<std::uint32_t>(cells.faces.size());
    const ContainerCut* cut = sites.cuts.empty() || !std::isfinite(sites.cuts[i].distance) ? nullptr : &sites.cuts[i];
    bool cut_off = false;  // whether a corner of the cell lies beyond the cut line
    double area = 0, clipped_area = 0;
    double cut_length = 0;  // -sum_F l_F n_F . n_cut: the closed boundary's vector length vanishes
    clipped_lengths.clear();
    auto edge = triangulation.incident_edges(v);
    const auto first = edge;
    do {
      const auto [face, opposite] = *edge;
      const auto a = face->vertex(Triangulation::cw(opposite));
      const auto neighbour = a == v ? face->vertex(Triangulation::ccw(opposite)) : a;
      const double length = (face->info() - face->neighbor(opposite)->info()).norm();
      const Point separation = position(neighbour->point()) - p_i;
      const double distance = separation.norm();
      const double w_j = CGAL::to_double(neighbour->point().weight());
      area += length * (distance * distance + w_i - w_j) / (4 * distance);
      cells.faces.push_back({sites.particle[neighbour->info()], length});
      cells.face_separations.insert(cells.face_separations.end(), separation.data(), separation.data() + 2);
      cells.face_walls.push_back(sites.wall[neighbour->info()]);
      if (cut) {
        const Point corner = face->info() - p_i, other = face->neighbor(opposite)->info() - p_i;
        cut_off = cut_off || excess(*cut, corner.data(), 2) > 0 || excess(*cut, other.data(), 2) > 0;
        const double clipped = clipped_length(*cut, corner.data(), other.data());
        clipped_area += clipped * (distance * distance + w_i - w_j) / (4 * distance);
        cut_length -= clipped * (separation.x() * cut->normal[0] + separation.y() * cut->normal[1]) / distance;
        clipped_lengths.push_back(clipped);
      }
    } while (++edge != first);
    if (cut_off) {
      area = clipped_area + cut_length * cut->distance / 2;
      for (std::size_t f = 0; f < clipped_lengths.size(); ++f) cells.faces[cells.first_face[i] + f].area = clipped_lengths[f];
      cells.faces.push_back({i, cut_length});
      for (int k = 0; k < 2; ++k) cells.face_separations.push_back(2 * cut->distance * cut->normal[k]);
      cells.face_walls.push_back(container_wall);
    }
    cells.volume[i] = area;
    cells.face_count[i] = static_cast<std::uint32_t>(cells.faces.size()) - cells.first_face[i];
  }
  return cells;
}

}  // namespace

PowerCells power_cells_2d(const PeriodicSites& sites, const VoronoiOptions& options) {
  return options.kernel == VoronoiOptions::Kernel::exact ? power_cells<CGAL::Epeck>(sites)
                                                         : power_cells<CGAL::Epick>(sites);
}

}  // namespace hardpack::voronoi_detail
