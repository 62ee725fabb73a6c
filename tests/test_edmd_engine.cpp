// The event-driven engine against exact kinematics and independent checks: collision times of pairs
// with analytic answers and their precision near contact (long double residuals), the calendar queue
// against the heap, energy and momentum conservation, and the brute-force overlap check at the events
// of compressions to reduced pressure 1e12.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include <boost/random/exponential_distribution.hpp>
#include <boost/random/mersenne_twister.hpp>
#include <boost/random/normal_distribution.hpp>
#include <boost/random/uniform_01.hpp>
#include <boost/random/uniform_int_distribution.hpp>
#include <boost/random/uniform_real_distribution.hpp>

#include "core/random.hpp"
#include "edmd/calendar_queue.hpp"
#include "edmd/event_driven_md.hpp"
#include "edmd/heap_queue.hpp"
#include "scene/initial_conditions.hpp"
#include "scene/scene.hpp"
#include "support/bisection.hpp"
#include "support/brute_force_overlap.hpp"

using hardpack::CalendarQueue;
using hardpack::EventDrivenMD;
using hardpack::effect_event_kind;
using hardpack::EventKind;
using hardpack::FixedSize;
using hardpack::HeapQueue;
using hardpack::LinearGrowth;
using hardpack::never;
using hardpack::predict_collision;
using hardpack::Scene;
using hardpack::SizeDistribution;
using hardpack::Vec;

