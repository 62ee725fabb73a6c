// Steinhardt bond order and hexatic psi_6 against exact lattice values (Steinhardt et al. 1983), exact
// Wigner 3j symbols, and the symmetries every rotational invariant must have.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <vector>

#include <boost/random/normal_distribution.hpp>
#include <Eigen/Geometry>

#include "analysis/bond_order.hpp"
#include "analysis/contact_network.hpp"
#include "core/geometry.hpp"
#include "support/jittered_crystal.hpp"
#include "core/random.hpp"
#include "support/lattices.hpp"

using namespace hardpack;
using testing::body_centred_cubic;
using testing::crystal;
using testing::face_centred_cubic;
using testing::simple_cubic;

namespace {

// Ideal hcp with unit nearest-neighbour distance in an orthorhombic cell of four sites.
Packing hcp() {
  const double h = std::sqrt(2.0 / 3.0);
  return crystal({1, std::sqrt(3.0), 2 * h}, {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 1.0 / 6, 0.5}, {0, 2.0 / 3, 0.5}},
                 {6, 3, 3}, 0.5);
}

// One particle at the centre of a big box and the 12 vertices of a unit icosahedron around it.
Packing icosahedron() {
  Packing p;
  p.dimension = 3;
  p.box = {10, 10, 10};
  const double golden = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector3d> sites{{0, 0, 0}};
  for (int s1 : {-1, 1})
    for (int s2 : {-1, 1})
      for (int axis = 0; axis < 3; ++axis) {
        Eigen::Vector3d v;
        v[axis] = 0;
        v[(axis + 1) % 3] = s1;
        v[(axis + 2) % 3] = s2 * golden;
        sites.push_back(v.normalized());
      }
  for (const Eigen::Vector3d& v : sites) {
    p.positions.insert(p.positions.end(), {5 + v.x(), 5 + v.y(), 5 + v.z()});
    p.radii.push_back(0.1);
  }
  return p;
}

struct Expected {
  double q4, q6;
};

void check_all_particles(const Packing& packing, int k, Expected expected) {
  const BondOrder order = compute_bond_order(packing, nearest_neighbours(packing, k));
  for (std::size_t i = 0; i < packing.size(); ++i) {
    CHECK(std::abs(order.local_q(4)[i] - expected.q4) < 1e-6);
    CHECK(std::abs(order.local_q(6)[i] - expected.q6) < 1e-6);
  }
  // Every particle has the same, identically oriented environment: the bond average agrees.
  CHECK(std::abs(order.global_q[0] - expected.q4) < 1e-6);
  CHECK(std::abs(order.global_q[1] - expected.q6) < 1e-6);
}

}  // namespace

