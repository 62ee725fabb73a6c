// Jamming onset of soft spheres by bisection (O'Hern et al. 2003): phi_J of random starts against the
// published N = 1000 windows, the onset's backbone isostatic, and the onset packing, shrunk until its
// deepest overlap closes, certified jammed as a hard-sphere packing by the certificate.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/backbone_count.hpp"
#include "certify/jamming_certificate.hpp"
#include "core/contact_tolerances.hpp"
#include "soft/jamming_onset.hpp"
#include "soft/shrunk_to_contact.hpp"
#include "support/lattices.hpp"

using namespace hardpack;
using namespace hardpack::soft;

namespace {

// Random centres; 2D: half of the disks 1.4 times as large as the others.
Packing random_start(int dimension, std::size_t count, double phi, std::uint64_t seed) {
  Packing packing = testing::random_packing(dimension, count, 10.0, 0.5, 0.5, seed);
  if (dimension == 2)
    for (std::size_t i = count / 2; i < count; ++i) packing.radii[i] = 0.7;
  set_packing_fraction(packing, phi);
  return packing;
}

void check_onset(const JammingOnset& onset, double threshold) {
  const double phi = onset.packing.packing_fraction();
  CHECK(phi == doctest::Approx(onset.jammed_packing_fraction).epsilon(1e-14));
  CHECK(onset.unjammed_packing_fraction < onset.jammed_packing_fraction);
  // E / N ~ (phi - phi_J)^alpha at 1e-16: a bracket of ~1e-8 (harmonic), ~1e-6 (Hertzian).
  CHECK(onset.jammed_packing_fraction - onset.unjammed_packing_fraction < 1e-5);
  CHECK(onset.energy_per_particle > threshold);
  CHECK(onset.energy_per_particle < 2 * threshold);
  CHECK(onset.pressure > 0);
  // The steps' classes agree with the bracket: every step at or below the unjammed end unjammed.
  for (const OnsetStep& step : onset.steps)
    if (step.packing_fraction <= onset.unjammed_packing_fraction) CHECK_FALSE(step.jammed);
  const long excess = excess_contacts(onset.network.backbone_contacts, onset.network.isostatic_contacts);
  MESSAGE(onset.packing.dimension << "D N = " << onset.packing.size() << ": phi_J in [" << onset.unjammed_packing_fraction
          << ", " << onset.jammed_packing_fraction << "], E/N " << onset.energy_per_particle << ", "
          << onset.network.backbone_contacts << " backbone contacts (isostatic " << onset.network.isostatic_contacts
          << "), " << onset.network.rattlers << " rattlers, " << onset.steps.size() << " minimisations, "
          << onset.iterations << " FIRE iterations, " << onset.seconds << " s");
  CHECK(std::abs(excess) <= 1);
}

void check_certified(const JammingOnset& onset) {
  JammingCertificateOptions options;
  options.contact_tolerance = shrunk_soft_contact_tolerance;
  // The default bound, 1e-6, is for LS packings with gaps <= 1e-9; these gaps reach ~1e-8 and the
  // network's levers amplify them near onset: ask whether a particle can move by 1e-3 instead.
  options.collective.displacement_bound = 1e-3;
  const JammingCertificate certificate = certify_jamming(shrunk_to_contact(onset.packing), options);
  MESSAGE("certificate: " << certificate.verdict_text << " (" << certificate.reason << "), by " << certificate.collective_method);
  CHECK(certificate.verdict == JammingVerdict::jammed);
  CHECK(certificate.network.backbone_contacts == onset.network.backbone_contacts);
}

}  // namespace

// N = 1000, the size of the published windows: ~11 s (3D) and ~6 s (2D) of CPU, so a slow test.
TEST_CASE("harmonic N = 1000 onsets in the published windows, isostatic, certified jammed") {
  struct Case {
    int dimension;
    double start, lowest, highest;  // 3D monodisperse [0.634, 0.646]; 2D bidisperse 1:1.4 [0.835, 0.847]
  };
  for (const Case& c : {Case{3, 0.66, 0.634, 0.646}, Case{2, 0.86, 0.835, 0.847}}) {
    CAPTURE(c.dimension);
    const JammingOnset onset = find_jamming_onset(random_start(c.dimension, 1000, c.start, 1), {1.0, 2.0});
    CHECK(onset.jammed_packing_fraction > c.lowest);
    CHECK(onset.jammed_packing_fraction < c.highest);
    check_onset(onset, 1e-16);
    check_certified(onset);
  }
}

TEST_CASE("3D N = 128 Hertzian from an unjammed start: compresses to a bracket, isostatic") {
  // From phi = 0.55 the search compresses; the Hertzian energy grows as (phi - phi_J)^(5/2).
  const JammingOnset onset = find_jamming_onset(random_start(3, 128, 0.55, 2), {1.0, 2.5});
  CHECK(onset.steps.front().jammed == false);
  CHECK(onset.jammed_packing_fraction > 0.60);
  CHECK(onset.jammed_packing_fraction < 0.67);
  check_onset(onset, 1e-16);
}

TEST_CASE("onset: bad options and a minimisation that cannot converge are errors") {
  const Packing start = random_start(3, 64, 0.66, 3);
  JammingOnsetOptions options;
  options.energy_threshold = -1;
  CHECK_THROWS_WITH_AS(find_jamming_onset(start, {1.0, 2.0}, options), doctest::Contains("energy_threshold"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(find_jamming_onset(start, {-2.0, 2.0}), doctest::Contains("epsilon"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(find_jamming_onset(start, {1.0, 0.9}), doctest::Contains("alpha"), std::invalid_argument);
  options = {};
  options.minimisation.max_iterations = 10;
  CHECK_THROWS_WITH_AS(find_jamming_onset(start, {1.0, 2.0}, options), doctest::Contains("did not converge"),
                       std::runtime_error);
}
