// Exact jamming by sequential linear programming, against references it does not produce: a shrunk,
// jittered FCC or triangular crystal must grow back to the close-packed fraction (pi / sqrt 18,
// pi / (2 sqrt 3)) with every particle at its 12 or 6 contacts; an LS packing stopped at p = 1e4
// must end, by an independent brute-force pair check, overlap-free, denser, with the backbone
// contact count d (N' - 1) + 1 (or more) counted over all periodic images, and certified jammed by
// the randomised-LP test; and the free-volume relation p ~ d phi_J / (phi_J - phi) must place the
// start's jamming fraction near the result. With sizes 1000 apart the finish stays within bounded
// time and memory (its pairs by each pair's own contact distance) and ends overlap-free.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <boost/random/uniform_real_distribution.hpp>
#include <nlohmann/json.hpp>

#include "certify/jamming_certificate.hpp"
#include "core/cpu_time.hpp"
#include "core/geometry.hpp"
#include "core/random.hpp"
#include "jamming/sequential_lp_jamming.hpp"
#include "ls/ls_protocol.hpp"
#include "support/brute_force_overlap.hpp"
#include "support/lattices.hpp"
#include "support/resource_bounds.hpp"

using namespace hardpack;

namespace {

// Radii times `shrink`, every coordinate moved by up to `jitter` lattice units.
Packing shrunk_and_jittered(Packing packing, double shrink, double jitter, std::uint64_t seed) {
  RandomEngine engine = make_engine(seed, RandomStream::positions);
  boost::random::uniform_real_distribution<double> move(-jitter, jitter);
  for (std::size_t k = 0; k < packing.positions.size(); ++k)
    packing.positions[k] = wrap_into_box(packing.positions[k] + move(engine), packing.box[k % packing.dimension]);
  for (double& r : packing.radii) r *= shrink;
  return packing;
}

// Contacts per particle over all periodic images, brute force.
std::vector<int> brute_force_coordination(const Packing& packing, double tolerance) {
  std::vector<int> z(packing.size(), 0);
  for (const testing::PairGap& c : testing::pairs_below(packing, tolerance)) {
    ++z[c.i];
    ++z[c.j];
  }
  return z;
}

}  // namespace

TEST_CASE("a shrunk, jittered crystal grows back to close packing: FCC pi/sqrt(18), triangular pi/(2 sqrt 3)") {
  struct Case {
    Packing crystal;
    double close_packed;
    int contacts;
  };
  for (const Case& c : {Case{testing::face_centred_cubic(3), std::numbers::pi / std::sqrt(18.0), 12},
                        Case{testing::triangular(6, 4), std::numbers::pi / (2 * std::sqrt(3.0)), 6}}) {
    CAPTURE(c.crystal.dimension);
    const Packing start = shrunk_and_jittered(c.crystal, 0.97, 0.005, 3);
    REQUIRE(testing::smallest_relative_gap(start) > 0);
    const SequentialLpJamming jammed = jam_by_sequential_lp(start);
    MESSAGE("dimension " << c.crystal.dimension << ": " << jammed.programs << " programs, phi "
                         << jammed.packing.packing_fraction() << " (close packed " << c.close_packed << ")");
    CHECK(jammed.converged);
    CHECK(jammed.packing.packing_fraction() == doctest::Approx(c.close_packed).epsilon(1e-12));
    CHECK(testing::smallest_relative_gap(jammed.packing) > -1e-13);
    const std::vector<int> z = brute_force_coordination(jammed.packing, 1e-9);
    CHECK(*std::min_element(z.begin(), z.end()) == c.contacts);
    CHECK(*std::max_element(z.begin(), z.end()) == c.contacts);
  }
}

