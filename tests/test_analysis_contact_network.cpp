// Contact network: exact lattices at contact, rattler cascades and the two rattler rules (C, C*,
// phi_r, nu* worked by hand), agreement with a brute-force search, and a jammed packing made by
// another code.
#include <doctest/doctest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/contact_network.hpp"
#include "analysis/coordination_statistics.hpp"
#include "analysis/fabric.hpp"
#include "core/geometry.hpp"
#include "support/brute_force_overlap.hpp"
#include "support/lattices.hpp"

using hardpack::Packing;
using namespace hardpack::testing;

namespace {

hardpack::ContactNetwork contacts_of(const Packing& packing, double tolerance = 1e-9) {
  return hardpack::compute_contact_network(packing, {.gap_tolerance = tolerance});
}

// Every particle has exactly z contacts, none is a rattler, and the counts follow.
void check_perfect_crystal(const Packing& packing, int z) {
  const auto network = contacts_of(packing);
  const std::size_t n = packing.size();
  for (std::size_t i = 0; i < n; ++i) CHECK(network.coordination[i] == z);
  CHECK(network.contacts.size() == z * n / 2);
  CHECK(network.rattlers == 0);
  CHECK(network.backbone_particles == n);
  CHECK(network.backbone_contacts == z * n / 2);
  CHECK(network.mean_coordination == z);
  CHECK(network.backbone_coordination == z);
  CHECK(network.isostatic_contacts == packing.dimension * (n - 1) + 1);
  for (const auto& c : network.contacts) {
    CHECK(c.i <= c.j);
    CHECK(std::abs(c.gap) < 1e-14);
  }
  CHECK(std::is_sorted(network.contacts.begin(), network.contacts.end(),
                       [](const auto& a, const auto& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; }));
}

// The library's pairs must be exactly the brute-force ones (same pairs, same image multiplicity).
template <class Found>
void check_same_pairs(const std::vector<Found>& found, const std::vector<hardpack::testing::PairGap>& expected) {
  REQUIRE(found.size() == expected.size());
  for (std::size_t k = 0; k < found.size(); ++k) {
    CHECK(found[k].i == expected[k].i);
    CHECK(found[k].j == expected[k].j);
    CHECK(found[k].gap == doctest::Approx(expected[k].gap).epsilon(1e-12));
  }
}

void check_against_brute_force(const Packing& packing) {
  for (double tolerance : {0.0, 0.05}) {
    const auto overlaps = hardpack::find_overlaps(packing, tolerance);
    check_same_pairs(overlaps, hardpack::testing::pairs_below(packing, -tolerance));
  }
  const auto network = contacts_of(packing, 0.1);
  check_same_pairs(network.contacts, hardpack::testing::pairs_below(packing, 0.1));

  // The most overlapping pair through the nearest image, from both sides.
  const auto worst = hardpack::testing::closest_pair(packing);
  const auto overlaps = hardpack::find_overlaps(packing, 0.0);
  if (worst.gap < 0) {
    REQUIRE(!overlaps.empty());
    const auto deepest = *std::min_element(overlaps.begin(), overlaps.end(),
                                           [](const auto& a, const auto& b) { return a.gap < b.gap; });
    CHECK(deepest.gap == doctest::Approx(worst.gap).epsilon(1e-12));
  }
}

}  // namespace

TEST_CASE("FCC at contact: 12 neighbours each, phi = pi / sqrt(18)") {
  for (int n : {3, 4}) {
    const Packing fcc = face_centred_cubic(n);
    REQUIRE(fcc.size() == static_cast<std::size_t>(4 * n * n * n));
    check_perfect_crystal(fcc, 12);
    CHECK(fcc.packing_fraction() == doctest::Approx(std::numbers::pi / std::sqrt(18.0)).epsilon(1e-12));
  }
}

TEST_CASE("BCC touching along the body diagonal, simple cubic, square and triangular lattices") {
  SUBCASE("bcc") { check_perfect_crystal(body_centred_cubic(3), 8); }
  SUBCASE("sc") { check_perfect_crystal(simple_cubic(4), 6); }
  SUBCASE("square") { check_perfect_crystal(square(5), 4); }
  SUBCASE("triangular") {
    const Packing lattice = triangular(6, 4);
    check_perfect_crystal(lattice, 6);
    CHECK(lattice.packing_fraction() == doctest::Approx(std::numbers::pi / std::sqrt(12.0)).epsilon(1e-12));
  }
}

