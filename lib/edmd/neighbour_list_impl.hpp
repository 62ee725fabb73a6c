#pragma once
// Implementation of NeighbourList (a template: included by neighbour_list.hpp).
#include <algorithm>
#include <stdexcept>

namespace hardpack {

namespace detail {
inline constexpr std::uint32_t no_particle = 0xffffffffu;
}

template <int Dim, unsigned PeriodicAxes>
void NeighbourList<Dim, PeriodicAxes>::initialise(const Vec<Dim>& box, double shell, std::size_t particles) {
  if (particles > max_particles) throw std::invalid_argument("too many particles for the neighbour list (max 2^24 - 1)");
  box_ = box;
  shell_ = shell;
  for (int code = 0; code < image_codes; ++code) {
    int rest = code;
    for (int k = 0; k < Dim; ++k) {
      shifts_[code][k] = (rest % 5 - image_range) * box[k];
      rest /= 5;
    }
  }
  balls_.assign(particles, Ball{Eigen::Matrix<float, Dim, 1>::Zero(), 0.0f});
  counts_.assign(particles, 0);
  cell_next_.assign(particles, detail::no_particle);
  capacity_ = Dim == 2 ? 8 : 16;
  lists_.assign(particles * capacity_, 0);
}

template <int Dim, unsigned PeriodicAxes>
std::size_t NeighbourList<Dim, PeriodicAxes>::bytes() const {
  return lists_.size() * sizeof(std::uint32_t) + counts_.size() * sizeof(std::uint16_t) +
         balls_.size() * sizeof(Ball) +
         (cell_next_.size() + cell_heads_.size()) * sizeof(std::uint32_t);
}

template <int Dim, unsigned PeriodicAxes>
void NeighbourList<Dim, PeriodicAxes>::setup_grid(double largest_ball_radius) {
  // Cells at least one ball diameter wide (with headroom for growth) so that overlapping balls sit in
  // adjacent cells; at least three cells per side so that every neighbour cell is distinct. A thin
  // axis, narrower than three cells, gets one cell met under the images -2..2 as in the scan, so
  // that one thin axis (a slab, a long tube) does not turn every rebuild into a scan of all N. With
  // every axis thin (small N) the scan remains. A non-periodic axis has no images to tell apart, so it
  // keeps any number of cells from one up.
  largest_ball_radius_ = largest_ball_radius * 1.1;
  const double cell_min = 2.0 * largest_ball_radius_;
  use_grid_ = false;
  std::size_t total = 1;
  for (int k = 0; k < Dim; ++k) {
    const int n = static_cast<int>(std::floor(box_[k] / cell_min));
    const int fewest = periodic(k) ? 3 : 2;
    if (n >= fewest) use_grid_ = true;
    cells_per_side_[k] = n < fewest ? 1 : n;
    inverse_cell_size_[k] = cells_per_side_[k] / box_[k];
    total *= static_cast<std::size_t>(cells_per_side_[k]);
  }
  // Pathologically many cells (tiny particles in a big box) would waste memory: cap at ~2 per particle.
  while (use_grid_ && total > 2 * balls_.size() + 27) {
    total = 1;
    for (int k = 0; k < Dim; ++k) {
      if (cells_per_side_[k] > 1) cells_per_side_[k] = std::max(periodic(k) ? 3 : 1, cells_per_side_[k] * 4 / 5);
      inverse_cell_size_[k] = cells_per_side_[k] / box_[k];
      total *= static_cast<std::size_t>(cells_per_side_[k]);
    }
    if (std::all_of(cells_per_side_.data(), cells_per_side_.data() + Dim, [](int n) { return n <= 3; })) break;
  }
  cell_heads_.assign(use_grid_ ? total : 0, detail::no_particle);
  if (use_grid_) {
    for (std::uint32_t i = 0; i < balls_.size(); ++i) cell_insert(i);
  }
}

template <int Dim, unsigned PeriodicAxes>
std::size_t NeighbourList<Dim, PeriodicAxes>::cell_of(const Vec<Dim>& centre) const {
  std::size_t index = 0;
  for (int k = Dim - 1; k >= 0; --k) {
    int c = static_cast<int>(centre[k] * inverse_cell_size_[k]);
    c = std::clamp(c, 0, cells_per_side_[k] - 1);
    index = index * static_cast<std::size_t>(cells_per_side_[k]) + static_cast<std::size_t>(c);
  }
  return index;
}

template <int Dim, unsigned PeriodicAxes>
void NeighbourList<Dim, PeriodicAxes>::cell_insert(std::uint32_t i) {
  const std::size_t c = cell_of(centre(i));
  cell_next_[i] = cell_heads_[c];
  cell_heads_[c] = i;
}

template <int Dim, unsigned PeriodicAxes>
void NeighbourList<Dim, PeriodicAxes>::cell_remove(std::uint32_t i) {
  // Cells hold a few particles: a singly linked list, searched on removal, saves memory per particle.
  std::uint32_t* link = &cell_heads_[cell_of(centre(i))];
  while (*link != i) link = &cell_next_[*link];
  *link = cell_next_[i];
}

template <int Dim, unsigned PeriodicAxes>
template <class Visit>
void NeighbourList<Dim, PeriodicAxes>::for_each_overlapping_ball(std::uint32_t i, Visit&& visit) const {
  const Vec<Dim> ci = centre(i);
  const double ri = balls_[i].radius;
  auto consider = [&](std::uint32_t j, std::uint32_t code) {
    const double reach = ri + balls_[j].radius;
    if ((centre(j) + shifts_[code] - ci).squaredNorm() < reach * reach) visit(j, code);
  };
  if (use_grid_) {
    // The stencil's cells first, their heads requested at once, then the first particle of each: at
    // N >= 3e4 these are misses, and issued together they overlap instead of queueing one by one.
    // Cells are built axis by axis (3 cells along each axis, the 5 images of the one cell along a
    // thin one), the last axis outermost, so axis 0 varies fastest.
    constexpr int max_stencil = Dim == 2 ? 25 : 125;
    std::array<std::uint32_t, max_stencil> heads, codes;
    std::array<std::size_t, max_stencil> cells;
    cells[0] = 0;
    codes[0] = 0;
    int stencil = 1;
    std::size_t stride = 1;
    std::uint32_t weight = 1;
    std::array<std::size_t, Dim> strides;
    std::array<std::uint32_t, Dim> weights;
    for (int k = 0; k < Dim; ++k) {
      strides[k] = stride;
      weights[k] = weight;
      stride *= static_cast<std::size_t>(cells_per_side_[k]);
      weight *= 5;
    }
    for (int k = Dim - 1; k >= 0; --k) {
      std::array<std::size_t, 2 * image_range + 1> axis_cell;
      std::array<std::uint32_t, 2 * image_range + 1> axis_code;
      int options = 0;
      if (cells_per_side_[k] == 1 && !periodic(k)) {
        axis_cell[0] = 0;
        axis_code[0] = static_cast<std::uint32_t>(image_range) * weights[k];
        options = 1;
      } else if (cells_per_side_[k] == 1) {
        for (int image = -image_range; image <= image_range; ++image, ++options) {
          axis_cell[options] = 0;
          axis_code[options] = static_cast<std::uint32_t>(image + image_range) * weights[k];
        }
      } else {
        const int home = std::clamp(static_cast<int>(ci[k] * inverse_cell_size_[k]), 0, cells_per_side_[k] - 1);
        for (int offset = -1; offset <= 1; ++offset) {
          int c = home + offset, image = 0;
          if (!periodic(k) && (c < 0 || c >= cells_per_side_[k])) continue;  // beyond a wall
          if (c < 0) { c += cells_per_side_[k]; image = -1; }
          if (c >= cells_per_side_[k]) { c -= cells_per_side_[k]; image = 1; }
          axis_cell[options] = static_cast<std::size_t>(c) * strides[k];  // same axis order as cell_of
          axis_code[options] = static_cast<std::uint32_t>(image + image_range) * weights[k];
          ++options;
        }
      }
      for (int s = stencil - 1; s >= 0; --s)
        for (int o = options - 1; o >= 0; --o) {
          cells[s * options + o] = cells[s] + axis_cell[o];
          codes[s * options + o] = codes[s] + axis_code[o];
        }
      stencil *= options;
    }
    for (int s = 0; s < stencil; ++s) __builtin_prefetch(&cell_heads_[cells[s]]);
    for (int s = 0; s < stencil; ++s) {
      heads[s] = cell_heads_[cells[s]];
      if (heads[s] != detail::no_particle) {
        __builtin_prefetch(&balls_[heads[s]]);
        __builtin_prefetch(&cell_next_[heads[s]]);
      }
    }
    for (int s = 0; s < stencil; ++s) {
      for (std::uint32_t j = heads[s]; j != detail::no_particle; j = cell_next_[j])
        if (j != i) consider(j, codes[s]);
    }
  } else {
    for (std::uint32_t j = 0; j < balls_.size(); ++j) {
      if (j == i) continue;
      for (std::uint32_t code = 0; code < image_codes; ++code)
        if (image_allowed(code)) consider(j, code);
    }
  }
}

template <int Dim, unsigned PeriodicAxes>
void NeighbourList<Dim, PeriodicAxes>::grow_capacity() {
  const std::size_t old_capacity = capacity_;
  capacity_ += std::max<std::size_t>(4, capacity_ / 4);  // modest steps: memory per particle matters
  if (capacity_ > 65535) throw std::runtime_error("neighbour list capacity exceeded: shell too large for the size distribution");
  std::vector<std::uint32_t> grown(balls_.size() * capacity_);
  for (std::size_t i = 0; i < balls_.size(); ++i)
    std::copy_n(lists_.data() + i * old_capacity, counts_[i], grown.data() + i * capacity_);
  lists_.swap(grown);
}

template <int Dim, unsigned PeriodicAxes>
void NeighbourList<Dim, PeriodicAxes>::add_entry(std::uint32_t i, std::uint32_t entry) {
  if (counts_[i] == capacity_) grow_capacity();
  lists_[std::size_t{i} * capacity_ + counts_[i]++] = entry;
}

template <int Dim, unsigned PeriodicAxes>
void NeighbourList<Dim, PeriodicAxes>::remove_entry(std::uint32_t i, std::uint32_t j) {
  // Removes every entry of j from i's list (in tiny boxes j may appear through several images).
  std::uint32_t* list = lists_.data() + std::size_t{i} * capacity_;
  for (std::uint32_t k = 0; k < counts_[i];) {
    if (index_of(list[k]) == j) {
      list[k] = list[--counts_[i]];
      if (each_pair_listed_once()) return;
    } else {
      ++k;
    }
  }
}

template <int Dim, unsigned PeriodicAxes>
void NeighbourList<Dim, PeriodicAxes>::build(const std::vector<Vec<Dim>>& centres, const std::vector<double>& radii_now) {
  double largest = 0;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    balls_[i].centre = centres[i].template cast<float>();
    balls_[i].radius = static_cast<float>(radii_now[i] + shell_);
    largest = std::max(largest, double{balls_[i].radius});
    counts_[i] = 0;
  }
  setup_grid(largest);
  for (std::uint32_t i = 0; i < balls_.size(); ++i) {
    for_each_overlapping_ball(i, [&](std::uint32_t j, std::uint32_t code) {
      if (j > i) {
        add_entry(i, j | (code << index_bits));
        add_entry(j, i | (opposite_image(code) << index_bits));
      }
    });
  }
}

