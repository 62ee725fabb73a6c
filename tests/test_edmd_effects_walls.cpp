// Hard walls and containers in the event-driven engine, against exact results and brute force:
// contact times inside a sphere against closed forms and bisection, no neighbour found through a
// closed axis's image (every collision's pair touches directly), the wall pressure from the impulses
// against the virial with its wall term (the virial theorem, exact for a gas in a container), no
// particle through a wall at any sampled time, LS growth in a cylinder to a high pressure, a deposit
// with restitution e = 0.5 that settles, and the errors for a particle outside a container, a
// container outside the box and gravity a container cannot take.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <boost/random/mersenne_twister.hpp>
#include <boost/random/uniform_real_distribution.hpp>

#include "edmd/calendar_queue.hpp"
#include "edmd/event_driven_md.hpp"
#include "edmd/wall_prediction.hpp"
#include "support/bisection.hpp"
#include "support/walled_systems.hpp"

using hardpack::CalendarQueue;
using hardpack::CylinderWall;
using hardpack::effect_event_kind;
using hardpack::EventDrivenMD;
using hardpack::EventKind;
using hardpack::FixedSize;
using hardpack::Gravity;
using hardpack::LinearGrowth;
using hardpack::never;
using hardpack::PlanarWalls;
using hardpack::predict_inner_contact;
using hardpack::Restitution;
using hardpack::SphereWall;
using hardpack::Vec;
using hardpack::testing::grow_inside;
using hardpack::testing::smallest_pair_gap;

namespace {

using Vec2 = Vec<2>;
using Vec3 = Vec<3>;

// The first t > 0 with |o + v t| = h - a t, by bisection in long double on f(t) = |o + v t|^2 - (h - a t)^2
// from inside (f(0) < 0), a quadratic crossing 0 once before the headroom h - a t vanishes (f >= 0 there):
// bracketed by t = h / a when growing, else by doubling.
double inner_contact_by_bisection(const Vec3& o, const Vec3& v, double h, double a) {
  auto f = [&](long double t) {
    long double d2 = 0;
    for (int k = 0; k < 3; ++k) {
      const long double x = static_cast<long double>(o[k]) + static_cast<long double>(v[k]) * t;
      d2 += x * x;
    }
    const long double s = h - static_cast<long double>(a) * t;
    return d2 - s * s;
  };
  if (v.squaredNorm() == 0 && a == 0) return never;
  long double high = a > 0 ? h / static_cast<long double>(a) : 1;
  while (f(high) < 0) high *= 2;
  return static_cast<double>(hardpack::testing::bisect([&](long double t) { return f(t) < 0; }, 0, high));
}

TEST_CASE("predict_inner_contact: inside a sphere") {
  // From the centre at unit speed, headroom 2: t = 2. From 1 off-centre moving back through it: 3.
  CHECK(predict_inner_contact<3>(Vec3(0, 0, 0), Vec3(1, 0, 0), 2.0, 0.0) == 2.0);
  CHECK(predict_inner_contact<3>(Vec3(1, 0, 0), Vec3(-1, 0, 0), 2.0, 0.0) == 3.0);
  // Touching and leaving inwards: across the container, the chord 4; touching and moving out: now.
  CHECK(predict_inner_contact<3>(Vec3(2, 0, 0), Vec3(-1, 0, 0), 2.0, 0.0) == 4.0);
  CHECK(predict_inner_contact<3>(Vec3(2, 0, 0), Vec3(1, 0, 0), 2.0, 0.0) == 0.0);
  // Growing at rest from the centre: 2 - 0.5 t = 0 at t = 4; growing faster than it moves: still meets.
  CHECK(predict_inner_contact<3>(Vec3(0, 0, 0), Vec3(0, 0, 0), 2.0, 0.5) == 4.0);
  CHECK(predict_inner_contact<3>(Vec3(1, 0, 0), Vec3(-0.25, 0, 0), 2.0, 0.5) ==
        doctest::Approx(inner_contact_by_bisection(Vec3(1, 0, 0), Vec3(-0.25, 0, 0), 2.0, 0.5)).epsilon(1e-14));
  // A chord at impact parameter 1.2 in a circle of headroom 2: half-chord 1.6, from the middle: 1.6.
  CHECK(predict_inner_contact<2>(Vec2(0, 1.2), Vec2(1, 0), 2.0, 0.0) == doctest::Approx(1.6).epsilon(1e-15));
  boost::random::mt19937_64 rng(9);
  boost::random::uniform_real_distribution<double> u(-1.0, 1.0);
  int cases = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Vec3 o(u(rng), u(rng), u(rng)), v(u(rng), u(rng), u(rng));
    const double h = 1.8, a = trial % 2 ? 0.0 : 2 * std::fabs(u(rng));
    if (o.norm() >= h) continue;
    REQUIRE(predict_inner_contact<3>(o, v, h, a) == doctest::Approx(inner_contact_by_bisection(o, v, h, a)).epsilon(1e-10));
    ++cases;
  }
  CHECK(cases > 10000);
}

