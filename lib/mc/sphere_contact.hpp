#pragma once
// The MC growth engine's pair rule for spheres and disks (mc/growth_engine.hpp's Contact): the level
// of a pair is q = |r|^2 / (rho_i + rho_j)^2, the square of its contact scale, so that growth and
// moves need no square root and a move test no division. The engine's sphere results of before
// shapes come from this rule unchanged, bit for bit.
#include <cmath>

#include "core/geometry.hpp"
#include "core/vector.hpp"
#include "mc/growth_margins.hpp"

namespace hardpack::mc {

template <int Dim>
struct SphereContact {
  struct Orientation {};  // spheres have none
  static constexpr bool oriented = false;

  double bounding_radius(double rho) const { return rho; }
  double volume(double rho) const { return ball_volume(Dim, rho); }
  double scale_of_level(double level) const { return std::sqrt(level); }
  double level_of_scale(double scale) const { return scale * scale; }

  // Whether the pair's level is certainly at least `level`: d^2 >= (level kRoundOffMargin) w^2
  // implies d^2 / w^2 >= level in floating point. A move is refused unless this holds for level s^2
  // (GrowthEngine::blocked), so every accepted move has q >= s^2 exactly as level() computes it.
  bool at_least(const Vec<Dim>& separation, double rho_i, double rho_j, double level) const {
    return separation.squaredNorm() >= level * kRoundOffMargin * contact_squared(rho_i, rho_j);
  }
  // The current scale does not enter (spheres touch at one scale only).
  double level(const Vec<Dim>& separation, double rho_i, Orientation, double rho_j, Orientation, double) const {
    return separation.squaredNorm() / contact_squared(rho_i, rho_j);
  }

 private:
  static double contact_squared(double rho_i, double rho_j) {
    const double contact = rho_i + rho_j;
    return contact * contact;
  }
};

}  // namespace hardpack::mc