namespace {

using Vec2 = Vec<2>;
using Vec3 = Vec<3>;

// ---------------------------------------------------------------------------------------------------
// Pair kinematics

// Relative error of t as a root of f(t) = |dx + dv t|^2 - (sigma + a t)^2, from its residual in
// long double: |f(t)| / (|f'(t)| t). For dx along the x axis only, so that C = (x - sigma)(x + sigma)
// is evaluated without cancellation and the reference is good to ~1e-19.
long double root_relative_error(double x, const Vec3& dv, double sigma, double rate, double t) {
  const long double lx = x, ls = sigma, la = rate, lt = t;
  const long double a = static_cast<long double>(dv[0]) * dv[0] + static_cast<long double>(dv[1]) * dv[1] +
                        static_cast<long double>(dv[2]) * dv[2] - la * la;
  const long double b = lx * dv[0] - ls * la;
  const long double c = (lx - ls) * (lx + ls);
  const long double f = (a * lt + 2 * b) * lt + c;
  const long double slope = 2 * (a * lt + b);
  return std::fabs(f) / (std::fabs(slope) * lt);
}

// The first time at which |dx + dv t| = sigma + a t, by bisection on the squared gap in long double:
// bracketed by the gap's minimum (or, when growth outpaces the motion, by doubling). Never if none.
double first_contact_by_bisection(const Vec3& dx, const Vec3& dv, double sigma, double rate) {
  auto gap = [&](long double t) {
    long double d2 = 0;
    for (int k = 0; k < 3; ++k) {
      const long double x = static_cast<long double>(dx[k]) + static_cast<long double>(dv[k]) * t;
      d2 += x * x;
    }
    const long double s = static_cast<long double>(sigma) + static_cast<long double>(rate) * t;
    return d2 - s * s;
  };
  const long double a = static_cast<long double>(dv.squaredNorm()) - static_cast<long double>(rate) * rate;
  const long double b = static_cast<long double>(dx.dot(dv)) - static_cast<long double>(sigma) * rate;
  long double high;
  if (a > 0) {
    high = -b / a;  // where the gap is smallest
    if (high <= 0 || gap(high) > 0) return never;
  } else {
    if (a == 0 && b >= 0) return never;  // the gap never shrinks
    high = 1;
    while (gap(high) > 0) high *= 2;
  }
  return static_cast<double>(hardpack::testing::bisect([&](long double t) { return gap(t) > 0; }, 0, high));
}

TEST_CASE("predict_collision: pairs with exact collision times") {
  SUBCASE("head-on, 3D and 2D") {
    CHECK(predict_collision<3>(Vec3(3, 0, 0), Vec3(-1, 0, 0), 1.0, 0.0) == 2.0);
    CHECK(predict_collision<2>(Vec2(0, -3), Vec2(0, 2), 1.0, 0.0) == 1.0);
    // Contact distance growing at rate 1: 3 - t = 1 + t.
    CHECK(predict_collision<3>(Vec3(3, 0, 0), Vec3(-1, 0, 0), 1.0, 1.0) == 1.0);
  }
  SUBCASE("oblique: impact parameter 0.6 sigma meets at x = sqrt(1 - 0.36) = 0.8") {
    CHECK(predict_collision<3>(Vec3(5, 0.6, 0), Vec3(-1, 0, 0), 1.0, 0.0) == doctest::Approx(4.2).epsilon(1e-15));
  }
  SUBCASE("receding, or passing at an impact parameter above sigma: never") {
    CHECK(predict_collision<3>(Vec3(3, 0, 0), Vec3(1, 0, 0), 1.0, 0.0) == never);
    CHECK(predict_collision<3>(Vec3(3, 2, 0), Vec3(-1, 0, 0), 1.0, 0.0) == never);
    CHECK(predict_collision<2>(Vec2(3, 1.5), Vec2(-1, 0), 1.0, 0.0) == never);
  }
}

TEST_CASE("predict_collision: a horizon drops only pairs that meet after it") {
  // Head-on at unit speed from 3 sigma apart: contact at t = 2 (1 with growth at rate 1). The bound
  // C / (-2B) is 4/3: a horizon below it drops the pair; one between 4/3 and 2 need not, and does not.
  CHECK(predict_collision<3>(Vec3(3, 0, 0), Vec3(-1, 0, 0), 1.0, 0.0, 2.5) == 2.0);
  CHECK(predict_collision<3>(Vec3(3, 0, 0), Vec3(-1, 0, 0), 1.0, 0.0, 1.5) == 2.0);
  CHECK(predict_collision<3>(Vec3(3, 0, 0), Vec3(-1, 0, 0), 1.0, 0.0, 1.2) == never);
  CHECK(predict_collision<3>(Vec3(3, 0, 0), Vec3(-1, 0, 0), 1.0, 1.0, 1.2) == 1.0);
  // Outgrown (A < 0): at rest 3 sigma apart with the contact distance growing at rate 1, they meet at
  // t = 2, below the bound C / (-2B) = 4, which therefore must not be applied.
  CHECK(predict_collision<3>(Vec3(3, 0, 0), Vec3(0, 0, 0), 1.0, 1.0, 3.0) == 2.0);
  // Touching and approaching: now, whatever the horizon, 0 included.
  CHECK(predict_collision<3>(Vec3(1, 0, 0), Vec3(-1, 0, 0), 1.0, 0.0, 1e-300) == 0.0);
  CHECK(predict_collision<3>(Vec3(1, 0, 0), Vec3(-1, 0, 0), 1.0, 0.0, 0.0) == 0.0);
  // Random pairs, half without growth and half growing, some outgrowing their relative motion
  // (A < 0): the meeting time solved independently (bisection on the squared distance) is kept
  // exactly when it lies before the horizon, and pairs that meet later are dropped by the bound.
  boost::random::mt19937_64 rng(5);
  boost::random::uniform_real_distribution<double> u(-1.0, 1.0);
  int kept = 0, beyond = 0, dropped_by_bound = 0, outgrown = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Vec3 dx = Vec3(u(rng), u(rng), u(rng)) * 2.0, dv(u(rng), u(rng), u(rng));
    if (dx.norm() <= 1.0) continue;
    const double rate = trial % 2 ? 0.0 : 1.5 * std::fabs(u(rng));
    if (dv.squaredNorm() < rate * rate) ++outgrown;
    const double horizon = std::fabs(u(rng)) * 3.0;
    const double t = predict_collision<3>(dx, dv, 1.0, rate, horizon);
    const double exact = first_contact_by_bisection(dx, dv, 1.0, rate);
    if (exact < horizon * (1 - 1e-9)) {
      REQUIRE(t == doctest::Approx(exact).epsilon(1e-9));
      ++kept;
    } else if (exact > horizon * (1 + 1e-9)) {
      REQUIRE((t == never || t >= horizon * (1 - 1e-9)));
      ++beyond;
      if (t == never && exact < never) ++dropped_by_bound;
    }
  }
  CHECK(kept > 1000);
  CHECK(beyond > 1000);
  CHECK(dropped_by_bound > 100);
  CHECK(outgrown > 1000);
}