TEST_CASE("boxes smaller than two diameters: every periodic image of a contact counts") {
  SUBCASE("bcc, one cell: the two particles touch through eight images") {
    const auto network = contacts_of(body_centred_cubic(1));
    CHECK(network.contacts.size() == 8);
    CHECK(network.coordination == std::vector<int>{8, 8});
  }
  SUBCASE("simple cubic, two cells per axis: each neighbour touches through two images") {
    check_perfect_crystal(simple_cubic(2), 6);
  }
  SUBCASE("a particle touching its own images: simple cubic with one particle, triangular with one cell") {
    check_perfect_crystal(simple_cubic(1), 6);
    check_perfect_crystal(triangular(1, 1), 6);
  }
}

// Triangular crystal with one vacancy; inside the hole a disk B touches two crystal disks and a
// smaller disk A, which touches nothing else. A has 1 < d + 1 contacts: a rattler. B has 3 = d + 1
// contacts, but only 2 once A is gone: a rattler as well when they are removed iteratively, not when
// they are counted once. The crystal around stays rigid. The crystal's sites come first, then B, A.
namespace {

Packing vacancy_with_rattler_pair() {
  Packing packing = triangular(6, 4);
  const std::size_t vacancy = 14;
  const double centre[2] = {packing.positions[2 * vacancy], packing.positions[2 * vacancy + 1]};
  packing.positions.erase(packing.positions.begin() + 2 * vacancy, packing.positions.begin() + 2 * vacancy + 2);
  packing.radii.erase(packing.radii.begin() + vacancy);

  // The vacancy's neighbours at angles 0 and 60 degrees lie at distance 1 from its centre; B sits on
  // the 30-degree bisector at distance t with |B - neighbour| = 0.5 + r_B.
  const double r_b = 0.15, r_a = 0.1;
  const double reach = 0.5 + r_b;
  const double t = (std::sqrt(3.0) - std::sqrt(3.0 - 4 * (1 - reach * reach))) / 2;
  const double direction[2] = {std::cos(std::numbers::pi / 6), std::sin(std::numbers::pi / 6)};
  for (double distance : {t, t - (r_a + r_b)}) {
    for (int a = 0; a < 2; ++a)
      packing.positions.push_back(hardpack::wrap_into_box(centre[a] + distance * direction[a], packing.box[a]));
  }
  packing.radii.push_back(r_b);
  packing.radii.push_back(r_a);
  return packing;
}

}  // namespace

TEST_CASE("rattler removal cascades") {
  const Packing packing = vacancy_with_rattler_pair();
  const std::size_t crystal_sites = packing.size() - 2, b = crystal_sites, a = crystal_sites + 1;
  const auto network = contacts_of(packing);
  CHECK(network.coordination[b] == 3);
  CHECK(network.coordination[a] == 1);
  CHECK(network.rattler[a] == 1);
  CHECK(network.rattler[b] == 1);
  CHECK(network.rattlers == 2);
  for (std::size_t i = 0; i < crystal_sites; ++i) CHECK(network.rattler[i] == 0);
  CHECK(network.backbone_particles == crystal_sites);
  CHECK(network.backbone_contacts == 3 * (crystal_sites + 1) - 6);
  CHECK(network.contacts.size() == network.backbone_contacts + 3);
  CHECK(network.isostatic_contacts == 2 * (crystal_sites - 1) + 1);
  CHECK(network.backbone_coordination == doctest::Approx(2.0 * network.backbone_contacts / crystal_sites));
}

