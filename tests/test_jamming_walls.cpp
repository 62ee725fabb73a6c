// The jamming finish with walls as constraints, from loose random insertions (random sequential
// addition written here, not the library's): bidisperse disks in a box walled along both axes, and
// spheres in a cylinder periodic along its axis. Checked independently of the finish: no pair
// overlaps and no particle crosses a wall, by brute force on the true distances (not the program's
// linearisation); the result is certified jammed; and its backbone holds the isostatic count
// d N' - f + 1 within one, pairs and wall contacts together, f the boundary's free rigid motions
// (0 for the walled box; the cylinder's translation along its axis and its rotation about it). The
// finish may leave free a particle that does not stop the growth (jammed except K): each must have
// its contacts in a half-space, checked on its own normals.
// Periodic packings keep their results: test_jamming_sequential_lp.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <numbers>

#include <boost/random/mersenne_twister.hpp>
#include <boost/random/uniform_01.hpp>

#include "certify/jamming_certificate.hpp"
#include "jamming/gravity_settling.hpp"
#include "jamming/sequential_lp_jamming.hpp"

using namespace hardpack;

namespace {

// Separation along axis a from i to j, folded to the nearest image only along periodic axes.
double separation(const Packing& p, std::size_t i, std::size_t j, int a) {
  double s = p.positions[j * p.dimension + a] - p.positions[i * p.dimension + a];
  if (p.boundary.periodic[a]) s -= p.box[a] * std::round(s / p.box[a]);
  return s;
}

// The smallest |x_i - x_j| / (r_i + r_j) - 1 over all pairs.
double smallest_pair_gap(const Packing& p) {
  double smallest = INFINITY;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      double squared = 0;
      for (int a = 0; a < p.dimension; ++a) squared += std::pow(separation(p, i, j, a), 2);
      smallest = std::min(smallest, std::sqrt(squared) / (p.radii[i] + p.radii[j]) - 1);
    }
  return smallest;
}

// The smallest clearance / r - 1 over all particles and walls: planes of the walled axes the
// container does not bound, the cylinder's surface (axis z, centred in the box).
double smallest_wall_gap(const Packing& p, bool cylinder) {
  double smallest = INFINITY;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double* x = &p.positions[i * p.dimension];
    const double r = p.radii[i];
    if (cylinder) {
      const double rho = std::hypot(x[0] - p.box[0] / 2, x[1] - p.box[1] / 2);
      smallest = std::min(smallest, (p.boundary.container->radius - rho) / r - 1);
    } else {
      for (int a = 0; a < p.dimension; ++a)
        if (!p.boundary.periodic[a]) smallest = std::min({smallest, x[a] / r - 1, (p.box[a] - x[a]) / r - 1});
    }
  }
  return smallest;
}

// Random sequential addition of the radii (largest first) inside the walls, each at a uniform point
// of the box kept when it crosses no wall and overlaps no particle placed before.
Packing random_insertion(Packing p, std::vector<double> radii, bool cylinder, std::uint64_t seed) {
  boost::random::mt19937_64 rng(seed);
  boost::random::uniform_01<double> uniform;
  std::sort(radii.rbegin(), radii.rend());
  for (const double r : radii) {
    for (int attempt = 0;; ++attempt) {
      REQUIRE(attempt < 1000000);
      std::vector<double> x(p.dimension);
      for (int a = 0; a < p.dimension; ++a) x[a] = uniform(rng) * p.box[a];
      Packing trial = p;
      trial.positions.insert(trial.positions.end(), x.begin(), x.end());
      trial.radii.push_back(r);
      Packing alone = trial;
      alone.positions.assign(x.begin(), x.end());
      alone.radii = {r};
      if (smallest_wall_gap(alone, cylinder) < 0) continue;
      bool overlaps = false;
      const std::size_t n = trial.size() - 1;
      for (std::size_t j = 0; j < n && !overlaps; ++j) {
        double squared = 0;
        for (int a = 0; a < p.dimension; ++a) squared += std::pow(separation(trial, n, j, a), 2);
        overlaps = squared < std::pow(r + trial.radii[j], 2);
      }
      if (overlaps) continue;
      p = std::move(trial);
      break;
    }
  }
  return p;
}