TEST_CASE("predict_collision: grazing pairs") {
  const double sigma = 1.0, x = 10.0;
  const Vec3 dv(-1, 0, 0);
  SUBCASE("impact parameter sigma (1 - 1e-12): a collision, when the centres are sigma apart") {
    const double b = sigma * (1 - 1e-12);
    const double t = predict_collision<3>(Vec3(x, b, 0), dv, sigma, 0.0);
    REQUIRE(t < never);
    const long double expected = x - std::sqrt(static_cast<long double>(sigma) * sigma - static_cast<long double>(b) * b);
    // D = sigma^2 - b^2 ~ 2e-12 comes out of |dx|^2 ~ 100, whose rounding (~1e-14) is ~0.5 % of it: no
    // double formula gets sqrt(D) ~ 1.4e-6 better than ~0.3 %, i.e. t better than ~1e-9.
    CHECK(static_cast<double>(std::fabs(t - expected) / expected) < 2e-9);
  }
  SUBCASE("impact parameter sigma (1 + 1e-9): no collision") {
    CHECK(predict_collision<3>(Vec3(x, sigma * (1 + 1e-9), 0), dv, sigma, 0.0) == never);
    CHECK(predict_collision<3>(Vec3(x, 0, -sigma * (1 + 1e-9)), dv, sigma, 0.0) == never);
  }
}

TEST_CASE("predict_collision: pairs starting at contact") {
  const Vec3 dx(1, 0, 0);  // |dx| = sigma exactly: C = 0
  const double sigma = 1.0;
  SUBCASE("approaching: collide now") {
    CHECK(predict_collision<3>(dx, Vec3(-1, 0.3, 0), sigma, 0.0) == 0.0);
    CHECK(predict_collision<3>(dx, Vec3(-1, 0.3, 0), sigma, 0.5) == 0.0);
  }
  SUBCASE("separating without growth, or tangential: never") {
    CHECK(predict_collision<3>(dx, Vec3(1, 0.3, 0), sigma, 0.0) == never);
    CHECK(predict_collision<3>(dx, Vec3(0, 0.3, 0.2), sigma, 0.0) == never);
  }
  SUBCASE("with growth") {
    // Separating faster than the contact distance grows: the gap |dx + dv t| - sigma - a t is convex and
    // starts at 0 with a positive slope, so the pair never meets again (this is the state every pair
    // leaves a collision in).
    CHECK(predict_collision<3>(dx, Vec3(1, 0.3, 0), sigma, 0.5) == never);
    // Separating slower than it grows (or sliding tangentially): the surfaces overlap at once.
    CHECK(predict_collision<3>(dx, Vec3(0.2, 0.3, 0), sigma, 0.5) == 0.0);
    CHECK(predict_collision<3>(dx, Vec3(0, 0.3, 0), sigma, 0.5) == 0.0);
  }
  SUBCASE("overlapping by round-off: as if touching") {
    const Vec3 inside(1 - 0x1p-52, 0, 0);
    CHECK(predict_collision<3>(inside, Vec3(-1, 0, 0), sigma, 0.0) == 0.0);
    CHECK(predict_collision<3>(inside, Vec3(1, 0, 0), sigma, 0.0) == never);
  }
}

