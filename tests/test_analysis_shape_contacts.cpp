// Contacts of shape packings along the true surfaces: lattices of touching ellipses, spherocylinders
// and dimers with their exact contact counts, rattlers by the d_f + 1 rule and the isostatic count
// d_f N' - d + 1; random packings against an all-pairs, all-images search; spheres unchanged.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <tuple>
#include <vector>

#include "analysis/contact_network.hpp"
#include "analysis/shape_contacts.hpp"
#include "shapes/with_shape.hpp"
#include "test_shapes_support.hpp"

using namespace hardpack;

namespace {

// Every pair image (x_j + shift - x_i for shifts of -1, 0, 1 box lengths per axis) with relative
// surface gap below the tolerance, O(N^2): no cell list, no cutoff.
template <int Dim>
std::set<std::tuple<std::uint32_t, std::uint32_t, long>> all_pairs_contacts(const Packing& packing, double tolerance) {
  std::set<std::tuple<std::uint32_t, std::uint32_t, long>> found;
  shapes::with_shape<Dim>(packing.shape, [&](const auto& shape) {
    for (std::uint32_t i = 0; i < packing.size(); ++i)
      for (std::uint32_t j = i; j < packing.size(); ++j)
        for (int image = 0; image < (Dim == 2 ? 9 : 27); ++image) {
          Vec<Dim> s;
          int rest = image;
          for (int a = 0; a < Dim; ++a, rest /= 3)
            s[a] = packing.position(j)[a] - packing.position(i)[a] + (rest % 3 - 1) * packing.box[a];
          if (i == j && s.squaredNorm() == 0) continue;
          const double r_i = packing.radii[i], r_j = packing.radii[j];
          const double gap = shape.surface_gap(s, r_i, shapes::orientation_of<Dim>(packing, i), r_j,
                                               shapes::orientation_of<Dim>(packing, j)) / (r_i + r_j);
          if (gap < tolerance) found.insert({i, j, std::lround(gap * 1e12)});
        }
  });
  return found;
}

}  // namespace

TEST_CASE("shape contacts: touching ellipses on a lattice have 4 contacts each, below 2 d_f = 6") {
  const double aspect = 1.8;
  // End to end along x (2 aspect r), side by side along y (2 r).
  const Packing packing = testing::aligned_lattice(2, {ShapeKind::ellipse, aspect}, {2 * aspect, 2}, 6, {0});
  const ContactNetwork network = compute_contact_network(packing, {.gap_tolerance = 1e-9});
  CHECK(network.contacts.size() == 2 * packing.size());
  for (const int z : network.coordination) CHECK(z == 4);
  CHECK(network.rattlers == 0);  // 4 = d_f + 1 contacts hold
  CHECK(network.isostatic_contacts == 3 * packing.size() - 2 + 1);
  CHECK(network.backbone_coordination == doctest::Approx(4));
  CHECK(packing.packing_fraction() == doctest::Approx(std::numbers::pi / 4));
  for (const Contact& c : network.contacts) CHECK(std::abs(c.gap) < 1e-14);

  // Rows apart by a relative gap 1e-6 along y: each keeps its 2 end-to-end contacts and is a rattler.
  Packing apart = testing::aligned_lattice(2, {ShapeKind::ellipse, aspect}, {2 * aspect, 2 * (1 + 1e-6)}, 6, {0});
  const ContactNetwork loose = compute_contact_network(apart, {.gap_tolerance = 1e-9});
  CHECK(loose.contacts.size() == apart.size());
  CHECK(loose.rattlers == apart.size());
  // Turned by 90 degrees the same lattice overlaps along y (long axes 2 apart), one pair per particle,
  // and comes apart along x (widths 2 r, 2 aspect r apart).
  Packing turned = testing::aligned_lattice(2, {ShapeKind::ellipse, aspect}, {2 * aspect, 2}, 6, {std::numbers::pi / 2});
  CHECK(find_overlaps(turned, 1e-9).size() == turned.size());
  CHECK(compute_contact_network(turned, {.gap_tolerance = 1e-9}).contacts.size() == turned.size());
}

