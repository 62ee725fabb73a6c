#pragma once
// The event-driven MD engine for hard disks and spheres: D dimensions, the size policy and further
// effects as compile-time policies (effects.hpp: particle events, walls, the motion, the collision
// rule), the event queue as a template parameter (calendar_queue.hpp, heap_queue.hpp). An engine
// without effects is the periodic elastic engine, its code unchanged by the others' existence.
// docs/engine.md describes the whole.
//
// One pending event per particle (Smallenburg 2022): its earliest predicted collision, its exit from
// its neighbour-list ball, or an effect's event. A collision whose partner's velocity has changed since
// is stale, detected by the partner's collision counter, and simply re-predicted. Particles are
// advanced lazily: each keeps the time its position refers to. Prediction (collision_prediction.hpp,
// the effects' predict()), the queue and execution (here, with collision_rule.hpp and the effects'
// execute()) stay separate.
//
// The protocol drives the engine in windows: run() until a collision budget or a time, then
// restart() re-bases time to 0 and rebuilds lists and events from the particles' state alone, so a
// run continued from a checkpoint at a window boundary repeats the same arithmetic bit for bit.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "core/geometry.hpp"
#include "core/vector.hpp"
#include "edmd/collision_prediction.hpp"
#include "edmd/collision_rule.hpp"
#include "edmd/effects.hpp"
#include "edmd/motion.hpp"
#include "edmd/neighbour_list.hpp"
#include "edmd/reduced_pressure.hpp"
#include "edmd/restitution.hpp"
#include "edmd/walls.hpp"

namespace hardpack {

// Up to this many particles the queue keeps every event in one bucket (see predict_all).
inline constexpr std::size_t single_bucket_particles = 32;

// What step() did. A pending event is a collision, a shell (ball) exit or an effect's event; stale is a
// collision whose partner's velocity changed since it was predicted (the particle is re-predicted,
// nothing else happens), none the time limit reached first. Effect k of the engine's pack reports
// first_effect + k, so an effect brings its own kind without a change here.
enum class EventKind : std::uint8_t { collision, stale, shell_exit, none, first_effect };

constexpr EventKind effect_event_kind(std::size_t effect) {
  return static_cast<EventKind>(static_cast<std::size_t>(EventKind::first_effect) + effect);
}

struct ProcessedEvent {
  EventKind kind = EventKind::none;
  std::uint32_t i = 0, j = 0;
  double time = 0;
};

namespace detail {
// The position of the one effect of `role` in the pack, or the pack's size if there is none.
template <EffectRole role, class... Effects>
consteval std::size_t effect_with_role() {
  constexpr EffectRole roles[] = {role_of<Effects>()..., role};
  std::size_t found = sizeof...(Effects);
  for (std::size_t k = 0; k < sizeof...(Effects); ++k)
    if (roles[k] == role && found == sizeof...(Effects)) found = k;
  return found;
}
template <EffectRole role, class... Effects>
consteval std::size_t effects_with_role() {
  return ((role_of<Effects>() == role ? 1 : 0) + ... + 0);
}
template <class E>
consteval unsigned closed_axes_of() {
  if constexpr (role_of<E>() == EffectRole::wall) return E::closed_axes;
  else return 0;
}
}  // namespace detail

template <int Dim, class Size, class Queue, class... Effects>
class EventDrivenMD {
  static_assert(detail::effects_with_role<EffectRole::motion, Effects...>() <= 1, "at most one motion policy");
  static_assert(detail::effects_with_role<EffectRole::collision_rule, Effects...>() <= 1, "at most one collision rule");
  static constexpr std::size_t motion_index = detail::effect_with_role<EffectRole::motion, Effects...>();
  static constexpr std::size_t rule_index = detail::effect_with_role<EffectRole::collision_rule, Effects...>();

 public:
  using Vector = Vec<Dim>;
  static constexpr std::uint32_t no_partner = std::numeric_limits<std::uint32_t>::max();
  // The axes no wall closes (bit k: axis k).
  static constexpr unsigned periodic_axes = every_axis(Dim) & ~(0u | ... | detail::closed_axes_of<Effects>());
  static constexpr bool periodic(int axis) { return (periodic_axes >> axis) & 1u; }
  using Neighbours = NeighbourList<Dim, periodic_axes>;
  using Motion = std::tuple_element_t<motion_index, std::tuple<Effects..., FreeFlight<Dim>>>;
  static constexpr bool accelerated = Motion::accelerated;
  static constexpr bool elastic = rule_index == sizeof...(Effects);
  static constexpr bool walled = detail::effects_with_role<EffectRole::wall, Effects...>() > 0;

