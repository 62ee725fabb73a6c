#pragma once
// Settling under gravity by sequential linear programming, radii fixed: from a packing in walls,
// repeat
//   minimise sum_i m_i g . dx_i over displacements |dx_i,a| <= D, subject to every pair and wall
//   that could close, d_ij + n_ij . (dx_j - dx_i) >= r_i + r_j and the walls' rows as in the
//   jamming finish (sequential_lp_jamming.hpp: planes exact, a container conservatively),
// and move, until the potential energy decreases by less than `energy_tolerance` m g <diameter> per
// particle. The tangent planes lie outside the excluded spheres, so every step is overlap-free to
// the solver's tolerance; a step whose true distances still overlap (round-off) is halved until none
// does. m_i proportional to r_i^d (or all equal, the deposition's engine's masses), g along minus the
// last axis; forces in units of the mean weight <m> g.
//
// At the end no first-order motion lowers the energy: the packing is mechanically stable under
// gravity, and the optimal duals of the last program are its contact forces (in units of m g):
// every particle's weight is balanced by its pair and wall contacts, sum_c f_c n_c(i) = m_i g
// (forces f_c >= 0, pushing i along -n_c): under gravity every particle rests on something. The
// final compaction of a deposition (protocol.final_compaction, deposition_run.hpp).
//
// A program whose step overlaps even at 1e-6 of its length (a start with overlapping pairs) ends the
// settling, not converged.
//
// D halves whenever no particle moves by half of it along any axis or a step was halved for
// round-off, down to 1e-13 mean diameters, and doubles, up to 1/2, when a particle falls by all of it
// (free fall); a particle sliding off another (moving by D across gravity, falling by less) keeps D. Motion
// across gravity costs gravity_settling_lateral_cost weights per D, sum_i,a<last |dx_i,a| / D in the
// objective: without it, motion that does not lower the energy (along a floor) would go to the
// solver's vertex, sliding particles by D every program and stacking falling ones on top of each
// other. It is a threshold: a particle whose contacts' tangential pull is below it in weights stays,
// so the forces balance every weight to it across gravity (exactly along gravity).
#include <cstddef>
#include <vector>

#include "certify/backbone_pairs.hpp"
#include "core/packing.hpp"

namespace hardpack {

inline constexpr double gravity_settling_lateral_cost = 1e-7;  // in weights; 100 times the solver's tolerance

enum class SettlingMasses { proportional_to_volume, equal };

struct GravitySettlingOptions {
  SettlingMasses masses = SettlingMasses::proportional_to_volume;
  double initial_step = 1e-2;       // D at the start, in mean diameters
  double energy_tolerance = 1e-13;  // stop once a program lowers the energy by less (m g <diameter> per particle)
  int max_programs = 500;
};

struct GravitySettling {
  Packing packing;
  int programs = 0;
  bool converged = false;
  double energy_decrease = 0;             // total, in units of m g <diameter> summed over the particles' m
  std::vector<BackbonePair> contacts;     // the last program's rows (pairs and walls)
  std::vector<double> forces;             // their optimal duals: contact forces, in the weights' units
};

// Throws std::invalid_argument for a packing the pair search rejects or bad options,
// std::runtime_error if the solver fails on a program.
GravitySettling settle_under_gravity(const Packing& start, const GravitySettlingOptions& options = {});

}  // namespace hardpack