// Every event of a run: at a collision the pair touches directly (no image along a closed axis), at
// a wall contact the particle touches that wall; every `period` events all particles inside and no
// pair overlapping (brute force, periodic along the open axes only).
struct WallRecord {
  std::uint64_t collisions = 0, wall_contacts = 0, full_checks = 0;
  double worst_contact = 0;    // |relative gap| of colliding pairs, directly along closed axes
  double worst_wall = 0;       // |relative gap| of particle and wall at a contact
  double outside = -1;         // largest relative penetration of a wall at the sampled times
  double smallest_gap = 1;     // brute force over pairs at the sampled times
};

template <int Dim, class Engine, class WallGap>
void check_events(Engine& md, const Vec<Dim>& box, unsigned open_axes, std::uint64_t events, std::uint64_t period,
                  const WallGap& wall_gap, WallRecord& record) {
  for (std::uint64_t k = 0; k < events; ++k) {
    const auto event = md.step();
    if (event.kind == EventKind::collision) {
      Vec<Dim> d = md.position_at_now(event.j) - md.position_at_now(event.i);
      for (int a = 0; a < Dim; ++a)
        if ((open_axes >> a) & 1u) d[a] -= box[a] * std::round(d[a] / box[a]);
      const double sigma = md.radius(event.i) + md.radius(event.j);
      record.worst_contact = std::max(record.worst_contact, std::fabs(d.norm() / sigma - 1));
      ++record.collisions;
    } else if (event.kind == effect_event_kind(0)) {
      record.worst_wall = std::max(record.worst_wall, std::fabs(wall_gap(md.position_at_now(event.i), md.radius(event.i))));
      ++record.wall_contacts;
    }
    if (k % period == 0) {
      const auto x = md.positions();
      std::vector<double> r(x.size());
      for (std::uint32_t i = 0; i < x.size(); ++i) {
        r[i] = md.radius(i);
        record.outside = std::max(record.outside, -wall_gap(x[i], r[i]));
      }
      record.smallest_gap = std::min(record.smallest_gap, smallest_pair_gap<Dim>(x, r, box, open_axes));
      ++record.full_checks;
    }
  }
}

