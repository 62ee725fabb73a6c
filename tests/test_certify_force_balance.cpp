// The force balance's candidate stress, against a stress known exactly: in the hexagonal disk
// crystal the contacts along one lattice direction form straight periodic chains, so equal forces on
// them and none elsewhere balance every disk. Round-off of either sign on the unloaded contacts (what
// the factorisation leaves where a stress vanishes) must be taken without a program, the negative
// values set to zero; a real negative force must not.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "certify/backbone_pairs.hpp"
#include "certify/force_balance.hpp"
#include "support/lattices.hpp"

using namespace hardpack;

namespace {

// Forces 1 on the chains parallel to the first contact, `other` elsewhere, scaled to mean 1.
std::vector<double> chain_stress(const std::vector<BackbonePair>& contacts, double other) {
  std::vector<double> forces(contacts.size());
  const auto& n0 = contacts.front().normal;
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const double cosine = contacts[k].normal[0] * n0[0] + contacts[k].normal[1] * n0[1];
    forces[k] = std::abs(cosine) > 1 - 1e-9 ? 3.0 : other;  // a third of the contacts are on chains
  }
  return forces;
}

}  // namespace

TEST_CASE("a stress vanishing on some contacts: round-off there counts as zero, a negative force does not") {
  const Packing crystal = testing::triangular(8, 5);
  const std::vector<std::uint8_t> member(crystal.size(), 1);
  const std::vector<BackbonePair> contacts = backbone_pairs(crystal, member, 1e-9);
  REQUIRE(contacts.size() == 3 * crystal.size());
  ForceBalanceOptions no_program;
  no_program.solve_program = false;

  std::vector<double> round_off = chain_stress(contacts, 0);
  for (std::size_t k = 0; k < round_off.size(); ++k)
    if (round_off[k] == 0) round_off[k] = k % 2 ? 1e-14 : -1e-14;
  const ForceBalance taken = compute_force_balance(crystal, member, contacts, no_program, round_off);
  CHECK(taken.solved);
  CHECK(taken.method == "linear_algebra");
  CHECK(taken.residual_per_contact < 1e-12);
  for (std::size_t k = 0; k < round_off.size(); ++k) {
    CAPTURE(k);
    CHECK(taken.forces[k] == std::max(round_off[k], 0.0));  // the negative round-off set to zero, the rest kept
  }
  CHECK(taken.zero_force_contacts == 2 * crystal.size());

  std::vector<double> negative = chain_stress(contacts, 0);
  for (double& f : negative)
    if (f == 0) {
      f = -1e-3;
      break;
    }
  const ForceBalance refused = compute_force_balance(crystal, member, contacts, no_program, negative);
  CHECK_FALSE(refused.solved);
  CHECK(refused.method == "none");
}
