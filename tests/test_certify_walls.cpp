// The jamming certificate with walls as fixed bodies, on packings whose answer is known by hand:
// - a triangular disk crystal periodic along x between two flat walls touching its outer rows, and
//   FCC with (100) faces on walls along z: jammed, every particle a backbone particle, the counts
//   (pairs, wall contacts, d N - f + 1 with f the free translations) as counted by hand;
// - the same crystals with the upper wall moved away by 1e-3 diameters: nothing holds them down,
//   and the collective program lifts layers by the bound (not jammed);
// - a pyramid of three disks in a box just wide enough, pressed by the lid: the forces' ratios are
//   fixed by statics (floor = lid / 2 per disk, the upper contacts lid / sqrt 3, side wall = bottom
//   pair force + upper contact / 2), whichever self-stress the certificate picks, and the mean
//   stress by Love's formula with the walls' levers equals the walls' pressures (static balance);
// - a square crystal between walls along y: the rows still slide along x (not jammed), and a disk
//   in a disk container with a ring of neighbours: the rotation of the ring is removed, not floppy.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "analysis/force_network.hpp"
#include "certify/jamming_certificate.hpp"
#include "certify/rigid_motion_gauge.hpp"
#include "support/lattices.hpp"

using namespace hardpack;

namespace {

JammingCertificate certify(const Packing& packing, const JammingCertificateOptions& options = {}) {
  const JammingCertificate c = certify_jamming(packing, options);
  MESSAGE(packing.dimension << "D N = " << packing.size() << ": " << c.verdict_text << " (" << c.reason
                            << "), pairs " << c.network.backbone_contacts << ", walls "
                            << c.network.backbone_wall_contacts << ", isostatic " << c.network.isostatic_contacts
                            << ", residual " << c.force_balance.residual_per_contact << ", method "
                            << c.collective_method);
  return c;
}

// A triangular crystal of `rows` rows of nx disks (radius 1/2, spacing 1), periodic along x, the
// outer rows touching flat walls at y = 0 and y = L_y (plus `gap`).
Packing triangular_between_walls(int nx, int rows, double gap) {
  Packing p;
  p.dimension = 2;
  const double row_height = std::sqrt(3.0) / 2;
  p.box = {static_cast<double>(nx), 1 + (rows - 1) * row_height + gap};
  p.boundary.periodic = {true, false, true};
  for (int k = 0; k < rows; ++k)
    for (int i = 0; i < nx; ++i) {
      p.positions.push_back(i + (k % 2) * 0.5 + 0.25);
      p.positions.push_back(0.5 + k * row_height);
      p.radii.push_back(0.5);
    }
  return p;
}

// FCC (lattice constant 1, touching radius sqrt 2 / 4), n x n x layers/2 cells, periodic along x and
// y, its (100) layers z = r, r + 1/2, ... with walls touching the outer ones (the upper one `gap` away).
Packing fcc_between_walls(int n, int layers, double gap) {
  const double r = std::sqrt(2.0) / 4;
  Packing p;
  p.dimension = 3;
  p.box = {static_cast<double>(n), static_cast<double>(n), 2 * r + (layers - 1) * 0.5 + gap};
  p.boundary.periodic = {true, true, false};
  for (int k = 0; k < layers; ++k)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int site = 0; site < 2; ++site) {
          // Layer k holds (0, 0) and (1/2, 1/2) of each cell, shifted by (1/2, 0) on odd layers.
          p.positions.push_back(i + 0.5 * site + 0.5 * (k % 2) + 0.1);
          p.positions.push_back(j + 0.5 * site + 0.1);
          p.positions.push_back(r + 0.5 * k);
          p.radii.push_back(r);
        }
  return p;
}

}  // namespace

