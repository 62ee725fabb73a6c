// The boundary's geometry against hand-computed values: clearances, penetration, wall contacts and
// their normals, container volumes, minimum images along periodic axes only, and the checks.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/boundary.hpp"
#include "core/packing.hpp"

using namespace hardpack;

namespace {

Boundary walled_along(std::initializer_list<int> axes) {
  Boundary boundary;
  for (int a : axes) boundary.periodic[a] = false;
  return boundary;
}

Boundary cylinder(int axis, double radius, bool periodic_along_axis) {
  Boundary boundary;
  boundary.periodic = {false, false, false};
  boundary.periodic[axis] = periodic_along_axis;
  boundary.container = Container{Container::Shape::cylinder, axis, radius};
  return boundary;
}

}  // namespace

TEST_CASE("boundary: a fully periodic box has no walls and folds every axis") {
  const Boundary boundary;
  const std::vector<double> box{4, 5, 6};
  CHECK(boundary.fully_periodic(3));
  const double x[3] = {0.1, 0.1, 0.1};
  CHECK(std::isinf(boundary.clearance(box, x)));
  CHECK(boundary.wall_contacts(box, x, 1.0, 1.0).empty());
  CHECK(boundary.container_volume(box) == 120);
  double s[3] = {3.5, -3, 1};
  boundary.minimum_image(box, s);
  CHECK(s[0] == -0.5);
  CHECK(s[1] == 2);
  CHECK(s[2] == 1);
}

TEST_CASE("boundary: planar walls along z only") {
  const Boundary boundary = walled_along({2});
  const std::vector<double> box{4, 4, 10};
  CHECK_FALSE(boundary.fully_periodic(3));
  CHECK(boundary.has_planar_walls(2));
  CHECK_FALSE(boundary.has_planar_walls(0));
  const double low[3] = {3.9, 0.1, 0.5};
  CHECK(boundary.clearance(box, low) == 0.5);
  CHECK_FALSE(boundary.penetrates(box, low, 0.5, 0));
  CHECK(boundary.penetrates(box, low, 0.5 + 1e-12, 0));
  CHECK_FALSE(boundary.penetrates(box, low, 0.5 + 1e-12, 1e-9));
  const WallContacts contacts = boundary.wall_contacts(box, low, 0.5, 1e-9);
  REQUIRE(contacts.size() == 1);
  CHECK(contacts[0].wall == 4);
  CHECK(wall_name(contacts[0].wall) == "z_low");
  CHECK(contacts[0].normal == std::array<double, 3>{0, 0, 1});
  CHECK(contacts[0].relative_gap == 0);
  const double high[3] = {1, 1, 9.25};
  const WallContacts top = boundary.wall_contacts(box, high, 0.5, 0.6);
  REQUIRE(top.size() == 1);
  CHECK(top[0].wall == 5);
  CHECK(top[0].normal == std::array<double, 3>{0, 0, -1});
  CHECK(top[0].relative_gap == 0.5);
  // Separations along z are never folded.
  double s[3] = {3, 3, 9};
  boundary.minimum_image(box, s);
  CHECK(s[0] == -1);
  CHECK(s[2] == 9);
  double x[3] = {4, -1, 11};
  boundary.wrap(box, x);
  CHECK(x[0] == 0);
  CHECK(x[1] == 3);
  CHECK(x[2] == 11);
}

TEST_CASE("boundary: a particle touching both walls of a thin walled axis has two contacts") {
  const Boundary boundary = walled_along({0, 1});
  const std::vector<double> box{1, 3};
  const double x[2] = {0.5, 1.5};
  const WallContacts contacts = boundary.wall_contacts(box, x, 0.5, 1e-12);
  REQUIRE(contacts.size() == 2);
  CHECK(wall_name(contacts[0].wall) == "x_low");
  CHECK(wall_name(contacts[1].wall) == "x_high");
}

