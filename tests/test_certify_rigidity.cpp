// The rigidity proof of the certificate against answers it does not compute itself: crystals whose
// contact networks are known rigid (triangular, FCC) or floppy (square, simple cubic: rows slide);
// the smallest eigenvalue and the self-stress of a small jammed LS packing against dense
// eigenvalue and singular-value decompositions; rank-nullity (the isostatic count d (N' - 1) + 1
// exceeds minimal rigidity by the one self-stress, so a network less one contact is still rigid and
// one less two has a floppy mode); and the randomised linear program, which must reach the same verdict on the
// packings the proof decides, and must decide alone when wide gaps make the proof inapplicable.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "certify/backbone_pairs.hpp"
#include "certify/contact_rigidity.hpp"
#include "certify/jamming_certificate.hpp"
#include "ls/ls_protocol.hpp"
#include "scene/scene.hpp"
#include "support/dense_rigidity_matrix.hpp"
#include "support/lattices.hpp"

using hardpack::BackbonePair;
using hardpack::ContactRigidity;
using hardpack::JammingCertificate;
using hardpack::JammingVerdict;
using hardpack::Packing;

namespace {

std::vector<std::uint8_t> all_members(const Packing& packing) { return std::vector<std::uint8_t>(packing.size(), 1); }

ContactRigidity rigidity_of_all_contacts(const Packing& packing, const hardpack::ContactRigidityOptions& options = {}) {
  const auto members = all_members(packing);
  return hardpack::compute_contact_rigidity(packing, hardpack::backbone_pairs(packing, members, 1e-9), members,
                                            hardpack::pin_particle(packing.dimension, 0),
                                            options);
}

// A jammed 3D LS packing (default finish, exactly isostatic), N = 64, with its certificate.
struct Jammed {
  Packing packing;
  double contact_tolerance;
  JammingCertificate certificate;
};

JammingCertificate certify_with(const Packing& packing, double contact_tolerance, bool linear_algebra_first,
                                bool linear_programs) {
  hardpack::JammingCertificateOptions options;
  options.contact_tolerance = contact_tolerance;
  options.linear_algebra_first = linear_algebra_first;
  options.linear_programs = linear_programs;
  return hardpack::certify_jamming(packing, options);
}

Jammed small_jammed_packing() {
  const nlohmann::json scene = {{"dimension", 3}, {"particles", {{"count", 64}}}, {"seed", 3}};
  const hardpack::LsResult result = hardpack::run_event_driven(hardpack::parse_scene(scene));
  hardpack::JammingCertificateOptions options;
  options.contact_tolerance = result.contact_tolerance;
  return {result.packing, result.contact_tolerance, hardpack::certify_jamming(result.packing, options)};
}

}  // namespace

TEST_CASE("rigidity of crystal contact networks: triangular and FCC rigid, square and simple cubic floppy") {
  for (const Packing& packing : {hardpack::testing::triangular(8, 5), hardpack::testing::face_centred_cubic(3)}) {
    const ContactRigidity r = rigidity_of_all_contacts(packing);
    CAPTURE(packing.dimension);
    MESSAGE(packing.dimension << "D crystal: smallest eigenvalue " << r.smallest_eigenvalue);
    CHECK(r.rigid);
    CHECK(r.smallest_eigenvalue > 1e-3);  // a crystal's softest mode: the longest wavelength, L ~ 5 cells
    CHECK(r.degrees_of_freedom == (packing.size() - 1) * static_cast<std::size_t>(packing.dimension));
  }
  for (const Packing& packing : {hardpack::testing::square(6), hardpack::testing::simple_cubic(4)}) {
    const ContactRigidity r = rigidity_of_all_contacts(packing);
    CAPTURE(packing.dimension);
    CHECK_FALSE(r.rigid);
    CHECK(r.smallest_eigenvalue < 1e-12);
  }
}