TEST_CASE("predict_collision: growth faster than the relative speed always meets") {
  // At rest: 2 = 1 + 0.5 t.
  CHECK(predict_collision<3>(Vec3(2, 0, 0), Vec3(0, 0, 0), 1.0, 0.5) == 2.0);
  // Receding at 0.25: 2 + 0.25 t = 1 + 0.5 t.
  CHECK(predict_collision<3>(Vec3(2, 0, 0), Vec3(0.25, 0, 0), 1.0, 0.5) == 4.0);
  // Sliding sideways at 0.3: 4 + 0.09 t^2 = (1 + 0.5 t)^2, i.e. 0.16 t^2 + t - 3 = 0.
  const double t = predict_collision<3>(Vec3(2, 0, 0), Vec3(0, 0.3, 0), 1.0, 0.5);
  CHECK(t == doctest::Approx((std::sqrt(1 + 4 * 0.16 * 3) - 1) / (2 * 0.16)).epsilon(1e-15));
}

TEST_CASE("predict_collision: full relative precision for pairs within 1e-16 of contact (C down to 1e-24)") {
  // The naive root (-B - sqrt(B^2 - A C)) / A loses everything here (relative error ~ eps / h for a
  // relative gap h); the stable form must stay within a few ulps. The double evaluation of C itself
  // drops h^2 (relative h / 2): that input rounding is allowed on top.
  int cases = 0;
  for (const double sigma : {1.0, 0x1p-14}) {            // sigma = 2^-14 and h = 2^-52 give C = 2^-79 ~ 1.7e-24
    for (const double h : {0x1p-52, 0x1p-40, 0x1p-30}) {  // ~2e-16, ~1e-12 (gaps at p = 1e12), ~1e-9
      for (const double speed : {1.0, 1e3}) {
        for (const double angle : {0.0, 1.0}) {            // head-on and oblique (radians)
          for (const double growth : {0.0, 0.3, 3.0}) {    // relative to the speed; 3: growth outpaces it
            const double x = sigma * (1 + h);
            const Vec3 dv(-speed * std::cos(angle), speed * std::sin(angle), 0);
            const double rate = growth * speed;
            const double t = predict_collision<3>(Vec3(x, 0, 0), dv, sigma, rate);
            CAPTURE(sigma);
            CAPTURE(h);
            CAPTURE(speed);
            CAPTURE(angle);
            CAPTURE(growth);
            REQUIRE(t > 0);
            REQUIRE(t < never);
            CHECK(static_cast<double>(root_relative_error(x, dv, sigma, rate, t)) <= 8 * 0x1p-52 + h);
            ++cases;
          }
        }
      }
    }
  }
  CHECK(cases == 72);
}

// ---------------------------------------------------------------------------------------------------
// Engine set-up: random points grown to a packing fraction, as the LS start does, from the engine alone

template <int Dim>
struct Fluid {
  Vec<Dim> box;
  std::vector<double> radii;  // relative radii: scale 1 is the target packing fraction
  std::vector<Vec<Dim>> x, v;
};

template <int Dim>
Scene scene_of(std::size_t count, SizeDistribution distribution, std::uint64_t seed) {
  Scene scene;
  scene.dimension = Dim;
  scene.count = count;
  scene.distribution = distribution;
  scene.seed = seed;
  return scene;
}

template <int Dim>
double kinetic_energy(const std::vector<Vec<Dim>>& v) {
  double sum = 0;
  for (const Vec<Dim>& u : v) sum += 0.5 * u.squaredNorm();
  return sum;
}

template <int Dim>
void rescale_to_unit_temperature(std::vector<Vec<Dim>>& v) {
  const double factor = std::sqrt(0.5 * Dim * static_cast<double>(v.size()) / kinetic_energy(v));
  for (Vec<Dim>& u : v) u *= factor;
}

template <int Dim>
Vec<Dim> momentum(const std::vector<Vec<Dim>>& v) {
  Vec<Dim> sum = Vec<Dim>::Zero();
  for (const Vec<Dim>& u : v) sum += u;
  return sum;
}

template <int Dim>
double speed_sum(const std::vector<Vec<Dim>>& v) {
  double sum = 0;
  for (const Vec<Dim>& u : v) sum += u.norm();
  return sum;
}