TEST_CASE("boundary: a cylinder along z of radius 3 in a 10 x 8 x 5 box") {
  const Boundary boundary = cylinder(2, 3, true);
  const std::vector<double> box{10, 8, 5};
  REQUIRE_NOTHROW(check_boundary(boundary, box));
  CHECK(boundary.container_bounds(0));
  CHECK(boundary.container_bounds(1));
  CHECK_FALSE(boundary.container_bounds(2));
  // The box's planes along x and y are outside the cylinder: not walls.
  CHECK_FALSE(boundary.has_planar_walls(0));
  CHECK(boundary.container_volume(box) == doctest::Approx(std::numbers::pi * 9 * 5).epsilon(1e-15));
  // Centre (5, 4); a point at (5 + 1.5, 4 + 2) is 2.5 from the axis: clearance 0.5, normal -(0.6, 0.8).
  const double x[3] = {6.5, 6, 0.01};
  CHECK(boundary.clearance(box, x) == doctest::Approx(0.5).epsilon(1e-15));
  const WallContacts contacts = boundary.wall_contacts(box, x, 0.5, 1e-9);
  REQUIRE(contacts.size() == 1);
  CHECK(contacts[0].wall == container_wall);
  CHECK(contacts[0].normal[0] == doctest::Approx(-0.6).epsilon(1e-15));
  CHECK(contacts[0].normal[1] == doctest::Approx(-0.8).epsilon(1e-15));
  CHECK(contacts[0].normal[2] == 0);
  // Periodic along its axis: no floor.
  CHECK(boundary.wall_contacts(box, x, 0.4, 0.3).size() == 1);
  // A closed can: the floor at z = 0 counts too, and the clearance is the nearest of the two.
  const Boundary can = cylinder(2, 3, false);
  CHECK(can.has_planar_walls(2));
  CHECK(can.clearance(box, x) == 0.01);
  const WallContacts both = can.wall_contacts(box, x, 0.5, 1e-9);
  REQUIRE(both.size() == 2);
  CHECK(both[0].wall == 4);
  CHECK(both[1].wall == container_wall);
  // Outside: negative clearance.
  const double outside[3] = {9, 4, 2};
  CHECK(boundary.clearance(box, outside) == -1);
}

TEST_CASE("boundary: a sphere and a disk") {
  Boundary sphere;
  sphere.periodic = {false, false, false};
  sphere.container = Container{Container::Shape::sphere, 2, 2};
  const std::vector<double> cube{4, 4, 4};
  REQUIRE_NOTHROW(check_boundary(sphere, cube));
  CHECK(sphere.container_volume(cube) == doctest::Approx(4.0 / 3 * std::numbers::pi * 8).epsilon(1e-15));
  const double x[3] = {2, 2, 3.5};
  CHECK(sphere.clearance(cube, x) == 0.5);
  const WallContacts contacts = sphere.wall_contacts(cube, x, 0.5, 0);
  CHECK(contacts.empty());  // gap exactly 0 is not below 0
  const WallContacts touching = sphere.wall_contacts(cube, x, 0.5, 1e-12);
  REQUIRE(touching.size() == 1);
  CHECK(touching[0].normal == std::array<double, 3>{0, 0, -1});
  // The centre has no normal: no contact, for any particle that fits.
  const double centre[3] = {2, 2, 2};
  CHECK(sphere.wall_contacts(cube, centre, 1.9, 0.1).empty());
  const std::vector<double> square{4, 4};
  CHECK(sphere.container_volume(square) == doctest::Approx(std::numbers::pi * 4).epsilon(1e-15));
}

TEST_CASE("boundary: the packing fraction uses the container's volume") {
  Packing packing;
  packing.dimension = 2;
  packing.box = {4, 4};
  packing.positions = {2, 2};
  packing.radii = {1};
  CHECK(packing.packing_fraction() == doctest::Approx(std::numbers::pi / 16).epsilon(1e-15));
  packing.boundary.periodic = {false, false, true};
  packing.boundary.container = Container{Container::Shape::sphere, 2, 2};
  CHECK(packing.packing_fraction() == doctest::Approx(0.25).epsilon(1e-15));
  scale_lengths(packing, 2);
  CHECK(packing.boundary.container->radius == 4);
  CHECK(packing.packing_fraction() == doctest::Approx(0.25).epsilon(1e-15));
}

TEST_CASE("boundary: check_boundary refuses what cannot be built") {
  const std::vector<double> box{10, 8, 5};
  CHECK_THROWS_WITH_AS(check_boundary(cylinder(2, 4.5, true), box), doctest::Contains("larger than the box along y"),
                       std::invalid_argument);
  Boundary periodic_cross_section = cylinder(2, 3, true);
  periodic_cross_section.periodic[0] = true;
  CHECK_THROWS_WITH_AS(check_boundary(periodic_cross_section, box), doctest::Contains("along x, which must then be walled"),
                       std::invalid_argument);
  Boundary disk_cylinder;
  disk_cylinder.periodic = {false, false, false};
  disk_cylinder.container = Container{Container::Shape::cylinder, 2, 1};
  CHECK_THROWS_WITH_AS(check_boundary(disk_cylinder, std::vector<double>{4, 4}), doctest::Contains("needs a 3D box"),
                       std::invalid_argument);
  CHECK_THROWS_AS(check_boundary(cylinder(2, 0, true), box), std::invalid_argument);
  CHECK_NOTHROW(check_boundary(cylinder(2, 4, true), box));  // exactly fits along y
}