TEST_CASE("Wigner 3j symbols match exact values") {
  // Exact values from rational arithmetic (SymPy's wigner_3j), e.g. (6 6 6; 0 0 0) = -20/sqrt(46189).
  CHECK(wigner_3j(1, 1, 1, 1, -1, 0) == doctest::Approx(1 / std::sqrt(6.0)).epsilon(1e-14));
  CHECK(wigner_3j(2, 2, 2, 0, 0, 0) == doctest::Approx(-std::sqrt(2.0 / 35)).epsilon(1e-14));
  CHECK(wigner_3j(6, 6, 6, 0, 0, 0) == doctest::Approx(-20 / std::sqrt(46189.0)).epsilon(1e-14));
  CHECK(wigner_3j(5, 7, 4, 2, -3, 1) == doctest::Approx(-43 / std::sqrt(170170.0)).epsilon(1e-14));
  CHECK(wigner_3j(10, 10, 10, -5, 2, 3) == doctest::Approx(3 * std::sqrt(15427730010.0) / 13357342).epsilon(1e-13));
  CHECK(wigner_3j(12, 12, 12, 3, -7, 4) == doctest::Approx(-std::sqrt(11159004714.0) / 4590294).epsilon(1e-13));
  CHECK(wigner_3j(12, 12, 12, 12, -12, 0) == doctest::Approx(std::sqrt(14535931.0) / 498945).epsilon(1e-13));
  CHECK(wigner_3j(3, 3, 3, 0, 0, 0) == 0);  // odd j1 + j2 + j3 with all m = 0
  CHECK(wigner_3j(2, 2, 5, 0, 0, 0) == 0);  // triangle rule
  CHECK(wigner_3j(2, 2, 2, 1, 1, 1) == 0);  // m1 + m2 + m3 != 0
  // (j j 0; m -m 0) = (-1)^(j - m) / sqrt(2j + 1).
  for (int m = -7; m <= 7; ++m)
    CHECK(wigner_3j(7, 7, 0, m, -m, 0) == doctest::Approx(((7 - m) % 2 == 0 ? 1 : -1) / std::sqrt(15.0)).epsilon(1e-14));
  // Orthogonality: sum over m1, m2 of (l l l; m1 m2 m3)^2 = 1 / (2l + 1) for every m3.
  for (int l : {2, 7, 12}) {
    for (int m3 : {0, -1, l}) {
      double sum = 0;
      for (int m1 = -l; m1 <= l; ++m1)
        for (int m2 = -l; m2 <= l; ++m2) sum += std::pow(wigner_3j(l, l, l, m1, m2, m3), 2);
      CHECK(sum == doctest::Approx(1.0 / (2 * l + 1)).epsilon(1e-13));
    }
  }
}

TEST_CASE("perfect lattices give Steinhardt's values with k nearest neighbours") {
  SUBCASE("fcc, 12 neighbours") {
    const Packing p = face_centred_cubic(3);
    check_all_particles(p, 12, {0.190941, 0.574524});
    const BondOrder order = compute_bond_order(p, nearest_neighbours(p, 12));
    CHECK(std::abs(order.local_w(4)[0] - -0.159317) < 1e-6);
    CHECK(std::abs(order.local_w(6)[0] - -0.013161) < 1e-6);
    CHECK(std::abs(order.global_w[1] - -0.013161) < 1e-6);
    CHECK(order.fcc_fraction == 1.0);
    CHECK(order.hcp_fraction == 0.0);
    CHECK(order.fcc_fraction_joint == 1.0);
    CHECK(order.hcp_fraction_joint == 0.0);
    CHECK(std::abs(order.w6_half_point - -0.013161) < 1e-6);
    // Cubic symmetry: q_2 vanishes, and w_2 is undefined.
    const BondOrder second = compute_bond_order(p, nearest_neighbours(p, 12), {.degrees = {2}, .windows = {}});
    CHECK(second.local_q(2)[0] < 1e-12);
    CHECK(std::isnan(second.local_w(2)[0]));
  }
  SUBCASE("hcp, 12 neighbours") {
    const Packing p = hcp();
    check_all_particles(p, 12, {0.097222, 0.484762});
    const BondOrder order = compute_bond_order(p, nearest_neighbours(p, 12));
    for (std::size_t i = 0; i < p.size(); ++i) {
      CHECK(std::abs(order.local_w(4)[i] - 0.134097) < 1e-6);
      CHECK(std::abs(order.local_w(6)[i] - -0.012442) < 1e-6);
    }
    CHECK(order.hcp_fraction == 1.0);
    CHECK(order.fcc_fraction == 0.0);
    CHECK(order.hcp_fraction_joint == 1.0);
    CHECK(order.fcc_fraction_joint == 0.0);
  }
  SUBCASE("bcc, 8 and 14 neighbours") {
    const Packing p = body_centred_cubic(4);
    check_all_particles(p, 8, {0.509175, 0.628539});
    check_all_particles(p, 14, {0.036370, 0.510688});
  }
  SUBCASE("simple cubic, 6 neighbours") {
    check_all_particles(simple_cubic(5), 6, {0.763763, 0.353553});
  }
  SUBCASE("icosahedron around its centre") {
    const Packing p = icosahedron();
    const BondOrder order = compute_bond_order(p, nearest_neighbours(p, 12));
    CHECK(std::abs(order.local_q(4)[0]) < 1e-6);
    CHECK(std::abs(order.local_q(6)[0] - 0.663325) < 1e-6);
    CHECK(std::abs(order.local_w(6)[0] - -0.169754) < 1e-6);
  }
}

