#include "protocols/make_packing.hpp"

#include <cmath>

#include "core/random.hpp"
#include "protocols/packing_forces.hpp"

namespace hardpack {

namespace {

LsControl ls_control(const ProtocolHooks& hooks) {
  LsControl control;
  control.resume = hooks.resume;
  if (hooks.progress) control.progress = [&hooks](const LsProgress& p) { hooks.progress(p); };
  return control;
}

// The scene an LS, NVE or deposition run starts from: the scene itself, or for enumeration trial k
// the scene with seed stream_seed(seed, RandomStream::trial, k) (ProtocolHooks::trial).
Scene scene_for_trial(const Scene& scene, const ProtocolHooks& hooks) {
  Scene run_scene = scene;
  if (hooks.trial) run_scene.seed = stream_seed(scene.seed, RandomStream::trial, *hooks.trial);
  return run_scene;
}

PackingRun event_driven_run(const Scene& scene, const ProtocolHooks& hooks) {
  const Scene run_scene = scene_for_trial(scene, hooks);
  const bool nve = scene.protocol == Scene::ProtocolKind::nve;
  PackingRun run{.result = run_event_driven(run_scene, ls_control(hooks))};
  const LsResult& result = std::get<LsResult>(run.result);
  run.jams = !nve;
  run.metrics = {{"reduced_pressure", result.reduced_pressure}, {"collisions", result.collisions},
                 {"events", result.events}, {"simulated_time", result.time}, {"stop_reason", result.stop_reason}};
  if (result.wall_pressure) run.metrics["wall_pressure"] = *result.wall_pressure;
  if (nve) {
    run.metrics["measured_time"] = result.measured_time;
    run.metrics["collision_rate_per_particle"] = result.collision_rate;
  } else {
    run.metrics["jamming_finish"] = result.finish;
    if (result.finish_programs > 0 || result.checkpoint.stage == LsStage::linear_programming) {
      run.metrics["linear_programming_finish"] = {{"programs", result.finish_programs},
                                                  {"radius_growth", result.finish_growth},
                                                  {"converged", result.finish_converged}};
      run.timings["finish_seconds"] = result.finish_seconds;
    }
  }
  if (result.interrupted) run.interrupted_during = ls_stage_name(result.checkpoint.stage);
  return run;
}

PackingRun mc_run(const Scene& scene, const ProtocolHooks& hooks) {
  std::function<void(const McProgress&)> progress;
  if (hooks.progress) progress = [&hooks](const McProgress& p) { hooks.progress(p); };
  PackingRun run{.result = run_mc_growth(scene, hooks.trial.value_or(0), progress)};
  const McResult& result = std::get<McResult>(run.result);
  run.metrics = {{"iterations", result.iterations}, {"last_relative_growth", result.last_relative_growth},
                 {"acceptance", result.acceptance}, {"jamming_finish", jamming_finish_name(scene.mc.finish)}};
  if (!scene.shape.is_sphere()) run.metrics["rotation_acceptance"] = result.rotation_acceptance;
  if (result.interrupted) run.interrupted_during = "mc_growth";
  return run;
}

PackingRun soft_run(const Scene& scene, const ProtocolHooks& hooks) {
  std::function<void(const soft::OnsetStep&)> progress;
  if (hooks.progress) progress = [&hooks](const soft::OnsetStep& step) { hooks.progress(step); };
  PackingRun run{.result = run_soft(scene, hooks.trial.value_or(0), progress)};
  const SoftResult& result = std::get<SoftResult>(run.result);
  run.jams = false;
  nlohmann::json soft = {{"energy_per_particle", result.energy_per_particle},
                         {"pressure", result.pressure},
                         {"fire_iterations", result.iterations}};
  if (result.settled_under_gravity) {
    soft["packing_fraction"] = result.jammed_packing_fraction;
    soft["gravitational_energy_per_particle"] = result.gravitational_energy_per_particle;
  } else {
    soft["unjammed_packing_fraction"] = result.unjammed_packing_fraction;
    soft["jammed_packing_fraction"] = result.jammed_packing_fraction;
    soft["within_energy_window"] = result.within_energy_window;
    soft["minimisations"] = result.minimisations;
  }
  if (!result.wall_pressures.empty()) soft["wall_pressures"] = result.wall_pressures;
  run.metrics = {{result.settled_under_gravity ? "soft_settled" : "soft_onset", std::move(soft)}};
  run.timings["soft_seconds"] = result.seconds;
  return run;
}

PackingRun deposition_run(const Scene& scene, const ProtocolHooks& hooks) {
  const Scene run_scene = scene_for_trial(scene, hooks);
  std::function<void(const DepositionProgress&)> progress;
  if (hooks.progress) progress = [&hooks](const DepositionProgress& p) { hooks.progress(p); };
  PackingRun run{.result = run_deposition(run_scene, progress)};
  const DepositionResult& result = std::get<DepositionResult>(run.result);
  run.jams = false;  // settled under gravity: a mechanically stable deposit, not a jammed packing of a closed box
  const auto number_or_null = [](double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); };
  run.metrics = {{"deposition",
                  {{"settled", result.settled},
                   {"kinetic_energy_per_particle", result.kinetic_energy_per_particle},
                   {"potential_energy_per_particle", result.potential_energy_per_particle},
                   {"time", result.time},
                   {"collisions", result.collisions},
                   {"wall_contacts", result.wall_contacts},
                   {"bulk_margin", deposition_bulk_margin},
                   {"bulk_particles", result.bulk_particles},
                   {"bulk_packing_fraction", number_or_null(result.bulk_packing_fraction)}}}};
  if (scene.deposition.batches > 1) run.metrics["deposition"]["batches_poured"] = result.batches_poured;
  if (const auto& compaction = result.compaction) {
    run.metrics["deposition"]["final_compaction"] = {
        {"programs", compaction->programs},
        {"converged", compaction->converged},
        {"energy_decrease_per_particle", compaction->energy_decrease_per_particle},
        {"bulk_packing_fraction_before", number_or_null(compaction->bulk_packing_fraction_before)},
        {"force_unit", "m g, the weight of one particle"}};
    run.members = protocol_force_members(result.packing, compaction->contacts, compaction->forces);
  }
  run.timings["deposition_seconds"] = result.seconds;
  if (result.interrupted) run.interrupted_during = "deposition";
  return run;
}

}  // namespace

