// Radical cells bounded by walls and containers, cell by cell against independent constructions: in
// 3D Voro++ (container_poly with the packing's periodic flags and the box as its bounds, wall_cylinder,
// wall_sphere), in 2D a brute-force cut of the box by every other disk's radical line and the
// container's tangent line; and exact lattices between walls. Links libvoro++.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <boost/random/uniform_real_distribution.hpp>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

#include "core/geometry.hpp"
#include "core/random.hpp"
#include "test_voronoi_voropp.hpp"
#include "voronoi/orientational_free_volume.hpp"
#include "voronoi/radical_voronoi.hpp"

using hardpack::Boundary;
using hardpack::Container;
using hardpack::Packing;
using hardpack::RadicalVoronoi;
using hardpack::VoronoiResult;

namespace {

// Random sequential addition inside a bounded box: radii uniform on [1, radius_ratio], largest first,
// each centre uniform in the box until the sphere clears the walls and every sphere placed before.
Packing random_bounded_packing(int dimension, const Boundary& boundary, const std::vector<double>& box, std::size_t n,
                               double radius_ratio, std::uint64_t seed) {
  Packing p;
  p.dimension = dimension;
  p.boundary = boundary;
  p.box = box;
  auto radius_engine = hardpack::make_engine(seed, hardpack::RandomStream::radii);
  boost::random::uniform_real_distribution<double> radius(1.0, radius_ratio);
  p.radii.resize(n);
  for (double& r : p.radii) r = radius(radius_engine);
  std::sort(p.radii.begin(), p.radii.end(), std::greater<>());
  auto position_engine = hardpack::make_engine(seed, hardpack::RandomStream::positions);
  p.positions.resize(n * dimension);
  for (std::size_t i = 0; i < n; ++i) {
    double* x = p.positions.data() + i * dimension;
    for (long attempt = 0;; ++attempt) {
      if (attempt > 10000000) throw std::runtime_error("random_bounded_packing: too dense");
      for (int k = 0; k < dimension; ++k) x[k] = boost::random::uniform_real_distribution<double>(0, box[k])(position_engine);
      if (boundary.penetrates(box, x, p.radii[i], 0)) continue;
      bool overlaps = false;
      for (std::size_t j = 0; j < i && !overlaps; ++j) {
        std::array<double, 3> s{};
        for (int k = 0; k < dimension; ++k) s[k] = x[k] - p.position(j)[k];
        boundary.minimum_image(box, s.data());
        double squared = 0;
        for (int k = 0; k < dimension; ++k) squared += s[k] * s[k];
        overlaps = squared < (p.radii[i] + p.radii[j]) * (p.radii[i] + p.radii[j]);
      }
      if (!overlaps) break;
    }
  }
  return p;
}

double particle_volume(const Packing& p) {
  double v = 0;
  for (double r : p.radii) v += hardpack::ball_volume(p.dimension, r);
  return v;
}

// A wall id as Voro++ numbers it: -1 ... -6 for the planes x_low ... z_high, -99 for a container.
int voropp_wall(int wall) { return wall == hardpack::container_wall ? -99 : -(wall + 1); }

struct Comparison {
  double largest_volume_difference = 0;  // relative
  double largest_area_difference = 0;    // relative to the cell's area scale
  double total_volume = 0, reference_total_volume = 0;
};

// Every cell's volume, its number of faces (walls included) and its neighbours with their face areas
// (walls apart, by wall) against Voro++'s.
Comparison compare_with_voropp(const Packing& p) {
  const auto start = std::chrono::steady_clock::now();
  RadicalVoronoi voronoi;
  const VoronoiResult& r = voronoi.compute(p);
  const double ours = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto reference = voronoi_test::voropp_cells(p);
  const double area_scale = std::pow(p.box_volume() / p.size(), 2.0 / 3);
  const double smallest_area = 1e-6 * area_scale;
  Comparison c;
  for (std::size_t i = 0; i < p.size(); ++i) {
    CAPTURE(i);
    c.total_volume += r.volume[i];
    c.reference_total_volume += reference.volume[i];
    c.largest_volume_difference = std::max(c.largest_volume_difference, std::abs(r.volume[i] / reference.volume[i] - 1));
    std::map<int, double> theirs, found;  // by neighbour (a wall: Voro++'s negative id)
    for (const auto& f : reference.faces[i])
      if (f.area > smallest_area) theirs[f.neighbour] += f.area;
    for (std::uint32_t f = r.face_offsets[i]; f < r.face_offsets[i + 1]; ++f)
      if (r.faces[f].area > smallest_area) found[static_cast<int>(r.faces[f].neighbour)] += r.faces[f].area;
    for (std::uint32_t f = r.wall_face_offsets[i]; f < r.wall_face_offsets[i + 1]; ++f)
      if (r.wall_faces[f].area > smallest_area) found[voropp_wall(r.wall_faces[f].wall)] += r.wall_faces[f].area;
    REQUIRE(found.size() == theirs.size());
    for (const auto& [neighbour, area] : theirs) {
      CAPTURE(neighbour);
      REQUIRE(found.count(neighbour) == 1);
      c.largest_area_difference = std::max(c.largest_area_difference, std::abs(found[neighbour] - area) / area_scale);
    }
  }
  MESSAGE("N " << p.size() << ": max relative cell volume difference " << c.largest_volume_difference
               << ", max face area difference " << c.largest_area_difference << " x (V/N)^(2/3); ours " << ours
               << " s; sum of cells " << c.total_volume << " (Voro++ " << c.reference_total_volume
               << "), container " << p.boundary.container_volume(p.box));
  CHECK(c.largest_volume_difference < 1e-10);
  CHECK(c.largest_area_difference < 1e-10);
  CHECK(r.total_volume == doctest::Approx(c.reference_total_volume).epsilon(1e-12));
  CHECK(r.mean_reduced_free_volume == doctest::Approx(r.total_volume / particle_volume(p) - 1).epsilon(1e-12));
  return c;
}

Boundary walled(std::array<bool, 3> periodic, std::optional<Container> container = std::nullopt) {
  Boundary b;
  b.periodic = periodic;
  b.container = container;
  return b;
}

// A box (cylinder, sphere) sized so that n spheres of radii uniform on [1, 2] fill `phi` of it.
double mean_ball_volume_3d() { return std::numbers::pi * (16 - 1) / 3; }  // 4/3 pi <r^3>, <r^3> = 15/4

}  // namespace