TEST_CASE("q_0 and w_0 are 1") {
  const Packing p = face_centred_cubic(3);
  BondOrderOptions options;
  options.degrees = {0};
  const BondOrder order = compute_bond_order(p, nearest_neighbours(p, 12), options);
  CHECK(order.local_q(0)[5] == doctest::Approx(1.0).epsilon(1e-14));
  CHECK(order.local_w(0)[5] == doctest::Approx(1.0).epsilon(1e-14));
  CHECK(std::isnan(order.fcc_fraction));  // q6 was not asked for
}

TEST_CASE("local invariants do not change under a random rotation") {
  // A finite fcc cluster in a box too big for periodic images to matter, rotated about its centre.
  Packing cluster;
  cluster.dimension = 3;
  cluster.box = {30, 30, 30};
  const Packing bulk = face_centred_cubic(6);
  std::vector<Eigen::Vector3d> sites;
  for (std::size_t i = 0; i < bulk.size(); ++i) {
    const Eigen::Vector3d x = Eigen::Map<const Eigen::Vector3d>(bulk.position(i)) - Eigen::Vector3d(3, 3, 3);
    if (x.norm() < 2.6) sites.push_back(x);
  }
  RandomEngine engine = make_engine(7, RandomStream::trial);
  boost::random::normal_distribution<double> normal;
  const Eigen::Quaterniond rotation =
      Eigen::Quaterniond(normal(engine), normal(engine), normal(engine), normal(engine)).normalized();
  const auto place = [&](const Eigen::Matrix3d& turn) {
    Packing p = cluster;
    for (const Eigen::Vector3d& x : sites) {
      const Eigen::Vector3d y = turn * x + Eigen::Vector3d(15, 15, 15);
      p.positions.insert(p.positions.end(), {y.x(), y.y(), y.z()});
      p.radii.push_back(0.1);
    }
    return p;
  };
  const Packing upright = place(Eigen::Matrix3d::Identity()), turned = place(rotation.toRotationMatrix());
  BondOrderOptions options;
  options.degrees = {4, 6, 8, 10, 12};
  const BondOrder before = compute_bond_order(upright, nearest_neighbours(upright, 12), options);
  const BondOrder after = compute_bond_order(turned, nearest_neighbours(turned, 12), options);
  // Sites whose full first shell lies inside the cluster; on the surface the 12th neighbour is a tie.
  int interior = 0;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    if (sites[i].norm() > 1.8) continue;
    ++interior;
    for (std::size_t k = 0; k < options.degrees.size(); ++k) {
      CHECK(std::abs(after.q[k][i] - before.q[k][i]) < 1e-12);
      CHECK(std::abs(after.w[k][i] - before.w[k][i]) < 1e-12);
    }
    CHECK(std::abs(after.local_q(6)[i] - 0.574524) < 1e-6);
    CHECK(std::abs(after.local_w(4)[i] - -0.159317) < 1e-6);
  }
  CHECK(interior == 87);  // the first seven fcc shells: 1 + 12 + 6 + 24 + 12 + 24 + 8
}

TEST_CASE("moving one particle changes only its own and its neighbours' values") {
  const Packing p = face_centred_cubic(4);
  const WeightedNeighbourList neighbours = nearest_neighbours(p, 12);
  Packing moved = p;
  const std::size_t target = 37;
  const double shift[3] = {0.013, -0.021, 0.017};
  for (int a = 0; a < 3; ++a) moved.positions[3 * target + a] = wrap_into_box(p.position(target)[a] + shift[a], p.box[a]);
  const BondOrder before = compute_bond_order(p, neighbours);
  const BondOrder after = compute_bond_order(moved, nearest_neighbours(moved, 12));
  std::set<std::size_t> affected(neighbours.neighbours.begin() + neighbours.offsets[target],
                                 neighbours.neighbours.begin() + neighbours.offsets[target + 1]);
  affected.insert(target);
  REQUIRE(affected.size() == 13);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double change = std::abs(after.local_q(6)[i] - before.local_q(6)[i]) + std::abs(after.local_q(4)[i] - before.local_q(4)[i]);
    if (affected.count(i)) {
      CHECK(change > 1e-6);
    } else {
      CHECK(change == 0);
    }
  }
}

