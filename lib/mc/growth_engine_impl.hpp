#pragma once
// GrowthEngine's definitions, included only by the source files that instantiate it per shape.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include <Eigen/Geometry>

#include "core/geometry.hpp"
#include "mc/growth_engine.hpp"
#include "mc/growth_margins.hpp"

namespace hardpack::mc {

namespace growth_detail {

// A moved coordinate back into [0, L). A step is at most one box length (2 r_i <= L), so one fold
// suffices (fmod is slow) unless x + L rounds to L itself for a tiny negative x.
inline double fold_into_box(double x, double length) {
  if (x < 0)
    x += length;
  else if (x >= length)
    x -= length;
  return x >= 0 && x < length ? x : wrap_into_box(x, length);
}

// One 64-bit draw, its top 53 bits k mapped to the odd multiples (2k + 1 - 2^53) 2^-53 of 2^-53 in
// (-1, 1): formed as an integer below 2^53 in magnitude, so exact, and exactly symmetric about 0;
// the same numbers on every platform, and cheaper than uniform_real_distribution (whose unsigned
// conversion and division showed in a small-N sweep's profile).
inline double symmetric_unit(RandomEngine& engine) {
  static_assert(RandomEngine::word_size == 64);  // draws uniform over all 64 bits
  constexpr std::int64_t half_range = std::int64_t{1} << 53;
  const auto k = static_cast<std::int64_t>(engine() >> 11);
  return static_cast<double>(2 * k + 1 - half_range) * 0x1p-53;
}

}  // namespace growth_detail

template <int Dim, class Contact>
GrowthEngine<Dim, Contact>::GrowthEngine(const Vec<Dim>& box, std::vector<double> relative_radii,
                                         std::vector<Vec<Dim>> positions, std::vector<Orientation> orientations,
                                         double displacement, double rotation_step, Contact contact)
    : contact_(std::move(contact)),
      box_(box),
      relative_radii_(std::move(relative_radii)),
      positions_(std::move(positions)),
      orientations_(std::move(orientations)),
      displacement_(displacement),
      rotation_step_(rotation_step) {
  if (relative_radii_.empty() || relative_radii_.size() != positions_.size())
    throw std::invalid_argument("MC growth: need one position per radius and at least one particle");
  if (!oriented) orientations_.assign(positions_.size(), Orientation{});
  if (orientations_.size() != positions_.size())
    throw std::invalid_argument("MC growth: need one orientation per particle");
  for (double rho : relative_radii_) {
    max_bounding_radius_ = std::max(max_bounding_radius_, contact_.bounding_radius(rho));
    relative_volume_ += contact_.volume(rho);
  }
  const double self_image_scale = box_.minCoeff() / (2 * max_bounding_radius_);
  self_image_level_ = contact_.level_of_scale(self_image_scale);
  first_growth_scale_ = kFirstGrowthFraction * self_image_scale;
  density_cell_side_ = std::pow(box_.prod() / positions_.size(), 1.0 / Dim);
  grid_ = PeriodicCellGrid<Dim>(box_, density_cell_side_, positions_);
  moved_.assign(positions_.size(), 1);
  grow();
  if (!(scale_ > 0)) throw std::invalid_argument("MC growth: two initial positions coincide");
}

template <int Dim, class Contact>
double GrowthEngine<Dim, Contact>::packing_fraction() const {
  return relative_volume_ * std::pow(scale_, Dim) / box_.prod();
}

template <int Dim, class Contact>
void GrowthEngine<Dim, Contact>::cover(double radius) {
  if (grid_.coverage() >= radius) return;
  const double side = std::max(density_cell_side_, radius * (1 + kCellMargin));
  // Once the box is down to one cell along the short axes, a new grid would be the same grid.
  if (PeriodicCellGrid<Dim>::counts_for(box_, side) != grid_.counts())
    grid_ = PeriodicCellGrid<Dim>(box_, side, positions_);
}

template <int Dim, class Contact>
double GrowthEngine<Dim, Contact>::pair_level(std::uint32_t i, const Orientation& o_i, std::uint32_t j,
                                              const Orientation& o_j, const Vec<Dim>& separation) const {
  const double scale = scale_ > 0 ? scale_ : first_growth_scale_;
  if (i < j) return contact_.level(separation, relative_radii_[i], o_i, relative_radii_[j], o_j, scale);
  return contact_.level(Vec<Dim>(-separation), relative_radii_[j], o_j, relative_radii_[i], o_i, scale);
}

template <int Dim, class Contact>
double GrowthEngine<Dim, Contact>::grow() {
  // A pair that touched at the last growth and has not moved since is still at the level of s, the
  // smallest possible: the growth is exactly zero (most iterations of a small jammed system). Pairs
  // that moved may no longer touch and are forgotten.
  std::erase_if(touching_, [&](const auto& pair) {
    return pair.first != pair.second && (moved_[pair.first] || moved_[pair.second]);
  });
  if (!touching_.empty()) return 0.0;
  const double old_scale = scale_;
  const double contact_per_scale = 2 * max_bounding_radius_;  // largest bounding contact distance at s = 1
  // Search first as far as a growth by the cell margin needs (everything the grid covers, at the
  // start); search further only if the minimum found is not proven.
  double reach = old_scale > 0 ? old_scale * (1 + kCellMargin) : grid_.coverage() / contact_per_scale;
  for (;;) {
    if (reach * contact_per_scale > grid_.coverage()) cover(reach * contact_per_scale);
    const double radius = std::min(reach * contact_per_scale, grid_.coverage());
    // Self images bound s as well (the box can be smaller than two diameters). A pair certainly at
    // or above the smallest level so far (with the round-off margin) cannot lower it: that saves
    // most divisions, and for shapes most contact tests.
    double smallest = self_image_level_;
    touching_.assign(1, {0, 0});  // i == j: a particle touching its own image
    grid_.for_each_pair(positions_, radius, [&](std::uint32_t i, std::uint32_t j, const Vec<Dim>& separation) {
      if (contact_.at_least(separation, relative_radii_[i], relative_radii_[j], smallest)) return;
      const double level = pair_level(i, orientations_[i], j, orientations_[j], separation);
      if (level < smallest) touching_.clear();
      if (level <= smallest) touching_.push_back({i, j});
      smallest = std::min(smallest, level);
    });
    // An image not visited is at least radius away, so its contact scale is at least radius / (2
    // b_max): a minimum found below that is the minimum. (When the radius is the whole box this
    // bound is the self-image bound, computed alike, so the test then passes.)
    const double proven = radius / contact_per_scale;
    if (smallest <= contact_.level_of_scale(proven)) {
      level_ = smallest;
      break;
    }
    // The margin keeps round-off in reach * contact / contact from failing the test again.
    reach = contact_.scale_of_level(smallest) * (1 + 1e-9);
  }
  scale_ = contact_.scale_of_level(level_);
  cover(scale_ * contact_per_scale);
  return scale_ / old_scale - 1;
}

template <int Dim, class Contact>
Vec<Dim> GrowthEngine<Dim, Contact>::random_displacement(RandomEngine& engine, double half_side) const {
  Vec<Dim> step;
  for (int a = 0; a < Dim; ++a) step[a] = half_side * growth_detail::symmetric_unit(engine);
  return step;
}

template <int Dim, class Contact>
typename GrowthEngine<Dim, Contact>::Orientation GrowthEngine<Dim, Contact>::rotated(const Orientation& orientation,
                                                                                    RandomEngine& engine) const {
  if constexpr (!oriented) {
    return orientation;
  } else if constexpr (Dim == 2) {
    // The angle kept in [0, 2 pi): the increment is at most pi, so one fold.
    constexpr double turn = 2 * std::numbers::pi;
    double angle = orientation + rotation_step_ * growth_detail::symmetric_unit(engine);
    if (angle < 0) angle += turn;
    else if (angle >= turn) angle -= turn;
    return angle;
  } else {
    // The rotation vector v uniform in a cube of half side rotation_step (symmetric: v and -v, a
    // move and its reverse, are equally likely), as the quaternion (1, v / 2) normalised, composed on
    // the lab side.
    const Vec<3> v = random_displacement(engine, rotation_step_) / 2;
    return (Eigen::Quaterniond(1, v[0], v[1], v[2]).normalized() * orientation).normalized();
  }
}

template <int Dim, class Contact>
bool GrowthEngine<Dim, Contact>::blocked(std::uint32_t i, const Vec<Dim>& x, const Orientation& o) const {
  // Skipping i itself skips both its old position and its own images (bounded by the self-image
  // level for every orientation).
  const double reach = 2 * scale_ * max_bounding_radius_;
  return grid_.any_neighbour(positions_, x, i, reach, [&](std::uint32_t j, const Vec<Dim>& separation) {
    // Spheres: refused unless certainly at or above the level (their exact rule); shapes: refused
    // when the pair's level, as grow() computes it, is below s.
    if (contact_.at_least(separation, relative_radii_[i], relative_radii_[j], level_)) return false;
    return !oriented || pair_level(i, o, j, orientations_[j], separation) < level_;
  });
}

template <int Dim, class Contact>
SweepCounts GrowthEngine<Dim, Contact>::sweep(RandomEngine& engine) {
  SweepCounts accepted;
  std::fill(moved_.begin(), moved_.end(), 0);
  for (std::uint32_t i = 0; i < positions_.size(); ++i) {
    const Vec<Dim> step = random_displacement(engine, displacement_ * scale_ * relative_radii_[i]);
    Vec<Dim> trial;
    for (int a = 0; a < Dim; ++a) trial[a] = growth_detail::fold_into_box(positions_[i][a] + step[a], box_[a]);
    if (!blocked(i, trial, orientations_[i])) {
      positions_[i] = trial;
      grid_.move(i, trial);
      moved_[i] = 1;
      ++accepted.translations;
    }
    if constexpr (oriented) {
      const Orientation turned = rotated(orientations_[i], engine);
      if (!blocked(i, positions_[i], turned)) {
        orientations_[i] = turned;
        moved_[i] = 1;
        ++accepted.rotations;
      }
    }
  }
  return accepted;
}

template <int Dim, class Contact>
void GrowthEngine<Dim, Contact>::adapt_displacement(double acceptance, double target) {
  displacement_ = std::clamp(displacement_ * (acceptance > target ? 1.1 : 0.9), 1e-14, 2.0);
}

template <int Dim, class Contact>
void GrowthEngine<Dim, Contact>::adapt_rotation_step(double acceptance, double target) {
  rotation_step_ = std::clamp(rotation_step_ * (acceptance > target ? 1.1 : 0.9), 1e-14, std::numbers::pi);
}

}  // namespace hardpack::mc