  EventDrivenMD(const Vector& box, std::vector<double> relative_radii, double shell, Effects... effects)
      : box_(box), shell_(shell), effects_(std::move(effects)...) {
    for_each_wall([&](const auto& wall) { wall.check(box, motion().acceleration()); });
    const std::size_t n = relative_radii.size();
    particles_.resize(n);
    for (std::size_t i = 0; i < n; ++i) particles_[i].r = relative_radii[i];
    events_.resize(n);
    counters_.assign(n, 0);
    external_of_.resize(n);
    internal_of_.resize(n);
    for (std::uint32_t i = 0; i < n; ++i) external_of_[i] = internal_of_[i] = i;
    neighbours_.initialise(box, shell, n);
  }

  // A new neighbour-list shell, taking effect at the next restart() (which rebuilds the lists).
  void set_shell(double shell) {
    if (shell == shell_) return;
    shell_ = shell;
    neighbours_.initialise(box_, shell, particles_.size());
  }

  // Sets the state at time 0 (positions anywhere: they are wrapped) and predicts every event.
  // Particles are stored in the order of a coarse spatial grid, so that neighbours sit close in memory
  // (large N is otherwise limited by cache misses); every public index is the caller's own.
  // A particle outside a wall throws std::invalid_argument.
  void restart(const std::vector<Vector>& positions, const std::vector<Vector>& velocities, const Size& size) {
    size_ = size;
    now_ = 0;
    rebase_effects(never);
    const std::size_t n = particles_.size();
    order_spatially(positions);
    std::vector<Vector> centres(n);
    std::vector<double> radii_now(n);
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t e = external_of_[k];
      for (int d = 0; d < Dim; ++d) particles_[k].x[d] = periodic(d) ? wrap_into_box(positions[e][d], box_[d]) : positions[e][d];
      particles_[k].v = velocities[e];
      particles_[k].t = 0;
      centres[k] = particles_[k].x;
      radii_now[k] = particles_[k].r * size_.scale(0);
      for_each_wall([&](const auto& wall) {
        if (!wall.contains(centres[k], radii_now[k]))
          throw std::invalid_argument("particle " + std::to_string(e) + " lies outside a wall of the container");
      });
    }
    counters_.assign(n, 0);
    neighbours_.build(centres, radii_now);
    predict_all();
  }

  // Continues from the current positions with new velocities and size policy: time re-based to 0, the
  // neighbour lists kept (their balls are fixed in space), every event re-predicted. Cheaper than
  // restart(); the protocol restarts from scratch only at checkpoint windows.
  void continue_with(const std::vector<Vector>& velocities, const Size& size) {
    synchronise_all();
    rebase_effects(now_);
    for (std::size_t k = 0; k < particles_.size(); ++k) {
      particles_[k].v = velocities[external_of_[k]];
      particles_[k].t = 0;
    }
    size_ = size;
    now_ = 0;
    predict_all();
  }

  // Processes the next event unless it lies beyond time_limit (then the clock moves to time_limit).
  ProcessedEvent step(double time_limit = never) {
    const std::uint32_t i = queue_.next();
    const double t = i == Queue::none ? never : queue_.time(i);
    if (t > time_limit) {
      advance_clock(time_limit);
      return {EventKind::none, 0, 0, time_limit};
    }
    advance_clock(t);
    const Event& e = events_[i];
    if (e.partner == no_partner) {  // an event of the particle alone
      if constexpr (sizeof...(Effects) > 0) {
        if (const std::uint32_t source = e.counter_or_source; source != 0) {
          execute_effect_event(i, source - 1);
          return {effect_event_kind(source - 1), external_of_[i], external_of_[i], t};
        }
      }
      exit_ball(i);
      return {EventKind::shell_exit, external_of_[i], external_of_[i], t};
    }
    const std::uint32_t j = Neighbours::index_of(e.partner);
    // Everything a collision reads first, requested at once: at N = 1e5 these are misses to memory,
    // and issued together they cost one latency instead of three.
    __builtin_prefetch(&particles_[j]);
    __builtin_prefetch(neighbours_.neighbours(j).data());
    __builtin_prefetch(neighbours_.neighbours(i).data());
    if (counters_[j] != e.counter_or_source) {
      synchronise(i);
      queue_.update(i, predict(i));
      return {EventKind::stale, external_of_[i], external_of_[j], t};
    }
    collide(i, j, Neighbours::image_of(e.partner));
    return {EventKind::collision, external_of_[i], external_of_[j], t};
  }