TEST_CASE("walls on one axis of a 2D box: pairs meet only directly across it, never through the wall") {
  // Disks in a box walled along x only (periodic along y), dense enough that disks at x ~ r and
  // x ~ L - r are common: through a periodic image they would be neighbours, and collide at distance L.
  constexpr std::size_t n = 300;
  using Walls = PlanarWalls<2, 1u>;
  const Vec2 box(30, 30);  // phi 0.39
  std::vector<double> radii(n);
  for (std::size_t i = 0; i < n; ++i) radii[i] = i % 2 ? 0.5 : 0.7;
  const auto fluid = grow_inside<2>(box, radii, [](const Vec2&) { return true; }, 3, Walls(box));
  EventDrivenMD<2, FixedSize, CalendarQueue, Walls> md(box, radii, 0.15, Walls(box));
  static_assert(decltype(md)::periodic_axes == 2u);
  md.restart(fluid.x, fluid.v, FixedSize{1.0});
  WallRecord record;
  const auto gap = [&](const Vec2& x, double r) { return std::min(x[0] - r, box[0] - x[0] - r) / r; };
  check_events<2>(md, box, 2u, 300000, 3000, gap, record);
  MESSAGE(record.collisions << " collisions, " << record.wall_contacts << " wall contacts, worst contact gap "
                            << record.worst_contact << ", worst wall gap " << record.worst_wall);
  CHECK(record.collisions > 30000);
  CHECK(record.wall_contacts > 1000);
  CHECK(record.worst_contact < 1e-12);
  CHECK(record.worst_wall < 1e-12);
  CHECK(record.outside < 1e-12);
  CHECK(record.smallest_gap >= -1e-12);
}

// The virial theorem in a container, without gravity: P d V = 2 KE + <sum sigma J + sum r J_wall> per
// time, P the pressure on the walls from their impulses. The only correction is the bounded term
// [sum x.v] / T, so over a long run the two agree to ~1 / (collisions per particle).
template <int Dim, class Wall>
void check_wall_pressure_against_virial(const Wall& wall, const Vec<Dim>& box, double volume, std::size_t n,
                                        double radius, const std::function<bool(const Vec<Dim>&)>& inside) {
  const auto fluid = grow_inside<Dim>(box, std::vector<double>(n, radius), inside, 11, wall);
  EventDrivenMD<Dim, FixedSize, CalendarQueue, Wall> md(box, fluid.radii, 0.2, wall);
  md.restart(fluid.x, fluid.v, FixedSize{1.0});
  md.run(20 * n);  // settle
  md.reset_measurements();
  const double start = md.now();
  const auto before = md.template effect<0>();
  WallRecord record;
  const auto gap = [&](const Vec<Dim>& x, double r) { return (wall.radius - r - (x - wall.centre).norm()) / r; };
  check_events<Dim>(md, box, 0u, 400000, 4000, gap, record);
  const double elapsed = md.now() - start;
  double impulse = 0;
  for (std::size_t f = 0; f < before.impulse.size(); ++f) impulse += md.template effect<0>().impulse[f] - before.impulse[f];
  const double wall_pressure = impulse / (wall.area(0) * elapsed);
  const double kT = 2 * md.kinetic_energy_integral() / (Dim * n * elapsed);
  const double virial_pressure = md.reduced_pressure() * n * kT / volume;
  MESSAGE(Dim << "D: " << record.collisions << " collisions, " << record.wall_contacts << " wall contacts; wall pressure "
              << wall_pressure << ", virial pressure " << virial_pressure << " (N kT / V " << n * kT / volume << ")");
  CHECK(std::fabs(wall_pressure - virial_pressure) / virial_pressure < 0.01);
  CHECK(record.worst_wall < 1e-12);
  CHECK(record.worst_contact < 1e-12);
  CHECK(record.outside < 1e-12);
  CHECK(record.smallest_gap >= -1e-12);
}

TEST_CASE("a gas in a sphere and in a circle: the wall pressure from impulses equals the virial pressure") {
  SUBCASE("3D sphere") {
    const SphereWall<3> wall(Vec3(5, 5, 5), 5);  // phi 0.25
    check_wall_pressure_against_virial<3>(wall, Vec3(10, 10, 10), 4.0 / 3 * M_PI * 125, 250, 0.5,
                                          [](const Vec3& x) { return (x - Vec3(5, 5, 5)).norm() < 4.5; });
  }
  SUBCASE("2D circle") {
    const SphereWall<2> wall(Vec2(12, 12), 12);  // phi 0.43
    check_wall_pressure_against_virial<2>(wall, Vec2(24, 24), M_PI * 144, 250, 0.5,
                                          [](const Vec2& x) { return (x - Vec2(12, 12)).norm() < 11.5; });
  }
}

