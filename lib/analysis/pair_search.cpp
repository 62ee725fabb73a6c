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

// Size classes span reaches within a factor 2 each; reaches more than 2^60 below the largest share the
// last class (still correct: a class's cells are as wide as its largest reach).
constexpr int last_size_class = 60;

// What a search keeps: |s| < a, relative gap < g, or surface gap < a + g (r_i + r_j). A template
// parameter, so that the test inlines into the pair loops.
enum class RangeTest { distance, relative_gap, surface_gap };

template <int Dim, RangeTest Test>
class PairSearch {
 public:
  // For distance, absolute is the cutoff; for relative_gap, relative is the bound on the gap.
  PairSearch(const Packing& packing, double absolute, double relative, const PairVisitor& visit)
      : packing_(packing), absolute_(absolute), relative_(relative), visit_(visit) {
    for (int a = 0; a < Dim; ++a) box_[a] = packing.box[a];
    // A pair in range is closer than reach_absolute_ + reach_per_contact_ (r_i + r_j).
    reach_absolute_ = Test == RangeTest::relative_gap ? 0.0 : absolute;
    reach_per_contact_ = Test == RangeTest::distance ? 0.0 : 1 + std::max(relative, 0.0);
  }

  void run() {
    make_size_classes();
    for (std::size_t k = 0; k < classes_.size(); ++k) {
      if (classes_[k].has_grid()) {
        fill_grid(classes_[k]);
        search_within_cells(classes_[k]);
      } else {
        search_all_images(k);
      }
    }
    for (std::size_t k = 0; k < classes_.size(); ++k) {
      if (!classes_[k].has_grid()) continue;
      for (std::size_t finer = k + 1; finer < classes_.size(); ++finer)
        for (const std::uint32_t j : classes_[finer].members) search_coarser_cells(j, classes_[k]);
    }
  }

 private:
  // The particles of one size class and their grid.
  struct SizeClass {
    std::vector<std::uint32_t> members;  // increasing
    double longest_in_range = 0;         // no pair with its larger member here is longer in range
    std::array<bool, Dim> thin{};        // box length < 2 longest_in_range: one cell, every image
    int thin_axes = 0;
    bool has_grid() const { return thin_axes < Dim; }
    IntVec<Dim> cells;
    std::vector<int> first;              // members of cell c: by_cell[first[c] .. first[c + 1])
    std::vector<std::uint32_t> by_cell;
  };

  Vec<Dim> position(std::size_t i) const { return Eigen::Map<const Vec<Dim>>(packing_.position(i)); }

  // The largest separation at which i is in range of a particle no larger than itself.
  double own_reach(std::size_t i) const { return reach_absolute_ + reach_per_contact_ * 2 * packing_.radii[i]; }

  // The distance within which the pair i, j may be in range, with the margin.
  double reach(std::size_t i, std::size_t j) const {
    return (reach_absolute_ + reach_per_contact_ * (packing_.radii[i] + packing_.radii[j])) * (1 + reach_margin);
  }

  void consider(std::uint32_t i, std::uint32_t j, const Vec<Dim>& separation) const {
    bool in_range;
    if constexpr (Test == RangeTest::distance) {
      in_range = separation.squaredNorm() < absolute_ * absolute_;
    } else if constexpr (Test == RangeTest::relative_gap) {
      in_range = relative_gap(packing_, i, j, separation.data()) < relative_;
    } else {
      double length = 0;
      for (int a = 0; a < Dim; ++a) length += separation[a] * separation[a];
      const double contact = packing_.radii[i] + packing_.radii[j];
      in_range = std::sqrt(length) - contact < absolute_ + relative_ * contact;
    }
    if (in_range) visit_(i, j, separation.data());
  }

  // Classes by the binary exponent of the reach, coarsest first; empty classes are left out.
  void make_size_classes() {
    double largest = 0;
    for (std::size_t i = 0; i < packing_.size(); ++i) largest = std::max(largest, own_reach(i));
    const int top = std::ilogb(largest);
    std::array<std::vector<std::uint32_t>, last_size_class + 1> members;
    for (std::uint32_t i = 0; i < packing_.size(); ++i) {
      const double r = own_reach(i);
      const int k = r > 0 ? std::clamp(top - std::ilogb(r), 0, last_size_class) : last_size_class;
      members[k].push_back(i);
    }
    for (auto& list : members) {
      if (list.empty()) continue;
      SizeClass& size_class = classes_.emplace_back();
      size_class.members = std::move(list);
      // The finer particle's own reach is at most the coarser one's, which bounds the pair's reach.
      for (const std::uint32_t i : size_class.members)
        size_class.longest_in_range = std::max(size_class.longest_in_range, own_reach(i));
      for (int a = 0; a < Dim; ++a) {
        // A walled axis has no images: never thin.
        size_class.thin[a] = packing_.boundary.periodic[a] && 2 * size_class.longest_in_range > box_[a];
        size_class.thin_axes += size_class.thin[a];
      }
    }
  }

