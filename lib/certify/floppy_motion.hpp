#pragma once
// Floppy motions by linear algebra: the fast way to prove a packing NOT jammed, where the
// collective-jamming program takes minutes (a hypostatic N = 1e4 backbone: > 10 min).
//
// R is the rigidity matrix of the program's own pairs (every backbone pair a motion within the bound
// D could close, walls included; collective_jamming.hpp), one particle pinned (with walls: the
// components of certify/rigid_motion_gauge.hpp held). A floppy motion dx (R dx = 0) keeps
// every pair length to first order and opens them to second order (|x_ij + dx_ij|^2 = |x_ij|^2 +
// |dx_ij|^2 when n . dx_ij = 0): it moves particles without closing a pair, however narrow the gaps,
// and its particles are not held by their cages but free to the bound. It is a feasible point of the
// program without using the gaps' slack.
//
// The motions come from shifted inverse iteration: x <- (K + delta I)^-1 x from a random start,
// K = R^T R. An eigenvector of K with eigenvalue lambda is scaled by 1 / (lambda + delta): the
// kernel (lambda = 0 but for round-off ~1e-15) by 1 / delta, a rigid mode by at most 1 / lambda, so
// every iteration shrinks the rigid part relative to the kernel by delta / lambda, and x tends to
// the random start's projection onto the kernel: a random floppy motion. With delta = 1e-11 (four
// orders above the round-off of K, whose norm is <= 2 z_max) and 6 iterations, a soft rigid mode at
// lambda = 1e-9 is left at 1e-12 of its share.
//
// Nothing here is trusted: each motion, scaled to |dx|_inf = D, must close no pair by more than the
// program's feasibility tolerance (1e-9 D; sparse_lp.hpp), gaps not counted, or it is dropped; a
// container contact's closing includes its second-order term curvature |drho|^2 / 2
// (certify/wall_curvature.hpp), since a motion along a concave wall presses into it. A
// rigid network yields no motion that passes: what is left of a rigid mode u closes some pair by
// ~sqrt(lambda) |u|, far above the tolerance for lambda >= 1e-10 (the rigidity threshold).
// A particle is moved when a kept motion displaces it by more than moved_fraction (1e-3) of D. This
// is not the program's threshold (half the bound, which suits an optimum pushing particles to the
// bound): a random floppy motion spreads its amplitude, and any displacement in a motion that closes
// nothing is a real flex, not a rattle within the gaps (the gaps are not used). Measured on a
// hypostatic N = 1e4 packing: 64 particles beyond 0.5 D, all 9719 beyond 1e-2 D; on a 3D N = 1000
// packing from the fast setting, 828 moved against 827 unjammed by the program.
#include <cstdint>
#include <vector>

#include "certify/collective_jamming.hpp"
#include "core/packing.hpp"

namespace hardpack {

struct FloppyMotionOptions {
  double shift = 1e-11;  // delta, in the units of K (unit normals)
  int iterations = 6;    // of the shifted inverse iteration
  int motions = 8;       // random starts, iterated together (one block solve per iteration)
  double moved_fraction = 1e-3;  // of D: a kept motion moving a particle further moves it
  std::uint64_t seed = 1;
};

struct FloppyMotions {
  // As the program reports it: the unjammed particles (moved beyond moved_fraction x D by a kept
  // motion), largest displacement / D per particle, pairs, the pinned particle, seconds;
  // objectives = the motions tried, objectives_solved = those kept.
  CollectiveJamming found;
  std::vector<std::vector<double>> motions;  // the kept motions dx: d per particle, absolute lengths,
                                             // zero outside the backbone and at the pinned particle
  bool factorised = false;                   // K + delta I factorised (fails only on bad input)
};

// member[i] != 0 marks the backbone; the bound, the pairs and the pinned particle are the program's.
FloppyMotions find_floppy_motions(const Packing& packing, const std::vector<std::uint8_t>& member,
                                  const std::vector<int>& coordination, const CollectiveJammingOptions& collective,
                                  const FloppyMotionOptions& options = {});

}  // namespace hardpack