TEST_CASE("walled box, every axis walled: cells equal Voro++'s and tile the box") {
  const double side = std::cbrt(500 * mean_ball_volume_3d() / 0.3);
  const Packing p = random_bounded_packing(3, walled({false, false, false}), {side, side, side}, 500, 2.0, 21);
  const Comparison c = compare_with_voropp(p);
  CHECK(c.total_volume == doctest::Approx(p.box_volume()).epsilon(1e-12));
}

TEST_CASE("slab walled along z, periodic along x and y: cells equal Voro++'s and tile the box") {
  const double side = std::cbrt(600 * mean_ball_volume_3d() / 0.3 / 0.5);
  const Packing p = random_bounded_packing(3, walled({true, true, false}), {side, side, side / 2}, 600, 2.0, 22);
  const Comparison c = compare_with_voropp(p);
  CHECK(c.total_volume == doctest::Approx(p.box_volume()).epsilon(1e-12));
}

TEST_CASE("a bed at the bottom of a tall box: cells reaching the lid equal Voro++'s") {
  // A walled box's spheres, the box then made four times taller: the top spheres' cells reach the
  // lid far above, so the certificate widens the images along each axis on its own (periodic along
  // x and y; second case walled on every axis).
  for (const std::array<bool, 3> periodic : {std::array<bool, 3>{true, true, false}, std::array<bool, 3>{false, false, false}}) {
    const double side = std::cbrt(400 * mean_ball_volume_3d() / 0.3 / 0.5);
    Packing p = random_bounded_packing(3, walled(periodic), {side, side, side / 2}, 400, 2.0, 26);
    p.box[2] *= 4;
    const Comparison c = compare_with_voropp(p);
    CHECK(c.total_volume == doctest::Approx(p.box_volume()).epsilon(1e-12));
  }
}