  // Runs until `collision_budget` more collisions have happened or the clock reaches time_limit.
  void run(std::uint64_t collision_budget, double time_limit = never) {
    const std::uint64_t target = collisions_ + collision_budget;
    while (collisions_ < target) {
      if (step(time_limit).kind == EventKind::none) return;
    }
  }

  // Brings every particle to the current time (positions may lie up to one shell outside the box).
  void synchronise_all() {
    for (std::uint32_t i = 0; i < particles_.size(); ++i) synchronise(i);
  }

  std::vector<Vector> positions() const {  // at the current time, wrapped into the box along periodic axes
    std::vector<Vector> out(particles_.size());
    for (std::size_t k = 0; k < particles_.size(); ++k) {
      const Vector x = position_now(particles_[k]);
      for (int d = 0; d < Dim; ++d) out[external_of_[k]][d] = periodic(d) ? wrap_into_box(x[d], box_[d]) : x[d];
    }
    return out;
  }
  std::vector<Vector> velocities() const {  // at the current time
    std::vector<Vector> out(particles_.size());
    for (std::size_t k = 0; k < particles_.size(); ++k) out[external_of_[k]] = velocity_now(particles_[k]);
    return out;
  }
  Vector position_at_now(std::uint32_t i) const { return position_now(particles_[internal_of_[i]]); }
  Vector velocity(std::uint32_t i) const { return velocity_now(particles_[internal_of_[i]]); }

  double now() const { return now_; }
  double scale() const { return size_.scale(now_); }  // the radius scale now
  double radius(std::uint32_t i) const { return particles_[internal_of_[i]].r * size_.scale(now_); }
  // Effect k of the pack, e.g. to read its bookkeeping.
  template <std::size_t K>
  const auto& effect() const { return std::get<K>(effects_); }
  // The potential energy per unit mass in the motion's field, -g . sum x_i (0 without one): along a
  // periodic axis it jumps by g L at each wrap, so it is meant for g along closed axes.
  double potential_energy() const {
    if constexpr (accelerated) {
      double sum = 0;
      for (const Vector& x : positions()) sum -= motion().acceleration().dot(x);
      return sum;
    } else {
      return 0.0;
    }
  }
  // Particle-wall contacts (every wall of the pack), beside collisions() (particle pairs).
  std::uint64_t wall_contacts() const { return wall_contacts_; }
  const Vector& box() const { return box_; }
  std::size_t size() const { return particles_.size(); }
  std::uint64_t collisions() const { return collisions_; }
  std::uint64_t events() const { return events_processed_; }
  double kinetic_energy() const { return kinetic_energy_; }  // tracked through every event (and the flight under g)
  // Sum over collisions of sigma_ij times the normal impulse per unit mass: the collision virial; with
  // walls also r_i J over the wall contacts, so that reduced_pressure() is P V / (N kT) exactly
  // (walls.hpp).
  double virial_sum() const { return virial_sum_; }
  // Integral of the kinetic energy over time since the last reset_measurements().
  double kinetic_energy_integral() const { return kinetic_energy_integral_; }
  // Over the time since the last reset_measurements() (reduced_pressure.hpp).
  double reduced_pressure() const { return hardpack::reduced_pressure(virial_sum_, kinetic_energy_integral_); }
  // Sum of the impulses per unit mass J that every wall gave since the last reset_measurements().
  double wall_impulse() const { return wall_impulse_; }
  void reset_measurements() {
    virial_sum_ = 0;
    kinetic_energy_integral_ = 0;
    if constexpr (walled) wall_impulse_ = 0;
  }
  std::size_t bytes() const {
    return particles_.size() * (sizeof(Particle) + sizeof(Event) + 3 * sizeof(std::uint32_t)) +
           neighbours_.bytes() + queue_.bytes();
  }

 private:
  // Everything the prediction loop reads of a neighbour, in one cache line in 3D.
  struct alignas(Dim == 3 ? 64 : 16) Particle {
    Vector x;     // position at time t
    Vector v;
    double t = 0;
    double r = 0;  // relative radius: the radius is r * the size policy's scale
  };
  // A particle's one pending event, in 8 bytes (memory per particle matters).
  struct Event {
    std::uint32_t partner = no_partner;  // a collision's neighbour-list entry (index and image), or none
    // With a partner: its collision counter when predicted (another one now: stale). Without: which
    // event of the particle alone, 0 its shell exit, k + 1 effect k's.
    std::uint32_t counter_or_source = 0;
  };

