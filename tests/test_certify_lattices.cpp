// The jamming certificate on crystals at contact, where the answer is known exactly: the hexagonal
// disk crystal and FCC are collectively jammed in a fixed periodic box (every contact network
// direction is blocked), the square and simple-cubic crystals are not (a row of particles slides along
// itself: its contacts with the neighbouring rows are perpendicular to the motion), and a lone
// particle in a large box is a rattler, so nothing is left to be jammed.
#include <doctest/doctest.h>

#include <cmath>

#include "certify/jamming_certificate.hpp"
#include "support/lattices.hpp"

using hardpack::certify_jamming;
using hardpack::JammingCertificate;
using hardpack::JammingVerdict;

namespace {

JammingCertificate certify(const hardpack::Packing& packing, const hardpack::JammingCertificateOptions& options = {}) {
  const JammingCertificate c = certify_jamming(packing, options);
  MESSAGE(packing.dimension << "D N = " << packing.size() << ": " << c.verdict_text << " (" << c.reason
                            << "), force residual per contact " << c.force_balance.residual_per_contact
                            << ", unjammed " << c.collective.unjammed_particles << ", constrained pairs "
                            << c.collective.constrained_pairs);
  return c;
}

}  // namespace

TEST_CASE("hexagonal disk crystal at contact: jammed, forces balance exactly, no rattler") {
  const JammingCertificate c = certify(hardpack::testing::triangular(8, 5));
  CHECK(c.network.rattlers == 0);
  CHECK(c.network.backbone_contacts == 3 * 80);  // Z = 6
  CHECK(c.forces_balanced);
  CHECK(c.force_balance.residual_per_contact < 1e-12);
  CHECK(c.collectively_jammed);
  CHECK(c.verdict == JammingVerdict::jammed);
  CHECK(c.verdict_text == "jammed");
}

TEST_CASE("FCC crystal at contact: jammed") {
  const JammingCertificate c = certify(hardpack::testing::face_centred_cubic(4));
  CHECK(c.network.rattlers == 0);
  CHECK(c.network.backbone_contacts == 6 * 256);  // Z = 12
  CHECK(c.forces_balanced);
  CHECK(c.collectively_jammed);
  CHECK(c.verdict == JammingVerdict::jammed);
}

TEST_CASE("simple-cubic and square crystals at contact: forces balance but the rows slide, not jammed") {
  for (const hardpack::Packing& packing : {hardpack::testing::simple_cubic(4), hardpack::testing::square(6)}) {
    CAPTURE(packing.dimension);
    // By default the floppy motions decide (the rows' slides), and the force program is not solved;
    // the programs alone find the same unjammed particles, and forces that balance.
    hardpack::JammingCertificateOptions programs_only;
    programs_only.linear_algebra_first = false;
    for (const JammingCertificate& c : {certify(packing), certify(packing, programs_only)}) {
      CAPTURE(c.collective_method);
      CHECK(c.network.rattlers == 0);  // 2d contacts each: not rattlers by counting
      CHECK(c.forces_balanced == (c.collective_method == "linear_program"));
      CHECK_FALSE(c.collectively_jammed);
      // Only the pinned particle is held: every other one lies on a row that misses it along some axis.
      CHECK(c.collective.unjammed_particles == packing.size() - 1);
      CHECK(c.verdict == JammingVerdict::not_jammed);
      CHECK(c.verdict_text == "not jammed");
    }
  }
}

TEST_CASE("a crystal just below contact is not jammed at the displacement bound, and a gas has no backbone") {
  // FCC with every gap 1e-4 of a diameter, far above the default displacement bound (1e-6): the
  // contacts are found at tolerance 1e-3, but every particle can move by the bound.
  hardpack::Packing expanded = hardpack::testing::face_centred_cubic(3, std::sqrt(2.0) / 4 / (1 + 1e-4));
  hardpack::JammingCertificateOptions options;
  options.contact_tolerance = 1e-3;
  const JammingCertificate loose = certify_jamming(expanded, options);
  CHECK(loose.network.rattlers == 0);
  CHECK(loose.collective.unjammed_particles == expanded.size() - 1);
  CHECK(loose.verdict == JammingVerdict::not_jammed);

  const JammingCertificate gas = certify(hardpack::testing::random_packing(3, 20, 10.0, 0.1, 0.1, 1));
  CHECK(gas.network.backbone_particles == 0);
  CHECK(gas.verdict == JammingVerdict::not_jammed);
  CHECK(std::isnan(gas.force_balance.residual_per_contact));
}
