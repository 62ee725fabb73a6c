#pragma once
// Orientational free volume (Song, Wang and Makse, Nature 453, 629 (2008)): along a direction s from a
// particle's centre, l(s) is the distance to the boundary of its radical Voronoi cell, and
//   omega^s = (l / r)^d - 1        (d = 3; d = 2 for disks),
// the reduced free volume of a cell that would be a ball of radius l. Its inverse cumulative
// distribution P_>(omega^s) over particles and directions is the quantity of their mean-field theory.
//
// Sampling: for every particle, `directions` unit vectors drawn uniformly on the sphere (circle) from
// Boost.Random's uniform_on_sphere, with a generator keyed by (seed, particle) so that each particle's
// directions reproduce on their own. Uniform directions make the sample mean of (l / r)^d an unbiased
// estimate of W / V_g (the cell volume is the solid-angle integral of l^d / d), so the mean of omega^s
// estimates the mean reduced free volume 1/phi - 1 of an equal-sphere packing.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/packing.hpp"
#include "voronoi/radical_voronoi.hpp"

namespace hardpack {

// The distance from particle i's centre to the boundary of its cell along the unit vector `direction`
// (dimension values): the nearest crossing of a face plane, min over faces f ahead of the direction of
// h_f / (s . n_f), with n_f the unit separation across f and h_f the distance to the radical plane,
// the cell's wall faces included (their outward normals and distances).
// NaN for a hidden particle or one whose centre lies outside its own cell (overlapping spheres).
double cell_boundary_distance(const Packing& packing, const VoronoiResult& voronoi, std::size_t i,
                              const double* direction);

struct OrientationalFreeVolumeOptions {
  int directions = 64;      // per particle
  std::uint64_t seed = 1;
  int survival_points = 201;  // points of the P_> curve, evenly spaced from the smallest to the largest sample
};

struct OrientationalFreeVolumeResult {
  std::vector<double> samples;    // omega^s, `directions` per particle, particle-major; NaN where l is undefined
  std::vector<double> omega;      // abscissae of the P_> curve
  std::vector<double> survival;   // P_>(omega): fraction of the finite samples above omega
  double mean = 0;                // mean of the finite samples
};

class OrientationalFreeVolume {
 public:
  explicit OrientationalFreeVolume(OrientationalFreeVolumeOptions options = {});
  // `cells`: 1 per particle sampled (e.g. analysis/wall_profiles.hpp's inner region), the others' samples
  // NaN; empty: all.
  const OrientationalFreeVolumeResult& compute(const Packing& packing, const VoronoiResult& voronoi,
                                               std::span<const std::uint8_t> cells = {});
  const OrientationalFreeVolumeResult& result() const { return result_; }

 private:
  OrientationalFreeVolumeOptions options_;
  OrientationalFreeVolumeResult result_;
};

}  // namespace hardpack