  // Cells at least as wide as the class's reach along its wide axes: a pair in range lies in the same
  // or adjacent cells (along a walled axis the first and last cells are adjacent too, which only
  // offers pairs that the exact test, on unfolded separations there, rejects). Along an axis with fewer than three cells every cell is adjacent to every
  // other, whatever its width: two cells there cost nothing and keep the particles of each cell pair
  // closer in memory than one. One cell along a thin axis. More cells than about 2 members only cost
  // memory: capped, larger cells stay correct.
  void fill_grid(SizeClass& size_class) const {
    const double width = size_class.longest_in_range * (1 + reach_margin);
    const double wide_axes = Dim - size_class.thin_axes;
    const int cap = std::max(2, static_cast<int>(std::ceil(std::pow(2.0 * size_class.members.size(), 1 / wide_axes))));
    for (int a = 0; a < Dim; ++a)
      size_class.cells[a] =
          size_class.thin[a] ? 1 : std::clamp(static_cast<int>(std::min(box_[a] / width, 1e9)), 2, cap);
    const int cell_count = size_class.cells.prod();
    std::vector<int> cell_of(size_class.members.size());
    size_class.first.assign(cell_count + 1, 0);
    for (std::size_t m = 0; m < size_class.members.size(); ++m) {
      cell_of[m] = linear_index(cell_containing(size_class.members[m], size_class.cells), size_class.cells);
      ++size_class.first[cell_of[m] + 1];
    }
    for (int c = 0; c < cell_count; ++c) size_class.first[c + 1] += size_class.first[c];
    size_class.by_cell.resize(size_class.members.size());
    std::vector<int> filled(size_class.first.begin(), size_class.first.end() - 1);
    for (std::size_t m = 0; m < size_class.members.size(); ++m)
      size_class.by_cell[filled[cell_of[m]]++] = size_class.members[m];
  }

  IntVec<Dim> cell_containing(std::uint32_t i, const IntVec<Dim>& cells) const {
    IntVec<Dim> cell;
    for (int a = 0; a < Dim; ++a) {
      const double coordinate = packing_.position(i)[a];
      const double x = packing_.boundary.periodic[a] ? wrap_into_box(coordinate, box_[a]) : std::clamp(coordinate, 0.0, box_[a]);
      cell[a] = std::min(cells[a] - 1, static_cast<int>(x / box_[a] * cells[a]));
    }
    return cell;
  }

  // The o-th of the distinct cells adjacent to `cell` (itself included), o < adjacent_count(cells).
  static IntVec<Dim> adjacent_cell(const IntVec<Dim>& cell, const IntVec<Dim>& cells, int o) {
    IntVec<Dim> neighbour;
    for (int a = 0, rest = o; a < Dim; ++a) {
      const int along = std::min(cells[a], 3);
      const int step = rest % along;
      rest /= along;
      neighbour[a] = cells[a] >= 3 ? (cell[a] + step - 1 + cells[a]) % cells[a] : step;
    }
    return neighbour;
  }

  static int adjacent_count(const IntVec<Dim>& cells) {
    int count = 1;
    for (int a = 0; a < Dim; ++a) count *= std::min(cells[a], 3);
    return count;
  }

  // The pair i < j whose larger member is in size_class: its minimum image, or with thin axes every
  // image within reach along them.
  void consider_pair(std::uint32_t i, std::uint32_t j, const SizeClass& size_class) const {
    if (size_class.thin_axes > 0) {
      consider_images(i, j, size_class.thin);
      return;
    }
    Vec<Dim> separation = position(j) - position(i);
    packing_.boundary.minimum_image(packing_.box, separation.data());
    consider(i, j, separation);
  }

  // Pairs within one class. Each unordered pair is met from both of its cells; i < j keeps one of the
  // two. A cell lists its members in increasing order, so within one cell the pairs with i < j
  // follow p. With thin axes a member may also reach its own images along them.
  void search_within_cells(const SizeClass& size_class) const {
    const int cell_count = size_class.cells.prod();
    for (int c = 0; c < cell_count; ++c) {
      const IntVec<Dim> cell = multi_index(c, size_class.cells);
      for (int o = 0; o < adjacent_count(size_class.cells); ++o) {
        const int n = linear_index(adjacent_cell(cell, size_class.cells, o), size_class.cells);
        for (int p = size_class.first[c]; p < size_class.first[c + 1]; ++p) {
          const std::uint32_t i = size_class.by_cell[p];
          for (int q = n == c ? p + 1 : size_class.first[n]; q < size_class.first[n + 1]; ++q) {
            const std::uint32_t j = size_class.by_cell[q];
            if (i >= j) continue;
            consider_pair(i, j, size_class);
          }
        }
      }
    }
    if (size_class.thin_axes > 0)
      for (const std::uint32_t i : size_class.members) consider_images(i, i, size_class.thin);
  }

