#pragma once
// Ellipses (2D): semi-axes aspect r along the long axis and r across (core/particle_shape.hpp), with
// Sigma = r^2 (I + (aspect^2 - 1) u u^T) (u the long axis) so that the ellipse is x^T Sigma^-1 x <= 1.
//   contact_scale: sqrt(F) with the Perram-Wertheim contact function (J. Comput. Phys. 58, 409, 1985)
//     F = max over lambda in [0, 1] of f(lambda) = lambda (1 - lambda) d^T M^-1 d,
//     M = (1 - lambda) Sigma_i + lambda Sigma_j, d = x_j - x_i: F < 1 overlapping, 1 touching, > 1 apart,
//     and F scales as 1 / s^2 when both ellipses are scaled by s. f is concave on [0, 1]; its maximum is
//     found by Newton's method on f' = 0 within a bisection bracket, to full double precision.
//   overlap:      F < 1, after two cheap exact answers (the inscribed disks overlap; f at one lambda >= 1).
//   surface_gap:  when apart (F > 1), the exact distance max over unit n of d.n - h_i(n) - h_j(n), with
//     h(n) = sqrt(n^T Sigma n) the support function, by golden-section search from the contact normal
//     M^-1 d at the Perram-Wertheim maximum (where the objective is already (sqrt(F) - 1)(h_i + h_j) > 0,
//     and unimodal on the set where it exceeds that); when overlapping, |d| (1 - 1 / sqrt(F)), minus the
//     overlap along the centre line (at least the penetration depth); -(r_i + r_j) for coincident centres.
#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "core/particle_shape.hpp"
#include "shapes/orientation.hpp"

namespace hardpack::shapes {

class Ellipse {
 public:
  static constexpr int dimension = 2;

  explicit Ellipse(double aspect) : aspect_(aspect) {}

  double aspect() const { return aspect_; }
  double bounding_radius(double r) const { return r * aspect_; }

  double contact_scale(const Vec<2>& separation, double r_i, const Orientation<2>& o_i, double r_j,
                       const Orientation<2>& o_j) const {
    return std::sqrt(contact_function(separation, shape_matrix(r_i, o_i), shape_matrix(r_j, o_j), r_i / (r_i + r_j)).value);
  }
  bool overlap(const Vec<2>& separation, double r_i, const Orientation<2>& o_i, double r_j,
               const Orientation<2>& o_j) const {
    if (separation.squaredNorm() < (r_i + r_j) * (r_i + r_j)) return true;
    const Eigen::Matrix2d sigma_i = shape_matrix(r_i, o_i), sigma_j = shape_matrix(r_j, o_j);
    // The start lambda is the disks' maximum: near it for near-circular ellipses.
    const double start = r_i / (r_i + r_j);
    if (objective(separation, sigma_i, sigma_j, start).value >= 1) return false;
    return contact_function(separation, sigma_i, sigma_j, start).value < 1;
  }
  double surface_gap(const Vec<2>& separation, double r_i, const Orientation<2>& o_i, double r_j,
                     const Orientation<2>& o_j) const;
  Vec<2> axis(const Orientation<2>& o) const { return long_axis<2>(o); }
  double volume(double r) const { return particle_volume({ShapeKind::ellipse, aspect_}, 2, r); }

 private:
  struct Evaluation {
    double value, slope, curvature;  // f, f', f'' at lambda
    Vec<2> normal;                   // M^-1 d: the common normal where the scaled ellipses touch
  };
  struct Maximum {
    double value;
    Vec<2> normal;
  };

  Eigen::Matrix2d shape_matrix(double r, const Orientation<2>& o) const {
    const Vec<2> u = long_axis<2>(o);
    return r * r * (Eigen::Matrix2d::Identity() + (aspect_ * aspect_ - 1) * u * u.transpose());
  }
  static Evaluation objective(const Vec<2>& d, const Eigen::Matrix2d& sigma_i, const Eigen::Matrix2d& sigma_j,
                              double lambda);
  static Maximum contact_function(const Vec<2>& d, const Eigen::Matrix2d& sigma_i, const Eigen::Matrix2d& sigma_j,
                                  double start);

