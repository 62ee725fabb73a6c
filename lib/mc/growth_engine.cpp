#include "mc/growth_engine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "core/geometry.hpp"

namespace hardpack::mc {

namespace {

// The cell side exceeds the largest contact distance by this much, so that the grid is rebuilt
// only after the radii have grown by as much.
constexpr double kCellMargin = 0.1;

// d^2 >= (q kRoundOffMargin) w^2 implies d^2 / w^2 >= q in floating point: the factor exceeds the
// round-off of both sides (two products against one quotient).
constexpr double kRoundOffMargin = 1 + 4 * std::numeric_limits<double>::epsilon();

// A moved coordinate back into [0, L). A step is at most one box length (2 r_i <= L), so one fold
// suffices (fmod is slow) unless x + L rounds to L itself for a tiny negative x.
double fold_into_box(double x, double length) {
  if (x < 0)
    x += length;
  else if (x >= length)
    x -= length;
  return x >= 0 && x < length ? x : wrap_into_box(x, length);
}

}  // namespace

template <int Dim>
GrowthEngine<Dim>::GrowthEngine(const Vec<Dim>& box, std::vector<double> relative_radii,
                                std::vector<Vec<Dim>> positions, double displacement)
    : box_(box),
      relative_radii_(std::move(relative_radii)),
      positions_(std::move(positions)),
      displacement_(displacement) {
  if (relative_radii_.empty() || relative_radii_.size() != positions_.size())
    throw std::invalid_argument("MC growth: need one position per radius and at least one particle");
  max_relative_radius_ = *std::max_element(relative_radii_.begin(), relative_radii_.end());
  for (double rho : relative_radii_) relative_volume_ += ball_volume(Dim, rho);
  const double self = box_.minCoeff() / (2 * max_relative_radius_);
  self_image_bound_ = self * self;
  density_cell_side_ = std::pow(box_.prod() / positions_.size(), 1.0 / Dim);
  grid_ = PeriodicCellGrid<Dim>(box_, density_cell_side_, positions_);
  moved_.assign(positions_.size(), 1);
  grow();
  if (!(scale_ > 0)) throw std::invalid_argument("MC growth: two initial positions coincide");
}

template <int Dim>
double GrowthEngine<Dim>::packing_fraction() const {
  return relative_volume_ * std::pow(scale_, Dim) / box_.prod();
}

template <int Dim>
void GrowthEngine<Dim>::cover(double radius) {
  if (grid_.coverage() >= radius) return;
  const double side = std::max(density_cell_side_, radius * (1 + kCellMargin));
  // Once the box is down to one cell along the short axes, a new grid would be the same grid.
  if (PeriodicCellGrid<Dim>::counts_for(box_, side) != grid_.counts())
    grid_ = PeriodicCellGrid<Dim>(box_, side, positions_);
}

template <int Dim>
double GrowthEngine<Dim>::grow() {
  // A pair that touched at the last growth and has not moved since still has q = s^2, the smallest
  // possible: the growth is exactly zero (most iterations of a small jammed system). Pairs that
  // moved may no longer touch and are forgotten.
  std::erase_if(touching_, [&](const auto& pair) {
    return pair.first != pair.second && (moved_[pair.first] || moved_[pair.second]);
  });
  if (!touching_.empty()) return 0.0;
  const double old_scale = scale_;
  const double contact_per_scale = 2 * max_relative_radius_;  // largest contact distance at s = 1
  // Search first as far as a growth by the cell margin needs (everything the grid covers, at the
  // start); search further only if the minimum found is not proven.
  double reach = old_scale > 0 ? old_scale * (1 + kCellMargin) : grid_.coverage() / contact_per_scale;
  for (;;) {
    if (reach * contact_per_scale > grid_.coverage()) cover(reach * contact_per_scale);
    const double radius = std::min(reach * contact_per_scale, grid_.coverage());
    // Self images bound s as well (the box can be smaller than two diameters). A pair whose d^2
    // exceeds the smallest q so far times w^2 (with the round-off margin) cannot lower it: that
    // saves most divisions.
    double smallest = self_image_bound_;
    touching_.assign(1, {0, 0});  // i == j: a particle touching its own image
    grid_.for_each_pair(positions_, radius,
                        [&](std::uint32_t i, std::uint32_t j, const Vec<Dim>& separation) {
                          if (separation.squaredNorm() >= smallest * kRoundOffMargin * contact_squared(i, j))
                            return;
                          const double q = pair_ratio_squared(i, j, separation);
                          if (q < smallest) touching_.clear();
                          if (q <= smallest) touching_.push_back({i, j});
                          smallest = std::min(smallest, q);
                        });
    // An image not visited is at least radius away, so its ratio is at least radius / (2 rho_max):
    // a minimum found below that is the minimum. (When the radius is the whole box this bound is the
    // self-image bound, computed alike, so the test then passes.)
    const double proven = radius / contact_per_scale;
    if (smallest <= proven * proven) {
      scale_squared_ = smallest;
      break;
    }
    // The margin keeps round-off in reach * contact / contact from failing the test again.
    reach = std::sqrt(smallest) * (1 + 1e-9);
  }
  scale_ = std::sqrt(scale_squared_);
  cover(scale_ * contact_per_scale);
  return scale_ / old_scale - 1;
}

template <int Dim>
Vec<Dim> GrowthEngine<Dim>::random_displacement(RandomEngine& engine, double half_side) const {
  // One 64-bit draw per axis, its top 53 bits k mapped to the odd multiples (2k + 1 - 2^53) 2^-53 of
  // 2^-53 in (-1, 1): formed as an integer below 2^53 in magnitude, so exact, and exactly symmetric
  // about 0; the same numbers on every platform, and cheaper than uniform_real_distribution (whose
  // unsigned conversion and division showed in a small-N sweep's profile).
  static_assert(RandomEngine::word_size == 64);  // draws uniform over all 64 bits
  constexpr std::int64_t half_range = std::int64_t{1} << 53;
  Vec<Dim> step;
  for (int a = 0; a < Dim; ++a) {
    const auto k = static_cast<std::int64_t>(engine() >> 11);
    step[a] = half_side * (static_cast<double>(2 * k + 1 - half_range) * 0x1p-53);
  }
  return step;
}

template <int Dim>
std::size_t GrowthEngine<Dim>::sweep(RandomEngine& engine) {
  // A move keeps pair (i, j) apart iff d^2 / w^2 >= s^2 (w = rho_i + rho_j). The test is made
  // without a division, with the round-off margin: every accepted move has q >= s^2 exactly as
  // grow() computes q, and only moves that would leave a relative gap below 1e-15 are lost.
  const double threshold = scale_squared_ * kRoundOffMargin;
  const double reach = 2 * scale_ * max_relative_radius_;
  std::size_t accepted = 0;
  std::fill(moved_.begin(), moved_.end(), 0);
  for (std::uint32_t i = 0; i < positions_.size(); ++i) {
    const Vec<Dim> step = random_displacement(engine, displacement_ * scale_ * relative_radii_[i]);
    Vec<Dim> trial;
    for (int a = 0; a < Dim; ++a) trial[a] = fold_into_box(positions_[i][a] + step[a], box_[a]);
    // Skipping i itself skips both its old position and its own images, which no move changes.
    const bool overlaps =
        grid_.any_neighbour(positions_, trial, i, reach, [&](std::uint32_t j, const Vec<Dim>& separation) {
          return separation.squaredNorm() < threshold * contact_squared(i, j);
        });
    if (overlaps) continue;
    positions_[i] = trial;
    grid_.move(i, trial);
    moved_[i] = 1;
    ++accepted;
  }
  return accepted;
}

template <int Dim>
void GrowthEngine<Dim>::adapt_displacement(double acceptance, double target) {
  displacement_ = std::clamp(displacement_ * (acceptance > target ? 1.1 : 0.9), 1e-14, 2.0);
}

template class GrowthEngine<2>;
template class GrowthEngine<3>;

}  // namespace hardpack::mc