TEST_CASE("a jammed LS packing: eigenvalue and self-stress agree with dense decompositions; two contacts less are floppy") {
  const Jammed jammed = small_jammed_packing();
  const JammingCertificate& c = jammed.certificate;
  REQUIRE(c.verdict == JammingVerdict::jammed);
  REQUIRE(c.network.backbone_contacts == c.network.isostatic_contacts);
  CHECK(c.force_balance.method == "linear_algebra");
  CHECK(c.collective_method == "rigidity");
  CHECK(c.stress_margin < 1e-3);  // the forces' residual is far too small to hide a motion
  const int d = jammed.packing.dimension;
  const std::vector<BackbonePair>& contacts = c.force_balance.contacts;
  const Eigen::MatrixXd r = hardpack::testing::dense_rigidity_matrix(contacts, jammed.packing.size(), d);

  // The smallest eigenvalue of R^T R with the pinned particle's columns and the rattlers' removed.
  std::vector<Eigen::Index> kept;
  std::vector<std::uint8_t> backbone(jammed.packing.size());
  for (std::size_t i = 0; i < backbone.size(); ++i) backbone[i] = !c.network.rattler[i];
  const std::uint32_t pin = hardpack::most_coordinated(backbone, c.network.coordination);
  CHECK(c.collective.pinned == pin);  // reported, though the program did not run
  for (std::size_t i = 0; i < backbone.size(); ++i)
    if (backbone[i] && i != pin)
      for (int a = 0; a < d; ++a) kept.push_back(static_cast<Eigen::Index>(i) * d + a);
  Eigen::MatrixXd reduced(r.rows(), static_cast<Eigen::Index>(kept.size()));
  for (std::size_t k = 0; k < kept.size(); ++k) reduced.col(static_cast<Eigen::Index>(k)) = r.col(kept[k]);
  const Eigen::VectorXd eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(reduced.transpose() * reduced, Eigen::EigenvaluesOnly).eigenvalues();
  MESSAGE("N = 64: smallest eigenvalue " << eigenvalues[0] << " (dense), " << c.rigidity.smallest_eigenvalue
                                         << " (inverse iteration), next " << eigenvalues[1]);
  // A Rayleigh quotient: never below the smallest eigenvalue; the default iterations resolve the
  // softest mode against the next one, more converge to it.
  CHECK(c.rigidity.smallest_eigenvalue >= eigenvalues[0] * (1 - 1e-9));
  CHECK(c.rigidity.smallest_eigenvalue < eigenvalues[1]);
  hardpack::ContactRigidityOptions converged;
  converged.iterations = 100;
  const hardpack::RigidMotionGauge pinned = hardpack::pin_particle(jammed.packing.dimension, pin);
  const ContactRigidity precise = hardpack::compute_contact_rigidity(
      jammed.packing, contacts, backbone, pinned, converged);
  CHECK(precise.smallest_eigenvalue == doctest::Approx(eigenvalues[0]).epsilon(1e-9));

  // The self-stress: the null vector of R^T (smallest singular value), scaled to mean 1.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(r.transpose(), Eigen::ComputeFullV);
  Eigen::VectorXd stress = svd.matrixV().col(svd.matrixV().cols() - 1);
  stress *= static_cast<double>(stress.size()) / stress.sum();
  double largest_difference = 0;
  for (Eigen::Index k = 0; k < stress.size(); ++k)
    largest_difference = std::max(largest_difference, std::abs(stress[k] - c.force_balance.forces[static_cast<std::size_t>(k)]));
  MESSAGE("self-stress against the dense null vector: largest difference " << largest_difference << " mean forces");
  CHECK(largest_difference < 1e-9);
  CHECK(stress.minCoeff() > 0);

  // Less one contact: d (N' - 1) rows for as many degrees of freedom, minimally rigid. Less two: a
  // kernel beyond the translations.
  const std::vector<BackbonePair> one_less(contacts.begin() + 1, contacts.end());
  CHECK(hardpack::compute_contact_rigidity(jammed.packing, one_less, backbone, pinned).rigid);
  const std::vector<BackbonePair> two_less(contacts.begin() + 2, contacts.end());
  const ContactRigidity floppy = hardpack::compute_contact_rigidity(jammed.packing, two_less, backbone, pinned);
  CHECK_FALSE(floppy.rigid);
  CHECK(floppy.smallest_eigenvalue < 1e-12);
}

