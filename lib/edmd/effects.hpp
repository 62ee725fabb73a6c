#pragma once
// Effects are compile-time policies of the event-driven engine, EventDrivenMD<Dim, Size, Queue,
// Effects...>: a run instantiates the engine with exactly the effects its scene declares, so the
// event loop carries no branch, no member and no memory for an absent one (docs/engine.md).
//
// The size policy, one per engine. Every radius is r_i(t) = relative_radius_i * scale(t), with
//   double scale(double time) const;   double scale_rate() const;   (d scale / dt, constant)
// Times are those of the engine, re-based to 0 at every restart, so the protocol passes a new policy
// (the scale reached) with each restart.
//
// Further effects (the pack Effects...) each have a role, `static constexpr EffectRole role` (absent:
// particle_event):
// - particle_event: single particles get events of their own. Such an effect E provides, for a
//   particle at the current time (its position x and velocity v are at `now`; `index` is the caller's
//   particle index, so that per-particle state of the effect needs no re-ordering):
//     double predict(std::uint32_t index, const Vec<Dim>& x, const Vec<Dim>& v, double now,
//                    double radius, double radius_rate) const;
//         the absolute time of the particle's next event of this effect, `never` if none;
//     void execute(std::uint32_t index, Vec<Dim>& x, Vec<Dim>& v, double now, double radius);
//         the event itself: the new velocity (and the effect's own bookkeeping).
//   The engine does the rest: it takes the earliest of the ball exit, the effects' events and the
//   collisions as the particle's one event, dispatches an effect's event to that effect's execute(),
//   tracks the kinetic-energy change, makes pending collisions with the particle stale and
//   re-predicts it. The event is reported as EventKind first_effect + the effect's position in the pack.
// - wall: a fixed hard wall (walls.hpp); its contacts are events too, resolved by the engine with the
//   collision rule, reported as first_effect + its position. Walls close axes: the engine's periodic
//   axes are those no wall closes.
// - motion: how particles move between events (motion.hpp: FreeFlight by default, Gravity); at most one.
// - collision_rule: the restitution of each collision (restitution.hpp: ElasticCollisions by default,
//   Restitution with the TC model); at most one.
// An effect may also provide `void rebase_time(double elapsed)`, called when the engine re-bases its
// clock to 0 (elapsed = never at a restart), for per-particle times it keeps.
#include <cstdint>

namespace hardpack {

enum class EffectRole : std::uint8_t { particle_event, wall, motion, collision_rule };

template <class E>
consteval EffectRole role_of() {
  if constexpr (requires { E::role; }) return E::role;
  else return EffectRole::particle_event;
}

// The bitmask of every axis of a Dim-dimensional box (bit k: axis k).
inline constexpr unsigned every_axis(int dim) { return (1u << dim) - 1; }

// Particles keep their size: the growth terms fold to the constant 0.
struct FixedSize {
  double scale0 = 1.0;
  double scale(double /*time*/) const { return scale0; }
  static constexpr double scale_rate() { return 0.0; }
};

// Lubachevsky–Stillinger growth: the scale factor grows linearly in time.
struct LinearGrowth {
  double scale0 = 1.0;  // scale at time 0
  double rate = 0.0;    // d scale / dt
  double scale(double time) const { return scale0 + rate * time; }
  double scale_rate() const { return rate; }
};

}  // namespace hardpack