// Random points and Maxwell velocities (zero momentum, kT = 1), grown at rate 0.5 with velocities
// rescaled after every collision per particle, until the radii reach their relative values.
template <int Dim, class Queue = CalendarQueue>
Fluid<Dim> grow_fluid(const Scene& scene, double packing_fraction, double shell = 0.15) {
  Fluid<Dim> fluid;
  fluid.radii = hardpack::make_relative_radii(scene);
  const std::vector<double> lengths = hardpack::box_lengths(scene, fluid.radii, packing_fraction);
  for (int k = 0; k < Dim; ++k) fluid.box[k] = lengths[k];
  const std::size_t n = scene.count;
  hardpack::RandomEngine engine = hardpack::make_engine(scene.seed, hardpack::RandomStream::positions);
  boost::random::uniform_01<double> uniform;
  boost::random::normal_distribution<double> normal;
  fluid.x.resize(n);
  fluid.v.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < Dim; ++k) {
      fluid.x[i][k] = uniform(engine) * fluid.box[k];
      fluid.v[i][k] = normal(engine);
    }
  const Vec<Dim> mean = momentum(fluid.v) / static_cast<double>(n);
  for (Vec<Dim>& u : fluid.v) u -= mean;
  rescale_to_unit_temperature(fluid.v);

  constexpr double rate = 0.5;
  EventDrivenMD<Dim, LinearGrowth, Queue> md(fluid.box, fluid.radii, shell);
  for (double scale = 0; scale < 1;) {
    md.restart(fluid.x, fluid.v, LinearGrowth{scale, rate});
    md.run(n, (1 - scale) / rate);
    md.synchronise_all();
    fluid.x = md.positions();
    fluid.v = md.velocities();
    scale = md.scale();
    if (scale >= 1 - 1e-12) scale = 1;
    rescale_to_unit_temperature(fluid.v);
  }
  return fluid;
}

template <int Dim, class Engine>
hardpack::Packing packing_of(const Engine& md) {
  hardpack::Packing packing;
  packing.dimension = Dim;
  packing.box.assign(md.box().data(), md.box().data() + Dim);
  for (const Vec<Dim>& x : md.positions()) packing.positions.insert(packing.positions.end(), x.data(), x.data() + Dim);
  for (std::uint32_t i = 0; i < md.size(); ++i) packing.radii.push_back(md.radius(i));
  return packing;
}

template <int Dim>
using DimTag = std::integral_constant<int, Dim>;

// ---------------------------------------------------------------------------------------------------
// Event queues

TEST_CASE("CalendarQueue and HeapQueue give the same next() for random updates, ties and infinite times") {
  constexpr std::uint32_t n = 500;
  constexpr double mean_interval = 1.0;  // mean time from "now" to a particle's next event
  // Bucket widths from nearly everything in the overflow to nearly everything in the current bucket.
  for (const double events_per_bucket : {0.05, 2.0, 200.0}) {
    CAPTURE(events_per_bucket);
    const double width = events_per_bucket * mean_interval / n;
    CalendarQueue calendar;
    HeapQueue heap;
    calendar.reset(n, width, n + n / 2);
    heap.reset(n, width, n + n / 2);
    hardpack::RandomEngine engine = hardpack::make_engine(7, hardpack::RandomStream::trial, n);
    boost::random::uniform_01<double> uniform;
    boost::random::exponential_distribution<double> exponential(1 / mean_interval);
    boost::random::uniform_int_distribution<std::uint32_t> particle(0, n - 1);
    double clock = 0;  // the time of the last event taken, as in the engine: no event is set before it
    const auto draw_time = [&] {
      const double kind = uniform(engine);
      if (kind < 0.05) return never;
      if (kind < 0.10) return clock;                                               // due now
      if (kind < 0.40) return clock + std::floor(8 * uniform(engine)) * 0.125;     // many ties
      if (kind < 0.45) return clock + 1000 * mean_interval * uniform(engine);      // far future
      return clock + exponential(engine);
    };
    const auto set = [&](std::uint32_t i, double time) {
      calendar.update(i, time);
      heap.update(i, time);
    };
    for (std::uint32_t i = 0; i < n; ++i) set(i, draw_time());

    std::uint64_t mismatches = 0, ties = 0, empties = 0;
    for (int step = 0; step < 200000; ++step) {
      const std::uint32_t next = heap.next();
      if (calendar.next() != next || (next != HeapQueue::none && calendar.time(next) != heap.time(next))) ++mismatches;
      if (next == HeapQueue::none) {  // everything was set to never: start again
        ++empties;
        for (std::uint32_t i = 0; i < n; ++i) set(i, draw_time());
        continue;
      }
      ties += heap.time(next) == clock;  // due at the same time as the previous event
      clock = heap.time(next);
      if (uniform(engine) < 0.6) set(next, draw_time());  // the event is processed, its particle re-predicted
      else set(particle(engine), draw_time());            // another particle's event changes
    }
    CHECK(mismatches == 0);
    CHECK(ties > 1000);
    for (std::uint32_t i = 0; i < n; ++i) set(i, never);
    CHECK(calendar.next() == CalendarQueue::none);
    CHECK(heap.next() == HeapQueue::none);
    MESSAGE("events per bucket " << events_per_bucket << ": " << ties << " ties, " << empties << " empty queues");
  }
}