TEST_CASE("cylinder, periodic along its axis: cells cut by tangent planes equal Voro++'s") {
  // pi R^2 (3R) = n <v> / phi.
  const double radius = std::cbrt(600 * mean_ball_volume_3d() / 0.3 / (3 * std::numbers::pi));
  const Packing p = random_bounded_packing(3, walled({false, false, true}, Container{Container::Shape::cylinder, 2, radius}),
                                           {2 * radius, 2 * radius, 3 * radius}, 600, 2.0, 23);
  const Comparison c = compare_with_voropp(p);
  CHECK(c.total_volume > p.boundary.container_volume(p.box));
}

TEST_CASE("closed cylinder along x, in a box wider than it: cells cut by tangent planes equal Voro++'s") {
  const double radius = std::cbrt(500 * mean_ball_volume_3d() / 0.3 / (3 * std::numbers::pi));
  const Packing p =
      random_bounded_packing(3, walled({false, false, false}, Container{Container::Shape::cylinder, 0, radius}),
                             {3 * radius, 2.4 * radius, 2 * radius}, 500, 2.0, 24);
  const Comparison c = compare_with_voropp(p);
  CHECK(c.total_volume > p.boundary.container_volume(p.box));
}

TEST_CASE("sphere: cells cut by tangent planes equal Voro++'s") {
  const double radius = std::cbrt(800 * mean_ball_volume_3d() / 0.3 / (4 * std::numbers::pi / 3));
  const Packing p = random_bounded_packing(3, walled({false, false, false}, Container{Container::Shape::sphere, 2, radius}),
                                           {2 * radius, 2 * radius, 2 * radius}, 800, 2.0, 25);
  const Comparison c = compare_with_voropp(p);
  CHECK(c.total_volume > p.boundary.container_volume(p.box));
}

TEST_CASE("simple cubic crystal between walls: every cell is the unit cube, walls included") {
  // 4 x 4 x 5 spheres of radius 1/2 at half-integer positions; walled along z (and, second case,
  // along every axis): the walls are the cubes' outer faces.
  for (const std::array<bool, 3> periodic : {std::array<bool, 3>{true, true, false}, std::array<bool, 3>{false, false, false}}) {
    Packing p;
    p.dimension = 3;
    p.boundary.periodic = periodic;
    p.box = {4, 4, 5};
    for (int z = 0; z < 5; ++z)
      for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
          p.positions.insert(p.positions.end(), {x + 0.5, y + 0.5, z + 0.5});
          p.radii.push_back(0.5);
        }
    RadicalVoronoi voronoi({.tetrahedra = true});
    const VoronoiResult& r = voronoi.compute(p);
    CHECK(r.total_volume == doctest::Approx(80).epsilon(1e-13));
    // The tetrahedra, none with a mirror image, tile the centres' hull: along a walled axis from the
    // first layer to the last (L - 1), along a periodic one the whole length.
    double hull = 1, tetrahedra = 0;
    for (int k = 0; k < 3; ++k) hull *= periodic[k] ? p.box[k] : p.box[k] - 1;
    for (const auto& t : r.tetrahedra) {
      const auto edge = [&](int m, int k) { return t.corners[m][k] - t.corners[0][k]; };
      tetrahedra += (edge(1, 0) * (edge(2, 1) * edge(3, 2) - edge(2, 2) * edge(3, 1)) -
                     edge(1, 1) * (edge(2, 0) * edge(3, 2) - edge(2, 2) * edge(3, 0)) +
                     edge(1, 2) * (edge(2, 0) * edge(3, 1) - edge(2, 1) * edge(3, 0))) / 6;
    }
    CHECK(tetrahedra == doctest::Approx(hull).epsilon(1e-12));
    for (std::size_t i = 0; i < p.size(); ++i) {
      CAPTURE(i);
      CHECK(r.volume[i] == doctest::Approx(1).epsilon(1e-13));
      int walls = 0;
      for (int k = 0; k < 3; ++k) {
        const double x = p.position(i)[k];
        if (!periodic[k]) walls += (x < 1) + (x > p.box[k] - 1);
      }
      REQUIRE(r.face_count(i) + r.wall_face_count(i) == 6);
      CHECK(r.wall_face_count(i) == walls);
      for (std::uint32_t f = r.face_offsets[i]; f < r.face_offsets[i + 1]; ++f)
        CHECK(r.faces[f].area == doctest::Approx(1).epsilon(1e-13));
      for (std::uint32_t f = r.wall_face_offsets[i]; f < r.wall_face_offsets[i + 1]; ++f) {
        const auto& wall = r.wall_faces[f];
        CHECK(wall.area == doctest::Approx(1).epsilon(1e-13));
        CHECK(wall.distance == doctest::Approx(0.5).epsilon(1e-13));
        // The wall's outward normal is along its own axis, towards its side.
        CHECK(wall.normal[wall.wall / 2] == (wall.wall % 2 == 0 ? -1.0 : 1.0));
      }
      // The orientational free volume's boundary distance sees the walls: along +z, 1/2 everywhere.
      const double up[3] = {0, 0, 1};
      CHECK(hardpack::cell_boundary_distance(p, r, i, up) == doctest::Approx(0.5).epsilon(1e-13));
    }
  }
}

