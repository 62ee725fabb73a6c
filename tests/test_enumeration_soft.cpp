// The lectures' claim that hard and soft methods find the same isostatic packings with different
// probabilities, on N = 6 bidisperse disks (ratio 1.4, periodic square): soft onsets by bisection,
// shrunk to contact, against LS jammed by the exact finish. Independent of either protocol's own
// verdict, every class is judged by the jamming certificate on its hard-sphere packing: every soft
// class the certificate finds jammed is isostatic and one of the LS classes (same packing fraction to
// 1e-6 and the same invariants); soft also finds stressed hypostatic states (all overlaps equal, a
// symmetric network with zero modes), which the certificate finds not jammed and LS never reaches, and
// a few onsets whose bracket closed on a discontinuous unjamming leave no backbone once shrunk.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "certify/jamming_certificate.hpp"
#include "enumeration/classify_packings.hpp"
#include "enumeration/enumeration_trials.hpp"
#include "scene/scene.hpp"

using namespace hardpack;

namespace {

struct Classes {
  std::vector<EnumerationTrial> trials;
  PackingClassification classification;
  const EnumerationTrial& representative(std::size_t c) const { return trials[classification.members[c].front()]; }
  double frequency(std::size_t c) const {
    return static_cast<double>(classification.members[c].size()) / static_cast<double>(trials.size());
  }
};

Classes enumerate(const char* protocol, std::uint64_t trials) {
  const Scene scene = parse_scene(nlohmann::json::parse(std::string(R"({"dimension": 2, "seed": 1,
    "particles": {"count": 6, "distribution": {"type": "bidisperse", "ratio": 1.4, "fraction_small": 0.5}},
    "protocol": )") + protocol + "}"));
  std::vector<std::uint64_t> indices(trials);
  for (std::uint64_t k = 0; k < trials; ++k) indices[k] = k;
  Classes classes{run_enumeration_trials(scene, indices, 2)};
  REQUIRE(classes.trials.size() == trials);
  std::vector<PackingInvariants> invariants;
  std::vector<std::uint64_t> index;
  for (const EnumerationTrial& t : classes.trials) {
    invariants.push_back(t.invariants);
    index.push_back(t.index);
  }
  classes.classification = classify_packings(invariants, index, 1e-6);
  return classes;
}

bool certified_jammed(const EnumerationTrial& trial) {
  JammingCertificateOptions options;
  options.contact_tolerance = trial.contact_tolerance;
  options.collective.displacement_bound = 1e-3;  // gaps up to ~1e-8 (docs/soft.md)
  return certify_jamming(trial.packing, options).verdict == JammingVerdict::jammed;
}

}  // namespace

TEST_CASE("soft onsets of 6 disks: the jammed classes are LS's isostatic classes, at other frequencies") {
  const Classes ls = enumerate(R"({"type": "ls", "stop": {"reduced_pressure": 1e4}, "finish": "linear_programming"})", 300);
  const Classes soft = enumerate(R"({"type": "soft"})", 300);
  const std::size_t ls_classes = ls.classification.members.size(), soft_classes = soft.classification.members.size();
  MESSAGE("LS: " << ls_classes << " classes, soft: " << soft_classes);
  for (std::size_t c = 0; c < ls_classes; ++c) REQUIRE(certified_jammed(ls.representative(c)));

  std::size_t soft_jammed = 0, soft_jammed_trials = 0;
  double largest_frequency_difference = 0;  // in standard errors, over the shared classes
  for (std::size_t c = 0; c < soft_classes; ++c) {
    const EnumerationTrial& s = soft.representative(c);
    const bool jammed = certified_jammed(s);
    MESSAGE("soft class phi " << s.invariants.packing_fraction << ", " << s.invariants.backbone_contacts << " of "
            << s.invariants.isostatic_contacts << " contacts, frequency " << soft.frequency(c)
            << (jammed ? ", certified jammed" : ", not jammed"));
    if (!jammed) {
      // Hypostatic, or no backbone at all (a bracket closed on a discontinuous unjamming, docs/soft.md).
      CHECK((s.invariants.backbone_particles == 0 || s.invariants.backbone_contacts < s.invariants.isostatic_contacts));
      continue;
    }
    ++soft_jammed;
    soft_jammed_trials += soft.classification.members[c].size();
    CHECK(s.invariants.backbone_contacts == s.invariants.isostatic_contacts);
    std::size_t matches = 0;
    for (std::size_t l = 0; l < ls_classes; ++l) {
      const EnumerationTrial& h = ls.representative(l);
      if (invariant_distance(s.invariants, h.invariants) > 1e-6) continue;
      ++matches;
      CHECK(std::abs(s.invariants.packing_fraction - h.invariants.packing_fraction) < 1e-6);
      const double p = soft.frequency(c), q = ls.frequency(l);
      const double error = std::sqrt(p * (1 - p) / soft.trials.size() + q * (1 - q) / ls.trials.size());
      largest_frequency_difference = std::max(largest_frequency_difference, std::abs(p - q) / error);
    }
    CHECK(matches == 1);
  }
  MESSAGE(soft_jammed << " jammed soft classes (" << soft_jammed_trials << " trials); largest frequency difference "
          << largest_frequency_difference << " standard errors");
  CHECK(soft_jammed >= 4);
  CHECK(soft_jammed_trials * 10 >= soft.trials.size() * 7);  // most soft onsets are jammed packings
  CHECK(largest_frequency_difference > 5);  // the protocols reach the packings with different probabilities
}

TEST_CASE("enumeration refuses a soft scene under gravity, naming protocol.gravity") {
  const nlohmann::json scene = {{"dimension", 2},
                                {"particles", {{"count", 6}}},
                                {"box", {{"periodic", {true, false}}}},
                                {"protocol", {{"type", "soft"}, {"gravity", 0.01}}}};
  CHECK_THROWS_WITH_AS(validate_enumeration_scene(parse_scene(scene)), doctest::Contains("protocol.gravity"), ValidationError);
}