template <class Growth>
void check_same_trajectory(const Fluid<3>& fluid, const Growth& growth) {
  EventDrivenMD<3, Growth, CalendarQueue> calendar(fluid.box, fluid.radii, 0.15);
  EventDrivenMD<3, Growth, HeapQueue> heap(fluid.box, fluid.radii, 0.15);
  calendar.restart(fluid.x, fluid.v, growth);
  heap.restart(fluid.x, fluid.v, growth);
  calendar.run(100000);
  heap.run(100000);
  calendar.synchronise_all();
  heap.synchronise_all();
  CHECK(calendar.collisions() == heap.collisions());
  CHECK(calendar.events() == heap.events());
  CHECK(calendar.now() == heap.now());
  const auto xc = calendar.positions(), xh = heap.positions();
  const auto vc = calendar.velocities(), vh = heap.velocities();
  std::size_t differing = 0;
  for (std::size_t i = 0; i < xc.size(); ++i) differing += xc[i] != xh[i] || vc[i] != vh[i];
  CHECK(differing == 0);
}

TEST_CASE("CalendarQueue and HeapQueue give bit-identical trajectories over 1e5 collisions") {
  const Fluid<3> fluid = grow_fluid<3>(scene_of<3>(500, {}, 11), 0.4);
  SUBCASE("fixed size") { check_same_trajectory(fluid, FixedSize{1.0}); }
  SUBCASE("growing") { check_same_trajectory(fluid, LinearGrowth{1.0, 0.01}); }
}

// ---------------------------------------------------------------------------------------------------
// Conservation

TEST_CASE_TEMPLATE("NVE: kinetic energy and momentum conserved to 1e-10 over 1e6 collisions", Dimension, DimTag<3>,
                   DimTag<2>) {
  constexpr int Dim = Dimension::value;
  const double phi = Dim == 3 ? 0.4 : 0.6;
  SizeDistribution distribution;
  if (Dim == 2) distribution.kind = SizeDistribution::Kind::bidisperse;  // monodisperse disks order
  const Fluid<Dim> fluid = grow_fluid<Dim>(scene_of<Dim>(500, distribution, 3), phi);
  EventDrivenMD<Dim, FixedSize, CalendarQueue> md(fluid.box, fluid.radii, 0.15);
  md.restart(fluid.x, fluid.v, FixedSize{1.0});
  md.run(1000000);
  REQUIRE(md.collisions() == 1000000);
  const auto v = md.velocities();
  const double initial = kinetic_energy(fluid.v), final = kinetic_energy(v);
  CHECK(std::fabs(final - initial) / initial < 1e-10);
  CHECK(std::fabs(md.kinetic_energy() - initial) / initial < 1e-10);
  CHECK((momentum(v) - momentum(fluid.v)).norm() / speed_sum(v) < 1e-10);
  CHECK(hardpack::testing::smallest_relative_gap(packing_of<Dim>(md)) >= -1e-12);
  MESSAGE(Dim << "D: relative energy change " << (final - initial) / initial << ", simulated time " << md.now());
}

// ---------------------------------------------------------------------------------------------------
// The extension point: an effect defined here alone

