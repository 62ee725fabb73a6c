#pragma once
// The MC growth engine for one dimension and one particle shape, HOOMD-blue HPMC's pattern: the shape
// is a template parameter `Contact` (mc/sphere_contact.hpp, mc/shape_contact.hpp), each
// instantiation made in its own source file (growth_engine_<shape>.cpp).
//
// Radii are r_i = s * rho_i with fixed relative radii rho_i and one scale s. Every pair has a level,
// a monotone function of the scale c_ij at which it next touches as s grows, its orientations fixed:
// c^2 = |x_j - x_i + shift|^2 / (rho_i + rho_j)^2 for spheres, c itself for other shapes. The engine
// keeps s = min over pairs and images of c: a growth step sets s to that minimum (exact: the closest pair touches, its gap is zero to
// round-off), and a trial move is accepted only if every level it changes stays >= the level of s as
// grow() computes it. So s never decreases and no pair ever overlaps by more than the round-off of
// its level (relative gaps of -2e-16 are seen for spheres). A pair's level is computed with the
// lower index first, so it is one number whoever asks.
//
// Oriented shapes also rotate: in each sweep every particle attempts a translation, then a rotation
// (2D: its angle plus a uniform increment; 3D: its quaternion composed on the lab side with a small
// rotation, renormalised), each with its own step adapted to its own acceptance. A particle of such a
// shape may not reach its own periodic image with its bounding sphere (the growth stops there; only
// boxes a few particles wide come near it).
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/random.hpp"
#include "core/vector.hpp"
#include "mc/periodic_cell_grid.hpp"

namespace hardpack::mc {

// Accepted moves of one sweep.
struct SweepCounts {
  std::size_t translations = 0;
  std::size_t rotations = 0;
};

template <int Dim, class Contact>
class GrowthEngine {
 public:
  using Orientation = typename Contact::Orientation;
  static constexpr int dimension = Dim;
  static constexpr bool oriented = Contact::oriented;

  // relative_radii: any positive scale; positions wrapped into the box; orientations one per
  // particle (empty for spheres). Grows to first contact.
  GrowthEngine(const Vec<Dim>& box, std::vector<double> relative_radii, std::vector<Vec<Dim>> positions,
               std::vector<Orientation> orientations, double displacement, double rotation_step, Contact contact = {});

  // One attempted displacement of every particle in turn, uniform in a cube of half side
  // displacement() * r_i (two or three draws, no rejection loop: the cheapest symmetric proposal),
  // each followed for oriented shapes by one attempted rotation of at most rotation_step() (one draw
  // in 2D, three in 3D).
  SweepCounts sweep(RandomEngine& engine);

  // Scales every radius by the largest factor that keeps all pairs apart; returns the factor - 1.
  double grow();

  // Moves the displacement towards the acceptance target: x1.1 above it, x0.9 below, kept within
  // [1e-14, 2] particle radii (moves beyond a diameter only get rejected; below 1e-14 they vanish
  // in the round-off of the positions).
  void adapt_displacement(double acceptance, double target);
  // The same for the rotation step, kept within [1e-14, pi] radians.
  void adapt_rotation_step(double acceptance, double target);

  double scale() const { return scale_; }
  double displacement() const { return displacement_; }
  double rotation_step() const { return rotation_step_; }
  double packing_fraction() const;
  const Vec<Dim>& box() const { return box_; }
  const std::vector<Vec<Dim>>& positions() const { return positions_; }
  const std::vector<Orientation>& orientations() const { return orientations_; }
  const std::vector<double>& relative_radii() const { return relative_radii_; }

 private:
  // Rebuilds the cell grid with larger cells if its coverage is below `radius` and larger cells help.
  void cover(double radius);
  Vec<Dim> random_displacement(RandomEngine& engine, double half_side) const;
  Orientation rotated(const Orientation& orientation, RandomEngine& engine) const;
  // The level of pair (i, j) at this separation (x_j - x_i + shift) and these orientations, taken
  // with the lower index first, from the current scale (first_growth_scale_ before the first growth).
  double pair_level(std::uint32_t i, const Orientation& o_i, std::uint32_t j, const Orientation& o_j,
                    const Vec<Dim>& separation) const;
  // Whether particle i at x with orientation o would bring some pair below the current level.
  bool blocked(std::uint32_t i, const Vec<Dim>& x, const Orientation& o) const;

  Contact contact_;
  Vec<Dim> box_;
  std::vector<double> relative_radii_;
  std::vector<Vec<Dim>> positions_;
  std::vector<Orientation> orientations_;
  double max_bounding_radius_ = 0;  // of the relative radii
  double relative_volume_ = 0;      // sum of particle volumes at s = 1
  double self_image_level_ = 0;     // level at which the largest bounding sphere touches its own image
  double density_cell_side_ = 0;    // (V / N)^(1/d): smallest cell side, about one particle per cell
  double first_growth_scale_ = 0;   // a scale at which no two random points' particles meet
  double level_ = 0;                // the level of s
  double scale_ = 0;
  double displacement_ = 1;
  double rotation_step_ = 1;
  PeriodicCellGrid<Dim> grid_;
  std::vector<std::uint8_t> moved_;                                // per particle, in the last sweep
  std::vector<std::pair<std::uint32_t, std::uint32_t>> touching_;  // pairs known to be at the level of s
};

}  // namespace hardpack::mc
