#include "voronoi/triclinic_cells.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include <Eigen/Geometry>  // cross product

namespace hardpack {

namespace {

constexpr std::uint8_t not_a_cell = 255;

// The angle at which spheres b and c, both touching sphere a, touch each other.
double touching_angle(double a, double b, double c) {
  const double ab = a + b, ac = a + c, bc = b + c;
  return std::acos(std::clamp((ab * ab + ac * ac - bc * bc) / (2 * ab * ac), -1.0, 1.0));
}

double angle_between(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  // atan2 of |u x v| and u . v: accurate near 0 and pi, unlike acos.
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

bool has_obtuse_angle(const TriclinicCellAngles& cell, double angle_tolerance) {
  for (int e = 0; e < 3; ++e)
    if (cell.angle[e] - std::max(std::numbers::pi / 2, cell.touching[e]) > angle_tolerance) return true;
  return false;
}

}  // namespace

int triclinic_cell_type(const TriclinicCellAngles& cell, double angle_tolerance) {
  if (has_obtuse_angle(cell, angle_tolerance)) return 3;
  int relaxed = 0;
  for (int e = 0; e < 3; ++e) relaxed += cell.angle[e] - cell.touching[e] > angle_tolerance;
  return relaxed;
}

TriclinicFractions triclinic_fractions(const std::vector<TriclinicCellAngles>& cells, double angle_tolerance) {
  TriclinicFractions result;
  result.cells = cells.size();
  for (const TriclinicCellAngles& cell : cells) {
    ++result.count[triclinic_cell_type(cell, angle_tolerance)];
    result.obtuse += has_obtuse_angle(cell, angle_tolerance);
  }
  for (int i = 0; i < 4; ++i) {
    const double x = static_cast<double>(result.count[i]) / result.cells;
    result.probability[i] = x;
    result.probability_error[i] = std::sqrt(x * (1 - x) / result.cells);
  }
  return result;
}

TriclinicCells::TriclinicCells(TriclinicCellOptions options) : options_(options) {
  if (!(options_.angle_tolerance >= 0)) throw std::invalid_argument("triclinic cells: angle_tolerance must be >= 0");
  if (!(options_.contact_tolerance >= 0))
    throw std::invalid_argument("triclinic cells: contact_tolerance must be >= 0");
}

const TriclinicCellResult& TriclinicCells::compute(const Packing& packing, const VoronoiResult& voronoi,
                                                   std::span<const std::uint8_t> corners) {
  if (packing.dimension != 3 || voronoi.dimension != 3 || voronoi.volume.size() != packing.size() ||
      !(corners.empty() || corners.size() == packing.size()))
    throw std::invalid_argument("triclinic cells: needs a 3D packing and its tessellation");
  if (voronoi.tetrahedra.empty())
    throw std::invalid_argument("triclinic cells: the tessellation lists no tetrahedra (VoronoiOptions::tetrahedra)");
  if (!std::all_of(packing.radii.begin(), packing.radii.end(), [](double r) { return r > 0; }))
    throw std::invalid_argument("triclinic cells: radii must be > 0");

  TriclinicCellResult result;
  result.tetrahedra = voronoi.tetrahedra.size();
  result.degrees_of_freedom.reserve(4 * result.tetrahedra);
  const auto is_contact = [&](const DelaunayTetrahedron& t, int a, int b) {
    const double distance = (Eigen::Vector3d::Map(t.corners[a].data()) - Eigen::Vector3d::Map(t.corners[b].data())).norm();
    return distance <= (1 + options_.contact_tolerance) * (packing.radii[t.particles[a]] + packing.radii[t.particles[b]]);
  };
  for (const DelaunayTetrahedron& t : voronoi.tetrahedra) {
    for (int a = 0; a < 4; ++a) {
      const Eigen::Vector3d apex = Eigen::Vector3d::Map(t.corners[a].data());
      std::array<int, 3> others;
      for (int m = 0, k = 0; m < 4; ++m)
        if (m != a) others[k++] = m;
      if (!corners.empty() && !corners[t.particles[a]]) {
        result.degrees_of_freedom.push_back(not_a_cell);
        continue;
      }
      if (options_.corners == TriclinicCellOptions::Corners::contacts &&
          !(is_contact(t, a, others[0]) && is_contact(t, a, others[1]) && is_contact(t, a, others[2]))) {
        result.degrees_of_freedom.push_back(not_a_cell);
        continue;
      }
      TriclinicCellAngles cell;
      for (int e = 0; e < 3; ++e) {
        const int b = others[e], c = others[(e + 1) % 3];
        cell.angle[e] = angle_between(Eigen::Vector3d::Map(t.corners[b].data()) - apex,
                                      Eigen::Vector3d::Map(t.corners[c].data()) - apex);
        cell.touching[e] = touching_angle(packing.radii[t.particles[a]], packing.radii[t.particles[b]],
                                          packing.radii[t.particles[c]]);
      }
      result.degrees_of_freedom.push_back(static_cast<std::uint8_t>(triclinic_cell_type(cell, options_.angle_tolerance)));
      result.cell_angles.push_back(cell);
    }
  }
  result.fractions = triclinic_fractions(result.cell_angles, options_.angle_tolerance);
  result_ = std::move(result);
  return result_;
}

}  // namespace hardpack