// Whether particle i has a direction u with u . n <= 1e-12 for every contact normal n pointing from
// it to a partner or a wall: it can move along u opening every contact. Candidates: minus each
// normal, and the directions perpendicular to one normal (2D) or to two (3D), of both signs.
bool has_free_direction(const std::vector<BackbonePair>& contacts, std::uint32_t i, int d) {
  std::vector<std::array<double, 3>> normals;
  for (const BackbonePair& c : contacts) {
    if (c.i == i) normals.push_back(c.normal);
    if (c.j == i) normals.push_back({-c.normal[0], -c.normal[1], -c.normal[2]});
  }
  std::vector<std::array<double, 3>> candidates;
  for (const auto& n : normals) {
    candidates.push_back({-n[0], -n[1], -n[2]});
    if (d == 2) candidates.push_back({-n[1], n[0], 0}), candidates.push_back({n[1], -n[0], 0});
    if (d == 3)
      for (const auto& m : normals) {
        const std::array<double, 3> u{n[1] * m[2] - n[2] * m[1], n[2] * m[0] - n[0] * m[2], n[0] * m[1] - n[1] * m[0]};
        const double length = std::hypot(u[0], u[1], u[2]);
        if (length < 1e-9) continue;
        candidates.push_back({u[0] / length, u[1] / length, u[2] / length});
        candidates.push_back({-u[0] / length, -u[1] / length, -u[2] / length});
      }
  }
  return std::any_of(candidates.begin(), candidates.end(), [&](const std::array<double, 3>& u) {
    return std::all_of(normals.begin(), normals.end(),
                       [&](const std::array<double, 3>& n) { return u[0] * n[0] + u[1] * n[1] + u[2] * n[2] <= 1e-12; });
  });
}

void check_finish(const Packing& start, bool cylinder, int free_motions) {
  SequentialLpJammingOptions options;
  options.max_programs = 1000;
  const auto begin = std::chrono::steady_clock::now();
  const SequentialLpJamming jammed = jam_by_sequential_lp(start, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  const Packing& p = jammed.packing;
  MESSAGE(p.dimension << "D N = " << p.size() << std::string(cylinder ? " in a cylinder" : " in a walled box") << ": "
                      << jammed.programs << " programs, " << seconds << " s, packing fraction "
                      << start.packing_fraction() << " -> " << p.packing_fraction() << ", last growth "
                      << jammed.last_growth);
  CHECK(jammed.converged);
  CHECK(seconds < 300);
  CHECK(p.packing_fraction() > start.packing_fraction());
  // Independent checks on the true distances: the tangent planes promise no more than round-off.
  CHECK(smallest_pair_gap(p) > -1e-12);
  CHECK(smallest_wall_gap(p, cylinder) > -1e-12);
  CHECK(p.boundary.free_rigid_motions(p.dimension) == free_motions);

  JammingCertificateOptions certificate;
  certificate.contact_tolerance = sequential_lp_contact_tolerance;
  const JammingCertificate c = certify_jamming(p, certificate);
  const ContactNetwork& network = c.network;
  const std::size_t contacts = network.backbone_contacts + network.backbone_wall_contacts;
  MESSAGE("certificate: " << c.verdict_text << " (" << c.reason << "), " << network.rattlers << " rattlers, "
                          << network.backbone_contacts << " pairs + " << network.backbone_wall_contacts
                          << " wall contacts against isostatic " << network.isostatic_contacts << ", method "
                          << c.collective_method);
  // The finish need not hold a particle that does not stop the growth: one whose contacts all lie in
  // a half-space (a disk on the floor between two neighbours, nothing above) passes the d + 1 rule
  // and is free. Each particle the certificate finds unjammed must be one, by its own normals.
  CHECK((c.verdict == JammingVerdict::jammed || c.verdict == JammingVerdict::jammed_except));
  for (std::size_t i = 0; i < p.size(); ++i)
    if (c.collective.unjammed[i]) CHECK(has_free_direction(c.force_balance.contacts, static_cast<std::uint32_t>(i), p.dimension));
  CHECK(network.isostatic_contacts ==
        p.dimension * network.backbone_particles - static_cast<std::size_t>(free_motions) + 1);
  CHECK(contacts + 1 >= network.isostatic_contacts);
  CHECK(contacts <= network.isostatic_contacts + 1);
}

}  // namespace

