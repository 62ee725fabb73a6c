#pragma once
// The motion policies of the event-driven engine (an effect of role `motion`, effects.hpp): how a
// particle moves between events. At most one per engine; without one the engine uses FreeFlight.
//   Vector position(x, v, dt) const;  Vector velocity(v, dt) const;   the state dt after (x, v)
//   static constexpr bool accelerated;                                 false: v constant in flight
//   Vector acceleration() const;                                       the same for every particle
// Gravity's position is x + v dt + g dt^2 / 2. A uniform g cancels in every relative motion, so pair
// contact times keep their form; wall contacts and shell exits become quadratic (wall_prediction.hpp,
// predict_shell_exit_accelerated).
#include "core/vector.hpp"
#include "edmd/effects.hpp"

namespace hardpack {

template <int Dim>
struct FreeFlight {
  static constexpr EffectRole role = EffectRole::motion;
  static constexpr bool accelerated = false;
  static Vec<Dim> position(const Vec<Dim>& x, const Vec<Dim>& v, double dt) { return x + v * dt; }
  static const Vec<Dim>& velocity(const Vec<Dim>& v, double /*dt*/) { return v; }
  static Vec<Dim> acceleration() { return Vec<Dim>::Zero(); }
};

// A constant acceleration, the same for every particle (equal masses): gravity, g in the engine's
// units (length / time^2). The potential energy is -g . x per unit mass.
template <int Dim>
struct Gravity {
  static constexpr EffectRole role = EffectRole::motion;
  static constexpr bool accelerated = true;
  Vec<Dim> g = Vec<Dim>::Zero();

  Vec<Dim> position(const Vec<Dim>& x, const Vec<Dim>& v, double dt) const { return x + v * dt + (0.5 * dt * dt) * g; }
  Vec<Dim> velocity(const Vec<Dim>& v, double dt) const { return v + g * dt; }
  const Vec<Dim>& acceleration() const { return g; }
};

}  // namespace hardpack