TEST_CASE("triangular crystal between flat walls: jammed, the counts by hand") {
  const int nx = 8, rows = 5;
  const JammingCertificate c = certify(triangular_between_walls(nx, rows, 0));
  const std::size_t n = nx * rows;
  CHECK(c.network.rattlers == 0);
  CHECK(c.network.backbone_contacts == n + 2 * nx * (rows - 1));  // along each row, and two to the next row
  CHECK(c.network.backbone_wall_contacts == 2 * nx);
  CHECK(c.network.isostatic_contacts == 2 * n - 1 + 1);  // f = 1: the translation along x
  CHECK(c.forces_balanced);
  CHECK(c.force_balance.residual_per_contact < 1e-12);
  CHECK(c.verdict == JammingVerdict::jammed);
  // The walls carry the rows' load: both walls the same total, and the balance puts it there.
  REQUIRE(c.wall_loads.size() == 2);
  CHECK(c.wall_loads[0].wall == 2);
  CHECK(c.wall_loads[1].wall == 3);
  CHECK(c.wall_loads[0].contacts == nx);
  CHECK(c.wall_loads[0].total_force == doctest::Approx(c.wall_loads[1].total_force).epsilon(1e-9));
  CHECK(c.wall_loads[0].area == nx);
  // sigma_yy over the box, Love's formula with the walls' levers, is the walls' pressure.
  const Packing crystal = triangular_between_walls(nx, rows, 0);
  ForceNetworkAnalysis analysis;
  const ForceNetwork& network = analysis.compute(crystal, contact_force_vectors(crystal, c.force_balance),
                                                 wall_force_vectors(crystal, c.force_balance));
  CHECK(network.stress[3] == doctest::Approx(c.wall_loads[0].pressure).epsilon(1e-12));
  // The gauge holds the x translation only.
  std::vector<std::uint8_t> all(n, 1);
  const RigidMotionGauge gauge = rigid_motion_gauge(triangular_between_walls(nx, rows, 0), all, c.network.coordination);
  REQUIRE(gauge.fixed.size() == 1);
  CHECK(gauge.fixed[0].direction[0] == 1);
}

TEST_CASE("triangular crystal with the upper wall 1e-3 away: nothing holds it down, not jammed") {
  const int nx = 8, rows = 5;
  for (const bool programs_only : {false, true}) {
    JammingCertificateOptions options;
    options.linear_algebra_first = !programs_only;
    const JammingCertificate c = certify(triangular_between_walls(nx, rows, 1e-3), options);
    CHECK(c.network.rattlers == 0);  // the upper row keeps its 4 contacts in the crystal
    CHECK(c.network.backbone_wall_contacts == nx);
    // The rows' own compression balances (periodic along x), but they lift off one another: the
    // program moves rows up by the bound.
    CHECK(c.verdict == JammingVerdict::not_jammed);
    CHECK(c.collective_method == "linear_program");
    CHECK(c.collective.unjammed_particles >= nx);
  }
}

TEST_CASE("FCC with (100) faces on flat walls: jammed; with the upper wall 1e-3 away: not jammed") {
  const int n = 3, layers = 4;
  const std::size_t count = 2 * n * n * layers;
  const JammingCertificate c = certify(fcc_between_walls(n, layers, 0));
  CHECK(c.network.rattlers == 0);
  // In-layer 4 neighbours (2 n^2 per layer), 4 to the next layer per particle of a layer.
  CHECK(c.network.backbone_contacts == 2 * count + 4 * 2 * n * n * (layers - 1));
  CHECK(c.network.backbone_wall_contacts == 2 * 2 * n * n);
  CHECK(c.network.isostatic_contacts == 3 * count - 2 + 1);  // f = 2: the translations along x and y
  CHECK(c.forces_balanced);
  CHECK(c.verdict == JammingVerdict::jammed);

  const JammingCertificate lifted = certify(fcc_between_walls(n, layers, 1e-3));
  CHECK(lifted.verdict == JammingVerdict::not_jammed);
  CHECK(lifted.collective.unjammed_particles >= 2 * n * n);
}

