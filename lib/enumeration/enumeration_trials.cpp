#include "enumeration/enumeration_trials.hpp"

#include <mutex>

#include "analysis/packing_metrics.hpp"
#include "core/interrupt.hpp"
#include "core/parallel_jobs.hpp"
#include "core/random.hpp"
#include "ls/ls_protocol.hpp"
#include "mc/run_mc_growth.hpp"

namespace hardpack {

void validate_enumeration_scene(const Scene& scene) {
  if (scene.count < enumeration_min_particles || scene.count > enumeration_max_particles)
    throw ValidationError("particles.count: enumeration needs " + std::to_string(enumeration_min_particles) + " to " +
                          std::to_string(enumeration_max_particles) + " particles, got " + std::to_string(scene.count));
}

EnumerationTrial run_enumeration_trial(const Scene& scene, std::uint64_t index) {
  EnumerationTrial trial;
  trial.index = index;
  if (scene.protocol == Scene::ProtocolKind::mc) {
    const McResult result = run_mc_growth(scene, index);
    if (result.interrupted) throw Interrupted("an enumeration trial");
    trial.packing = result.packing;
    trial.contact_tolerance = result.contact_tolerance;
  } else {
    Scene trial_scene = scene;
    trial_scene.seed = stream_seed(scene.seed, RandomStream::trial, index);
    const LsResult result = run_ls(trial_scene);
    if (result.interrupted) throw Interrupted("an enumeration trial");
    trial.packing = result.packing;
    trial.contact_tolerance = result.contact_tolerance;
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
