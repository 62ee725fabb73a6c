#pragma once
// Hard-particle Monte Carlo growth (the small-N packing method): random points in a periodic box,
// grown uniformly until the closest pair touches; then iterations of one attempted random move of
// every particle in turn (rejected if it creates an overlap) followed by uniform growth until the
// closest pair touches again, for a given number of iterations or until the radii stop growing.
//
// One iteration often grows nothing at all, long before jamming: whenever the moves of both
// particles of the touching pair are rejected (about half the iterations at 30 % acceptance). So the
// tolerance is compared with the relative growth over the last tolerance_window iterations. Near
// jamming the touching pair is caged and the radii can stall for longer than that: 100 disks stop
// at phi 0.81-0.83 where 1e5 iterations reach 0.834, while 6 disks stop at their jammed packing.
// A fixed number of iterations gives the better-defined end point.
//
// Particles of a shape other than spheres (core/particle_shape.hpp) also rotate: every particle
// attempts a translation and then a rotation in each iteration, each move's step adapted to its own
// acceptance (mc/growth_engine.hpp).
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "core/packing.hpp"
#include "core/random.hpp"

namespace hardpack {

struct McOptions {
  std::uint64_t iterations = 10000;      // N_I
  double tolerance = 0.0;                // stop once the radii grew by less than this (relative) ...
  std::uint64_t tolerance_window = 100;  // ... over this many iterations
  double acceptance_target = 0.3;        // the displacement adapts towards this acceptance ratio
  double initial_displacement = 1.0;     // trial moves: half side of a cube, in particle radii
  double initial_rotation_step = 0.5;    // trial rotations (shapes): largest angle per axis, radians
};

// Reported after every iteration.
struct McProgress {
  std::uint64_t iteration = 0;
  double packing_fraction = 0;
  double relative_growth = 0;  // this iteration's radius factor - 1
  double acceptance = 0;       // this iteration's accepted fraction of moves
  double displacement = 0;     // half side of the next iteration's trial moves, in particle radii
  double rotation_acceptance = 0;  // shapes: this iteration's accepted fraction of rotations (NaN for spheres)
  double rotation_step = 0;        // shapes: the next iteration's rotation step, radians (NaN for spheres)
};

struct McRunSummary {
  std::uint64_t iterations = 0;     // iterations done, by this object over its lifetime
  double last_relative_growth = 0;  // NaN before the first iteration
  double acceptance = 0;            // accepted / attempted moves over all iterations (NaN before any)
  bool interrupted = false;         // run() stopped between iterations for an interrupt (core/interrupt.hpp)
  double rotation_acceptance = std::numeric_limits<double>::quiet_NaN();  // shapes: accepted / attempted rotations
};

// The engine behind run_mc_growth, for callers that choose their own box, radii and starting points
// (enumeration of small packings). Only the ratios of the radii matter: the constructor grows them
// until the closest pair touches. Same inputs and engine state -> the same packing, bit for bit.
class McGrowth {
 public:
  // box: d lengths; relative_radii: N positive values; positions: N * d values, particle-major
  // (wrapped into the box here); shape: every particle's (validate_shape's rules), with orientations
  // as Packing::orientations holds them (none for spheres; quaternions normalised here). Throws
  // std::invalid_argument on mismatched sizes, a shape not of this dimension or coincident points.
  McGrowth(int dimension, const std::vector<double>& box, std::vector<double> relative_radii,
           const std::vector<double>& positions, McOptions options = {}, const ParticleShape& shape = {},
           const std::vector<double>& orientations = {});
  ~McGrowth();
  McGrowth(McGrowth&&) noexcept;
  McGrowth& operator=(McGrowth&&) noexcept;

  // One iteration: a sweep of moves, then exact growth and adaptation of the displacement.
  McProgress iterate(RandomEngine& engine);

  // Iterates until options.iterations in total, until the tolerance stops it, or until an interrupt
  // is requested (checked before every iteration).
  McRunSummary run(RandomEngine& engine, const std::function<void(const McProgress&)>& progress = {});

  McRunSummary summary() const;
  Packing packing() const;  // final radii in the given box, with the shape and orientations
  double packing_fraction() const;
  double displacement() const;
  double rotation_step() const;  // radians; NaN for spheres

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace hardpack