TEST_CASE("the proof and the linear program agree where the proof applies; wide gaps leave it to the program") {
  const Jammed jammed = small_jammed_packing();
  const JammingCertificate program = certify_with(jammed.packing, jammed.contact_tolerance, false, true);
  CHECK(jammed.certificate.collective_method == "rigidity");
  CHECK(program.collective_method == "linear_program");
  CHECK(program.verdict == jammed.certificate.verdict);
  CHECK(program.collective.unjammed_particles == 0);
  CHECK(jammed.certificate.gap_motion < 1e-2);

  // Every radius 1e-5 smaller: the same contact network at tolerance 1e-4, as rigid, but its gaps are
  // ten times the displacement bound, so the network can move by the bound: not jammed there.
  Packing shrunk = jammed.packing;
  for (double& radius : shrunk.radii) radius *= 1 - 1e-5;
  hardpack::JammingCertificateOptions wide;
  wide.contact_tolerance = 1e-4;
  const JammingCertificate loose = hardpack::certify_jamming(shrunk, wide);
  MESSAGE("shrunk by 1e-5: " << loose.verdict_text << ", gap motion " << loose.gap_motion);
  CHECK(loose.rigidity.rigid);
  CHECK(loose.gap_motion > wide.collective.unjammed_fraction);
  CHECK(loose.collective_method == "linear_program");
  CHECK(loose.verdict == JammingVerdict::not_jammed);
}

TEST_CASE("crystals: the self-stress is equal forces on every contact, and the proof decides") {
  // By symmetry equal forces balance every particle of a crystal whose contacts come in opposite pairs.
  for (const Packing& packing : {hardpack::testing::triangular(8, 5), hardpack::testing::face_centred_cubic(3)}) {
    const JammingCertificate c = hardpack::certify_jamming(packing);
    CAPTURE(packing.dimension);
    CHECK(c.force_balance.method == "linear_algebra");
    CHECK(c.collective_method == "rigidity");
    CHECK(c.verdict == JammingVerdict::jammed);
    double largest_deviation = 0;
    for (const double f : c.force_balance.forces) largest_deviation = std::max(largest_deviation, std::abs(f - 1));
    CHECK(largest_deviation < 1e-12);
  }
}

TEST_CASE("linear algebra alone: what it proves is jammed or not jammed, what it cannot decide is undecided") {
  const Jammed jammed = small_jammed_packing();
  const JammingCertificate proven = certify_with(jammed.packing, jammed.contact_tolerance, true, false);
  CHECK(proven.verdict == JammingVerdict::jammed);
  CHECK(proven.collective_method == "rigidity");

  // The same scene stopped at p = 1e4: hypostatic, and its floppy motions decide as the programs do.
  const nlohmann::json scene = {{"dimension", 3}, {"particles", {{"count", 64}}}, {"seed", 3},
                                {"protocol", {{"stop", {{"reduced_pressure", 1e4}}}, {"finish", "none"}}}};
  const hardpack::LsResult early = hardpack::run_event_driven(hardpack::parse_scene(scene));
  CHECK(certify_with(early.packing, early.contact_tolerance, false, true).verdict == JammingVerdict::not_jammed);
  const JammingCertificate floppy = certify_with(early.packing, early.contact_tolerance, true, false);
  MESSAGE("p = 1e4 by linear algebra alone: " << floppy.verdict_text << " (" << floppy.reason << ")");
  CHECK(floppy.verdict == JammingVerdict::not_jammed);
  CHECK(floppy.collective_method == "floppy_motion");

  // Rigid, but with gaps ten times the displacement bound (every radius 1e-5 smaller): neither the
  // proof nor a floppy motion applies, and the algebra alone must not claim either answer.
  Packing shrunk = jammed.packing;
  for (double& radius : shrunk.radii) radius *= 1 - 1e-5;
  const JammingCertificate open = certify_with(shrunk, 1e-4, true, false);
  MESSAGE("shrunk by 1e-5, linear algebra alone: " << open.verdict_text << " (" << open.reason << ")");
  CHECK(open.rigidity.rigid);
  CHECK(open.verdict == JammingVerdict::undecided);
  CHECK(open.verdict_text == "undecided");
  CHECK(open.collective_method == "none");
}
