#include "analysis/pair_search.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <boost/container/small_vector.hpp>

#include "core/geometry.hpp"
#include "core/vector.hpp"

namespace hardpack {
namespace {

// Widens every reach a little, so that rounding in the cell assignment or the per-axis pruning never
// drops a pair that the exact test would keep. The exact test alone decides.
constexpr double reach_margin = 1e-9;

// Keeps the pair images with |s| < range, or with relative gap < range when RelativeGap. The choice
// is a template parameter so that the test inlines into the pair loops.
template <int Dim, bool RelativeGap>
class PairSearch {
 public:
  PairSearch(const Packing& packing, double range, const PairVisitor& visit)
      : packing_(packing), range_(range), visit_(visit) {
    for (int a = 0; a < Dim; ++a) box_[a] = packing.box[a];
    const double r_max = *std::max_element(packing.radii.begin(), packing.radii.end());
    if constexpr (RelativeGap) {
      reach_per_contact_distance_ = (1 + std::max(range, 0.0)) * (1 + reach_margin);
      search_radius_ = 2 * r_max * reach_per_contact_distance_;
      longest_in_range_ = 2 * r_max * (1 + range);
    } else {
      search_radius_ = range * (1 + reach_margin);
      longest_in_range_ = range;
    }
  }

  void run() {
    // Along an axis at least twice as long as any pair in range, a pair has a single image in range,
    // the minimum one. Along a thinner axis it may have several: cells along the long axes, every
    // image along the thin ones (a slab, a tube), all images of all pairs when every axis is thin.
    for (int a = 0; a < Dim; ++a) {
      thin_[a] = 2 * longest_in_range_ > box_[a];
      thin_axes_ += thin_[a];
    }
    if (thin_axes_ < Dim) {
      search_cells();
    } else {
      search_all_images();
    }
  }

 private:
  Vec<Dim> position(std::size_t i) const { return Eigen::Map<const Vec<Dim>>(packing_.position(i)); }

  // The distance within which the pair i, j may be in range, with the margin.
  double reach(std::size_t i, std::size_t j) const {
    if constexpr (RelativeGap) return (packing_.radii[i] + packing_.radii[j]) * reach_per_contact_distance_;
    return search_radius_;
  }

  void consider(std::uint32_t i, std::uint32_t j, const Vec<Dim>& separation) const {
    bool in_range;
    if constexpr (RelativeGap) {
      in_range = relative_gap(packing_, i, j, separation.data()) < range_;
    } else {
      in_range = separation.squaredNorm() < range_ * range_;
    }
    if (in_range) visit_(i, j, separation.data());
  }

  // Cells at least search_radius_ wide: a pair in range lies in the same or adjacent cells. Along an
  // axis with fewer than three cells every cell is adjacent to every other, whatever its width: two
  // cells there cost nothing and keep the particles of each cell pair closer in memory than one.
  void search_cells() {
    // More cells than about 2 N only costs memory: cap them, larger cells stay correct.
    const int cap = std::max(2, static_cast<int>(std::ceil(std::pow(2.0 * packing_.size(), 1.0 / Dim))));
    for (int a = 0; a < Dim; ++a)
      cells_[a] = thin_[a] ? 1 : std::clamp(static_cast<int>(std::min(box_[a] / search_radius_, 1e9)), 2, cap);
    const int cell_count = cells_.prod();
    std::vector<int> cell_of(packing_.size());
    std::vector<int> first(cell_count + 1, 0);
    for (std::size_t i = 0; i < packing_.size(); ++i) {
      IntVec<Dim> cell;
      for (int a = 0; a < Dim; ++a) {
        const double x = wrap_into_box(packing_.position(i)[a], box_[a]);
        cell[a] = std::min(cells_[a] - 1, static_cast<int>(x / box_[a] * cells_[a]));
      }
      cell_of[i] = linear_index(cell);
      ++first[cell_of[i] + 1];
    }
    for (int c = 0; c < cell_count; ++c) first[c + 1] += first[c];
    std::vector<std::uint32_t> members(packing_.size());
    std::vector<int> filled(first.begin(), first.end() - 1);
    for (std::size_t i = 0; i < packing_.size(); ++i) members[filled[cell_of[i]]++] = static_cast<std::uint32_t>(i);

    IntVec<Dim> adjacent_count;  // distinct adjacent cells per axis, the cell itself included
    for (int a = 0; a < Dim; ++a) adjacent_count[a] = std::min(cells_[a], 3);
    for (int c = 0; c < cell_count; ++c) {
      const IntVec<Dim> cell = multi_index(c);
      for (int o = 0; o < adjacent_count.prod(); ++o) {
        IntVec<Dim> neighbour;
        for (int a = 0, rest = o; a < Dim; ++a) {
          const int step = rest % adjacent_count[a];
          rest /= adjacent_count[a];
          neighbour[a] = cells_[a] >= 3 ? (cell[a] + step - 1 + cells_[a]) % cells_[a] : step;
        }
        const int n = linear_index(neighbour);
        // Each unordered pair is met from both of its cells; i < j keeps one of the two. A cell lists
        // its members in increasing order, so within one cell the pairs with i < j follow p.
        for (int p = first[c]; p < first[c + 1]; ++p) {
          const std::uint32_t i = members[p];
          const Vec<Dim> x_i = position(i);
          for (int q = n == c ? p + 1 : first[n]; q < first[n + 1]; ++q) {
            const std::uint32_t j = members[q];
            if (i >= j) continue;
            Vec<Dim> separation = position(j) - x_i;
            if (thin_axes_ > 0) {
              consider_images(i, j, separation);
              continue;
            }
            for (int a = 0; a < Dim; ++a) separation[a] = minimum_image(separation[a], box_[a]);
            consider(i, j, separation);
          }
        }
      }
    }
    // A particle may reach its own images along the thin axes.
    if (thin_axes_ > 0)
      for (std::uint32_t i = 0; i < packing_.size(); ++i) consider_images(i, i, Vec<Dim>::Zero());
  }