  double aspect_;
};

// With M(lambda) = Sigma_i + lambda Delta, Delta = Sigma_j - Sigma_i, y = M^-1 d and g = d^T y:
// g' = -y^T Delta y, g'' = 2 (Delta y)^T M^-1 (Delta y); f = lambda (1 - lambda) g.
inline Ellipse::Evaluation Ellipse::objective(const Vec<2>& d, const Eigen::Matrix2d& sigma_i,
                                              const Eigen::Matrix2d& sigma_j, double lambda) {
  const Eigen::Matrix2d delta = sigma_j - sigma_i, m = sigma_i + lambda * delta;
  const double determinant = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
  const auto solve = [&](const Vec<2>& b) {
    return Vec<2>((m(1, 1) * b[0] - m(0, 1) * b[1]) / determinant, (m(0, 0) * b[1] - m(1, 0) * b[0]) / determinant);
  };
  const Vec<2> y = solve(d), delta_y = delta * y;
  const double g = d.dot(y), slope_g = -y.dot(delta_y), curvature_g = 2 * delta_y.dot(solve(delta_y));
  const double weight = lambda * (1 - lambda);
  return {weight * g, (1 - 2 * lambda) * g + weight * slope_g,
          -2 * g + 2 * (1 - 2 * lambda) * slope_g + weight * curvature_g, y};
}

inline Ellipse::Maximum Ellipse::contact_function(const Vec<2>& d, const Eigen::Matrix2d& sigma_i,
                                                  const Eigen::Matrix2d& sigma_j, double start) {
  // f'(0) = g(0) > 0 > f'(1) = -g(1): the maximum is inside [low, high], which every step keeps.
  double low = 0, high = 1;
  double lambda = start;
  Evaluation at = objective(d, sigma_i, sigma_j, lambda);
  for (int iteration = 0; iteration < 100; ++iteration) {
    if (at.slope > 0) low = lambda; else high = lambda;
    double next = at.curvature < 0 ? lambda - at.slope / at.curvature : 0.5 * (low + high);
    if (!(next > low && next < high)) next = 0.5 * (low + high);
    if (next == lambda || high - low <= 4 * std::numeric_limits<double>::epsilon()) break;
    const bool converged = std::abs(next - lambda) <= 1e-13;
    lambda = next;
    at = objective(d, sigma_i, sigma_j, lambda);
    if (converged) break;
  }
  return {at.value, at.normal};
}

inline double Ellipse::surface_gap(const Vec<2>& separation, double r_i, const Orientation<2>& o_i, double r_j,
                                   const Orientation<2>& o_j) const {
  const Eigen::Matrix2d sigma_i = shape_matrix(r_i, o_i), sigma_j = shape_matrix(r_j, o_j);
  const Maximum contact = contact_function(separation, sigma_i, sigma_j, r_i / (r_i + r_j));
  const double scale = std::sqrt(contact.value);
  if (!(scale > 0)) return -(r_i + r_j);  // coincident centres
  if (!(scale > 1)) return separation.norm() * (1 - 1 / scale);
  const auto gap_along = [&](double angle) {
    const Vec<2> n(std::cos(angle), std::sin(angle));
    return separation.dot(n) - std::sqrt(n.dot(sigma_i * n)) - std::sqrt(n.dot(sigma_j * n));
  };
  // Bracket the maximum (a < x < b, gap(x) >= gap(a), gap(b)) walking uphill from the contact normal.
  double x = std::atan2(contact.normal[1], contact.normal[0]), best = gap_along(x);
  double step = 1e-2, a = x - step, b;
  for (int k = 0; k < 16 && gap_along(a) > best; ++k) x = a, best = gap_along(x), step *= 2, a = x - step;
  step = 1e-2, b = x + step;
  for (int k = 0; k < 16 && gap_along(b) > best; ++k) a = x, x = b, best = gap_along(x), step *= 2, b = x + step;
  // Golden section on [a, b] around x, keeping the best point.
  constexpr double kGolden = 0.3819660112501051;  // (3 - sqrt 5) / 2
  while (b - a > 1e-10 * (1 + std::abs(x))) {
    const double trial = (x - a > b - x) ? x - kGolden * (x - a) : x + kGolden * (b - x);
    const double value = gap_along(trial);
    if (value > best) {
      (trial < x ? b : a) = x;
      x = trial, best = value;
    } else {
      (trial < x ? a : b) = trial;
    }
  }
  return best;
}

}  // namespace hardpack::shapes
