#pragma once
// The deposition protocol of a scene (Scene::DepositionProtocol, docs/protocols.md): the particles at
// random non-overlapping positions in the box (insert_at_random) are dropped from rest under gravity
// g along minus the last axis, with restitution e and the TC model (edmd/restitution.hpp), and the
// run ends when the kinetic energy per particle falls below settled_kinetic_energy (checked every N
// collisions) or the collision budget is spent (settled = false: reported, never silent). The
// engine is instantiated with exactly the walls the scene declares, gravity and restitution.
#include <cstdint>
#include <functional>

#include "core/packing.hpp"
#include "scene/scene.hpp"

namespace hardpack {

struct DepositionProgress {
  double time = 0;                         // in sqrt(<d>/g)
  std::uint64_t collisions = 0, wall_contacts = 0;
  double kinetic_energy_per_particle = 0;  // in m g <d>
  double highest = 0;                      // largest centre height, in <d>
};

// A particle bouncing with kinetic energy K rises K / (m g) above its contact, and the TC model
// keeps resting particles bouncing at speeds up to ~g t_c, rising g t_c^2 / 2: in mean diameters, a
// relative gap of K / (m g <d>) + g t_c^2 / (2 <d>) for a pair at distance <d>. Ten times that, with
// K the settled threshold (a mean: single particles carry several times it), takes the contacts.
double settled_contact_tolerance(const DepositionProtocol& protocol);

struct DepositionResult {
  Packing packing;  // the settled deposit, in initial mean diameters, with the scene's boundary
  double contact_tolerance = 0;  // settled_contact_tolerance
  bool settled = false;          // false: the collision budget ran out first
  bool interrupted = false;
  double time = 0;
  std::uint64_t collisions = 0, wall_contacts = 0;
  double kinetic_energy_per_particle = 0, potential_energy_per_particle = 0;  // in m g <d>; height from the floor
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
