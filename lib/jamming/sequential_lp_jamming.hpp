#pragma once
// Exact jamming by sequential linear programming (Torquato & Jiao, Phys. Rev. E 82, 061302, 2010,
// with the box fixed): from a packing near jamming, repeat
//   maximise eps over displacements dx, |dx_i,a| <= D, subject to, for every pair that could close,
//       d_ij + n_ij . (dx_j - dx_i) >= (1 + eps) (r_i + r_j),
// move the particles by dx and scale every radius by 1 + eps, until eps vanishes. The linear
// constraint is the tangent plane of the excluded sphere, which the true distance can only exceed
// (|s + ds| >= n . (s + ds)), so every step is overlap-free and no step loses density. At the end no
// first-order motion of the fixed box makes room to grow: the packing is jammed, with its contacts
// closed to round-off, and the optimal duals of the last program are the contact forces.
//
// With walls (core/boundary.hpp), every wall a particle could reach is a constraint too, the wall
// fixed (certify/backbone_pairs.hpp): a plane along axis a, x_ia + dx_ia >= (1 + eps) r_i at 0 and
// x_ia + dx_ia <= L_a - (1 + eps) r_i at L_a, exact (linear); the container, |rho_i + drho_i| <= R -
// (1 + eps) r_i with rho_i the offset from its axis or centre, linearised conservatively:
//   rhohat . drho + (D / (2 rho)) sum_a |drho_a| <= R - rho - (1 + eps) r_i
// (the tangent plane alone lies outside the concave wall; certify/wall_curvature.hpp derives the
// bound). So every step is overlap-free and penetration-free as the program states it; the radius
// factor of a step is then the smallest of 1 + eps and the true ratios after the move (centre
// distance / (r_i + r_j) of each constrained pair, Boundary::clearance / r_i of every particle), which
// round-off alone can lower. The curvature term costs a slide along the container (curvature / 2) D
// |drho|, which can stop the growth only because D is wide: with container rows, the finish
// converges once the growth vanishes at D <= sqrt(2 growth_tolerance r_i / curvature) on every
// container row, where that cost is below the growth tolerance, and a program whose growth vanishes
// at a wider D halves it. A periodic box has no wall rows: its programs are those above.
//
// Why: growth at a finite rate leaves floppy parts of the network open at any stop pressure (a
// backbone short of the isostatic count), while the program closes exactly the contacts a jammed
// packing needs, in a few tens of programs, from any state whose contact network is nearly formed
// (an LS packing at p >= 1e4, an MC packing after its iterations).
//
// The step bound D adapts: it starts at `initial_step` mean diameters and halves whenever a step uses
// less than half of the bound (the optimum lies inside: a smaller box keeps the program small and
// the linearisation tight) or the round-off undid it, down to 1e-13 mean diameters. Rattlers move
// freely within the bound, so in a packing with rattlers most steps reach it and D stays put.
#include <cstddef>
#include <functional>

#include "core/contact_tolerances.hpp"
#include "core/packing.hpp"

namespace hardpack {

struct SequentialLpJamming;

struct SequentialLpJammingOptions {
  double initial_step = 1e-2;        // D at the start, in mean diameters
  double growth_tolerance = 1e-14;   // stop once a program's optimal relative growth eps is below this
  int max_programs = 200;            // and in any case after this many programs
  // Called after every program with the result so far (programs, last_growth, total_growth,
  // converged), for progress lines.
  std::function<void(const SequentialLpJamming&)> after_program;
};

struct SequentialLpJamming {
  Packing packing;                   // the jammed packing (same box, grown radii, wrapped positions)
  int programs = 0;                  // linear programs solved
  double total_growth = 0;           // radius factor - 1 over all steps
  double last_growth = 0;            // eps of the last program
  double last_step = 0;              // D of the last program, absolute length
  std::size_t last_pairs = 0;        // pairs in the last program
  // last_growth < growth_tolerance. Only then are the contacts closed to round-off, to be counted at
  // sequential_lp_contact_tolerance; a finish stopped by max_programs leaves them as open as the
  // last program did, and its callers count them by their own rule (and say that it did not converge).
  bool converged = false;
  // An interrupt was requested (core/interrupt.hpp): the solver stopped within an iteration, and the
  // packing is that of the last completed step (overlap-free like every step).
  bool interrupted = false;
  double seconds = 0;                // wall time
  // Where the time goes (CPU seconds of this thread, inside CLP's simplex; the rest is the pair search
  // and the program's assembly): the first program, solved from the touching pairs, and every later
  // one, warm started from the previous optimal basis.
  long first_program_iterations = 0;
  double first_program_solver_seconds = 0;
  long warm_iterations = 0;          // over programs 2, 3, ...
  double warm_solver_seconds = 0;
};

// Throws std::invalid_argument for a packing the pair search rejects (see analysis/pair_search.hpp)
// or bad options, std::runtime_error if the solver fails on a program.
SequentialLpJamming jam_by_sequential_lp(const Packing& start, const SequentialLpJammingOptions& options = {});

}  // namespace hardpack
