#pragma once
// A scene's MC growth run: relative radii and box from the scene, random starting points, McGrowth.
#include <cstdint>
#include <functional>

#include "core/contact_tolerances.hpp"
#include "core/packing.hpp"
#include "mc/mc_growth.hpp"
#include "scene/scene.hpp"

namespace hardpack {

struct McResult {
  Packing packing;  // final radii in the box described below
  double contact_tolerance = mc_contact_tolerance;  // sequential_lp_contact_tolerance after that finish
  std::uint64_t iterations = 0;
  double last_relative_growth = 0;  // radius factor - 1 of the last iteration
  double acceptance = 0;            // accepted / attempted moves over the run
  double displacement = 0;          // final half side of the trial moves, in particle radii
  double rotation_acceptance = 0;   // shapes: accepted / attempted rotations over the run (NaN for spheres)
  double rotation_step = 0;         // shapes: final rotation step, radians (NaN for spheres)
  int finish_programs = 0;           // linear programs of the finish (mc.finish = linear_programming)
  double finish_growth = 0;          // radius factor - 1 that they added
  // An interrupt stopped the iterations (the finish is then skipped) or the finish's programs: the
  // packing is the valid one reached so far.
  bool interrupted = false;
  double wall_seconds = 0;
};

// The box is box_lengths(scene, relative radii, phi_box) with phi_box = box_packing_fraction(scene):
// mc.initial_packing_fraction if it is > 0, else 0.5 in 2D and 0.3 in 3D. The method is scale-free (radii are grown by the exact
// factor to contact, moves are in units of the radii), so phi_box only sets the length unit of the
// output: the box is that of the relative radii at phi_box, and the final radii are whatever fits.
// The starting points are uniform in the box, drawn from make_engine(seed, monte_carlo, trial_index),
// which then drives the moves: the same scene and trial index give the same packing, bit for bit.
// Particles of scene.shape other than spheres start uniformly oriented, from the same engine after
// the positions (angles uniform in [0, 2 pi) in 2D, quaternions uniform over rotations in 3D).
// With mc.finish = linear_programming the packing is then jammed exactly (jamming/sequential_lp_jamming.hpp).
// An interrupt (core/interrupt.hpp) ends the run early with McResult::interrupted.
McResult run_mc_growth(const Scene& scene, std::uint64_t trial_index = 0,
                       const std::function<void(const McProgress&)>& progress = {});

}  // namespace hardpack