template <int Dim, unsigned PeriodicAxes>
void NeighbourList<Dim, PeriodicAxes>::rebuild(std::uint32_t i, const Vec<Dim>& centre, double radius_now) {
  const std::uint32_t* list = lists_.data() + std::size_t{i} * capacity_;
  // The old neighbours' lists, requested at once: their misses then overlap (at N >= 3e4 most are).
  for (std::uint32_t k = 0; k < counts_[i]; ++k) {
    __builtin_prefetch(lists_.data() + std::size_t{index_of(list[k])} * capacity_);
    __builtin_prefetch(&counts_[index_of(list[k])]);
  }
  for (std::uint32_t k = 0; k < counts_[i]; ++k) {
    const std::uint32_t j = index_of(list[k]);
    // In tiny boxes j may appear through several images: remove_entry clears them all at once.
    if (each_pair_listed_once() || std::none_of(list, list + k, [&](std::uint32_t e) { return index_of(e) == j; }))
      remove_entry(j, i);
  }
  counts_[i] = 0;
  if (use_grid_) cell_remove(i);
  balls_[i].centre = centre.template cast<float>();
  balls_[i].radius = static_cast<float>(radius_now + shell_);
  if (balls_[i].radius > largest_ball_radius_) {
    setup_grid(balls_[i].radius);  // balls outgrew the cells: a coarser grid (re-bins everyone, i included)
  } else if (use_grid_) {
    cell_insert(i);
  }
  for_each_overlapping_ball(i, [&](std::uint32_t j, std::uint32_t code) {
    add_entry(i, j | (code << index_bits));
    add_entry(j, i | (opposite_image(code) << index_bits));
  });
}

}  // namespace hardpack