// ---- 2D: against a brute-force cut ----

namespace {

using Point2 = std::array<double, 2>;

// The cell of disk i relative to its centre, cut from a large rectangle by half-planes
// {v : v . s <= c}, each edge labelled by the half-plane (neighbour >= 0, or a wall -1 - id) that made it.
struct LabelledPolygon {
  std::vector<Point2> corners;
  std::vector<int> labels;  // edge k from corners[k] to corners[k + 1]

  void cut(const Point2& s, double c, int label) {
    LabelledPolygon out;
    const std::size_t m = corners.size();
    for (std::size_t k = 0; k < m; ++k) {
      const Point2 &a = corners[k], &b = corners[(k + 1) % m];
      const double ea = a[0] * s[0] + a[1] * s[1] - c, eb = b[0] * s[0] + b[1] * s[1] - c;
      const auto crossing = [&] {
        const double t = ea / (ea - eb);
        return Point2{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])};
      };
      if (ea <= 0) {
        out.corners.push_back(a);
        out.labels.push_back(labels[k]);
        if (eb > 0) {
          out.corners.push_back(crossing());
          out.labels.push_back(label);
        }
      } else if (eb <= 0) {
        out.corners.push_back(crossing());
        out.labels.push_back(labels[k]);
      }
    }
    *this = std::move(out);
  }
  double area() const {
    double twice = 0;
    for (std::size_t k = 0; k < corners.size(); ++k) {
      const Point2 &a = corners[k], &b = corners[(k + 1) % corners.size()];
      twice += a[0] * b[1] - a[1] * b[0];
    }
    return twice / 2;
  }
  std::map<int, double> lengths() const {
    std::map<int, double> by_label;
    for (std::size_t k = 0; k < corners.size(); ++k) {
      const Point2 &a = corners[k], &b = corners[(k + 1) % corners.size()];
      by_label[labels[k]] += std::hypot(b[0] - a[0], b[1] - a[1]);
    }
    return by_label;
  }
};

LabelledPolygon brute_force_cell(const Packing& p, std::size_t i) {
  const double* x = p.position(i);
  // The box along walled axes (its planes labelled as walls), two box lengths along periodic ones.
  std::array<double, 2> low{}, high{};
  for (int k = 0; k < 2; ++k) {
    low[k] = p.boundary.periodic[k] ? -p.box[k] : -x[k];
    high[k] = p.boundary.periodic[k] ? p.box[k] : p.box[k] - x[k];
  }
  LabelledPolygon cell{{{low[0], low[1]}, {high[0], low[1]}, {high[0], high[1]}, {low[0], high[1]}}, {-3, -2, -4, -1}};
  const double r_i = p.radii[i];
  for (std::size_t j = 0; j < p.size(); ++j)
    for (int nx = -1; nx <= 1; ++nx)
      for (int ny = -1; ny <= 1; ++ny) {
        if ((nx != 0 && !p.boundary.periodic[0]) || (ny != 0 && !p.boundary.periodic[1])) continue;
        if (j == i && nx == 0 && ny == 0) continue;
        const Point2 s{p.position(j)[0] + nx * p.box[0] - x[0], p.position(j)[1] + ny * p.box[1] - x[1]};
        cell.cut(s, (s[0] * s[0] + s[1] * s[1] + r_i * r_i - p.radii[j] * p.radii[j]) / 2, static_cast<int>(j));
      }
  if (const auto nearest = p.boundary.nearest_container_point(p.box, x)) {
    // The disk's tangent line at the point nearest the centre: outward normal, at the distance to it.
    cell.cut({-nearest->inward_normal[0], -nearest->inward_normal[1]}, nearest->distance, -1 - hardpack::container_wall);
  }
  return cell;
}

