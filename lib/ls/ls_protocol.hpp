#pragma once
// The Lubachevsky–Stillinger protocol: particles start as random points, grow to the scene's initial
// packing fraction, then grow at the scene's rate while colliding elastically, with velocities
// rescaled to kT = 1 every `rescale_period` collisions per particle, until the reduced pressure
// (or another stop criterion) is reached; a jamming finish follows. The NVE measurement (protocol
// nve) shares the start, then runs at fixed size and reports the equilibrium pressure.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/packing.hpp"
#include "scene/scene.hpp"

namespace hardpack {

// Growth rate of the start phase (from points to the initial packing fraction).
inline constexpr double start_growth_rate = 0.5;

// Every this many windows the engine is rebuilt from the state alone: a checkpoint window, where an
// interrupt (core/interrupt.hpp) is honoured and from which a resumed run continues bit for bit. The
// linear-programming finish stops within a solver iteration (see LsResult::interrupted).
inline constexpr std::uint64_t ls_windows_per_checkpoint = 8;

// The stages of an event-driven run, in order: the start (points grown to the initial packing
// fraction), then for ls the compression and, when the finish is linear_programming, the finish's
// programs; for nve the equilibration and the measurement.
enum class LsStage { start, compress, linear_programming, equilibrate, measure, done };
// The stages' names in checkpoint files and progress lines.
inline constexpr std::pair<std::string_view, LsStage> ls_stage_names[] = {
    {"start", LsStage::start},           {"compress", LsStage::compress}, {"linear_programming", LsStage::linear_programming},
    {"equilibrate", LsStage::equilibrate}, {"measure", LsStage::measure}, {"done", LsStage::done}};
std::string ls_stage_name(LsStage stage);

struct LsProgress {
  LsStage stage = LsStage::start;
  double packing_fraction = 0;
  double reduced_pressure = 0;
  std::uint64_t collisions = 0;
  double time = 0;
  // Stage linear_programming: programs solved so far, the last one's relative growth eps (0
  // before the first), and whether it converged (the finish's last report).
  int finish_programs = 0;
  double finish_growth = 0;
  bool finish_converged = false;
};

// Everything a run needs to continue from a window boundary: the state is all there is, because the
// engine rebuilds lists and events from it (EventDrivenMD::restart).
struct LsCheckpoint {
  LsStage stage = LsStage::start;
  std::vector<double> positions, velocities;  // N * d, particle-major
  double scale = 0;                   // radius scale: r_i = relative_radius_i * scale
  double time = 0;                    // simulated time so far
  double stage_time = 0;              // simulated time spent in the current stage
  std::uint64_t collisions = 0;
  std::uint64_t events = 0;           // events processed (collisions, stale events, ball exits)
  std::uint64_t stage_collisions = 0;
  std::uint64_t windows = 0;
  double reduced_pressure = 0;        // of the last window
  double virial_sum = 0, kinetic_energy_integral = 0;  // NVE measurement accumulators
  // With walls or a container only: the walls' impulse per unit mass over the NVE measurement.
  std::optional<double> wall_impulse;
  // With walls or a container only: the walls' reduced pressure of the last window (NVE: of the
  // measurement), as reduced_pressure, so that a run resumed in its finish still reports it.
  std::optional<double> wall_pressure;
};

nlohmann::json checkpoint_to_json(const LsCheckpoint& checkpoint);

// Reads a checkpoint's state (its "state" member) for the scene it was written with, validated as
// strictly as the scene: every key present and no other; stage "start", then "compress" (protocol ls)
// or "equilibrate"/"measure" (protocol nve); N * d positions, each in [0, L) of its axis, and N * d
// finite velocities; scale in (0, 1) during the start and >= 1 after it (exactly 1 for nve), with no pair overlapping
// at radii relative radius * scale beyond round-off (relative gap >= -1e-10, by a cell search);
// times, pressure and the NVE accumulators finite and >= 0; integer counters with
// stage_collisions <= collisions <= events and windows a multiple of ls_windows_per_checkpoint (the only
// windows that write checkpoints); with walls or a container, every particle inside them at its radius
// (Boundary::penetrates within 1e-9 of it) and wall_impulse and wall_pressure finite and >= 0, which a periodic
// scene's checkpoint does not have. Throws ValidationError naming the key, e.g. "state.positions[12]".
LsCheckpoint checkpoint_from_json(const nlohmann::json& state, const Scene& scene);

struct LsControl {
  std::function<void(const LsProgress&)> progress;   // called after every window and every finish program
  const LsCheckpoint* resume = nullptr;
};

struct LsResult {
  Packing packing;
  double reduced_pressure = 0;   // of the last window (NVE: over the whole measurement); NaN (JSON null)
                                 // when the stop was met at the start, before any window measured it.
                                 // With walls: P V / (N kT) from the pair and wall virial (walls.hpp)
  // With walls or a container only: the walls' pressure over the same time, impulse per unit wall area
  // per unit time in the same units (edmd/reduced_pressure.hpp, reduced_wall_pressure).
  std::optional<double> wall_pressure;
  double packing_fraction = 0;
  std::uint64_t collisions = 0;
  std::uint64_t events = 0;
  double time = 0;
  double measured_time = 0;      // NVE: length of the measurement
  double collision_rate = 0;     // NVE: collisions per particle per unit time during the measurement
  double kinetic_temperature = 0;
  std::string stop_reason;       // "reduced_pressure", "packing_fraction", "collisions", "time", "interrupted",
                                 // or "packing_fraction_at_start" (the start reached stop.packing_fraction)
  std::string finish;            // the jamming finish used
  double contact_tolerance = 0;  // relative gap below which a pair of the packing is a contact
  // The linear-programming finish, when it ran (see jamming/sequential_lp_jamming.hpp).
  int finish_programs = 0;
  double finish_growth = 0;      // radius factor - 1 that the programs added
  bool finish_converged = false;
  double finish_seconds = 0;
  // An interrupt was requested: at a checkpoint window, or in the linear-programming finish, which
  // then leaves `packing` as far as its programs had jammed it (overlap-free) and the checkpoint at
  // the compression's end (a resumed run repeats the finish).
  bool interrupted = false;
  LsCheckpoint checkpoint;       // the final state (resumable when interrupted)
  double engine_bytes = 0;       // memory of the engine's data structures
};

// Runs a scene whose protocol is ls or nve (protocols/make_packing.hpp dispatches every protocol).
LsResult run_event_driven(const Scene& scene, const LsControl& control = {});

}  // namespace hardpack