TEST_CASE("bidisperse disks in a box walled along both axes: jammed by the finish, isostatic") {
  Packing box;
  box.dimension = 2;
  box.box = {24, 24};  // packing fraction 0.40
  box.boundary.periodic = {false, false, true};
  std::vector<double> radii;
  for (int k = 0; k < 200; ++k) radii.push_back(k % 2 ? 0.5 : 0.7);
  const Packing start = random_insertion(box, radii, false, 7);
  check_finish(start, false, 0);
}

TEST_CASE("spheres in a cylinder periodic along its axis: jammed by the finish, isostatic") {
  Packing tube;
  tube.dimension = 3;
  tube.box = {8, 8, 10};
  tube.boundary.periodic = {false, false, true};
  tube.boundary.container = Container{Container::Shape::cylinder, 2, 4};
  std::vector<double> radii(200, 0.5);  // packing fraction 0.28
  for (std::size_t k = 0; k < radii.size(); k += 2) radii[k] = 0.6;
  const Packing start = random_insertion(tube, radii, true, 11);
  check_finish(start, true, 2);
}

TEST_CASE("gravity settling: disks in a walled box come to rest, every weight balanced by its contacts") {
  Packing box;
  box.dimension = 2;
  box.box = {4, 12};
  box.boundary.periodic = {false, false, true};
  SUBCASE("one disk falls to the floor and the floor carries its weight") {
    Packing p = box;
    p.positions = {1.3, 7.2};
    p.radii = {0.5};
    const GravitySettling settled = settle_under_gravity(p);
    CHECK(settled.converged);
    CHECK(settled.packing.positions[1] == doctest::Approx(0.5).epsilon(1e-12));
    double floor = 0;
    for (std::size_t c = 0; c < settled.contacts.size(); ++c)
      if (settled.contacts[c].is_wall() && settled.contacts[c].wall == 2) floor += settled.forces[c];
    CHECK(floor == doctest::Approx(1).epsilon(1e-9));
  }
  SUBCASE("seven disks of two sizes: at rest, supported, balanced, overlap-free") {
    Packing p = box;
    const std::vector<double> radii{0.5, 0.7, 0.5, 0.7, 0.5, 0.6, 0.5};
    for (std::size_t k = 0; k < radii.size(); ++k) {
      p.positions.push_back(0.8 + std::fmod(1.37 * static_cast<double>(k), 2.4));
      p.positions.push_back(1 + 1.5 * static_cast<double>(k));
      p.radii.push_back(radii[k]);
    }
    REQUIRE(smallest_pair_gap(p) > 0);
    const GravitySettling settled = settle_under_gravity(p);
    const Packing& q = settled.packing;
    MESSAGE(settled.programs << " programs, energy decrease " << settled.energy_decrease);
    CHECK(settled.converged);
    CHECK(smallest_pair_gap(q) > -1e-12);
    CHECK(smallest_wall_gap(q, false) > -1e-12);
    // Weights: r^2 over the mean r^2. Every particle balanced: the contacts' pushes sum to its weight, upwards.
    double mean_weight = 0;
    for (double r : q.radii) mean_weight += r * r / static_cast<double>(q.size());
    std::vector<std::array<double, 2>> net(q.size(), {0, 0});
    for (std::size_t c = 0; c < settled.contacts.size(); ++c) {
      const BackbonePair& contact = settled.contacts[c];
      CHECK(settled.forces[c] >= -1e-9);
      for (int a = 0; a < 2; ++a) {
        net[contact.i][a] -= settled.forces[c] * contact.normal[a];
        if (!contact.is_wall()) net[contact.j][a] += settled.forces[c] * contact.normal[a];
      }
    }
    for (std::size_t i = 0; i < q.size(); ++i) {
      CHECK(std::abs(net[i][0]) <= 2 * gravity_settling_lateral_cost);  // across gravity: to the lateral cost
      CHECK(net[i][1] == doctest::Approx(q.radii[i] * q.radii[i] / mean_weight).epsilon(1e-8));
    }
    // The floor carries every weight: the total is N mean weights.
    double floor = 0;
    for (std::size_t c = 0; c < settled.contacts.size(); ++c)
      if (settled.contacts[c].is_wall() && settled.contacts[c].wall == 2) floor += settled.forces[c];
    CHECK(floor == doctest::Approx(static_cast<double>(q.size())).epsilon(1e-8));
  }
}