TEST_CASE("LS packings at p = 1e4 (3D N = 200, 2D bidisperse N = 200) jam exactly: no overlap, isostatic, certified") {
  for (const int dimension : {3, 2}) {
    CAPTURE(dimension);
    nlohmann::json scene = {{"dimension", dimension}, {"particles", {{"count", 200}}}, {"seed", 5},
                            {"protocol", {{"stop", {{"reduced_pressure", 1e4}}}, {"finish", "none"}}}};
    if (dimension == 2)
      scene["particles"]["distribution"] = {{"type", "bidisperse"}, {"ratio", 1.4}, {"fraction_small", 0.5}};
    const LsResult start = run_event_driven(parse_scene(scene));
    const double cpu_start = thread_cpu_seconds();
    const SequentialLpJamming jammed = jam_by_sequential_lp(start.packing);
    const double cpu = thread_cpu_seconds() - cpu_start;
    // The solver's share is part of the call's CPU time, and a start short of jamming makes the first
    // program pivot.
    CHECK(jammed.first_program_iterations > 0);
    CHECK(jammed.warm_iterations >= 0);
    CHECK(jammed.first_program_solver_seconds + jammed.warm_solver_seconds <= cpu);
    const double phi_start = start.packing.packing_fraction(), phi = jammed.packing.packing_fraction();
    // p = d phi_J / (phi_J - phi): the start's own estimate of where it jams.
    const double phi_free_volume = phi_start * start.reduced_pressure / (start.reduced_pressure - dimension);
    MESSAGE("dimension " << dimension << ": " << jammed.programs << " programs, phi " << phi_start << " -> " << phi
                         << ", free-volume estimate " << phi_free_volume);
    CHECK(jammed.converged);
    CHECK(phi > phi_start);
    // A cage estimate: the finish may also rearrange (measured |phi - estimate| up to 5.2e-4 in 2D).
    CHECK(std::abs(phi - phi_free_volume) < 1e-3);
    CHECK(testing::smallest_relative_gap(jammed.packing) > -1e-13);

    // The backbone by brute force: contacts over all images, rattlers (< d + 1 contacts) peeled.
    const std::vector<testing::PairGap> contacts = testing::pairs_below(jammed.packing, sequential_lp_contact_tolerance);
    std::vector<bool> rattler(jammed.packing.size(), false);
    for (bool changed = true; changed;) {
      changed = false;
      std::vector<int> z(jammed.packing.size(), 0);
      for (const testing::PairGap& c : contacts)
        if (!rattler[c.i] && !rattler[c.j]) ++z[c.i], ++z[c.j];
      for (std::size_t i = 0; i < z.size(); ++i)
        if (!rattler[i] && z[i] < dimension + 1) rattler[i] = changed = true;
    }
    const auto backbone = static_cast<long>(std::count(rattler.begin(), rattler.end(), false));
    const auto backbone_contacts = std::count_if(contacts.begin(), contacts.end(),
                                                 [&](const testing::PairGap& c) { return !rattler[c.i] && !rattler[c.j]; });
    CHECK(backbone > 0);
    CHECK(backbone_contacts >= dimension * (backbone - 1) + 1);

    JammingCertificateOptions options;
    options.contact_tolerance = sequential_lp_contact_tolerance;
    const JammingCertificate certificate = certify_jamming(jammed.packing, options);
    MESSAGE("certificate: " << certificate.verdict_text << " " << certificate.reason);
    CHECK(certificate.verdict == JammingVerdict::jammed);

    // Deterministic: the same start gives the same packing, bit for bit.
    CHECK(jam_by_sequential_lp(start.packing).packing.positions == jammed.packing.positions);
  }
}

TEST_CASE("sizes 1000 apart (3D bidisperse N = 100): the finish jams in bounded time and memory, no overlap") {
  // Before the pairs were bounded by their own contact distance, this start needed more than 2 GB.
  constexpr std::size_t memory_limit = std::size_t{2} << 30;
  testing::bound_time_and_memory(300, memory_limit);
  const nlohmann::json scene = {
      {"dimension", 3}, {"seed", 2},
      {"particles", {{"count", 100}, {"distribution", {{"type", "bidisperse"}, {"ratio", 1000}}}}},
      {"protocol", {{"stop", {{"reduced_pressure", 1e6}}}, {"finish", "none"}}}};
  const LsResult start = run_event_driven(parse_scene(scene));
  const SequentialLpJamming jammed = jam_by_sequential_lp(start.packing);
  MESSAGE(jammed.programs << " programs, " << jammed.last_pairs << " pairs in the last, phi "
                          << start.packing.packing_fraction() << " -> " << jammed.packing.packing_fraction()
                          << ", peak resident " << testing::peak_resident_bytes() / 1e6 << " MB");
  CHECK(jammed.converged);
  CHECK(jammed.packing.packing_fraction() > start.packing.packing_fraction());
  CHECK(testing::smallest_relative_gap(jammed.packing) > -1e-13);
  // Each particle meets a few neighbours in a program, not every particle within the largest reach.
  CHECK(jammed.last_pairs < 10 * jammed.packing.size());
  CHECK(testing::peak_resident_bytes() < std::size_t{200} << 20);
}

TEST_CASE("sequential LP jamming rejects bad options") {
  const Packing crystal = testing::triangular(4, 2);
  CHECK_THROWS_AS(jam_by_sequential_lp(crystal, {.initial_step = 0}), std::invalid_argument);
  CHECK_THROWS_AS(jam_by_sequential_lp(crystal, {.growth_tolerance = -1}), std::invalid_argument);
  CHECK_THROWS_AS(jam_by_sequential_lp(crystal, {.max_programs = 0}), std::invalid_argument);
}
