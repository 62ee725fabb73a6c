#pragma once
// Random pairs for the shape tests: positions, radii and orientations drawn independently of the
// code under test.
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <boost/random/normal_distribution.hpp>
#include <boost/random/uniform_real_distribution.hpp>
#include <Eigen/Geometry>

#include "core/packing.hpp"
#include "core/vector.hpp"
#include "shapes/orientation.hpp"

namespace hardpack::testing {

class RandomPairs {
 public:
  explicit RandomPairs(std::uint64_t seed) : engine_(seed) {}

  double uniform(double low, double high) { return boost::random::uniform_real_distribution<double>(low, high)(engine_); }
  double normal() { return boost::random::normal_distribution<double>()(engine_); }

  template <int Dim>
  Vec<Dim> direction() {
    Vec<Dim> v;
    for (int a = 0; a < Dim; ++a) v[a] = normal();
    return v.normalized();
  }
  // Uniform over the rotations: a normalised 4D Gaussian.
  Eigen::Quaterniond rotation() {
    Eigen::Quaterniond q(normal(), normal(), normal(), normal());
    q.normalize();
    return q;
  }
  double angle() { return uniform(-M_PI, M_PI); }

  template <int Dim>
  auto orientation() {
    if constexpr (Dim == 2) return angle(); else return rotation();
  }

 private:
  std::mt19937_64 engine_;
};

// Two particles of one shape: j at separation from i.
template <int Dim>
struct ShapePair {
  Vec<Dim> separation;
  double r_i, r_j;
  shapes::Orientation<Dim> o_i, o_j;
};

// Radii in [0.5, 1.5], uniform orientations, centre distance uniform in [0.2, 2.5] reach along a uniform direction.
template <int Dim>
ShapePair<Dim> random_pair(RandomPairs& random, double reach) {
  ShapePair<Dim> p;
  p.r_i = random.uniform(0.5, 1.5);
  p.r_j = random.uniform(0.5, 1.5);
  p.o_i = random.orientation<Dim>();
  p.o_j = random.orientation<Dim>();
  p.separation = random.uniform(0.2, 2.5) * reach * random.direction<Dim>();
  return p;
}

// A simple lattice of n^d aligned particles of one radius with the given spacings, each with the
// same orientation values (one angle in 2D, a quaternion w, x, y, z in 3D), half a spacing from the origin.
inline Packing aligned_lattice(int dimension, ParticleShape shape, const std::vector<double>& spacing, int n,
                               const std::vector<double>& orientation, double radius = 1) {
  Packing packing;
  packing.dimension = dimension;
  packing.shape = shape;
  for (int a = 0; a < dimension; ++a) packing.box.push_back(spacing[a] * n);
  const int count = dimension == 2 ? n * n : n * n * n;
  for (int k = 0; k < count; ++k) {
    int rest = k;
    for (int a = 0; a < dimension; ++a, rest /= n) packing.positions.push_back((rest % n + 0.5) * spacing[a]);
    packing.radii.push_back(radius);
    packing.orientations.insert(packing.orientations.end(), orientation.begin(), orientation.end());
  }
  return packing;
}

// The rotation taking the body long axis (z) to the unit vector u.
inline Eigen::Quaterniond rotation_to(const Vec<3>& u) {
  return Eigen::Quaterniond::FromTwoVectors(Vec<3>::UnitZ(), u);
}

}  // namespace hardpack::testing