TEST_CASE("rattlers counted once (Göncü et al.) and removed iteratively: C, C*, phi_r, nu*, and the fabric") {
  const Packing packing = vacancy_with_rattler_pair();
  const std::size_t crystal_sites = packing.size() - 2, b = crystal_sites, a = crystal_sites + 1;
  const double n = packing.size();
  const auto network = contacts_of(packing);
  // Crystal-crystal contacts (both ends count under either rule), B's two with the crystal, B-A.
  const double crystal_contacts = 3 * (crystal_sites + 1) - 6;
  const double area_a = hardpack::ball_volume(2, packing.radii[a]), area_b = hardpack::ball_volume(2, packing.radii[b]);
  struct Expected {
    hardpack::RattlerRule rule;
    double rattlers, contact_ends, rattler_area;
  };
  // once: A alone is a rattler; B's ends count, its contact with A included (M4 gains 2 * 2 + 1 ends).
  for (const Expected& e : {Expected{hardpack::RattlerRule::once, 1, 2 * crystal_contacts + 5, area_a},
                            Expected{hardpack::RattlerRule::iterative, 2, 2 * crystal_contacts, area_a + area_b}}) {
    CAPTURE(static_cast<int>(e.rule));
    const hardpack::RattlerClassification r = hardpack::classify_rattlers(packing, network, e.rule);
    CHECK(r.rattlers == e.rattlers);
    CHECK(r.rattler[a] == 1);
    CHECK(r.rattler[b] == (e.rule == hardpack::RattlerRule::iterative));
    const hardpack::CoordinationStatistics s = hardpack::compute_coordination_statistics(packing, network, {.rattlers = e.rule});
    CHECK(s.rattler_rule == e.rule);
    CHECK(s.backbone_contact_ends == e.contact_ends);
    CHECK(s.coordination == doctest::Approx(e.contact_ends / n).epsilon(1e-15));
    CHECK(s.backbone_coordination == doctest::Approx(e.contact_ends / (n - e.rattlers)).epsilon(1e-15));
    CHECK(s.rattler_fraction == doctest::Approx(e.rattlers / n).epsilon(1e-15));
    CHECK(s.rattler_packing_fraction == doctest::Approx(e.rattler_area / packing.box_volume()).epsilon(1e-14));
    CHECK(s.backbone_packing_fraction ==
          doctest::Approx(packing.packing_fraction() - e.rattler_area / packing.box_volume()).epsilon(1e-14));
    CHECK(s.backbone_contacts[b] == (e.rule == hardpack::RattlerRule::once ? 3 : 0));
    CHECK(s.backbone_contacts[a] == 0);
    // tr F over the counted particles is C*; the fabric counts the same contact ends.
    const hardpack::Fabric fabric = hardpack::compute_fabric(packing, network, {.rattlers = &r});
    CHECK(fabric.contact_ends == e.contact_ends);
    CHECK(fabric.number_trace == doctest::Approx(s.backbone_coordination).epsilon(1e-14));
  }
}

TEST_CASE("no backbone: everything is a rattler, backbone coordination is undefined") {
  Packing pair;
  pair.dimension = 2;
  pair.box = {10, 10};
  pair.positions = {1, 1, 2, 1};
  pair.radii = {0.5, 0.5};
  const auto network = contacts_of(pair);
  CHECK(network.contacts.size() == 1);
  CHECK(network.rattlers == 2);
  CHECK(network.backbone_particles == 0);
  CHECK(network.isostatic_contacts == 0);
  CHECK(network.mean_coordination == 1);
  CHECK(std::isnan(network.backbone_coordination));
}

TEST_CASE("overlaps and contacts agree with a brute-force search") {
  SUBCASE("3D, cell list") { check_against_brute_force(random_packing(3, 400, 7.0, 0.3, 0.7, 1)); }
  SUBCASE("2D, cell list") { check_against_brute_force(random_packing(2, 400, 18.0, 0.3, 0.7, 2)); }
  SUBCASE("3D, three cells per axis") { check_against_brute_force(random_packing(3, 60, 4.8, 0.3, 0.7, 3)); }
  SUBCASE("2D, two cells per axis") { check_against_brute_force(random_packing(2, 20, 3.5, 0.3, 0.7, 4)); }
  SUBCASE("3 disks in a box smaller than two diameters") {
    for (std::uint64_t seed = 0; seed < 20; ++seed) check_against_brute_force(random_packing(2, 3, 1.6, 0.45, 0.5, 5 + seed));
  }
  SUBCASE("3D, box narrower than a diameter: particles overlap their own images") {
    check_against_brute_force(random_packing(3, 4, 0.9, 0.45, 0.5, 30));
  }
}

