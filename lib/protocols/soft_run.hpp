#pragma once
// The soft protocol of a scene (Scene::SoftProtocol, docs/soft.md): random centres in the scene's box
// (inside its walls and container) with its radii at initial_packing_fraction, then the jamming onset
// by bisection (soft/jamming_onset.hpp); under gravity (SoftProtocol::gravity) one minimisation at
// initial_packing_fraction instead.
#include <cstddef>
#include <functional>
#include <map>
#include <string>

#include "core/packing.hpp"
#include "scene/scene.hpp"
#include "soft/jamming_onset.hpp"

namespace hardpack {

struct SoftResult {
  Packing packing;                // the minimised state just above phi_J (overlaps ~1e-8 of sigma), or the settled one
  double contact_tolerance = 0;   // its contacts are the overlapping pairs (relative gap < 0)
  double unjammed_packing_fraction = 0, jammed_packing_fraction = 0;  // the bracket (the packing's phi twice under gravity)
  double energy_per_particle = 0;  // elastic (pairs and walls), in epsilon
  double gravitational_energy_per_particle = 0;  // sum of g x_last / N, in epsilon (0 without gravity)
  double pressure = 0;             // virial (pairs and walls), in epsilon / <sigma>^d of the packing
  // Per wall (core/boundary.hpp's wall_name) the wall's pushes per its area, in epsilon / <sigma>^d;
  // empty in a periodic box.
  std::map<std::string, double> wall_pressures;
  bool within_energy_window = false;  // soft::JammingOnset::within_energy_window; false under gravity
  bool settled_under_gravity = false; // one minimisation under SoftProtocol::gravity, no onset
  std::size_t minimisations = 0, iterations = 0;
  double seconds = 0;
};

// The start: random centres (RandomStream::positions of the scene's seed, trial_index) in the scene's
// box with its radii and boundary, at the box's packing fraction (initial_packing_fraction). A centre
// drawn outside the container (clearance <= 0, Boundary::clearance) is drawn again: the draws of a
// box without a container are those of a periodic one.
Packing soft_start_packing(const Scene& scene, std::uint64_t trial_index = 0);

// The onset from soft_start_packing(scene, trial_index), or under gravity its minimisation.
// Throws as find_jamming_onset does (under gravity std::runtime_error when the minimisation stops short
// of the force tolerance); Interrupted.
SoftResult run_soft(const Scene& scene, std::uint64_t trial_index = 0,
                    const std::function<void(const soft::OnsetStep&)>& on_step = {});

}  // namespace hardpack
