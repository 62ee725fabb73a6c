#pragma once
// The deposition protocol of a scene (Scene::DepositionProtocol, docs/protocols.md): the particles at
// random non-overlapping positions in the box (insert_at_random) are dropped from rest under gravity
// g along minus the last axis, with restitution e and the TC model (edmd/restitution.hpp), and the
// run ends when the kinetic energy per particle falls below settled_kinetic_energy (checked every N
// collisions) or the collision budget is spent (settled = false: reported, never silent). The
// engine is instantiated with exactly the walls the scene declares, gravity and restitution.
//
// Batches (protocol.batches K > 1): batch k (k = 0 .. K-1) is the particles i with i mod K = k (so
// every batch has the size mix; sizes differ by at most one). Batch k is inserted by insert_at_random
// (seed stream_seed(seed, RandomStream::insertion, k + 1)) into the region of the box between the
// deposit's top, max_j (x_j,last + r_j) over the particles poured before (the floor for batch 0), and
// the ceiling, at rest; the region must hold it at no more than max_insertion_packing_fraction
// (ValidationError naming box.lengths and protocol.batches otherwise). The poured particles then fall
// and settle, with their velocities carried over (the TC model's collision times start afresh), until
// their kinetic energy per particle is below settled_kinetic_energy, checked as in one go but only
// once the batch has had its free-fall time across the region, sqrt(2 (L - top) / g) (the batch
// starts at rest, and the deposit's chatter can fill the first check's N collisions at once), before
// the next batch: a settled deposit at every insertion. The collision budget is over the whole run; when it runs out
// or an interrupt comes, the packing is the particles poured so far, as they stood.
//
// Final compaction (protocol.final_compaction): a settled deposit is then brought to its
// mechanically stable state by settle_under_gravity (equal masses, as the engine's), whose last
// program's duals are the contact forces; the bulk is measured again after it.
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "certify/backbone_pairs.hpp"
#include "core/packing.hpp"
#include "scene/scene.hpp"

namespace hardpack {

struct DepositionProgress {
  double time = 0;                         // in sqrt(<d>/g)
  std::uint64_t collisions = 0, wall_contacts = 0;
  double kinetic_energy_per_particle = 0;  // in m g <d>
  double highest = 0;                      // largest centre height, in <d>
  std::uint64_t batch = 1, batches = 1;    // the batch falling (from 1), of protocol.batches
};

// A particle bouncing with kinetic energy K rises K / (m g) above its contact, and the TC model
// keeps resting particles bouncing at speeds up to ~g t_c, rising g t_c^2 / 2: in mean diameters, a
// relative gap of K / (m g <d>) + g t_c^2 / (2 <d>) for a pair at distance <d>. Ten times that, with
// K the settled threshold (a mean: single particles carry several times it), takes the contacts.
double settled_contact_tolerance(const DepositionProtocol& protocol);

// The final compaction's outcome (jamming/gravity_settling.hpp's GravitySettling, the packing aside).
struct FinalCompaction {
  int programs = 0;
  bool converged = false;
  double energy_decrease_per_particle = 0;    // in m g <d>: the deposit's potential energy minus the compacted one's
  double bulk_packing_fraction_before = 0;     // the settled deposit's, as DepositionResult's
  std::vector<BackbonePair> contacts;          // the last program's rows, pairs and walls
  std::vector<double> forces;                  // their contact forces, in units of the weight m g
};

// The tolerance of a compacted deposit's contacts: its programs stop on touching pairs, whose true
// gaps are the tangent planes' second-order error on the last, vanishing steps.
inline constexpr double compacted_contact_tolerance = 1e-9;

struct DepositionResult {
  Packing packing;  // the settled deposit, in initial mean diameters, with the scene's boundary
  double contact_tolerance = 0;  // settled_contact_tolerance, or compacted_contact_tolerance after a compaction
  bool settled = false;          // false: the collision budget ran out first
  bool interrupted = false;
  std::uint64_t batches_poured = 0;  // of protocol.batches; fewer when the budget or an interrupt ended the run
  std::optional<FinalCompaction> compaction;  // protocol.final_compaction, on a settled deposit
  double time = 0;
  std::uint64_t collisions = 0, wall_contacts = 0;
  double kinetic_energy_per_particle = 0, potential_energy_per_particle = 0;  // in m g <d>; height from the floor (after a compaction)
  // The bulk: centres at least 4 <d> from every wall and from the top (the highest centre), each
  // particle counted whole where its centre is, over that region's volume; NaN when it is empty.
  double bulk_packing_fraction = 0;
  std::size_t bulk_particles = 0;
  double seconds = 0;
};

// The bulk's margin from the walls and the top, in mean diameters (the tomography convention).
inline constexpr double deposition_bulk_margin = 4.0;

// The insertion draws from the scene's seed; the engine has the scene's walls (edmd/boundary_walls.hpp).
// Throws std::invalid_argument from the engine's checks. An
// interrupt ends the run with interrupted set and the deposit as it is.
DepositionResult run_deposition(const Scene& scene, const std::function<void(const DepositionProgress&)>& progress = {});

}  // namespace hardpack
