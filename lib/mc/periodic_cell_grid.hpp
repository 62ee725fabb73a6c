#pragma once
// Cell list of a periodic box for the MC growth engine. A query visits the 3^d cells around a point,
// each paired with the periodic image shift that brings it next to the point; with one or two cells
// along an axis the same cell comes back under different shifts, so every nearby image is visited
// once however small the box. A box of one cell (N = 3..16 in enumerations, side below two contact
// distances) is queried pair by pair instead: through the nearest image alone while the query radius
// is at most half the box (the hot path of small-N sweeps), else through at most two images per axis.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/vector.hpp"

namespace hardpack::mc {

template <int Dim>
class PeriodicCellGrid {
 public:
  PeriodicCellGrid() = default;

  // Cells of side at least min_side where the box allows it (one cell along an axis otherwise).
  PeriodicCellGrid(const Vec<Dim>& box, double min_side, const std::vector<Vec<Dim>>& positions);

  // Cells per axis for a given smallest side: as many as fit, or one where fewer than three fit.
  static IntVec<Dim> counts_for(const Vec<Dim>& box, double min_side);

  // Every image of every particle closer than this to a query point is visited.
  double coverage() const { return coverage_; }
  const IntVec<Dim>& counts() const { return counts_; }

  // Particle i is now at x.
  void move(std::uint32_t i, const Vec<Dim>& x);

  // Calls visit(j, separation) for images of the particles other than `self` near point x, with
  // separation = (x_j - x) + image shift, until visit returns true; returns whether it did. Every
  // image closer than radius (<= coverage()) is visited, and perhaps others. The separation of j seen
  // from i is exactly minus that of i seen from j, so a pair's distance is one number whoever asks.
  template <class Visitor>
  bool any_neighbour(const std::vector<Vec<Dim>>& positions, const Vec<Dim>& x, std::uint32_t self,
                     double radius, Visitor&& visit) const;

  // Calls visit(i, j, separation) with i != j for every pair image closer than radius (<= coverage())
  // and perhaps others, each once from one of its two ends: the half stencil.
  template <class Visitor>
  void for_each_pair(const std::vector<Vec<Dim>>& positions, double radius, Visitor&& visit) const;

 private:
  static constexpr int kStencil = Dim == 2 ? 9 : 27;
  static constexpr int kCentre = kStencil / 2;  // stencil entry s and kStencil - 1 - s are opposite

  bool single_cell() const { return members_.size() == 1; }
  int cell_of(const Vec<Dim>& x) const;

  // Per axis, the three cells around a cell (as strided offsets) and their image shifts.
  struct Stencil {
    std::array<std::array<int, 3>, Dim> offset;
    std::array<std::array<double, 3>, Dim> shift;
  };
  Stencil stencil_of(int cell) const;

  // Stencil entries [first, last) around x.
  template <class Visitor>
  bool any_in_stencil(const std::vector<Vec<Dim>>& positions, const Vec<Dim>& x, const Stencil& stencil,
                      int first, int last, Visitor&& visit) const;

  // The one-cell box: particles j in [first, last), through their nearest image only (radius at
  // most nearest_image_radius_: no other image can be within it).
  template <class Visitor>
  bool any_nearest_image(const std::vector<Vec<Dim>>& positions, const Vec<Dim>& x, std::uint32_t first,
                         std::uint32_t last, Visitor&& visit) const;

  // The one-cell box: particles j in [first, last), through each image within radius.
  template <class Visitor>
  bool any_image(const std::vector<Vec<Dim>>& positions, const Vec<Dim>& x, std::uint32_t first,
                 std::uint32_t last, double radius, Visitor&& visit) const;

