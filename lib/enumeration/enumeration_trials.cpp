#include "enumeration/enumeration_trials.hpp"

#include <mutex>
#include <variant>

#include "analysis/packing_metrics.hpp"
#include "core/contact_tolerances.hpp"
#include "core/interrupt.hpp"
#include "core/parallel_jobs.hpp"
#include "protocols/make_packing.hpp"
#include "soft/shrunk_to_contact.hpp"

namespace hardpack {

void validate_enumeration_scene(const Scene& scene) {
  if (scene.protocol == Scene::ProtocolKind::nve)
    throw ValidationError("protocol.type: enumeration needs a protocol that jams (\"ls\", \"mc\" or \"soft\"), got \"nve\"");
  if (scene.protocol == Scene::ProtocolKind::soft && scene.soft.gravity > 0)
    throw ValidationError("protocol.gravity: enumeration needs the soft protocol's jamming onset; under gravity it runs one "
                          "minimisation instead");
  if (!scene.shape.is_sphere())
    throw ValidationError(std::string("particles.shape: enumeration classifies packings of spheres; got \"") +
                          shape_kind_name(scene.shape.kind) + "\"");
  if (scene.count < enumeration_min_particles || scene.count > enumeration_max_particles)
    throw ValidationError("particles.count: enumeration needs " + std::to_string(enumeration_min_particles) + " to " +
                          std::to_string(enumeration_max_particles) + " particles, got " + std::to_string(scene.count));
}

EnumerationTrial run_enumeration_trial(const Scene& scene, std::uint64_t index) {
  EnumerationTrial trial;
  trial.index = index;
  PackingRun run = make_packing(scene, {.trial = index});
  if (!run.interrupted_during.empty()) throw Interrupted("an enumeration trial");
  if (const auto* soft = std::get_if<SoftResult>(&run.result)) {
    // Classified as the hard-sphere packing it touches, so that its classes compare with LS and MC's.
    trial.packing = soft::shrunk_to_contact(soft->packing);
    trial.contact_tolerance = shrunk_soft_contact_tolerance;
  } else {
    trial.contact_tolerance = run.contact_tolerance();
    trial.packing = std::visit([](auto& result) { return std::move(result.packing); }, run.result);
  }
  const ContactNetwork network = compute_contact_network(trial.packing, ContactNetworkOptions{trial.contact_tolerance});
  trial.invariants = compute_packing_invariants(trial.packing, network);
  return trial;
}

std::vector<EnumerationTrial> run_enumeration_trials(const Scene& scene, const std::vector<std::uint64_t>& indices,
                                                     unsigned threads,
                                                     const std::function<void(std::size_t)>& trials_done) {
  std::vector<EnumerationTrial> trials(indices.size());
  std::vector<std::uint8_t> finished(indices.size(), 0);  // one writer per element
  std::size_t done = 0;
  std::mutex mutex;  // guards done and the callback
  run_parallel_jobs(
      indices.size(), threads,
      [&](std::size_t k) {
        try {
          trials[k] = run_enumeration_trial(scene, indices[k]);
        } catch (const Interrupted&) {
          return;  // the trial is dropped; the others stop at their next check
        }
        finished[k] = 1;
        const std::lock_guard lock(mutex);
        ++done;
        if (trials_done) trials_done(done);
      },
      interrupt_requested);
  std::vector<EnumerationTrial> kept;
  kept.reserve(done);
  for (std::size_t k = 0; k < trials.size(); ++k)
    if (finished[k]) kept.push_back(std::move(trials[k]));
  return kept;
}

}  // namespace hardpack