TEST_CASE("three disks pressed by the lid: the wall forces are statics' values") {
  // Two disks on the floor between the side walls, touching each other; the third on top of both,
  // touching the lid. Radius 1.
  Packing p;
  p.dimension = 2;
  const double top = 1 + std::sqrt(3.0);
  p.box = {4, top + 1};
  p.boundary.periodic = {false, false, true};
  p.positions = {1, 1, 3, 1, 2, top};
  p.radii = {1, 1, 1};
  const JammingCertificate c = certify(p);
  CHECK(c.network.rattlers == 0);
  CHECK(c.network.backbone_contacts == 3);
  CHECK(c.network.backbone_wall_contacts == 5);
  CHECK(c.network.isostatic_contacts == 2 * 3 + 1);  // f = 0
  REQUIRE(c.forces_balanced);
  CHECK(c.verdict == JammingVerdict::jammed);
  double lid = 0, floor_left = 0, floor_right = 0, side_left = 0, side_right = 0, bottom_pair = 0, upper_left = 0,
         upper_right = 0;
  const ForceBalance& f = c.force_balance;
  for (std::size_t k = 0; k < f.contacts.size(); ++k) {
    const BackbonePair& contact = f.contacts[k];
    const double force = f.forces[k];
    if (contact.is_wall() && contact.wall == 3) lid = force;
    if (contact.is_wall() && contact.wall == 2) (contact.i == 0 ? floor_left : floor_right) = force;
    if (contact.is_wall() && contact.wall == 0) side_left = force;
    if (contact.is_wall() && contact.wall == 1) side_right = force;
    if (!contact.is_wall() && contact.j == 1) bottom_pair = force;
    if (!contact.is_wall() && contact.j == 2) (contact.i == 0 ? upper_left : upper_right) = force;
  }
  MESSAGE("lid " << lid << ", floor " << floor_left << ", side " << side_left << ", bottom pair " << bottom_pair
                 << ", upper " << upper_left);
  REQUIRE(lid > 0);
  CHECK(floor_left == doctest::Approx(lid / 2).epsilon(1e-9));
  CHECK(floor_right == doctest::Approx(lid / 2).epsilon(1e-9));
  CHECK(upper_left == doctest::Approx(lid / std::sqrt(3.0)).epsilon(1e-9));
  CHECK(upper_right == doctest::Approx(lid / std::sqrt(3.0)).epsilon(1e-9));
  CHECK(side_left == doctest::Approx(bottom_pair + upper_left / 2).epsilon(1e-9));
  CHECK(side_right == doctest::Approx(side_left).epsilon(1e-9));
  // The lid's pressure: its force over its length.
  REQUIRE(c.wall_loads.size() == 4);
  CHECK(c.wall_loads[3].wall == 3);
  CHECK(c.wall_loads[3].pressure == doctest::Approx(lid / 4).epsilon(1e-12));
  // In static balance the mean stress over the box (Love's formula, walls' levers included) equals
  // the walls' traction: sigma_xx the side walls' pressure, sigma_yy the floor's and the lid's.
  ForceNetworkAnalysis analysis;
  const ForceNetwork& network = analysis.compute(p, contact_force_vectors(p, f), wall_force_vectors(p, f));
  CHECK(network.stress[0] == doctest::Approx(c.wall_loads[0].pressure).epsilon(1e-12));
  CHECK(network.stress[3] == doctest::Approx(c.wall_loads[2].pressure).epsilon(1e-12));
  CHECK(network.stress[3] == doctest::Approx(c.wall_loads[3].pressure).epsilon(1e-12));
  CHECK(std::abs(network.stress[1]) < 1e-12);
  CHECK(network.largest_net_force < 1e-12);
}

TEST_CASE("square crystal between flat walls along y: the rows slide along x, not jammed") {
  Packing p = testing::square(6);
  for (std::size_t i = 0; i < p.size(); ++i) p.positions[2 * i + 1] += 0.5;  // rows at y = 1/2, 3/2, ...
  p.boundary.periodic = {true, false, true};
  const JammingCertificate c = certify(p);
  CHECK(c.network.backbone_wall_contacts == 12);
  CHECK(c.verdict == JammingVerdict::not_jammed);
  // Every row but the pinned particle's slides.
  CHECK(c.collective.unjammed_particles == p.size() - 6);
}

TEST_CASE("a hexagonal ring about a disk in a disk container: its rotation is held by the gauge, jammed") {
  // Seven unit disks, a centre and its six neighbours, in a container of radius 3 touching the ring.
  Packing p;
  p.dimension = 2;
  p.box = {6, 6};
  p.boundary.periodic = {false, false, true};
  p.boundary.container = Container{Container::Shape::sphere, 2, 3};
  p.positions = {3, 3};
  for (int k = 0; k < 6; ++k) {
    p.positions.push_back(3 + 2 * std::cos(k * std::numbers::pi / 3));
    p.positions.push_back(3 + 2 * std::sin(k * std::numbers::pi / 3));
  }
  p.radii.assign(7, 1);
  const JammingCertificate c = certify(p);
  CHECK(c.network.rattlers == 0);
  CHECK(c.network.backbone_contacts == 12);
  CHECK(c.network.backbone_wall_contacts == 6);
  CHECK(c.network.isostatic_contacts == 2 * 7 - 1 + 1);  // f = 1: the rotation
  const std::vector<std::uint8_t> all(7, 1);
  const RigidMotionGauge gauge = rigid_motion_gauge(p, all, c.network.coordination);
  REQUIRE(gauge.fixed.size() == 1);
  CHECK(gauge.fixed[0].particle != 0);  // a ring particle: the centre has no lever
  CHECK(c.forces_balanced);
  CHECK(c.verdict == JammingVerdict::jammed);
}
