#pragma once
// The soft protocol of a scene (Scene::SoftProtocol, docs/soft.md): random centres in the scene's box
// with its radii at initial_packing_fraction, then the jamming onset by bisection (soft/jamming_onset.hpp).
#include <cstddef>
#include <functional>

#include "core/packing.hpp"
#include "scene/scene.hpp"
#include "soft/jamming_onset.hpp"

namespace hardpack {

struct SoftResult {
  Packing packing;                // the minimised state just above phi_J (overlaps ~1e-8 of sigma)
  double contact_tolerance = 0;   // its contacts are the overlapping pairs (relative gap < 0)
  double unjammed_packing_fraction = 0, jammed_packing_fraction = 0;  // the bracket
  double energy_per_particle = 0;  // in epsilon
  double pressure = 0;             // virial, in epsilon / <sigma>^d of the packing
  bool within_energy_window = false;  // soft::JammingOnset::within_energy_window
  std::size_t minimisations = 0, iterations = 0;
  double seconds = 0;
};

// trial_index picks the centres' random stream (RandomStream::positions, the scene's seed).
// Throws as find_jamming_onset does; Interrupted.
SoftResult run_soft(const Scene& scene, std::uint64_t trial_index = 0,
                    const std::function<void(const soft::OnsetStep&)>& on_step = {});

}  // namespace hardpack
