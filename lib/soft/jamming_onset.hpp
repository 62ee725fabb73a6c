#pragma once
// The jamming onset of soft spheres by bisection on the packing fraction (O'Hern, Silbert, Liu &
// Nagel, PRE 68, 011306 (2003)): a minimised state is jammed when its energy per particle stays above
// a threshold (1e-16 epsilon), unjammed when the minimisation takes it below.
//   1. Minimise the start at its packing fraction phi_0.
//   2. Find a bracket: from a jammed start decompress (from the last jammed state), from an unjammed
//      one compress (from the last unjammed state), by initial_step, doubling the step each time,
//      until the classification flips.
//   3. Bisect: minimise the last jammed state, its radii scaled to a packing fraction inside the
//      bracket, and move the bracket's end of the same class there. The packing fraction is the
//      secant estimate of where E / N = 1.5 threshold, or a hundredth of the last jammed energy if
//      higher ((E / N)^(1/alpha) is linear in phi - phi_J above jamming), through the last two jammed states when it lies strictly inside the
//      bracket, else the middle. Stop when the jammed end's energy per particle is
//      below twice the threshold (O'Hern et al.'s window), or the bracket is narrower than
//      relative_bracket phi.
//   4. Probe below: minimise the jammed end at twice its distance to the secant's phi_J (E = 0); it
//      usually unjams and becomes the bracket's lower end (else it is the new jammed end).
// Every change of packing fraction scales the radii at a fixed box, walls and container (positions
// stay; the packing fraction's volume is Boundary::container_volume). The result is
// the last jammed state: the packing just above phi_J, its overlapping pairs and the bracket.
#include <array>
#include <cstddef>
#include <functional>
#include <vector>

#include "analysis/contact_network.hpp"
#include "core/packing.hpp"
#include "soft/soft_minimisation.hpp"

namespace hardpack::soft {

struct JammingOnsetOptions {
  double energy_threshold = 1e-16;  // per particle, in epsilon
  double initial_step = 1e-3;       // first change of packing fraction of the bracket search
  double relative_bracket = 1e-12;  // bisection stops at (phi_high - phi_low) / phi_high below this
  std::size_t max_minimisations = 300;
  SoftMinimisationOptions minimisation;  // its energy floor is set to energy_threshold
};

struct OnsetStep {
  double packing_fraction = 0;
  bool jammed = false;
  SoftMinimisation minimisation;
};

struct JammingOnset {
  Packing packing;                      // the last jammed state, minimised
  double unjammed_packing_fraction = 0; // the bracket: unjammed here ...
  double jammed_packing_fraction = 0;   // ... jammed here (packing's phi)
  double energy_per_particle = 0;       // of packing, in epsilon
  double pressure = 0;                  // of packing
  std::array<double, container_wall + 1> wall_pressures{};  // of packing (SoftMinimisation::wall_pressures)
  // The jammed end's V/N is below twice the threshold (O'Hern et al.'s window). False when the
  // bracket closed first: the state jumps from a finite energy to zero within relative_bracket (its
  // minimum disappears on decompression), a jammed packing but not one at its onset.
  bool within_energy_window = false;
  ContactNetwork network;               // packing's overlapping pairs (relative gap < 0), rattlers removed
  std::vector<OnsetStep> steps;         // every minimisation, in order
  std::size_t iterations = 0;           // FIRE iterations, all minimisations
  double seconds = 0;                   // CPU time
};

// Scales every radius by one factor so that the packing fraction becomes phi (> 0).
void set_packing_fraction(Packing& packing, double phi);

// Throws std::invalid_argument for bad options (naming them; gravity is refused), std::runtime_error when a minimisation
// stops short of both the force tolerance and the energy floor (naming the packing fraction, the
// outcome and the force reached) or the minimisations run out before a bracket is found; Interrupted.
JammingOnset find_jamming_onset(const Packing& start, const SoftPotential& potential,
                                const JammingOnsetOptions& options = {},
                                const std::function<void(const OnsetStep&)>& on_step = {});

}  // namespace hardpack::soft