  // Pairs of particle j with the members of a coarser class, each met once, from j.
  void search_coarser_cells(std::uint32_t j, const SizeClass& coarser) const {
    const IntVec<Dim> cell = cell_containing(j, coarser.cells);
    for (int o = 0; o < adjacent_count(coarser.cells); ++o) {
      const int n = linear_index(adjacent_cell(cell, coarser.cells, o), coarser.cells);
      for (int q = coarser.first[n]; q < coarser.first[n + 1]; ++q) {
        const std::uint32_t i = coarser.by_cell[q];
        consider_pair(std::min(i, j), std::max(i, j), coarser);
      }
    }
  }

  // (image shift, separation component) along one axis; three fit unless the box is narrower than
  // the reach.
  using AxisImages = boost::container::small_vector<std::pair<int, double>, 3>;

  // A class thin along every axis: each member with every particle of its own class (itself included)
  // and of every finer class, through every image within reach.
  void search_all_images(std::size_t k) const {
    const SizeClass& size_class = classes_[k];
    const std::vector<std::uint32_t>& members = size_class.members;
    for (std::size_t p = 0; p < members.size(); ++p) {
      for (std::size_t q = p; q < members.size(); ++q) consider_images(members[p], members[q], size_class.thin);
      for (std::size_t finer = k + 1; finer < classes_.size(); ++finer)
        for (const std::uint32_t j : classes_[finer].members)
          consider_images(std::min(members[p], j), std::max(members[p], j), size_class.thin);
    }
  }

  // The images of pair i <= j within reach: the minimum one along the axes that are not thin, every
  // one along the thin axes. Image shifts s and -s of a particle with itself are one image pair: keep
  // the shift whose first non-zero component is positive.
  void consider_images(std::uint32_t i, std::uint32_t j, const std::array<bool, Dim>& thin) const {
    std::array<AxisImages, Dim> candidates;
    const double pair_reach = reach(i, j);
    Vec<Dim> base = position(j) - position(i);
    packing_.boundary.minimum_image(packing_.box, base.data());
    for (int a = 0; a < Dim; ++a) {
      const double nearest = base[a];
      if (!thin[a]) {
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

  static int linear_index(const IntVec<Dim>& cell, const IntVec<Dim>& cells) {
    int index = 0;
    for (int a = Dim - 1; a >= 0; --a) index = index * cells[a] + cell[a];
    return index;
  }

  static IntVec<Dim> multi_index(int index, const IntVec<Dim>& cells) {
    IntVec<Dim> cell;
    for (int a = 0; a < Dim; ++a) {
      cell[a] = index % cells[a];
      index /= cells[a];
    }
    return cell;
  }

  const Packing& packing_;
  const double absolute_, relative_;
  const PairVisitor& visit_;
  Vec<Dim> box_;
  double reach_absolute_ = 0, reach_per_contact_ = 0;
  std::vector<SizeClass> classes_;  // coarsest first
};

template <RangeTest Test>
void search_pairs(const Packing& packing, double absolute, double relative, const PairVisitor& visit) {
  if (packing.size() == 0) return;
  if (packing.dimension == 2) {
    PairSearch<2, Test>(packing, absolute, relative, visit).run();
  } else {
    PairSearch<3, Test>(packing, absolute, relative, visit).run();
  }
}

}  // namespace

void check_periodic_packing(const Packing& packing, const char* caller) {
  check_packing_arrays(packing, caller);
  if (!packing.boundary.fully_periodic(packing.dimension))
    throw std::invalid_argument(std::string(caller) +
                                ": needs a periodic box; walls and containers are not yet supported here");
}

void check_packing_arrays(const Packing& packing, const char* caller) {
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
  check_packing_arrays(packing, "pair search");
  if (!(cutoff > 0) || !std::isfinite(cutoff))
    throw std::invalid_argument("pair search: cutoff must be positive and finite, got " + std::to_string(cutoff));
  search_pairs<RangeTest::distance>(packing, cutoff, 0, visit);
}

void for_each_pair_below_gap(const Packing& packing, double max_gap, const PairVisitor& visit) {
  check_packing_arrays(packing, "pair search");
  if (!(max_gap > -1) || !std::isfinite(max_gap))
    throw std::invalid_argument("pair search: max_gap must be finite and > -1, got " + std::to_string(max_gap));
  search_pairs<RangeTest::relative_gap>(packing, 0, max_gap, visit);
}

void for_each_pair_below_surface_gap(const Packing& packing, const SurfaceGapBound& bound, const PairVisitor& visit) {
  check_packing_arrays(packing, "pair search");
  if (!(bound.absolute >= 0) || !std::isfinite(bound.absolute) || !(bound.relative > -1) || !std::isfinite(bound.relative))
    throw std::invalid_argument("pair search: the surface-gap bound needs a finite absolute part >= 0 and a finite "
                                "relative part > -1, got " + std::to_string(bound.absolute) + " and " +
                                std::to_string(bound.relative));
  search_pairs<RangeTest::surface_gap>(packing, bound.absolute, bound.relative, visit);
}

}  // namespace hardpack