const Packing& PackingRun::packing() const {
  return std::visit([](const auto& r) -> const Packing& { return r.packing; }, result);
}

double PackingRun::contact_tolerance() const {
  return std::visit([](const auto& r) { return r.contact_tolerance; }, result);
}

const LsCheckpoint* PackingRun::checkpoint() const {
  const auto* ls = std::get_if<LsResult>(&result);
  return ls && ls->interrupted ? &ls->checkpoint : nullptr;
}

PackingRun make_packing(const Scene& scene, const ProtocolHooks& hooks) {
  switch (scene.protocol) {
    case Scene::ProtocolKind::ls:
    case Scene::ProtocolKind::nve:
      return event_driven_run(scene, hooks);
    case Scene::ProtocolKind::mc:
      if (hooks.resume) throw std::invalid_argument("make_packing: mc runs have no checkpoints to resume");
      return mc_run(scene, hooks);
    case Scene::ProtocolKind::soft:
      if (hooks.resume) throw std::invalid_argument("make_packing: soft runs have no checkpoints to resume");
      return soft_run(scene, hooks);
    case Scene::ProtocolKind::deposition:
      if (hooks.resume) throw std::invalid_argument("make_packing: deposition runs have no checkpoints to resume");
      return deposition_run(scene, hooks);
  }
  throw std::invalid_argument("make_packing: unknown protocol");
}

}  // namespace hardpack