  // Re-orders the internal storage by cells about one diameter wide (ties by the caller's index), and
  // the relative radii with it.
  void order_spatially(const std::vector<Vector>& positions) {
    const std::size_t n = particles_.size();
    IntVec<Dim> cells;
    for (int d = 0; d < Dim; ++d) cells[d] = std::max(1, static_cast<int>(box_[d]));
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keys(n);
    for (std::uint32_t e = 0; e < n; ++e) {
      std::uint64_t key = 0;
      for (int d = Dim - 1; d >= 0; --d) {
        const double x = wrap_into_box(positions[e][d], box_[d]);
        const int c = std::min(cells[d] - 1, static_cast<int>(x / box_[d] * cells[d]));
        key = key * static_cast<std::uint64_t>(cells[d]) + static_cast<std::uint64_t>(c);
      }
      keys[e] = {key, e};
    }
    std::sort(keys.begin(), keys.end());
    std::vector<double> radii(n);
    for (std::size_t k = 0; k < n; ++k) radii[k] = particles_[internal_of_[keys[k].second]].r;
    for (std::size_t k = 0; k < n; ++k) particles_[k].r = radii[k];
    for (std::uint32_t k = 0; k < n; ++k) {
      external_of_[k] = keys[k].second;
      internal_of_[keys[k].second] = k;
    }
  }

  // Predicts every particle's event and refills the queue. The bucket width comes from the events
  // themselves, so the queue needs no history and restarts are reproducible: twice the median event
  // time per particle, a few events per bucket. The median, not the mean: near jamming the caged
  // particles collide ever faster while rattlers' and shell exits' times stay long, so a mean-based
  // width put most pending events in the current bucket's heap (13 % of a jamming run in its sift).
  // A few dozen particles share one bucket: its heap is then cheaper than turning a calendar of
  // near-empty buckets (6 disks: 12 % of an enumeration trial).
  void predict_all() {
    const std::size_t n = particles_.size();
    std::vector<double> times(n);
    for (std::uint32_t i = 0; i < n; ++i) times[i] = predict(i);
    std::vector<double> finite;
    finite.reserve(n);
    for (const double t : times)
      if (t < never) finite.push_back(t);
    double median = 0;
    if (!finite.empty()) {
      const auto middle = finite.begin() + static_cast<std::ptrdiff_t>(finite.size() / 2);
      std::nth_element(finite.begin(), middle, finite.end());
      median = *middle;
    }
    const double width = n <= single_bucket_particles ? never : median > 0 ? 2.0 * median / static_cast<double>(n) : 1.0;
    queue_.reset(n, width, n / 2);
    for (std::uint32_t i = 0; i < n; ++i) queue_.update(i, times[i]);
    kinetic_energy_ = 0;
    for (const Particle& p : particles_) kinetic_energy_ += 0.5 * p.v.squaredNorm();
    if constexpr (accelerated) {
      momentum_ = Vector::Zero();
      for (const Particle& p : particles_) momentum_ += p.v;
    }
  }

  // Under an acceleration g the kinetic energy is quadratic in time between events: dKE/dt = g . P,
  // dP/dt = N g for the total momentum P, so KE and its integral advance exactly.
  void advance_clock(double t) {
    if constexpr (accelerated) {
      const double dt = t - now_;
      const Vector& g = motion().acceleration();
      const double n = static_cast<double>(particles_.size());
      const double power = g.dot(momentum_), g2 = g.squaredNorm();
      kinetic_energy_integral_ += dt * (kinetic_energy_ + dt * (0.5 * power + dt * n * g2 / 6.0));
      kinetic_energy_ += dt * (power + 0.5 * dt * n * g2);
      momentum_ += (n * dt) * g;
    } else {
      kinetic_energy_integral_ += kinetic_energy_ * (t - now_);
    }
    now_ = t;
    ++events_processed_;
  }

  // The motion policy's flight: the state at the current time of a particle whose state refers to p.t.
  Vector position_now(const Particle& p) const { return motion().position(p.x, p.v, now_ - p.t); }
  decltype(auto) velocity_now(const Particle& p) const { return motion().velocity(p.v, now_ - p.t); }