TEST_CASE("contacts, nearest neighbours and weights agree where they must") {
  // Touching fcc spheres: the contacts are the 12 nearest neighbours.
  const Packing p = face_centred_cubic(3);
  const BondOrder by_distance = compute_bond_order(p, nearest_neighbours(p, 12));
  const BondOrder by_contact = compute_bond_order(p, contact_neighbours(compute_contact_network(p, {})));
  for (std::size_t i = 0; i < p.size(); ++i) CHECK(std::abs(by_contact.local_q(6)[i] - by_distance.local_q(6)[i]) < 1e-12);

  // bcc with 14 neighbours, the 6 second neighbours weighted 0: the 8-neighbour values.
  const Packing bcc = body_centred_cubic(4);
  WeightedNeighbourList weighted = nearest_neighbours(bcc, 14);
  for (std::size_t i = 0; i < bcc.size(); ++i)
    for (int m = 0; m < 14; ++m) weighted.weights.push_back(m < 8 ? 2.5 : 0.0);
  const BondOrder order = compute_bond_order(bcc, weighted);
  CHECK(std::abs(order.local_q(4)[3] - 0.509175) < 1e-6);
  CHECK(std::abs(order.local_q(6)[3] - 0.628539) < 1e-6);
  CHECK(std::abs(order.global_q[1] - 0.628539) < 1e-6);
}

TEST_CASE("the joint q4-q6-w4 criterion keeps a jittered crystal fcc-like and no particle of it hcp-like") {
  // Every coordinate moved by up to 0.8 % of the neighbour distance: the local order of a crystal
  // near contact, which the classification must still read as fcc.
  const Packing p = hardpack::testing::jittered_crystal(3, 7);
  const BondOrder order = compute_bond_order(p, nearest_neighbours(p, 12));
  CHECK(order.fcc_fraction_joint >= 0.95);
  CHECK(order.fcc_fraction_joint <= order.fcc_fraction);
  CHECK(order.hcp_fraction_joint == 0.0);
}

TEST_CASE("a particle without neighbours has NaN local values") {
  const Packing p = face_centred_cubic(3);
  ContactNetwork network = compute_contact_network(p, {});
  std::erase_if(network.contacts, [](const Contact& c) { return c.i == 0 || c.j == 0; });
  const BondOrder order = compute_bond_order(p, contact_neighbours(network));
  CHECK(std::isnan(order.local_q(6)[0]));
  CHECK(std::isnan(order.local_w(6)[0]));
  CHECK(!std::isnan(order.local_q(6)[50]));
  // Particle 0 is not fcc-like; those far from it are.
  CHECK(order.fcc_fraction <= 1.0 - 1.0 / p.size());
  CHECK(order.fcc_fraction >= 1.0 - 13.0 / p.size());
}

TEST_CASE("hexatic order: 1 on the triangular lattice, 0 on the square lattice") {
  const Packing triangular = testing::triangular(8, 4);
  const HexaticOrder hexatic = compute_hexatic_order(triangular, nearest_neighbours(triangular, 6));
  for (double psi : hexatic.local) CHECK(psi == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(hexatic.global == doctest::Approx(1.0).epsilon(1e-12));

  const Packing square = testing::square(6);
  const WeightedNeighbourList four = nearest_neighbours(square, 4);
  CHECK(compute_hexatic_order(square, four).local[7] < 1e-12);
  CHECK(compute_hexatic_order(square, four, {.symmetry = 4}).global == doctest::Approx(1.0).epsilon(1e-12));
}