namespace {

struct PackingGenerationOutput {
  Packing packing;  // diameters as stored: the initial ones
  double final_porosity = 0;
};

// PackingGeneration's .xyzd: little-endian float64 x, y, z, d per particle; box and final porosity in
// the .nfo beside it.
std::optional<PackingGenerationOutput> read_packing_generation(const std::filesystem::path& directory) {
  std::ifstream nfo(directory / "packing.nfo");
  std::ifstream xyzd(directory / "packing.xyzd", std::ios::binary);
  if (!nfo || !xyzd) return std::nullopt;
  PackingGenerationOutput output;
  Packing& packing = output.packing;
  packing.dimension = 3;
  for (std::string line; std::getline(nfo, line);) {
    const auto value_after = [&](const std::string& key) -> std::optional<std::istringstream> {
      const auto at = line.find(key);
      if (at == std::string::npos) return std::nullopt;
      return std::istringstream(line.substr(at + key.size()));
    };
    if (auto in = value_after("Dimensions:")) packing.box = {std::istream_iterator<double>(*in), {}};
    if (auto in = value_after("Final Porosity:")) *in >> output.final_porosity;
  }
  const std::vector<char> bytes{std::istreambuf_iterator<char>(xyzd), {}};
  std::vector<double> values(bytes.size() / sizeof(double));
  std::memcpy(values.data(), bytes.data(), values.size() * sizeof(double));
  for (std::size_t k = 0; k + 3 < values.size(); k += 4) {
    for (int a = 0; a < 3; ++a) packing.positions.push_back(hardpack::wrap_into_box(values[k + a], packing.box[a]));
    packing.radii.push_back(values[k + 3] / 2);
  }
  return output;
}

}  // namespace

TEST_CASE("a jammed packing made by PackingGeneration (Lubachevsky-Stillinger, N = 10000)") {
  const std::filesystem::path directory =
      std::filesystem::path(HARDPACK_SOURCE_DIR) / "../shared/data/external/packing-generation-example";
  auto output = read_packing_generation(directory);
  if (!output || std::endian::native != std::endian::little) {
    MESSAGE("skipped: " << directory.string() << " is absent (or this machine is not little-endian)");
    return;
  }
  Packing& packing = output->packing;
  REQUIRE(packing.size() == 10000);
  REQUIRE(packing.box.size() == 3);

  // The final diameter of this monodisperse packing is its closest centre distance. (Its .nfo gives
  // equal theoretical and final porosities, so the porosity-ratio factor would be 1, yet the stored
  // diameters are 0.99919: that theoretical porosity belongs to the nominal diameter 1.) The final
  // porosity, which the contact-defined diameter is checked against, is independent of this choice.
  const double scale = 1 + hardpack::testing::smallest_relative_gap(packing);
  for (double& r : packing.radii) r *= scale;
  const double phi = packing.packing_fraction();
  const auto worst = hardpack::testing::closest_pair(packing);
  MESSAGE("final diameter = " << 2 * packing.radii[0] << ", phi = " << phi << " (1 - final porosity = "
                              << 1 - output->final_porosity << "), smallest relative gap = " << worst.gap);
  CHECK(phi >= 0.62);
  CHECK(phi <= 0.66);
  CHECK(phi == doctest::Approx(1 - output->final_porosity).epsilon(1e-6));
  CHECK(worst.gap >= -1e-9);
  CHECK(hardpack::find_overlaps(packing, 1e-9).empty());

  // The run stopped at a finite pressure: contact gaps spread up to about 1e-6, so tighter tolerances
  // miss contacts and turn much of the packing into "rattlers". From 1e-6 on the backbone is
  // isostatic, Z' = 2d, with the published 1.5-2.5 % rattlers.
  for (double tolerance : {1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4}) {
    const auto network = contacts_of(packing, tolerance);
    const double rattler_fraction = static_cast<double>(network.rattlers) / packing.size();
    MESSAGE("gap tolerance " << tolerance << ": Z = " << network.mean_coordination << ", backbone Z = "
                             << network.backbone_coordination << ", rattler fraction = " << rattler_fraction
                             << ", backbone contacts " << network.backbone_contacts << " vs isostatic "
                             << network.isostatic_contacts);
    if (tolerance == 1e-6) {
      std::size_t brute_force_contacts = 0;
      for (std::size_t i = 0; i < packing.size(); ++i)
        for (std::size_t j = i + 1; j < packing.size(); ++j)
          brute_force_contacts += hardpack::testing::relative_gap(packing, i, j) < tolerance;
      CHECK(network.contacts.size() == brute_force_contacts);
    }
    if (tolerance >= 1e-6) {
      CHECK(rattler_fraction >= 0.015);
      CHECK(rattler_fraction <= 0.025);
      CHECK(network.backbone_coordination == doctest::Approx(6).epsilon(0.02));
    }
  }
}
