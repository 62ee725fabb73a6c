// Gravity and restitution in the event-driven engine, against exact results: wall-contact times of
// parabolic flight against closed forms and a long-double bisection, a sphere bouncing between floor
// and ceiling (its period and apex height after 1e4 bounces), e = 1 against the elastic engine bit for
// bit, and an elastic gas in a walled box under g: energy conservation, momentum balance on the
// floor and ceiling, and hydrostatic balance of its density profile with the Carnahan-Starling
// equation of state.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include <boost/random/mersenne_twister.hpp>
#include <boost/random/uniform_real_distribution.hpp>

#include "edmd/calendar_queue.hpp"
#include "edmd/event_driven_md.hpp"
#include "edmd/wall_prediction.hpp"
#include "support/bisection.hpp"
#include "support/walled_systems.hpp"

using hardpack::CalendarQueue;
using hardpack::EventDrivenMD;
using hardpack::EventKind;
using hardpack::FixedSize;
using hardpack::Gravity;
using hardpack::never;
using hardpack::PlanarWalls;
using hardpack::predict_gap_closing;
using hardpack::Restitution;
using hardpack::Vec;

namespace {

using Vec3 = Vec<3>;
constexpr unsigned z_walls = 1u << 2;  // floor at z = 0, ceiling at z = L_z; x and y periodic
using Floor = PlanarWalls<3, z_walls>;

// The first t >= 0 where gap + rate t + accel t^2 / 2 = 0, by bisection in long double on brackets
// from the exact extremum; never if none.
double first_closing_by_bisection(double gap, double rate, double accel) {
  auto g = [&](long double t) { return gap + rate * t + 0.5L * accel * t * t; };
  long double high;
  if (accel > 0) {
    high = -static_cast<long double>(rate) / accel;  // the minimum of the gap
    if (high <= 0 || g(high) > 0) return never;
  } else {
    if (accel == 0 && rate >= 0) return never;
    high = 1;
    while (g(high) > 0) high *= 2;
  }
  return static_cast<double>(hardpack::testing::bisect([&](long double t) { return g(t) > 0; }, 0, high));
}

TEST_CASE("predict_gap_closing: parabolic flight towards a plane") {
  // Dropped from rest 5 above the floor at g = 1: sqrt(10). Thrown up at 3 towards a ceiling 3.5 away
  // with g = 1 pulling back: 3.5 = 3 t - t^2 / 2, t = 3 - sqrt(2).
  CHECK(predict_gap_closing(5.0, 0.0, -1.0) == doctest::Approx(std::sqrt(10.0)).epsilon(1e-15));
  CHECK(predict_gap_closing(3.5, -3.0, 1.0) == doctest::Approx(3 - std::sqrt(2.0)).epsilon(1e-15));
  // Thrown up from the floor at 3 (touching, leaving): back at t = 6; turns 0.5 below a ceiling: never.
  CHECK(predict_gap_closing(0.0, 3.0, -1.0) == 6.0);
  CHECK(predict_gap_closing(5.0, -3.0, 1.0) == never);
  // Touching and approaching: now. Linear flight without gravity: gap / speed.
  CHECK(predict_gap_closing(0.0, -1.0, -1.0) == 0.0);
  CHECK(predict_gap_closing(2.0, -0.5, 0.0) == 4.0);
  SUBCASE("grazing apex: a turn 1e-12 below the wall touches, 1e-9 above it does not") {
    // Apex gap = gap - rate^2 / (2 accel): rate = -1, accel = 1.
    CHECK(predict_gap_closing(0.5 - 1e-12, -1.0, 1.0) < never);
    CHECK(predict_gap_closing(0.5 + 1e-9, -1.0, 1.0) == never);
  }
  SUBCASE("random flights against bisection") {
    boost::random::mt19937_64 rng(3);
    boost::random::uniform_real_distribution<double> u(-1.0, 1.0);
    int met = 0, missed = 0;
    for (int trial = 0; trial < 20000; ++trial) {
      const double gap = 2 * std::fabs(u(rng)), rate = 2 * u(rng), accel = trial % 3 == 0 ? 0.0 : u(rng);
      const double t = predict_gap_closing(gap, rate, accel);
      const double exact = first_closing_by_bisection(gap, rate, accel);
      if (exact == never) {
        // Only a graze within round-off may be found where bisection finds none.
        if (t != never) REQUIRE(std::fabs(gap + rate * t + 0.5 * accel * t * t) < 1e-12);
        ++missed;
      } else {
        REQUIRE(t == doctest::Approx(exact).epsilon(1e-10));
        ++met;
      }
    }
    CHECK(met > 5000);
    CHECK(missed > 2000);
  }
}

// A single sphere of radius 0.5 in a box walled along z only, under g = -e_z.
struct Bounce {
  std::vector<double> floor_times, ceiling_times;
  Vec3 x, v;
  double now = 0;
};

template <class... Rule>
Bounce bounce(double height, const Vec3& x0, const Vec3& v0, std::size_t floor_contacts, double run_after, Rule... rule) {
  const Vec3 box(4, 4, height);
  EventDrivenMD<3, FixedSize, CalendarQueue, Floor, Gravity<3>, Rule...> md(box, {0.5}, 0.15, Floor(box),
                                                                          Gravity<3>{Vec3(0, 0, -1)}, rule...);
  md.restart({x0}, {v0}, FixedSize{1.0});
  Bounce b;
  for (std::uint64_t events = 0; b.floor_times.size() < floor_contacts && events < 100'000'000; ++events) {
    const auto event = md.step();
    if (event.kind == hardpack::effect_event_kind(0))
      (md.position_at_now(0)[2] < height / 2 ? b.floor_times : b.ceiling_times).push_back(event.time);
  }
  if (run_after > 0) {  // on to a time: events up to it, then the clock stops there
    const double until = md.now() + run_after;
    for (std::uint64_t events = 0; md.step(until).kind != EventKind::none && events < 1'000'000; ++events) {
    }
  }
  b.x = md.position_at_now(0);
  b.v = md.velocity(0);
  b.now = md.now();
  return b;
}

TEST_CASE("a sphere bouncing elastically on the floor returns to its apex height after 1e4 bounces") {
  // Dropped from rest at z = 5.5 (5 above contact): bounce k at (2k + 1) sqrt(10), back at rest at 5.5
  // sqrt(10) after each. The ceiling at 20 is never reached.
  constexpr std::size_t bounces = 10000;
  const double half = std::sqrt(10.0);
  const Bounce b = bounce(20.0, Vec3(1, 1, 5.5), Vec3::Zero(), bounces, half);
  REQUIRE(b.floor_times.size() == bounces);
  CHECK(b.ceiling_times.empty());
  const double last_expected = (2.0 * bounces - 1) * half;
  MESSAGE("last bounce at " << b.floor_times.back() << " (exact " << last_expected << "), apex z " << b.x[2]
                            << ", v_z there " << b.v[2]);
  CHECK(std::fabs(b.floor_times.front() - half) / half < 1e-14);
  CHECK(std::fabs(b.floor_times.back() - last_expected) / last_expected < 1e-10);
  CHECK(std::fabs(b.x[2] - 5.5) / 5.5 < 1e-10);
  CHECK(std::fabs(b.v[2]) < 1e-7);
  CHECK(b.x[0] == 1.0);  // no horizontal drift
}

TEST_CASE("between floor and ceiling: the period 2 (3 - sqrt 2) and z + v_z^2 / 2g conserved over 1e4 bounces") {
  // From the floor (z = 0.5) up at 3 to the ceiling contact at z = 4 (ceiling at 4.5): there at
  // sqrt(2), so each way takes 3 - sqrt(2); the energy z + v^2 / 2 is 5 throughout.
  constexpr std::size_t floor_bounces = 5000;
  const Bounce b = bounce(4.5, Vec3(1, 1, 0.5), Vec3(0, 0, 3), floor_bounces, 0);
  REQUIRE(b.floor_times.size() == floor_bounces);
  CHECK(b.ceiling_times.size() == floor_bounces);
  const double way = 3 - std::sqrt(2.0);
  const double last_expected = 2.0 * floor_bounces * way;
  CHECK(std::fabs(b.floor_times.back() - last_expected) / last_expected < 1e-10);
  CHECK(std::fabs(b.ceiling_times.front() - way) / way < 1e-14);
  const double energy = b.x[2] + 0.5 * b.v[2] * b.v[2];
  MESSAGE("after " << 2 * floor_bounces << " bounces: energy " << energy << " (5), last floor contact at "
                   << b.floor_times.back() << " (" << last_expected << ")");
  CHECK(std::fabs(energy - 5) / 5 < 1e-10);
  SUBCASE("restitution e = 1 is the elastic trajectory bit for bit") {
    const Bounce r = bounce(4.5, Vec3(1, 1, 0.5), Vec3(0, 0, 3), floor_bounces, 0, Restitution(1.0, 0.1, 1));
    CHECK(r.floor_times == b.floor_times);
    CHECK(r.ceiling_times == b.ceiling_times);
    CHECK(r.x == b.x);
    CHECK(r.v == b.v);
  }
  SUBCASE("e = 0.5 against the floor: the bounce speed halves, until the TC model keeps it elastic") {
    // Falls from z = 4 at rest: first contact speed sqrt(7), then sqrt(7) / 2^k, each bounce taking
    // 2 v / g; once that is below t_c = 0.01, the next bounce is elastic and repeats forever.
    const Bounce r = bounce(4.5, Vec3(1, 1, 4), Vec3::Zero(), 40, 0, Restitution(0.5, 0.01, 1));
    std::vector<double> intervals;
    for (std::size_t k = 1; k < r.floor_times.size(); ++k) intervals.push_back(r.floor_times[k] - r.floor_times[k - 1]);
    const double first_speed = std::sqrt(7.0);
    for (std::size_t k = 0; k < 5; ++k) CHECK(intervals[k] == doctest::Approx(2 * first_speed / std::pow(2.0, k + 1)).epsilon(1e-12));
    // The last intervals are equal and below t_c: a steady elastic bounce, no collapse.
    CHECK(intervals.back() < 0.01);
    CHECK(intervals.back() == doctest::Approx(intervals[intervals.size() - 2]).epsilon(1e-9));
  }
}

// ---------------------------------------------------------------------------------------------------
// An elastic gas under gravity

double carnahan_starling_pressure(double number_density, double kT) {  // diameter 1
  const double phi = M_PI / 6 * number_density;
  return number_density * kT * (1 + phi + phi * phi - phi * phi * phi) / std::pow(1 - phi, 3);
}

TEST_CASE("elastic gas under gravity: energy, momentum balance on the walls, hydrostatic balance with CS") {
  constexpr std::size_t n = 600;
  constexpr double g = 0.3;
  const Vec3 box(8, 8, 40);
  const Floor walls(box);
  hardpack::testing::WalledFluid<3> fluid = hardpack::testing::grow_inside<3>(
      box, std::vector<double>(n, 0.5), [](const Vec3& x) { return x[2] > 0.5 && x[2] < 24; }, 17, walls);
  using Engine = EventDrivenMD<3, FixedSize, CalendarQueue, Floor, Gravity<3>>;
  Engine md(box, fluid.radii, 0.3, walls, Gravity<3>{Vec3(0, 0, -g)});
  // Settling: windows of 20 collisions per particle, velocities rescaled to kT = 1 after each.
  md.restart(fluid.x, fluid.v, FixedSize{1.0});
  for (int window = 0; window < 30; ++window) {
    md.run(20 * n);
    std::vector<Vec3> v = md.velocities();
    hardpack::testing::rescale_to_temperature(v, 1.0);
    md.continue_with(v, FixedSize{1.0});
  }
  const auto energy = [&] {
    double potential = 0;
    for (const Vec3& x : md.positions()) potential += g * x[2];
    return hardpack::testing::kinetic_energy_of(md.velocities()) + potential;
  };
  const auto momentum_z = [&] {
    double p = 0;
    for (const Vec3& u : md.velocities()) p += u[2];
    return p;
  };
  const double energy_start = energy(), momentum_start = momentum_z(), start = md.now();
  const auto floor_before = md.effect<0>().impulse[4], ceiling_before = md.effect<0>().impulse[5];
  md.reset_measurements();
  const std::uint64_t collisions_start = md.collisions();
  constexpr std::uint64_t measured_collisions = 1'000'000;
  constexpr int bins = 40;  // of height 1
  std::vector<double> counts(bins, 0);
  std::size_t samples = 0;
  constexpr double sample_interval = 0.05;
  double smallest_gap = 1, lowest_wall_gap = 1;
  while (md.collisions() - collisions_start < measured_collisions) {
    md.run(measured_collisions, md.now() + sample_interval);
    const auto x = md.positions();
    for (const Vec3& p : x) {
      counts[std::min(bins - 1, static_cast<int>(p[2]))] += 1;
      lowest_wall_gap = std::min({lowest_wall_gap, p[2] - 0.5, box[2] - p[2] - 0.5});
    }
    if (++samples % 200 == 0) smallest_gap = std::min(smallest_gap, hardpack::testing::smallest_pair_gap<3>(x, fluid.radii, box, 3u));
  }
  const double elapsed = md.now() - start;
  const double energy_end = energy();
  const double kT = 2 * md.kinetic_energy_integral() / (3 * n * elapsed);
  MESSAGE("measured " << md.collisions() - collisions_start << " collisions, " << md.wall_contacts() << " wall contacts, time "
                      << elapsed << ", kT " << kT << ", relative energy change " << (energy_end - energy_start) / energy_start);
  CHECK(std::fabs(energy_end - energy_start) / energy_start < 1e-10);
  CHECK(std::fabs(hardpack::testing::kinetic_energy_of(md.velocities()) - md.kinetic_energy()) / md.kinetic_energy() < 1e-9);
  CHECK(smallest_gap >= -1e-12);
  CHECK(lowest_wall_gap >= -1e-12);

  // Momentum balance: floor impulse - ceiling impulse = N g T + the change of P_z, exactly; the last term
  // is bounded, so over a long run the impulse rate difference is N g.
  const double floor = md.effect<0>().impulse[4] - floor_before, ceiling = md.effect<0>().impulse[5] - ceiling_before;
  const double rate_difference = (floor - ceiling) / elapsed;
  MESSAGE("floor - ceiling impulse rate " << rate_difference << ", N g " << n * g << "; impulse balance residual "
                                          << floor - ceiling - n * g * elapsed - (momentum_z() - momentum_start));
  CHECK(std::fabs(rate_difference - n * g) / (n * g) < 0.01);
  CHECK(std::fabs(floor - ceiling - n * g * elapsed - (momentum_z() - momentum_start)) / (n * g * elapsed) < 1e-9);

  // Hydrostatic balance: P(z) = P_ceiling + g (number of centres above z) / A; P(z) by CS at the local
  // density n(z) (local-density approximation, good where n changes little over a diameter). Compared
  // at the bin boundaries z = 4..zmax, away from the floor's layering, where phi > 0.05 (above, a bin
  // holds a few particles and the weight above them is noisy).
  const double area = box[0] * box[1];
  std::vector<double> density(bins);
  for (int b = 0; b < bins; ++b) density[b] = counts[b] / (static_cast<double>(samples) * area);
  const double ceiling_pressure = ceiling / (area * elapsed);
  double above = 0, worst = 0;
  int compared = 0;
  for (int b = bins - 1; b >= 4; --b) {
    above += density[b] * area;  // centres above z = b
    // The density at z = b: between the bins below and above it.
    const double local = 0.5 * (density[b] + density[b - 1]);
    if (M_PI / 6 * local < 0.05) continue;
    const double weight = ceiling_pressure + g * above / area;
    const double cs = carnahan_starling_pressure(local, kT);
    worst = std::max(worst, std::fabs(cs - weight) / weight);
    ++compared;
    MESSAGE("z " << b << ": phi " << M_PI / 6 * local << ", CS pressure " << cs << ", weight above " << weight);
  }
  CHECK(compared >= 8);
  CHECK(worst < 0.03);
}

TEST_CASE("restitution e = 1 in a gas under gravity is the elastic trajectory bit for bit") {
  constexpr std::size_t n = 200;
  const Vec3 box(6, 6, 20);
  const Floor walls(box);
  const auto fluid = hardpack::testing::grow_inside<3>(
      box, std::vector<double>(n, 0.5), [](const Vec3& x) { return x[2] > 0.5 && x[2] < 19.5; }, 5, walls);
  EventDrivenMD<3, FixedSize, CalendarQueue, Floor, Gravity<3>> elastic(box, fluid.radii, 0.3, walls, Gravity<3>{Vec3(0, 0, -1)});
  EventDrivenMD<3, FixedSize, CalendarQueue, Floor, Gravity<3>, Restitution> unit(box, fluid.radii, 0.3, walls,
                                                                                   Gravity<3>{Vec3(0, 0, -1)},
                                                                                   Restitution(1.0, 0.01, n));
  elastic.restart(fluid.x, fluid.v, FixedSize{1.0});
  unit.restart(fluid.x, fluid.v, FixedSize{1.0});
  elastic.run(100000);
  unit.run(100000);
  CHECK(elastic.events() == unit.events());
  CHECK(elastic.now() == unit.now());
  CHECK(elastic.wall_contacts() == unit.wall_contacts());
  CHECK(elastic.positions() == unit.positions());
  CHECK(elastic.velocities() == unit.velocities());
}

}  // namespace