void compare_with_brute_force(const Packing& p) {
  RadicalVoronoi voronoi;
  const VoronoiResult& r = voronoi.compute(p);
  const double length_scale = std::sqrt(p.box_volume() / p.size());
  const double shortest = 1e-6 * length_scale;
  double largest_area_difference = 0, largest_length_difference = 0, total = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    CAPTURE(i);
    const LabelledPolygon cell = brute_force_cell(p, i);
    total += cell.area();
    largest_area_difference = std::max(largest_area_difference, std::abs(r.volume[i] / cell.area() - 1));
    std::map<int, double> expected, found;
    for (const auto& [label, length] : cell.lengths())
      if (length > shortest) expected[label] = length;
    for (std::uint32_t f = r.face_offsets[i]; f < r.face_offsets[i + 1]; ++f)
      if (r.faces[f].area > shortest) found[static_cast<int>(r.faces[f].neighbour)] += r.faces[f].area;
    for (std::uint32_t f = r.wall_face_offsets[i]; f < r.wall_face_offsets[i + 1]; ++f)
      if (r.wall_faces[f].area > shortest) found[-1 - r.wall_faces[f].wall] += r.wall_faces[f].area;
    REQUIRE(found.size() == expected.size());
    for (const auto& [label, length] : expected) {
      CAPTURE(label);
      REQUIRE(found.count(label) == 1);
      largest_length_difference = std::max(largest_length_difference, std::abs(found[label] - length) / length_scale);
    }
  }
  MESSAGE("N " << p.size() << ": max relative cell area difference " << largest_area_difference
               << ", max edge length difference " << largest_length_difference << " x sqrt(A/N); sum of cells " << total
               << ", container " << p.boundary.container_volume(p.box));
  CHECK(largest_area_difference < 1e-10);
  CHECK(largest_length_difference < 1e-10);
  CHECK(r.total_volume == doctest::Approx(total).epsilon(1e-12));
}

constexpr double mean_disk_area = std::numbers::pi * 7 / 3;  // pi <r^2>, r uniform on [1, 2]

}  // namespace

TEST_CASE("2D walled square: cells equal the brute-force cut and tile the box") {
  const double side = std::sqrt(400 * mean_disk_area / 0.3);
  const Packing p = random_bounded_packing(2, walled({false, false, true}), {side, side}, 400, 2.0, 31);
  compare_with_brute_force(p);
}

TEST_CASE("2D channel, periodic along x, walled along y: cells equal the brute-force cut") {
  const double side = std::sqrt(400 * mean_disk_area / 0.3 / 0.5);
  const Packing p = random_bounded_packing(2, walled({true, false, true}), {side, side / 2}, 400, 2.0, 32);
  compare_with_brute_force(p);
}

TEST_CASE("2D disk container: cells cut by tangent lines equal the brute-force cut") {
  const double radius = std::sqrt(400 * mean_disk_area / 0.3 / std::numbers::pi);
  const Packing p = random_bounded_packing(2, walled({false, false, true}, Container{Container::Shape::sphere, 2, radius}),
                                           {2 * radius, 2.2 * radius}, 400, 2.0, 33);
  compare_with_brute_force(p);
}

TEST_CASE("a centre outside the walls is refused") {
  Packing p;
  p.dimension = 2;
  p.boundary.periodic = {false, false, true};
  p.box = {4, 4};
  p.positions = {1, 1, 4.5, 2};
  p.radii = {0.5, 0.5};
  CHECK_THROWS_WITH_AS(RadicalVoronoi().compute(p), doctest::Contains("particle 1"), std::invalid_argument);
}
