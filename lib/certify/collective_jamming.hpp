#pragma once
// Collective jamming by the randomised linear-programming test of Donev, Torquato, Stillinger and
// Connelly (J. Comput. Phys. 197, 139, 2004): maximise a random linear objective b . dx over small
// displacements dx of the backbone particles, |dx_i,a| <= D, subject to the linearised non-overlap
// constraint of every backbone pair that such a motion could close,
//     n_ij . (dx_j - dx_i) >= -h_ij          (h_ij the actual surface gap),
// with one particle pinned (removing the d translations of the periodic box) and the box fixed.
// With walls (core/boundary.hpp): a wall that the motion could close is a pair with a fixed partner,
// -n . dx_i >= -h (the wall's rows are exact for a plane; a container's carries the conservative
// curvature term of certify/wall_curvature.hpp, so that a motion found penetrates no wall), and the
// boundary's free rigid motions, not the d translations, are removed (certify/rigid_motion_gauge.hpp).
// In a jammed packing every motion is confined by the gaps, |dx| = O(h) << D; a particle that reaches
// the bound belongs to a floppy motion and is unjammed. The linearised constraints are stricter than
// the true ones (the tangent plane lies outside the excluded sphere), so a motion found is a real one:
// "unjammed" is rigorous, "jammed" holds to first order in D.
//
// Tolerances (defaults chosen for packings whose contact gaps are <= ~1e-9 of a diameter):
// - D = displacement_bound x mean diameter, 1e-6: far above the contact gaps of a packing at
//   p >= 1e9 (h ~ 1/p) and far below the gaps of one that is not yet jammed (p = 1e4: h ~ 1e-4),
//   with a linearisation error D^2 / sigma = 1e-12 of a diameter. A packing is certified at this
//   resolution: no backbone particle can move by D.
// - Unknowns are scaled, y = dx / D in [-1, 1], so CLP's feasibility tolerance (1e-9, sparse_lp.hpp)
//   is 1e-9 D ~ 1e-15 diameters, below the smallest gaps that matter (1e-12 at p = 1e12).
// - Pairs: every backbone pair with surface gap below 2 sqrt(d) D, the most a pair can close under
//   the bound; farther pairs cannot constrain. A negative gap (an overlap from round-off, which the
//   LS output keeps above -1e-12) counts as zero: a stressed network cannot open all its contacts at
//   once, so demanding that an overlap open would make the program infeasible.
// - Unjammed: max_a |dx_i,a| > unjammed_fraction x D (0.5) in any objective. A jammed particle moves
//   by the gaps of its cage, amplified by the network's levers; the threshold leaves a factor
//   0.5 D / h (5e5 at h = 1e-12 and the defaults) for that amplification.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "certify/backbone_pairs.hpp"
#include "core/packing.hpp"

namespace hardpack {

struct CollectiveJammingOptions {
  double displacement_bound = 1e-6;  // D in mean diameters
  double unjammed_fraction = 0.5;    // a particle moving beyond this fraction of D is unjammed
  int objectives = 4;                // random objectives b, each uniform on the unit sphere
  std::uint64_t seed = 1;            // of the objectives
};

struct CollectiveJamming {
  double displacement_bound = 0;             // D, absolute length
  std::vector<std::uint8_t> unjammed;        // per particle: 1 if it reached the bound in any objective
  std::vector<double> largest_displacement;  // per particle, max_a |dx_i,a| / D over the objectives;
                                             // NaN outside the backbone
  std::size_t unjammed_particles = 0;        // backbone particles with unjammed = 1
  std::size_t constrained_pairs = 0;         // pairs in the program
  std::uint32_t pinned = 0;                  // the pinned particle (with walls: the gauge's p)
  int objectives_solved = 0;                 // objectives for which CLP reached an optimum
  int objectives = 0;
  double seconds = 0;                        // wall time: pair search, program, every solve
};

// The particle to pin: a member with the highest coordination (contacts per particle), so that it
// lies in the rigid part when there is one (pinning a floppy particle would let the rigid rest
// translate to the bound).
std::uint32_t most_coordinated(const std::vector<std::uint8_t>& member, const std::vector<int>& coordination);

// The pairs of members that a motion within the bound D (absolute length) could close: surface gap
// below 2 sqrt(d) D. The program's constraints, one per pair.
std::vector<BackbonePair> closable_pairs(const Packing& packing, const std::vector<std::uint8_t>& member, double bound);

// member[i] != 0 marks the backbone (rattlers out); the components held are rigid_motion_gauge's
// (in a periodic box: most_coordinated's particle pinned).
CollectiveJamming compute_collective_jamming(const Packing& packing, const std::vector<std::uint8_t>& member,
                                             const std::vector<int>& coordination,
                                             const CollectiveJammingOptions& options = {});

}  // namespace hardpack