  void synchronise(std::uint32_t i) {
    Particle& p = particles_[i];
    if constexpr (accelerated) {
      const double dt = now_ - p.t;
      p.x = motion().position(p.x, p.v, dt);
      p.v = motion().velocity(p.v, dt);
    } else {
      p.x = position_now(p);
    }
    p.t = now_;
  }

  const Motion& motion() const {
    if constexpr (motion_index < sizeof...(Effects)) return std::get<motion_index>(effects_);
    else return free_flight_;
  }
  decltype(auto) rule() {
    if constexpr (elastic) return (elastic_);
    else return (std::get<rule_index>(effects_));
  }

  // visit(effect) for every effect of the pack (in pack order).
  template <class Visit>
  void for_each_effect(Visit&& visit) {
    std::apply([&](auto&... effect) { (visit(effect), ...); }, effects_);
  }
  template <class Visit>
  void for_each_wall(Visit&& visit) {
    for_each_effect([&]<class E>(E& effect) {
      if constexpr (role_of<E>() == EffectRole::wall) visit(effect);
    });
  }
  void rebase_effects(double elapsed) {
    for_each_effect([&](auto& effect) {
      if constexpr (requires { effect.rebase_time(elapsed); }) effect.rebase_time(elapsed);
    });
  }

  // Every neighbour's cache line requested before the first is used: at N = 1e5 the particles no
  // longer fit in cache, and the misses then overlap (+8 % collisions/s measured; none at 1e3-1e4).
  void prefetch_neighbours(std::uint32_t i) const {
    for (const std::uint32_t entry : neighbours_.neighbours(i))
      __builtin_prefetch(&particles_[Neighbours::index_of(entry)]);
  }

  // Earliest event of particle i (already synchronised to now): stores it and returns its time.
  double predict(std::uint32_t i) {
    const Particle& pi = particles_[i];
    const double scale = size_.scale(now_);
    const double rate = size_.scale_rate();
    const double ri = pi.r;
    double best;
    if constexpr (accelerated)
      best = now_ + predict_shell_exit_accelerated<Dim>(pi.x - neighbours_.centre(i), pi.v, motion().acceleration().norm(),
                                                        neighbours_.ball_radius(i) - ri * scale, ri * rate);
    else
      best = now_ + predict_shell_exit<Dim>(pi.x - neighbours_.centre(i), pi.v, neighbours_.ball_radius(i) - ri * scale,
                                            ri * rate);
    std::uint32_t source = 0;  // of the particle's own event: the shell exit, unless an effect's comes first
    if constexpr (sizeof...(Effects) > 0) predict_effect_events(i, ri * scale, ri * rate, best, source);
    std::uint32_t partner = no_partner;
    prefetch_neighbours(i);
    for (const std::uint32_t entry : neighbours_.neighbours(i)) {
      const std::uint32_t j = Neighbours::index_of(entry);
      const Particle& pj = particles_[j];
      const Vector dx = position_now(pj) + neighbours_.image_shift(Neighbours::image_of(entry)) - pi.x;
      const double sum = ri + pj.r;
      // g cancels in the relative motion: the pair moves as in free flight from now.
      const double t = now_ + predict_collision<Dim>(dx, velocity_now(pj) - pi.v, sum * scale, sum * rate, best - now_);
      if (t < best) {
        best = t;
        partner = entry;
      }
    }
    Event& e = events_[i];
    e.partner = partner;
    e.counter_or_source = partner == no_partner ? source : counters_[Neighbours::index_of(partner)];
    return best;
  }

  // Lowers `best` to the earliest effect event of particle i that precedes it, and sets `source`.
  void predict_effect_events(std::uint32_t i, double radius, double radius_rate, double& best, std::uint32_t& source) const {
    const Particle& p = particles_[i];
    const auto consider = [&](double t, std::uint32_t from) {
      if (t < best) {
        best = t;
        source = from;
      }
    };
    [&]<std::size_t... K>(std::index_sequence<K...>) {
      (
          [&] {
            const auto& effect = std::get<K>(effects_);
            constexpr EffectRole role = role_of<std::tuple_element_t<K, std::tuple<Effects...>>>();
            if constexpr (role == EffectRole::particle_event)
              consider(effect.predict(external_of_[i], p.x, p.v, now_, radius, radius_rate), K + 1);
            else if constexpr (role == EffectRole::wall)
              consider(now_ + effect.contact_time(p.x, p.v, motion().acceleration(), radius, radius_rate), K + 1);
          }(),
          ...);
    }(std::index_sequence_for<Effects...>{});
  }