// Every particle's velocity reverses at `time`, as an effect with an event of its own. Elastic
// hard-sphere dynamics is time-reversible, so a fluid run to twice that time comes back to its
// initial positions with reversed velocities, up to round-off amplified by the collisions on the way.
// It does only if the engine predicts every particle's reversal, takes it in time order with the
// collisions, dispatches it to this effect and makes the partners' pending collisions stale (one kept
// would collide with the former velocity and break the reversal).
template <int Dim>
struct VelocityReversal {
  double time = 0;
  std::vector<std::uint8_t> reversed;  // by the caller's particle index
  std::uint64_t executed = 0;

  double predict(std::uint32_t index, const Vec<Dim>& /*x*/, const Vec<Dim>& /*v*/, double /*now*/, double /*radius*/,
                 double /*radius_rate*/) const {
    return reversed[index] ? never : time;
  }
  void execute(std::uint32_t index, Vec<Dim>& /*x*/, Vec<Dim>& v, double /*now*/, double /*radius*/) {
    v = -v;
    reversed[index] = 1;
    ++executed;
  }
};

TEST_CASE("an effect through the extension point: velocities reversed at t bring a fluid back at 2t") {
  constexpr std::size_t n = 200;
  constexpr double reversal_time = 1.0;  // ~5 collisions per particle before, as many after
  const Fluid<3> fluid = grow_fluid<3>(scene_of<3>(n, {}, 13), 0.3);
  EventDrivenMD<3, FixedSize, CalendarQueue, VelocityReversal<3>> md(
      fluid.box, fluid.radii, 0.15, VelocityReversal<3>{reversal_time, std::vector<std::uint8_t>(n, 0)});
  md.restart(fluid.x, fluid.v, FixedSize{1.0});
  std::uint64_t reversals = 0, mistimed = 0, collisions_before = 0;
  for (std::uint64_t events = 0; events < 10'000'000; ++events) {  // bounded: a runaway fails, not hangs
    const hardpack::ProcessedEvent event = md.step(2 * reversal_time);
    if (event.kind == EventKind::none) break;
    if (event.kind == effect_event_kind(0)) {
      ++reversals;
      mistimed += event.time != reversal_time;
      collisions_before = md.collisions();
    }
  }
  CHECK(md.now() == 2 * reversal_time);
  CHECK(reversals == n);
  CHECK(md.effect<0>().executed == n);
  CHECK(mistimed == 0);
  const std::uint64_t collisions_after = md.collisions() - collisions_before;
  CHECK(collisions_before > 3 * n);
  CHECK(collisions_after > 3 * n);
  const auto x = md.positions();
  const auto v = md.velocities();
  double position_error = 0, velocity_error = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      position_error = std::max(position_error,
                                std::fabs(hardpack::testing::nearest_separation(x[i][k] - fluid.x[i][k], fluid.box[k])));
      velocity_error = std::max(velocity_error, std::fabs(v[i][k] + fluid.v[i][k]));
    }
  MESSAGE("collisions " << collisions_before << " before the reversal, " << collisions_after << " after; largest "
                        << "position error " << position_error << ", velocity error " << velocity_error);
  CHECK(position_error < 1e-8);
  CHECK(velocity_error < 1e-8);
  CHECK(std::fabs(md.kinetic_energy() - kinetic_energy(fluid.v)) / kinetic_energy(fluid.v) < 1e-12);
}

// ---------------------------------------------------------------------------------------------------
// No overlap at any event of an LS compression to p = 1e12

struct CompressionRecord {
  double pressure = 0;
  double packing_fraction = 0;
  std::uint64_t collisions = 0, full_checks = 0;
  double smallest_contact_gap = 1;   // relative gap of the colliding pair, over every collision
  double largest_contact_gap = -1;   // a pair collides at contact: this must stay ~0 as well
  double smallest_pair_gap = 1;      // brute force over all pairs
};