TEST_CASE("shape contacts: spherocylinders and dimers on lattices, 6 contacts each, and rattlers by d_f + 1") {
  const Eigen::Quaterniond up = Eigen::Quaterniond::Identity();
  const std::vector<double> q = {up.w(), up.x(), up.y(), up.z()};
  for (const ParticleShape shape : {ParticleShape{ShapeKind::spherocylinder, 2.5}, ParticleShape{ShapeKind::dimer, 0.5},
                                    ParticleShape{ShapeKind::dimer, 1.5}}) {
    CAPTURE(shape_kind_name(shape.kind));
    CAPTURE(shape.aspect);
    // Along z the particles touch end to end: length 2 aspect r (spherocylinder), 2 (1 + aspect) r (dimer).
    const double length = shape.kind == ShapeKind::spherocylinder ? 2 * shape.aspect : 2 * (1 + shape.aspect);
    const Packing packing = testing::aligned_lattice(3, shape, {2, 2, length}, 4, q, 1);
    const ContactNetwork network = compute_contact_network(packing, {.gap_tolerance = 1e-9});
    for (const int z : network.coordination) CHECK(z == 6);
    CHECK(network.rattlers == 0);  // 6 = d_f + 1
    CHECK(network.isostatic_contacts == 5 * packing.size() - 3 + 1);
    // Stretched along z by a relative gap 1e-6: 4 contacts each, all rattlers (fewer than 6).
    const Packing stretched = testing::aligned_lattice(3, shape, {2, 2, length * (1 + 1e-6)}, 4, q, 1);
    const ContactNetwork loose = compute_contact_network(stretched, {.gap_tolerance = 1e-9});
    for (const int z : loose.coordination) CHECK(z == 4);
    CHECK(loose.rattlers == stretched.size());
    CHECK(loose.backbone_particles == 0);
  }
}

TEST_CASE("shape contacts: random packings against an all-pairs, all-images search") {
  testing::RandomPairs random(79);
  for (const ParticleShape shape : {ParticleShape{ShapeKind::ellipse, 2.2}, ParticleShape{ShapeKind::dimer, 0.7},
                                    ParticleShape{ShapeKind::spherocylinder, 1.8}, ParticleShape{ShapeKind::dimer, 1.4}}) {
    for (const int dimension : {2, 3}) {
      try {
        validate_shape(shape, dimension);
      } catch (const std::invalid_argument&) {
        continue;
      }
      CAPTURE(shape_kind_name(shape.kind));
      CAPTURE(dimension);
      Packing packing;
      packing.dimension = dimension;
      packing.shape = shape;
      packing.box.assign(dimension, dimension == 2 ? 14.0 : 7.0);
      const int n = dimension == 2 ? 120 : 100;
      for (int k = 0; k < n; ++k) {
        for (int a = 0; a < dimension; ++a) packing.positions.push_back(random.uniform(0, packing.box[a]));
        packing.radii.push_back(random.uniform(0.3, 0.6));
        if (dimension == 2) {
          packing.orientations.push_back(random.angle());
        } else {
          const Eigen::Quaterniond q = random.rotation();
          packing.orientations.insert(packing.orientations.end(), {q.w(), q.x(), q.y(), q.z()});
        }
      }
      const double tolerance = 0.2;
      const ContactNetwork network = compute_contact_network(packing, {.gap_tolerance = tolerance});
      std::set<std::tuple<std::uint32_t, std::uint32_t, long>> found;
      for (const Contact& c : network.contacts) found.insert({c.i, c.j, std::lround(c.gap * 1e12)});
      const auto expected = dimension == 2 ? all_pairs_contacts<2>(packing, tolerance) : all_pairs_contacts<3>(packing, tolerance);
      CHECK(found.size() == network.contacts.size());
      CHECK(found == expected);
      CHECK(expected.size() > static_cast<std::size_t>(n) / 2);  // overlaps and near pairs both occur
    }
  }
}

TEST_CASE("shape contacts: refused with walls or mismatched orientations; spheres keep their relative gaps") {
  Packing packing = testing::aligned_lattice(2, {ShapeKind::ellipse, 1.5}, {3, 2}, 3, {0});
  packing.orientations.pop_back();
  CHECK_THROWS_AS(compute_contact_network(packing, {}), std::invalid_argument);
  packing.orientations.push_back(0);
  packing.boundary.periodic = {1, 0, 1};
  CHECK_THROWS_AS(compute_contact_network(packing, {}), std::invalid_argument);

  // Spheres: the same lattice as disks of radius 1, touching along y only.
  Packing disks = testing::aligned_lattice(2, {}, {3, 2}, 3, {});
  const ContactNetwork network = compute_contact_network(disks, {.gap_tolerance = 1e-9});
  CHECK(network.contacts.size() == disks.size());
  CHECK(network.rattlers == disks.size());  // 2 contacts < d + 1 = 3
}