  Vec<Dim> box_;
  Vec<Dim> half_box_;
  IntVec<Dim> counts_;
  IntVec<Dim> strides_;
  Vec<Dim> inverse_side_;
  double coverage_ = 0;
  double nearest_image_radius_ = 0;
  Vec<Dim> inverse_box_;
  std::vector<std::vector<std::uint32_t>> members_;
  std::vector<int> cell_of_particle_;
};

template <int Dim>
PeriodicCellGrid<Dim>::PeriodicCellGrid(const Vec<Dim>& box, double min_side,
                                        const std::vector<Vec<Dim>>& positions)
    : box_(box), half_box_(box / 2), counts_(counts_for(box, min_side)) {
  coverage_ = box.minCoeff();
  // Another image of j is at least L/2 away along some axis; the margin covers the round-off of
  // forming the nearest image.
  nearest_image_radius_ = half_box_.minCoeff() * (1 - 1e-12);
  inverse_box_ = box.cwiseInverse();
  int total = 1;
  for (int a = 0; a < Dim; ++a) {
    inverse_side_[a] = counts_[a] / box[a];
    strides_[a] = total;
    total *= counts_[a];
    // With one cell the next unvisited image is more than a box length away, exactly. Otherwise a
    // cell's edge can be off by round-off in the cell index: keep a relative margin far above it.
    if (counts_[a] > 1) coverage_ = std::min(coverage_, box[a] / counts_[a] * (1 - 1e-12));
  }
  members_.assign(total, {});
  cell_of_particle_.resize(positions.size());
  for (std::uint32_t i = 0; i < positions.size(); ++i) {
    cell_of_particle_[i] = cell_of(positions[i]);
    members_[cell_of_particle_[i]].push_back(i);
  }
}

template <int Dim>
IntVec<Dim> PeriodicCellGrid<Dim>::counts_for(const Vec<Dim>& box, double min_side) {
  IntVec<Dim> counts;
  // Two cells along an axis save nothing (the stencil's three visit both, one of them twice): one.
  for (int a = 0; a < Dim; ++a) {
    const int fit = static_cast<int>(std::floor(box[a] / min_side));
    counts[a] = fit < 3 ? 1 : fit;
  }
  return counts;
}

template <int Dim>
int PeriodicCellGrid<Dim>::cell_of(const Vec<Dim>& x) const {
  int cell = 0;
  for (int a = 0; a < Dim; ++a) {
    const int c = std::min(counts_[a] - 1, static_cast<int>(x[a] * inverse_side_[a]));
    cell += c * strides_[a];
  }
  return cell;
}

template <int Dim>
void PeriodicCellGrid<Dim>::move(std::uint32_t i, const Vec<Dim>& x) {
  if (single_cell()) return;
  const int cell = cell_of(x);
  const int old = cell_of_particle_[i];
  if (old == cell) return;
  auto& from = members_[old];
  for (auto& member : from) {
    if (member == i) {
      member = from.back();
      break;
    }
  }
  from.pop_back();
  members_[cell].push_back(i);
  cell_of_particle_[i] = cell;
}

template <int Dim>
typename PeriodicCellGrid<Dim>::Stencil PeriodicCellGrid<Dim>::stencil_of(int cell) const {
  Stencil stencil;
  for (int a = 0; a < Dim; ++a) {
    const int c = (cell / strides_[a]) % counts_[a];
    for (int k = 0; k < 3; ++k) {
      const int t = c + k - 1;
      const int wrapped = t < 0 ? t + counts_[a] : (t >= counts_[a] ? t - counts_[a] : t);
      stencil.offset[a][k] = wrapped * strides_[a];
      stencil.shift[a][k] = t < 0 ? -box_[a] : (t >= counts_[a] ? box_[a] : 0.0);
    }
  }
  return stencil;
}

template <int Dim>
template <class Visitor>
bool PeriodicCellGrid<Dim>::any_in_stencil(const std::vector<Vec<Dim>>& positions, const Vec<Dim>& x,
                                           const Stencil& stencil, int first, int last,
                                           Visitor&& visit) const {
  for (int s = first; s < last; ++s) {
    int target = 0;
    Vec<Dim> image;
    for (int a = 0, digits = s; a < Dim; ++a, digits /= 3) {
      target += stencil.offset[a][digits % 3];
      image[a] = stencil.shift[a][digits % 3];
    }
    for (const std::uint32_t j : members_[target]) {
      const Vec<Dim> separation = (positions[j] - x) + image;
      if (visit(j, separation)) return true;
    }
  }
  return false;
}

template <int Dim>
template <class Visitor>
bool PeriodicCellGrid<Dim>::any_neighbour(const std::vector<Vec<Dim>>& positions, const Vec<Dim>& x,
                                          std::uint32_t self, double radius, Visitor&& visit) const {
  if (single_cell() && radius <= nearest_image_radius_)
    return any_nearest_image(positions, x, 0, self, visit) ||
           any_nearest_image(positions, x, self + 1, positions.size(), visit);
  if (single_cell())
    return any_image(positions, x, 0, self, radius, visit) ||
           any_image(positions, x, self + 1, positions.size(), radius, visit);
  return any_in_stencil(
      positions, x, stencil_of(cell_of(x)), 0, kStencil,
      [&](std::uint32_t j, const Vec<Dim>& separation) { return j != self && visit(j, separation); });
}

template <int Dim>
template <class Visitor>
void PeriodicCellGrid<Dim>::for_each_pair(const std::vector<Vec<Dim>>& positions, double radius,
                                          Visitor&& visit) const {
  for (std::uint32_t i = 0; i < positions.size(); ++i) {
    const auto visit_from_i = [&](std::uint32_t j, const Vec<Dim>& separation) {
      if (j != i) visit(i, j, separation);
      return false;
    };
    if (single_cell()) {
      any_image(positions, positions[i], i + 1, positions.size(), radius, visit_from_i);
      continue;
    }
    // The own cell's other members once (from the lower index), then the half of the stencil whose
    // opposite the partner visits: every pair image comes up once. A cell met again under another
    // shift (one or two cells along an axis) is another image.
    const int cell = cell_of_particle_[i];
    for (const std::uint32_t j : members_[cell])
      if (j > i) visit(i, j, Vec<Dim>(positions[j] - positions[i]));
    any_in_stencil(positions, positions[i], stencil_of(cell), kCentre + 1, kStencil, visit_from_i);
  }
}

template <int Dim>
template <class Visitor>
bool PeriodicCellGrid<Dim>::any_nearest_image(const std::vector<Vec<Dim>>& positions, const Vec<Dim>& x,
                                              std::uint32_t first, std::uint32_t last, Visitor&& visit) const {
  // The number of box lengths to take off, round(d / L), by the add-and-subtract trick: whole vector
  // operations, no branch (the sign of each component is a coin toss) and no scalar round trip
  // through memory. Where it rounds otherwise than d > L/2 would (|d| within round-off of L/2), both
  // images are farther than nearest_image_radius_, so no overlap test changes.
  constexpr double kRounder = 0x1.8p52;  // 1.5 * 2^52: adding it rounds to an integer (round-to-nearest)
  for (std::uint32_t j = first; j < last; ++j) {
    const Vec<Dim> direct = positions[j] - x;
    const Vec<Dim> turns = ((direct.cwiseProduct(inverse_box_).array() + kRounder) - kRounder).matrix();
    if (visit(j, Vec<Dim>(direct - turns.cwiseProduct(box_)))) return true;
  }
  return false;
}

template <int Dim>
template <class Visitor>
bool PeriodicCellGrid<Dim>::any_image(const std::vector<Vec<Dim>>& positions, const Vec<Dim>& x,
                                      std::uint32_t first, std::uint32_t last, double radius,
                                      Visitor&& visit) const {
  // Along each axis x_j - x lies in (-L, L); its images within radius <= L are the nearest one and
  // the one on the other side, a box length away, both formed as (x_j - x) + shift. The image
  // nearest along every axis comes first (an overlap is likeliest there); the other side is looked
  // at only along axes where it may be within radius, |farther| = L - |nearest| < radius (tested
  // with a margin far above round-off; the exact test on |farther| follows).
  for (std::uint32_t j = first; j < last; ++j) {
    const Vec<Dim> direct = positions[j] - x;
    Vec<Dim> nearest;
    bool reachable = true, farther_reachable = false;
    for (int a = 0; a < Dim; ++a) {
      const double d = direct[a];
      nearest[a] = d > half_box_[a] ? d - box_[a] : (d < -half_box_[a] ? d + box_[a] : d);
      reachable = reachable && std::abs(nearest[a]) < radius;
      farther_reachable = farther_reachable || std::abs(nearest[a]) > box_[a] - radius * (1 + 1e-12);
    }
    if (!reachable) continue;
    if (visit(j, nearest)) return true;
    if (!farther_reachable) continue;
    Vec<Dim> farther;
    for (int a = 0; a < Dim; ++a) {
      const double d = direct[a];
      farther[a] = nearest[a] == d ? d + (d > 0 ? -box_[a] : box_[a]) : d;
    }
    // Images taking the farther component along the axes of a non-empty mask.
    for (unsigned mask = 1; mask < (1u << Dim); ++mask) {
      Vec<Dim> separation = nearest;
      bool within = true;
      for (int a = 0; a < Dim; ++a) {
        if (!(mask >> a & 1u)) continue;
        separation[a] = farther[a];
        within = within && std::abs(farther[a]) < radius;
      }
      if (within && visit(j, separation)) return true;
    }
  }
  return false;
}

}  // namespace hardpack::mc