// LS growth at `rate` with velocities rescaled to kT = 1 every two collisions per particle, stepping
// every event; after every collision the colliding pair's gap, every `check_period` events all pairs.
template <int Dim>
CompressionRecord compress_checking_every_event(const Fluid<Dim>& fluid, double rate, double stop_pressure,
                                                double initial_packing_fraction) {
  constexpr std::uint64_t check_period = 300;
  constexpr std::uint64_t collision_cap = 20'000'000;  // a runaway compression fails instead of hanging
  const std::size_t n = fluid.x.size();
  EventDrivenMD<Dim, LinearGrowth, CalendarQueue> md(fluid.box, fluid.radii, 0.15);
  CompressionRecord record;
  std::vector<Vec<Dim>> x = fluid.x, v = fluid.v;
  double scale = 1;
  while (record.pressure < stop_pressure && md.collisions() < collision_cap) {
    md.restart(x, v, LinearGrowth{scale, rate});
    md.reset_measurements();
    const std::uint64_t window_end = md.collisions() + 2 * n;
    while (md.collisions() < window_end) {
      const hardpack::ProcessedEvent event = md.step();
      if (event.kind == EventKind::collision) {
        const Vec<Dim> xi = md.position_at_now(event.i), xj = md.position_at_now(event.j);
        double squared = 0;
        for (int k = 0; k < Dim; ++k) {
          const double dx = hardpack::testing::nearest_separation(xj[k] - xi[k], fluid.box[k]);
          squared += dx * dx;
        }
        const double gap = std::sqrt(squared) / (md.radius(event.i) + md.radius(event.j)) - 1;
        record.smallest_contact_gap = std::min(record.smallest_contact_gap, gap);
        record.largest_contact_gap = std::max(record.largest_contact_gap, gap);
      }
      if (md.events() % check_period == 0) {
        record.smallest_pair_gap =
            std::min(record.smallest_pair_gap, hardpack::testing::smallest_relative_gap(packing_of<Dim>(md)));
        ++record.full_checks;
      }
    }
    md.synchronise_all();
    x = md.positions();
    v = md.velocities();
    scale = md.scale();
    record.pressure = md.reduced_pressure();
    rescale_to_unit_temperature(v);
  }
  record.collisions = md.collisions();
  record.packing_fraction = initial_packing_fraction * std::pow(scale, Dim);
  record.smallest_pair_gap = std::min(record.smallest_pair_gap, hardpack::testing::smallest_relative_gap(packing_of<Dim>(md)));
  return record;
}

template <int Dim>
void check_compression_without_overlap(const Scene& scene) {
  const double phi0 = Dim == 3 ? 0.3 : 0.5;
  const Fluid<Dim> fluid = grow_fluid<Dim>(scene, phi0);
  const CompressionRecord r = compress_checking_every_event<Dim>(fluid, 0.01, 1e12, phi0);
  MESSAGE(Dim << "D N = " << scene.count << ": p " << r.pressure << ", phi " << r.packing_fraction << ", "
               << r.collisions << " collisions, " << r.full_checks << " full checks, contact gaps ["
               << r.smallest_contact_gap << ", " << r.largest_contact_gap << "], smallest pair gap "
               << r.smallest_pair_gap);
  CHECK(r.pressure >= 1e12);
  CHECK(r.smallest_contact_gap >= -1e-12);
  CHECK(r.largest_contact_gap <= 1e-12);
  CHECK(r.smallest_pair_gap >= -1e-12);
}

TEST_CASE("no overlap at any event of an LS compression to p = 1e12, N = 64") {
  SUBCASE("3D monodisperse") { check_compression_without_overlap<3>(scene_of<3>(64, {}, 5)); }
  SUBCASE("2D bidisperse 1:1.4") {
    SizeDistribution bidisperse;
    bidisperse.kind = SizeDistribution::Kind::bidisperse;
    check_compression_without_overlap<2>(scene_of<2>(64, bidisperse, 5));
  }
  SUBCASE("3D polydisperse, uniform radii of width 10") {
    SizeDistribution uniform;
    uniform.kind = SizeDistribution::Kind::uniform;
    uniform.width = 10;
    check_compression_without_overlap<3>(scene_of<3>(64, uniform, 5));
  }
}

}  // namespace