  // (image shift, separation component) along one axis; three fit unless the box is narrower than
  // the reach.
  using AxisImages = boost::container::small_vector<std::pair<int, double>, 3>;

  // Boxes narrower than twice the range along every axis: every pair, through every image within
  // reach, including a particle's own images.
  void search_all_images() const {
    for (std::uint32_t i = 0; i < packing_.size(); ++i)
      for (std::uint32_t j = i; j < packing_.size(); ++j) consider_images(i, j, position(j) - position(i));
  }

  // The images of pair i <= j at separation base (x_j - x_i, unwrapped) within reach: the minimum
  // one along the long axes, every one along the thin axes. Image shifts s and -s of a particle with
  // itself are one image pair: keep the shift whose first non-zero component is positive.
  void consider_images(std::uint32_t i, std::uint32_t j, const Vec<Dim>& base) const {
    std::array<AxisImages, Dim> candidates;
    const double pair_reach = reach(i, j);
    for (int a = 0; a < Dim; ++a) {
      const double nearest = minimum_image(base[a], box_[a]);
      if (!thin_[a]) {
        candidates[a].emplace_back(0, nearest);
        continue;
      }
      const int shifts = static_cast<int>(std::ceil(pair_reach / box_[a]));
      for (int k = -shifts; k <= shifts; ++k) {
        const double component = nearest + k * box_[a];
        if (std::abs(component) < pair_reach) candidates[a].emplace_back(k, component);
      }
    }
    visit_images(i, j, candidates, 0, Vec<Dim>::Zero(), 0);
  }

  // Walks the product of the per-axis candidates; sign is the sign of the first non-zero shift so far.
  void visit_images(std::uint32_t i, std::uint32_t j, const std::array<AxisImages, Dim>& candidates, int axis,
                    Vec<Dim> separation, int sign) const {
    if (axis == Dim) {
      if (i != j || sign > 0) consider(i, j, separation);
      return;
    }
    for (const auto& [shift, component] : candidates[axis]) {
      separation[axis] = component;
      visit_images(i, j, candidates, axis + 1, separation, sign != 0 ? sign : (shift > 0) - (shift < 0));
    }
  }

  int linear_index(const IntVec<Dim>& cell) const {
    int index = 0;
    for (int a = Dim - 1; a >= 0; --a) index = index * cells_[a] + cell[a];
    return index;
  }

  IntVec<Dim> multi_index(int index) const {
    IntVec<Dim> cell;
    for (int a = 0; a < Dim; ++a) {
      cell[a] = index % cells_[a];
      index /= cells_[a];
    }
    return cell;
  }

  const Packing& packing_;
  const double range_;
  const PairVisitor& visit_;
  Vec<Dim> box_;
  double longest_in_range_ = 0;            // no pair in range is longer (up to rounding)
  double search_radius_ = 0;               // at least every pair's reach
  double reach_per_contact_distance_ = 0;  // reach / (r_i + r_j), for RelativeGap
  IntVec<Dim> cells_;
  std::array<bool, Dim> thin_{};  // shorter than twice the longest pair in range
  int thin_axes_ = 0;
};

template <bool RelativeGap>
void search_pairs(const Packing& packing, double range, const PairVisitor& visit) {
  if (packing.size() == 0) return;
  if (packing.dimension == 2) {
    PairSearch<2, RelativeGap>(packing, range, visit).run();
  } else {
    PairSearch<3, RelativeGap>(packing, range, visit).run();
  }
}

}  // namespace

void check_periodic_packing(const Packing& packing, const char* caller) {
  const int d = packing.dimension;
  const std::string what(caller);
  if (d != 2 && d != 3) throw std::invalid_argument(what + ": dimension must be 2 or 3");
  if (packing.box.size() != static_cast<std::size_t>(d))
    throw std::invalid_argument(what + ": box must have one length per dimension");
  if (packing.positions.size() != packing.size() * d)
    throw std::invalid_argument(what + ": positions must hold dimension values per particle");
  if (packing.size() > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument(what + ": too many particles for 32-bit indices");
}

double relative_gap(const Packing& packing, std::uint32_t i, std::uint32_t j, const double* separation) {
  double squared = 0;
  for (int a = 0; a < packing.dimension; ++a) squared += separation[a] * separation[a];
  return std::sqrt(squared) / (packing.radii[i] + packing.radii[j]) - 1;
}

void for_each_pair_within(const Packing& packing, double cutoff, const PairVisitor& visit) {
  check_periodic_packing(packing, "pair search");
  if (!(cutoff > 0) || !std::isfinite(cutoff))
    throw std::invalid_argument("pair search: cutoff must be positive and finite, got " + std::to_string(cutoff));
  search_pairs<false>(packing, cutoff, visit);
}

void for_each_pair_below_gap(const Packing& packing, double max_gap, const PairVisitor& visit) {
  check_periodic_packing(packing, "pair search");
  if (!(max_gap > -1) || !std::isfinite(max_gap))
    throw std::invalid_argument("pair search: max_gap must be finite and > -1, got " + std::to_string(max_gap));
  search_pairs<true>(packing, max_gap, visit);
}

}  // namespace hardpack
