#pragma once
// Set-ups and independent checks for the engine's effect tests (walls, gravity, restitution): random
// points inside a container grown to their radii by LS in the engine itself (a set-up, not a check),
// and an O(N^2) pair check and a wall check with their own arithmetic, periodic only along the axes
// the caller names.
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include <boost/random/mersenne_twister.hpp>
#include <boost/random/normal_distribution.hpp>
#include <boost/random/uniform_01.hpp>

#include "core/vector.hpp"
#include "edmd/calendar_queue.hpp"
#include "edmd/event_driven_md.hpp"

namespace hardpack::testing {

template <int Dim>
struct WalledFluid {
  Vec<Dim> box;
  std::vector<double> radii;
  std::vector<Vec<Dim>> x, v;
};

template <int Dim>
double kinetic_energy_of(const std::vector<Vec<Dim>>& v) {
  double sum = 0;
  for (const Vec<Dim>& u : v) sum += 0.5 * u.squaredNorm();
  return sum;
}

template <int Dim>
void rescale_to_temperature(std::vector<Vec<Dim>>& v, double kT) {
  const double factor = std::sqrt(0.5 * Dim * kT * static_cast<double>(v.size()) / kinetic_energy_of(v));
  for (Vec<Dim>& u : v) u *= factor;
}

// Points drawn uniformly in the box, kept when `inside` accepts them, Maxwell velocities at kT = 1,
// then grown from radius 0 at rate 0.5 (velocities rescaled to kT = 1 every collision per particle)
// until the radii reach `radii`, inside the walls `walls...`.
template <int Dim, class... Walls>
WalledFluid<Dim> grow_inside(const Vec<Dim>& box, const std::vector<double>& radii,
                             const std::function<bool(const Vec<Dim>&)>& inside, std::uint64_t seed,
                             const Walls&... walls) {
  WalledFluid<Dim> fluid{box, radii, {}, {}};
  boost::random::mt19937_64 rng(seed);
  boost::random::uniform_01<double> uniform;
  boost::random::normal_distribution<double> normal;
  for (std::size_t i = 0; i < radii.size(); ++i) {
    Vec<Dim> x;
    do {
      for (int k = 0; k < Dim; ++k) x[k] = uniform(rng) * box[k];
    } while (!inside(x));
    Vec<Dim> u;
    for (int k = 0; k < Dim; ++k) u[k] = normal(rng);
    fluid.x.push_back(x);
    fluid.v.push_back(u);
  }
  rescale_to_temperature(fluid.v, 1.0);
  constexpr double rate = 0.5;
  EventDrivenMD<Dim, LinearGrowth, CalendarQueue, Walls...> md(box, radii, 0.15, walls...);
  for (double scale = 0; scale < 1;) {
    md.restart(fluid.x, fluid.v, LinearGrowth{scale, rate});
    md.run(radii.size(), (1 - scale) / rate);
    md.synchronise_all();
    fluid.x = md.positions();
    fluid.v = md.velocities();
    scale = md.scale();
    if (scale >= 1 - 1e-12) scale = 1;
    rescale_to_temperature(fluid.v, 1.0);
  }
  return fluid;
}

// min over pairs of |x_i - x_j| / (r_i + r_j) - 1, nearest images along the axes in periodic_axes only.
template <int Dim>
double smallest_pair_gap(const std::vector<Vec<Dim>>& x, const std::vector<double>& r, const Vec<Dim>& box,
                         unsigned periodic_axes) {
  double smallest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      double squared = 0;
      for (int k = 0; k < Dim; ++k) {
        double d = x[j][k] - x[i][k];
        if ((periodic_axes >> k) & 1u) d -= box[k] * std::round(d / box[k]);
        squared += d * d;
      }
      smallest = std::min(smallest, std::sqrt(squared) / (r[i] + r[j]) - 1);
    }
  return smallest;
}

}  // namespace hardpack::testing
