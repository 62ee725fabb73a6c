#pragma once
// The collision rules of the event-driven engine (an effect of role `collision_rule`, effects.hpp):
// the normal coefficient of restitution e of each collision, particle-particle and particle-wall. At
// most one per engine; without one the engine uses ElasticCollisions, e = 1 folded in at compile time.
//   double pair_coefficient(i, j, now);   double wall_coefficient(i, now);   (caller's indices, engine time)
// each called once per collision, so a rule may record it. The rules themselves are in
// collision_rule.hpp: u' - a = -e (u - a) for the normal surface velocity u in the frame of the
// growing contact (a the contact distance's or the radius' rate).
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "edmd/effects.hpp"

namespace hardpack {

struct ElasticCollisions {
  static constexpr EffectRole role = EffectRole::collision_rule;
  static constexpr double pair_coefficient(std::uint32_t, std::uint32_t, double) { return 1.0; }
  static constexpr double wall_coefficient(std::uint32_t, double) { return 1.0; }
};

// Restitution e in (0, 1] with the TC model against inelastic collapse (Luding & McNamara, Granular
// Matter 1, 113 (1998)): a collision is elastic (e = 1) when the previous collision of either particle
// (pair or wall) was less than t_c = elastic_within ago. A deposit's particles then settle into
// bounces of speed ~ |g| t_c instead of colliding infinitely often in a finite time. e = 1 gives the
// elastic trajectories bit for bit, (1 + e) / 2 being exactly 1.
struct Restitution {
  static constexpr EffectRole role = EffectRole::collision_rule;
  double coefficient = 1.0;
  double elastic_within = 0.0;            // t_c
  std::vector<double> last_collision;     // by the caller's particle index, engine time; -inf: none yet

  Restitution(double e, double t_c, std::size_t particles)
      : coefficient(e), elastic_within(t_c), last_collision(particles, -std::numeric_limits<double>::infinity()) {
    if (!(e > 0 && e <= 1)) throw std::invalid_argument("restitution coefficient must lie in (0, 1]");
    if (!(t_c >= 0)) throw std::invalid_argument("TC model: the elastic time t_c must be >= 0");
  }

  double pair_coefficient(std::uint32_t i, std::uint32_t j, double now) {
    const bool recent = now - last_collision[i] < elastic_within || now - last_collision[j] < elastic_within;
    last_collision[i] = last_collision[j] = now;
    return recent ? 1.0 : coefficient;
  }
  double wall_coefficient(std::uint32_t i, double now) {
    const bool recent = now - last_collision[i] < elastic_within;
    last_collision[i] = now;
    return recent ? 1.0 : coefficient;
  }
  // The engine re-bases its clock to 0 (by `elapsed`; never at a restart, which starts from the
  // particles' state alone, so every previous collision then counts as long ago).
  void rebase_time(double elapsed) {
    for (double& t : last_collision) t -= elapsed;
  }
};

}  // namespace hardpack