TEST_CASE("LS growth in a cylinder periodic along its axis: to p = 1e9 with no particle through the wall") {
  constexpr std::size_t n = 120;
  const double wall_radius = 2.5, length = 10.7;  // phi = 0.3 at scale 1 for diameter 1
  const Vec3 box(2 * wall_radius + 1, 2 * wall_radius + 1, length);
  const CylinderWall<2> wall(Vec3(box[0] / 2, box[1] / 2, 0), wall_radius, length);
  const auto inside = [&](const Vec3& x) { return (wall.across(x) - wall.centre).norm() < wall_radius - 0.5; };
  auto fluid = grow_inside<3>(box, std::vector<double>(n, 0.5), inside, 21, wall);
  EventDrivenMD<3, LinearGrowth, CalendarQueue, CylinderWall<2>> md(box, fluid.radii, 0.15, wall);
  WallRecord record;
  const auto gap = [&](const Vec3& x, double r) { return (wall_radius - r - (wall.across(x) - wall.centre).norm()) / r; };
  double scale = 1, pressure = 0;
  std::uint64_t windows = 0;
  while (pressure < 1e9 && windows < 20000) {  // bounded: a runaway compression fails, not hangs
    md.restart(fluid.x, fluid.v, LinearGrowth{scale, 0.01});
    md.reset_measurements();
    check_events<3>(md, box, 4u, 2 * n, 2 * n, gap, record);
    md.synchronise_all();
    fluid.x = md.positions();
    fluid.v = md.velocities();
    hardpack::testing::rescale_to_temperature(fluid.v, 1.0);
    scale = md.scale();
    pressure = md.reduced_pressure();
    ++windows;
  }
  const double phi = 0.3 * std::pow(scale, 3);
  MESSAGE("p " << pressure << ", phi " << phi << " after " << windows << " windows, " << record.collisions
               << " collisions, " << record.wall_contacts << " wall contacts; worst wall gap at contact " << record.worst_wall
               << ", smallest pair gap " << record.smallest_gap << ", largest penetration " << record.outside);
  CHECK(pressure >= 1e9);
  CHECK(phi > 0.45);
  CHECK(record.wall_contacts > 1000);
  CHECK(record.worst_wall < 1e-9);
  CHECK(record.worst_contact < 1e-9);
  CHECK(record.outside < 1e-12);
  CHECK(record.smallest_gap >= -1e-12);
}

TEST_CASE("a deposit with restitution e = 0.5 settles on the floor: no stall, no overlap, no particle through a wall") {
  constexpr std::size_t n = 300;
  using Walls = PlanarWalls<3, 4u>;
  const Vec3 box(6, 6, 60);
  const auto fluid = grow_inside<3>(box, std::vector<double>(n, 0.5), [](const Vec3& x) { return x[2] > 1 && x[2] < 50; }, 8,
                                    Walls(box));
  EventDrivenMD<3, FixedSize, CalendarQueue, Walls, Gravity<3>, Restitution> md(
      box, fluid.radii, 0.2, Walls(box), Gravity<3>{Vec3(0, 0, -1)}, Restitution(0.5, 1e-3, n));
  // Dropped at rest: the horizontal momentum, which nothing but collisions between particles changes
  // (smooth walls, x and y periodic), is then 0, and a settled deposit has no kinetic energy left.
  md.restart(fluid.x, std::vector<Vec3>(n, Vec3::Zero()), FixedSize{1.0});
  WallRecord record;
  const auto gap = [&](const Vec3& x, double r) { return std::min(x[2] - r, box[2] - x[2] - r) / r; };
  constexpr double settled = 1e-4;  // kinetic energy per particle, in units of m g d
  constexpr std::uint64_t event_cap = 40'000'000;
  std::uint64_t events = 0;
  double kinetic = 0;
  while (events < event_cap) {
    check_events<3>(md, box, 3u, 100000, 100000, gap, record);
    events += 100000;
    kinetic = hardpack::testing::kinetic_energy_of(md.velocities()) / n;
    if (kinetic < settled) break;
  }
  const auto x = md.positions();
  double top = 0;
  for (const Vec3& p : x) top = std::max(top, p[2]);
  MESSAGE("settled to KE/N " << kinetic << " at t " << md.now() << " after " << events << " events, " << md.collisions()
                             << " collisions, " << md.wall_contacts() << " wall contacts; highest centre " << top
                             << "; smallest pair gap " << record.smallest_gap << ", largest penetration " << record.outside);
  CHECK(kinetic < settled);
  CHECK(events < event_cap);
  CHECK(top < 15);  // 300 spheres on 36 d^2 at phi ~ 0.6 stand ~7.3 d high
  CHECK(record.smallest_gap >= -1e-12);
  CHECK(record.outside < 1e-12);
  CHECK(smallest_pair_gap<3>(x, fluid.radii, box, 3u) >= -1e-12);
}

