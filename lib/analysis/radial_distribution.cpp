#include "analysis/radial_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <boost/math/special_functions/binomial.hpp>
#include <boost/math/tools/minima.hpp>
#include <Eigen/Dense>

#include "analysis/pair_search.hpp"
#include "core/geometry.hpp"

namespace hardpack {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

double shortest_box_length(const Packing& packing) { return *std::min_element(packing.box.begin(), packing.box.end()); }

// sum_{i<j} sigma_ij^dim with sigma_ij = r_i + r_j, from the radius moments M_k = sum_i r_i^k:
// sum_{i,j} (r_i + r_j)^dim = sum_k C(dim, k) M_k M_{dim-k}, minus the i = j terms, halved.
double contact_distance_power_sum(const Packing& packing) {
  const int d = packing.dimension;
  std::vector<double> moments(d + 1, 0.0);
  double diagonal = 0;
  for (double r : packing.radii) {
    for (int k = 0; k <= d; ++k) moments[k] += std::pow(r, k);
    diagonal += std::pow(2 * r, d);
  }
  double all_ordered = 0;
  for (int k = 0; k <= d; ++k) all_ordered += boost::math::binomial_coefficient<double>(d, k) * moments[k] * moments[d - k];
  return 0.5 * (all_ordered - diagonal);
}

// Residual sum of squares and coefficients of the linear least squares fit z = z_m + gamma t.
struct LinearFit {
  double z_m, gamma, residual_squares;
};

LinearFit fit_line(const Eigen::VectorXd& t, const Eigen::VectorXd& z) {
  Eigen::MatrixXd design(t.size(), 2);
  design.col(0).setOnes();
  design.col(1) = t;
  const Eigen::Vector2d coefficients = design.colPivHouseholderQr().solve(z);
  return {coefficients[0], coefficients[1], (design * coefficients - z).squaredNorm()};
}

}  // namespace

PowerLawFit fit_coordination_power_law(std::span<const double> x, std::span<const double> z) {
  if (x.size() != z.size()) throw std::invalid_argument("power-law fit: x and z must have equal sizes");
  if (x.size() < 3) return {nan, nan, nan, nan};
  const Eigen::VectorXd excess = (Eigen::Map<const Eigen::VectorXd>(x.data(), x.size()).array() - 1).max(0.0);
  const Eigen::VectorXd zs = Eigen::Map<const Eigen::VectorXd>(z.data(), z.size());
  const auto fit_at = [&](double alpha) { return fit_line(excess.array().pow(alpha).matrix(), zs); };
  const auto residual_at = [&](double alpha) { return fit_at(alpha).residual_squares; };

  // The residual can have several minima in alpha: locate the best on a grid, then refine within
  // the neighbouring grid cells.
  constexpr double alpha_min = 0.02, alpha_max = 3.0, step = 0.02;
  double best_alpha = alpha_min, best_residual = residual_at(alpha_min);
  for (double alpha = alpha_min + step; alpha <= alpha_max + 1e-12; alpha += step) {
    const double residual = residual_at(alpha);
    if (residual < best_residual) best_alpha = alpha, best_residual = residual;
  }
  const auto [alpha, residual] = boost::math::tools::brent_find_minima(
      residual_at, std::max(alpha_min, best_alpha - step), std::min(alpha_max, best_alpha + step),
      std::numeric_limits<double>::digits / 2);
  const LinearFit line = fit_at(alpha);
  return {line.z_m, line.gamma, alpha, std::sqrt(residual / x.size())};
}

RadialDistribution compute_radial_distribution(const Packing& packing, const RadialDistributionOptions& options) {
  check_periodic_packing(packing, "radial distribution");
  const std::size_t n = packing.size();
  if (n < 2) throw std::invalid_argument("radial distribution: needs at least two particles");
  if (options.bins == 0) throw std::invalid_argument("radial distribution: bins must be positive");
  const bool contact_unit = options.distance == PairDistance::contact;
  // A pair closer than x in the chosen unit is closer than x * unit_scale.
  const double unit_scale = contact_unit ? 2 * *std::max_element(packing.radii.begin(), packing.radii.end()) : 1.0;
  const double search_limit = 0.5 * shortest_box_length(packing);
  const double unit_limit = search_limit / unit_scale;
  const double range = options.range > 0 ? options.range : unit_limit;
  if (range > unit_limit * (1 + 1e-12))
    throw std::invalid_argument("radial distribution: range must not exceed " + std::to_string(unit_limit) +
                                " (half the shortest box length), got " + std::to_string(range));

  RadialDistribution result;
  double mean_radius = 0;
  for (double r : packing.radii) mean_radius += r / n;
  result.contact_distance = contact_unit ? 1.0 : 2 * mean_radius;
  const double d = result.contact_distance;
  const double fit_range = std::min(options.fit_upper * d, unit_limit);
  const double search_range = std::max(range, fit_range);

  const std::size_t bins = options.bins;
  const double width = range / bins;
  result.counts.assign(bins, 0);
  std::vector<double> near_distances;  // pair distances below fit_range, for the fit
  const PairVisitor add_pair = [&](std::uint32_t i, std::uint32_t j, const double* separation) {
    double r = 0;
    for (int a = 0; a < packing.dimension; ++a) r += separation[a] * separation[a];
    r = std::sqrt(r);
    if (contact_unit) r /= packing.radii[i] + packing.radii[j];
    if (r < fit_range) near_distances.push_back(r);
    const auto bin = static_cast<std::size_t>(r / width);
    if (bin < bins) ++result.counts[bin];
  };
  for_each_pair_within(packing, std::min(search_range * unit_scale * (1 + 1e-12), search_limit), add_pair);

  const double scale_sum = contact_unit ? contact_distance_power_sum(packing) : 0.5 * n * (n - 1.0);
  const double pairs_per_volume = scale_sum / packing.box_volume();
  std::uint64_t cumulative = 0;
  for (std::size_t k = 0; k < bins; ++k) {
    const double lower = k * width, upper = (k + 1) * width;
    result.edges.push_back(lower);
    result.centres.push_back(lower + 0.5 * width);
    const double shell = ball_volume(packing.dimension, upper) - ball_volume(packing.dimension, lower);
    result.g.push_back(result.counts[k] / (pairs_per_volume * shell));
    cumulative += result.counts[k];
    result.coordination.push_back(2.0 * cumulative / n);
    result.coordination_density.push_back(2.0 * result.counts[k] / (n * width / d));
  }
  result.edges.push_back(range);

  // Exact Z(x) at evenly spaced x in (1, fit_upper] from the sorted pair distances.
  std::sort(near_distances.begin(), near_distances.end());
  std::vector<double> fit_x, fit_z;
  for (std::size_t k = 1; k <= options.fit_points; ++k) {
    const double x = 1 + (options.fit_upper - 1) * k / options.fit_points;
    if (x * d > fit_range * (1 + 1e-12)) break;
    const auto closer = std::lower_bound(near_distances.begin(), near_distances.end(), x * d) - near_distances.begin();
    fit_x.push_back(x);
    fit_z.push_back(2.0 * closer / n);
  }
  result.fit = fit_coordination_power_law(fit_x, fit_z);
  return result;
}

}  // namespace hardpack