  // Effect `effect`'s event of particle i: its execute(), or for a wall the contact, resolved with the
  // collision rule (collision_rule.hpp) and recorded by the wall and in the virial.
  void execute_effect_event(std::uint32_t i, std::uint32_t effect) {
    synchronise(i);
    Particle& p = particles_[i];
    const Vector before = p.v;
    [&]<std::size_t... K>(std::index_sequence<K...>) {
      (
          [&] {
            if (K != effect) return;
            auto& e = std::get<K>(effects_);
            constexpr EffectRole role = role_of<std::tuple_element_t<K, std::tuple<Effects...>>>();
            if constexpr (role == EffectRole::particle_event) {
              e.execute(external_of_[i], p.x, p.v, now_, p.r * size_.scale(now_));
            } else if constexpr (role == EffectRole::wall) {
              const double radius = p.r * size_.scale(now_), rate = p.r * size_.scale_rate();
              const auto hit = e.contact(p.x, p.v, motion().acceleration(), radius, rate);
              const double impulse = resolve_wall_contact<Dim>(hit.normal, p.v, rate, rule().wall_coefficient(external_of_[i], now_));
              e.record(hit.face, impulse);
              virial_sum_ += radius * impulse;
              wall_impulse_ += impulse;
              ++wall_contacts_;
            }
          }(),
          ...);
    }(std::index_sequence_for<Effects...>{});
    kinetic_energy_ += 0.5 * (p.v.squaredNorm() - before.squaredNorm());
    if constexpr (accelerated) momentum_ += p.v - before;
    ++counters_[i];  // partners' pending collisions with i assumed its former velocity
    queue_.update(i, predict(i));
  }

  void collide(std::uint32_t i, std::uint32_t j, std::uint32_t image) {
    synchronise(i);
    synchronise(j);
    Particle& pi = particles_[i];
    Particle& pj = particles_[j];
    const Vector dx = pj.x + neighbours_.image_shift(image) - pi.x;
    const double sum = pi.r + pj.r;
    const double sigma_rate = sum * size_.scale_rate();
    const double e = rule().pair_coefficient(external_of_[i], external_of_[j], now_);
    const double impulse = resolve_collision<Dim>(dx.normalized(), pi.v, pj.v, sigma_rate, e);
    virial_sum_ += sum * size_.scale(now_) * impulse;
    // The exact energy change of the rule: J a (0 without growth) when elastic, J a - J^2 (1 - e) / (1 + e).
    if constexpr (elastic) kinetic_energy_ += impulse * sigma_rate;
    else kinetic_energy_ += impulse * (sigma_rate - impulse * (1 - e) / (1 + e));
    ++counters_[i];
    ++counters_[j];
    ++collisions_;
    prefetch_neighbours(j);  // arrives while i's prediction runs
    queue_.update(i, predict(i));
    queue_.update(j, predict(j));
  }

  void exit_ball(std::uint32_t i) {
    synchronise(i);
    Particle& p = particles_[i];
    bool wrapped = false;
    for (int k = 0; k < Dim; ++k) {
      if (periodic(k) && (p.x[k] < 0 || p.x[k] >= box_[k])) {
        p.x[k] = wrap_into_box(p.x[k], box_[k]);
        wrapped = true;
      }
    }
    // Partners' pending events refer to i through its old image: make them stale.
    if (wrapped) ++counters_[i];
    neighbours_.rebuild(i, p.x, p.r * size_.scale(now_));
    queue_.update(i, predict(i));
  }

  Vector box_;
  double shell_;
  Size size_{};
  [[no_unique_address]] std::tuple<Effects...> effects_;
  static constexpr FreeFlight<Dim> free_flight_{};
  static constexpr ElasticCollisions elastic_{};
  std::vector<Particle> particles_;
  std::vector<Event> events_;
  std::vector<std::uint32_t> counters_;
  std::vector<std::uint32_t> external_of_, internal_of_;  // storage order <-> the caller's indices
  Neighbours neighbours_;
  Queue queue_;
  double now_ = 0;
  std::uint64_t collisions_ = 0;
  std::uint64_t events_processed_ = 0;
  double kinetic_energy_ = 0;
  double virial_sum_ = 0;
  double kinetic_energy_integral_ = 0;
  double wall_impulse_ = 0;
  std::uint64_t wall_contacts_ = 0;
  struct NoMomentum {};
  [[no_unique_address]] std::conditional_t<accelerated, Vector, NoMomentum> momentum_{};  // total, now (under g)
};

}  // namespace hardpack
