#pragma once
// The trials of an enumeration: trial k jams its own packing, reproducible alone, by make_packing
// with ProtocolHooks::trial = k (protocols/make_packing.hpp gives each protocol's seeds).
#include <cstdint>
#include <functional>
#include <vector>

#include "core/packing.hpp"
#include "enumeration/packing_invariants.hpp"
#include "scene/scene.hpp"

namespace hardpack {

// Enumeration is meant for small systems, where distinct packings recur.
inline constexpr std::size_t enumeration_min_particles = 3;
inline constexpr std::size_t enumeration_max_particles = 64;


// Throws ValidationError when the scene's protocol does not jam (nve), its particles are not spheres
// (particles.shape) or its particle count is outside the enumeration range.
void validate_enumeration_scene(const Scene& scene);

struct EnumerationTrial {
  std::uint64_t index = 0;
  Packing packing;
  double contact_tolerance = 0;  // relative gap below which a pair is a contact
  PackingInvariants invariants;
};

// Throws Interrupted (core/interrupt.hpp) when an interrupt stopped the trial's run.
EnumerationTrial run_enumeration_trial(const Scene& scene, std::uint64_t index);

// The given trials on `threads` threads; the result is in the order of `indices` whatever the threads.
// `trials_done` is called (one thread at a time) with the number of finished trials. Once an
// interrupt is requested no trial starts and those under way stop (LS at their next checkpoint
// window, MC at their next iteration): the result then holds the finished trials alone, fewer than
// `indices`, each the same as in an uninterrupted run.
std::vector<EnumerationTrial> run_enumeration_trials(const Scene& scene, const std::vector<std::uint64_t>& indices,
                                                     unsigned threads,
                                                     const std::function<void(std::size_t)>& trials_done = {});

}  // namespace hardpack
