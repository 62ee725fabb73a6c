// Reading a checkpoint's state back, with every rule of checkpoint_from_json (ls_protocol.hpp).
#include <algorithm>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/pair_search.hpp"
#include "ls/ls_protocol.hpp"
#include "core/json_fields.hpp"
#include "scene/initial_conditions.hpp"

namespace hardpack {
namespace {

using nlohmann::json;
using namespace json_fields;

// A checkpoint's pairs touch to round-off (relative gaps of -1e-15 at p = 1e12); any deeper overlap
// did not come from a run.
constexpr double deepest_round_off_overlap = -1e-10;

// count numbers, the one at index k within range(k).
template <class Range>
std::vector<double> read_numbers(const ObjectReader& state, std::string_view key, std::size_t count,
                                 const std::string& what, Range range) {
  const json& value = state.required(key);
  const std::string path = state.path_of(key);
  if (!value.is_array() || value.size() != count)
    throw ValidationError(path + ": must be an array of " + std::to_string(count) + " numbers (" + what + "), got " +
                          (value.is_array() ? std::to_string(value.size()) + " values" : value.dump()));
  std::vector<double> numbers(count);
  for (std::size_t k = 0; k < count; ++k)
    numbers[k] = read_number(value[k], path + "[" + std::to_string(k) + "]", range(k));
  return numbers;
}

// The engine's own slack for a particle on a wall (edmd/walls.hpp, contains).
constexpr double wall_round_off = 1e-9;

void check_no_overlap(const Scene& scene, const std::vector<double>& box, const LsCheckpoint& checkpoint) {
  Packing packing;
  packing.dimension = scene.dimension;
  packing.box = box;
  packing.boundary = scene.boundary;
  packing.positions = checkpoint.positions;
  packing.radii = make_relative_radii(scene);
  for (double& r : packing.radii) r *= checkpoint.scale;
  for_each_pair_below_gap(packing, deepest_round_off_overlap, [&](std::uint32_t i, std::uint32_t j, const double* s) {
    throw ValidationError("state.positions: particles " + std::to_string(i) + " and " + std::to_string(j) +
                          " overlap at state.scale " + format_bound(checkpoint.scale) + " (relative gap " +
                          format_bound(relative_gap(packing, i, j, s)) + ", below " +
                          format_bound(deepest_round_off_overlap) + ")");
  });
  for (std::size_t i = 0; i < packing.size(); ++i)
    if (scene.boundary.penetrates(box, packing.position(i), packing.radii[i], wall_round_off))
      throw ValidationError("state.positions[" + std::to_string(i * packing.dimension) + "]: particle " + std::to_string(i) +
                            " lies outside the walls or the container at state.scale " + format_bound(checkpoint.scale) +
                            " (clearance " + format_bound(scene.boundary.clearance(box, packing.position(i))) +
                            ", radius " + format_bound(packing.radii[i]) + ")");
}

}  // namespace

LsCheckpoint checkpoint_from_json(const json& document, const Scene& scene) {
  const ObjectReader state(document, "state");
  const bool walled = !scene.boundary.fully_periodic(scene.dimension);
  state.allow_only({"stage", "positions", "velocities", "scale", "time", "stage_time", "collisions", "events",
                    "stage_collisions", "windows", "reduced_pressure", "virial_sum", "kinetic_energy_integral", "wall_impulse",
                    "wall_pressure"});
  for (const char* key : {"wall_impulse", "wall_pressure"})
    if (!walled && state.find(key))
      throw ValidationError(state.path_of(key) + ": only a scene with walls or a container has it");
  LsCheckpoint checkpoint;
  const bool nve = scene.protocol == Scene::ProtocolKind::nve;
  // linear_programming: the finish was interrupted; the state is the compression's end, from which
  // the finish's programs run again.
  std::vector<std::pair<std::string_view, LsStage>> stages;
  for (const auto& entry : ls_stage_names) {
    const LsStage s = entry.second;
    const bool of_nve = s == LsStage::equilibrate || s == LsStage::measure;
    const bool of_ls = s == LsStage::compress ||
                       (s == LsStage::linear_programming && scene.ls.finish == JammingFinish::linear_programming);
    if (s == LsStage::start || (nve ? of_nve : of_ls)) stages.push_back(entry);
  }
  checkpoint.stage = read_name(state.required("stage"), state.path_of("stage"), stages);
  const std::size_t d = static_cast<std::size_t>(scene.dimension);
  const std::string per_particle =
      "particles.count " + std::to_string(scene.count) + " x dimension " + std::to_string(d);
  const std::vector<double> box = box_lengths(scene, make_relative_radii(scene), box_packing_fraction(scene));
  checkpoint.positions = read_numbers(state, "positions", scene.count * d, per_particle, [&](std::size_t k) {
    return Interval{.low = 0, .high = box[k % d], .high_open = true};
  });
  checkpoint.velocities = read_numbers(state, "velocities", scene.count * d, per_particle, [](std::size_t) { return Interval{}; });
  const auto number = [&](std::string_view key, const Interval& range) {
    return read_number(state.required(key), state.path_of(key), range);
  };
  const auto counter = [&](std::string_view key, std::uint64_t minimum) {
    return read_integer(state.required(key), state.path_of(key), minimum);
  };
  // The start grows the radii from points to scale 1 (the initial packing fraction); the compression
  // grows them further, the NVE stages keep them.
  checkpoint.scale = number("scale", checkpoint.stage == LsStage::start ? open_interval(0, 1) : at_least(1));
  if (nve && checkpoint.stage != LsStage::start && checkpoint.scale != 1)
    fail(state.path_of("scale"), "must be 1 after the start of an nve run (the size is fixed)", state.required("scale"));
  checkpoint.time = number("time", at_least(0));
  checkpoint.stage_time = number("stage_time", at_least(0));
  checkpoint.reduced_pressure = number("reduced_pressure", at_least(0));
  checkpoint.virial_sum = number("virial_sum", at_least(0));
  checkpoint.kinetic_energy_integral = number("kinetic_energy_integral", at_least(0));
  if (walled) {
    checkpoint.wall_impulse = number("wall_impulse", at_least(0));
    checkpoint.wall_pressure = number("wall_pressure", at_least(0));
  }
  checkpoint.collisions = counter("collisions", 0);
  checkpoint.events = counter("events", checkpoint.collisions);
  checkpoint.stage_collisions = counter("stage_collisions", 0);
  if (checkpoint.stage_collisions > checkpoint.collisions)
    fail(state.path_of("stage_collisions"), "must be <= state.collisions (" + std::to_string(checkpoint.collisions) + ")",
         state.required("stage_collisions"));
  checkpoint.windows = counter("windows", 0);
  if (checkpoint.stage != LsStage::linear_programming && checkpoint.windows % ls_windows_per_checkpoint != 0)
    fail(state.path_of("windows"),
         "must be a multiple of " + std::to_string(ls_windows_per_checkpoint) +
             " (compression checkpoints are written there only)",
         state.required("windows"));

  check_no_overlap(scene, box, checkpoint);
  return checkpoint;
}

}  // namespace hardpack
