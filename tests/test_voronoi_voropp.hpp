#pragma once
// Radical Voronoi cells of a 3D packing by Voro++ (rectangular container_poly, the box as its bounds,
// periodic along the packing's periodic axes; its polydisperse container is the radical tessellation),
// the reference for the tests and the benchmark. A container is Voro++'s wall_cylinder or wall_sphere
// through the box centre. Voro++'s triclinic periodic container is avoided: it has been seen to drop
// cells.
#include <cmath>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>
#include <voro++/voro++.hh>

#include "core/packing.hpp"

namespace voronoi_test {

struct VoroppFace {
  int neighbour;  // negative for a wall: -1 ... -6 the box's planes, -99 a container
  double area;
};

struct VoroppCells {
  std::vector<double> volume;
  std::vector<std::vector<VoroppFace>> faces;
};

inline VoroppCells voropp_cells(const hardpack::Packing& p) {
  // About five particles per block, Voro++'s recommendation.
  const double block = std::cbrt(5 * p.box_volume() / p.size());
  int blocks[3];
  for (int k = 0; k < 3; ++k) blocks[k] = std::max(1, static_cast<int>(p.box[k] / block));
  const auto& periodic = p.boundary.periodic;
  voro::container_poly container(0, p.box[0], 0, p.box[1], 0, p.box[2], blocks[0], blocks[1], blocks[2], periodic[0],
                                 periodic[1], periodic[2], 8);
  std::optional<voro::wall_cylinder> cylinder;
  std::optional<voro::wall_sphere> sphere;
  if (const auto& c = p.boundary.container) {
    const double x = p.box[0] / 2, y = p.box[1] / 2, z = p.box[2] / 2;
    if (c->shape == hardpack::Container::Shape::cylinder) {
      cylinder.emplace(x, y, z, c->axis == 0, c->axis == 1, c->axis == 2, c->radius);
      container.add_wall(*cylinder);
    } else {
      sphere.emplace(x, y, z, c->radius);
      container.add_wall(*sphere);
    }
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    container.put(static_cast<int>(i), p.position(i)[0], p.position(i)[1], p.position(i)[2], p.radii[i]);

  VoroppCells cells;
  cells.volume.assign(p.size(), 0.0);
  cells.faces.resize(p.size());
  voro::c_loop_all loop(container);
  voro::voronoicell_neighbor cell;
  std::vector<int> neighbours;
  std::vector<double> areas;
  if (loop.start()) do {
      if (!container.compute_cell(cell, loop)) continue;
      const int i = loop.pid();
      cells.volume[i] = cell.volume();
      cell.neighbors(neighbours);
      cell.face_areas(areas);
      for (std::size_t f = 0; f < neighbours.size(); ++f) cells.faces[i].push_back({neighbours[f], areas[f]});
    } while (loop.inc());
  return cells;
}

}  // namespace voronoi_test
