#pragma once
// FIRE 2.0 energy minimisation (Guenole, Noehring, Vaid, Houlle, Xie, Prakash & Bitzek, Comput. Mater.
// Sci. 175, 109584 (2020), Algorithm 2; FIRE: Bitzek et al., PRL 97, 170201 (2006)), unit masses, in
// the form of its authors' LAMMPS implementation (min_style fire, integrator eulerimplicit,
// halfstepback yes, initialdelay yes). Each iteration, with P = F . v at the current state:
//   P > 0: keep = 1 - a, steer = a |v| / |F| (this v, before the kick); after more than `delay` such
//     steps in a row, dt <- min(dt f_inc, dt_max), a <- a f_a;
//   P <= 0 (uphill): stop after max_uphill such steps in a row; unless within the first `delay`
//     iterations (the initial delay), dt <- dt f_dec while that stays >= dt_min, and a <- a_start;
//     then x <- x - dt v / 2 (half a step back), v <- 0 and F is evaluated there;
//   the step dt' = dt, cut so that the velocity before the kick (dt F after a reset) moves no block
//   farther than max_displacement; semi-implicit Euler with the mixing of a downhill step:
//     v <- keep (v + dt' F) + steer F,  x <- x + dt' v.
// Converged when the largest block force norm (a block: one particle's coordinates) is below
// force_tolerance. The energy floor ends a minimisation whose energy falls below it (for the jamming
// onset: a state that unjams). A step is "downhill" when the power P at its end is positive.
#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

namespace hardpack::soft {

struct FireSettings {
  double force_tolerance = 0;  // absolute, > 0
  double time_step = 0;        // initial dt, > 0
  double max_time_step = 0;    // dt_max (the paper: 10 dt)
  double min_time_step = 0;    // dt_min (the paper: 0.02 dt)
  double max_displacement = 0; // per block and step, > 0
  int delay = 20;              // N_delay
  double time_step_growth = 1.1, time_step_shrink = 0.5;  // f_inc, f_dec
  double mixing_start = 0.25, mixing_shrink = 0.99;       // a_start, f_a
  std::size_t max_uphill = 2000;                          // N_P<0,max
  std::size_t max_iterations = 0;
  double energy_floor = -std::numeric_limits<double>::infinity();
};

enum class FireOutcome { converged, below_energy_floor, iteration_limit, uphill_limit };
const char* fire_outcome_name(FireOutcome outcome);  // "converged", "below energy floor", ...

// What the callback sees after every iteration's force evaluation.
struct FireStep {
  std::size_t iteration = 0;
  double energy = 0;
  double max_force = 0;  // largest block force norm
  double time_step = 0;  // dt of the move just made
  double power = 0;      // F . v at the new positions: > 0 for a downhill step
};

struct FireResult {
  FireOutcome outcome = FireOutcome::iteration_limit;
  std::size_t iterations = 0;
  double energy = 0;
  double max_force = 0;
};

// Energy at x, with -grad E written to forces (resized to x's size).
using EnergyAndForces = std::function<double(const std::vector<double>& x, std::vector<double>& forces)>;

// Minimises from x (updated in place) in blocks of block_size (1 to 3) coordinates. Polls the interrupt every
// 256 iterations and throws Interrupted (core/interrupt.hpp). Throws std::invalid_argument for
// settings out of range.
FireResult fire_minimise(std::vector<double>& x, int block_size, const EnergyAndForces& energy_and_forces,
                         const FireSettings& settings, const std::function<void(const FireStep&)>& on_step = {});

}  // namespace hardpack::soft