TEST_CASE("bad containers, particles outside them and gravity they cannot take: clear errors") {
  const Vec3 box(6, 6, 10);
  const CylinderWall<2> cylinder(Vec3(3, 3, 0), 2.5, 10);
  using Cylinder = EventDrivenMD<3, FixedSize, CalendarQueue, CylinderWall<2>>;
  Cylinder md(box, {0.5, 0.5}, 0.2, cylinder);
  CHECK_NOTHROW(md.restart({Vec3(3, 3, 1), Vec3(3, 4.9, 5)}, {Vec3::Zero(), Vec3::Zero()}, FixedSize{1.0}));
  CHECK_THROWS_WITH_AS(md.restart({Vec3(3, 3, 1), Vec3(3, 5.1, 5)}, {Vec3::Zero(), Vec3::Zero()}, FixedSize{1.0}),
                       "particle 1 lies outside a wall of the container", std::invalid_argument);
  CHECK_THROWS_AS(Cylinder(box, {0.5}, 0.2, CylinderWall<2>(Vec3(3, 3, 0), 3.5, 10)), std::invalid_argument);
  CHECK_THROWS_AS(Cylinder(box, {0.5}, 0.2, CylinderWall<2>(Vec3(3, 3, 0), 2.5, 9)), std::invalid_argument);
  using Falling = EventDrivenMD<3, FixedSize, CalendarQueue, CylinderWall<2>, Gravity<3>>;
  CHECK_NOTHROW(Falling(box, {0.5}, 0.2, cylinder, Gravity<3>{Vec3(0, 0, -1)}));
  CHECK_THROWS_AS(Falling(box, {0.5}, 0.2, cylinder, Gravity<3>{Vec3(0.1, 0, -1)}), std::invalid_argument);
  using InSphere = EventDrivenMD<3, FixedSize, CalendarQueue, SphereWall<3>, Gravity<3>>;
  CHECK_THROWS_AS(InSphere(box, {0.5}, 0.2, SphereWall<3>(Vec3(3, 3, 5), 2.5), Gravity<3>{Vec3(0, 0, -1)}), std::invalid_argument);
  using Box = EventDrivenMD<3, FixedSize, CalendarQueue, PlanarWalls<3, 4u>>;
  CHECK_THROWS_AS(Box(box, {0.5}, 0.2, PlanarWalls<3, 4u>(Vec3(6, 6, 11))), std::invalid_argument);
  Box walled(box, {0.5}, 0.2, PlanarWalls<3, 4u>(box));
  CHECK_THROWS_AS(walled.restart({Vec3(3, 3, 0.4)}, {Vec3::Zero()}, FixedSize{1.0}), std::invalid_argument);
  CHECK_NOTHROW(walled.restart({Vec3(-1, 7, 0.5)}, {Vec3::Zero()}, FixedSize{1.0}));  // x and y wrap: periodic
  CHECK_THROWS_AS(Restitution(0.0, 1e-3, 1), std::invalid_argument);
  CHECK_THROWS_AS(Restitution(1.01, 1e-3, 1), std::invalid_argument);
  CHECK_THROWS_AS(Restitution(0.5, -1, 1), std::invalid_argument);
}

}  // namespace
