#pragma once
// The one way to make a packing from a scene: make_packing dispatches the scene's protocol (LS
// compression, MC growth, the NVE measurement) and returns its packing with what the protocol
// measured. generate, enumerate, the benchmarks and the Python module all call it; a new protocol
// joins here (docs/extending.md): a Scene::ProtocolKind, its scene keys, its run, one case below.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <variant>

#include <nlohmann/json.hpp>

#include "core/packing.hpp"
#include "ls/ls_protocol.hpp"
#include "mc/run_mc_growth.hpp"
#include "protocols/deposition_run.hpp"
#include "protocols/soft_run.hpp"
#include "scene/scene.hpp"

namespace hardpack {

// What a running protocol reports: LsProgress for ls and nve, McProgress for mc, each minimisation
// of the onset for soft, DepositionProgress every N collisions of a deposition.
using ProtocolProgress = std::variant<LsProgress, McProgress, soft::OnsetStep, DepositionProgress>;

struct ProtocolHooks {
  std::function<void(const ProtocolProgress&)> progress;
  // Continue an interrupted ls or nve run from its checkpoint (protocols/checkpoint_file.hpp).
  const LsCheckpoint* resume = nullptr;
  // Run enumeration trial k instead of the scene's own run: LS and NVE trials take the seed
  // stream_seed(seed, RandomStream::trial, k), MC trials the scene's seed with trial index k
  // (mc/run_mc_growth.hpp), so that trial k is the same packing however the trials are shared out.
  std::optional<std::uint64_t> trial;
};

// The protocol's own result, with everything it measured.
using ProtocolResult = std::variant<LsResult, McResult, SoftResult, DepositionResult>;

struct PackingRun {
  ProtocolResult result;
  // The protocol's measurements as the packing document's "metrics" carries them: ls: reduced_pressure,
  // collisions, events, simulated_time, stop_reason, jamming_finish (and linear_programming_finish
  // when it ran), and with walls or a container wall_pressure (LsResult::wall_pressure); nve: the same without a finish, with measured_time and collision_rate_per_particle;
  // mc: iterations, last_relative_growth, acceptance, jamming_finish; soft: the bracket, energy per
  // particle, pressure in epsilon / <sigma>^d, minimisations, FIRE iterations; deposition: settled, the
  // energies per particle in m g <d>, time, collisions, wall contacts and the bulk's packing fraction. Dimensionless, so either
  // output unit gives them bit for bit.
  nlohmann::json metrics = nlohmann::json::object();
  nlohmann::json timings = nlohmann::json::object();  // seconds of the run's phases, for the provenance
  // Further top-level members of the packing document: a compacted deposition's contact_forces and
  // wall_forces (protocols/packing_forces.hpp reads them).
  nlohmann::json members = nlohmann::json::object();
  // The phase an interrupt stopped ("start", "compress", "linear_programming", "equilibrate",
  // "measure", "mc_growth", "deposition"); empty when the run finished.
  std::string interrupted_during{};
  // The protocol makes a jammed packing of hard particles (ls, mc), so the jamming certificate applies
  // to it; an nve run's packing is an equilibrium fluid, a soft one overlaps (certify it shrunk to
  // contact, docs/soft.md).
  bool jams = true;

  const Packing& packing() const;
  // Relative gap below which a pair of the packing is a contact (the protocol's rule).
  double contact_tolerance() const;
  // An interrupted ls or nve run's state, from which make_packing with hooks.resume continues bit for
  // bit; null for mc and for finished runs.
  const LsCheckpoint* checkpoint() const;
};

// The packing in initial mean diameters (io/output_units.hpp converts it for output). Interrupts
// (core/interrupt.hpp) end the run early with interrupted_during set and a valid packing.
PackingRun make_packing(const Scene& scene, const ProtocolHooks& hooks = {});

}  // namespace hardpack
