#pragma once
// Neighbour lists of "validity balls" for event-driven MD (after Smallenburg 2022).
//
// When particle i's list is built at time t_b, it gets a ball of radius R_i = r_i(t_b) + shell centred
// on its position then. Two particles can collide only if their balls overlap, so i's list holds
// exactly the particles whose balls overlap its own, and stays valid until i's sphere (growing, moving)
// leaves its ball: that is the "shell exit" event, which rebuilds i's list alone.
//
// Each entry stores the neighbour's index and the periodic image it is seen through, so the event loop
// does no minimum-image arithmetic and boxes smaller than two diameters (small-N enumeration) work.
// Lists have a common capacity, grown when a particle needs more; a cell grid over the ball centres
// finds new neighbours, with one cell met under several images along an axis too thin for three
// cells, or a scan over all particles and images when every axis is that thin.
//
// PeriodicAxes is the bitmask of the periodic axes (bit k: axis k), all of them by default. Along a
// non-periodic axis (one closed by walls, lib/edmd/walls.hpp) there are no images: every entry's
// image along it is 0, the cells there do not wrap, and one or two cells are as good as three.
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "core/geometry.hpp"
#include "core/vector.hpp"
#include "edmd/effects.hpp"

namespace hardpack {

template <int Dim, unsigned PeriodicAxes = every_axis(Dim)>
class NeighbourList {
 public:
  static constexpr bool periodic(int axis) { return (PeriodicAxes >> axis) & 1u; }
  static constexpr int image_range = 2;                      // images -2..2 along each axis
  static constexpr int image_codes = Dim == 2 ? 25 : 125;    // 5^Dim
  static constexpr std::uint32_t index_bits = 24;
  static constexpr std::uint32_t index_mask = (1u << index_bits) - 1;
  static constexpr std::size_t max_particles = index_mask;

  // An entry: neighbour index in the low 24 bits, image code in the high 8.
  static std::uint32_t index_of(std::uint32_t entry) { return entry & index_mask; }
  static std::uint32_t image_of(std::uint32_t entry) { return entry >> index_bits; }
  // The same pair seen from the other side: the opposite image.
  static std::uint32_t opposite_image(std::uint32_t code) { return image_codes - 1 - code; }

  void initialise(const Vec<Dim>& box, double shell, std::size_t particles);

  // Builds every list from scratch; centres must lie in [0, L).
  void build(const std::vector<Vec<Dim>>& centres, const std::vector<double>& radii_now);

  // Moves i's ball to `centre` (in [0, L)) with radius radius_now + shell and rebuilds its list.
  void rebuild(std::uint32_t i, const Vec<Dim>& centre, double radius_now);

  std::span<const std::uint32_t> neighbours(std::uint32_t i) const {
    return {lists_.data() + std::size_t{i} * capacity_, counts_[i]};
  }
  const Vec<Dim>& image_shift(std::uint32_t code) const { return shifts_[code]; }
  Vec<Dim> centre(std::uint32_t i) const { return balls_[i].centre.template cast<double>(); }
  double ball_radius(std::uint32_t i) const { return balls_[i].radius; }
  std::size_t bytes() const;

 private:
  template <class Visit>
  void for_each_overlapping_ball(std::uint32_t i, Visit&& visit) const;
  void add_entry(std::uint32_t i, std::uint32_t entry);
  void remove_entry(std::uint32_t i, std::uint32_t j);
  void grow_capacity();
  void setup_grid(double largest_ball_radius);
  std::size_t cell_of(const Vec<Dim>& centre) const;
  void cell_insert(std::uint32_t i);
  void cell_remove(std::uint32_t i);

  Vec<Dim> box_ = Vec<Dim>::Ones();
  double shell_ = 0;
  std::array<Vec<Dim>, image_codes> shifts_{};
  // Balls are stored in single precision (memory per particle): a ball is whatever is stored, used
  // alike for the lists and the exit events, so rounding only moves the centre by <= L 2^-24 from the
  // particle, far inside any shell the scene accepts. Centre and radius share one record, so a
  // candidate of a rebuild costs one cache line, not two.
  struct Ball {
    Eigen::Matrix<float, Dim, 1> centre;
    float radius;
  };
  std::vector<Ball> balls_;
  double largest_ball_radius_ = 0;
  std::size_t capacity_ = 0;
  std::vector<std::uint32_t> lists_;
  std::vector<std::uint16_t> counts_;
  // Cell grid over ball centres (intrusive singly linked lists), unused when the box is too small.
  bool use_grid_ = false;
  // Three cells or more along every periodic axis: each pair is seen through one image only.
  bool each_pair_listed_once() const {
    if (!use_grid_) return false;
    for (int k = 0; k < Dim; ++k)
      if (periodic(k) && cells_per_side_[k] < 3) return false;
    return true;
  }
  // An image code with image 0 along every non-periodic axis.
  static constexpr bool image_allowed(std::uint32_t code) {
    for (int k = 0; k < Dim; ++k, code /= 5)
      if (!periodic(k) && code % 5 != image_range) return false;
    return true;
  }
  IntVec<Dim> cells_per_side_ = IntVec<Dim>::Ones();
  Vec<Dim> inverse_cell_size_ = Vec<Dim>::Ones();
  std::vector<std::uint32_t> cell_heads_;
  std::vector<std::uint32_t> cell_next_;
};

}  // namespace hardpack

#include "edmd/neighbour_list_impl.hpp"
