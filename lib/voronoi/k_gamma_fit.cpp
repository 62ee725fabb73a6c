#include "voronoi/k_gamma_fit.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <boost/math/distributions/gamma.hpp>

namespace hardpack {

double smallest_possible_cell(int dimension, double radius) {
  if (dimension == 2) return 2 * std::sqrt(3.0) * radius * radius;
  // Regular dodecahedron of inradius r: edge a = 2 r / sqrt(5/2 + 11/(2 sqrt 5)), volume (15 + 7 sqrt 5) a^3 / 4.
  const double edge = 2 * radius / std::sqrt(2.5 + 5.5 / std::sqrt(5.0));
  return (15 + 7 * std::sqrt(5.0)) / 4 * edge * edge * edge;
}

KGammaResult fit_k_gamma(const std::vector<double>& volumes, double minimum_volume) {
  if (volumes.size() < 2) throw std::invalid_argument("k-Gamma fit: needs at least two volumes");
  KGammaResult fit;
  fit.cells = volumes.size();
  fit.minimum_volume = minimum_volume;
  const double n = static_cast<double>(volumes.size());
  const double lowest_accepted = minimum_volume - k_gamma_minimum_tolerance * std::abs(minimum_volume);
  std::vector<double> clamped(volumes.size());
  for (std::size_t i = 0; i < volumes.size(); ++i) {
    if (!(volumes[i] >= lowest_accepted)) {
      std::ostringstream message;
      message << std::setprecision(17) << "k-Gamma fit: volume " << volumes[i] << " (entry " << i
              << ") lies below W_min = " << minimum_volume << " by more than the relative round-off tolerance "
              << k_gamma_minimum_tolerance;
      throw std::invalid_argument(message.str());
    }
    clamped[i] = std::max(volumes[i], minimum_volume);
    fit.mean_volume += clamped[i] / n;
  }
  for (double w : clamped) fit.volume_variance += (w - fit.mean_volume) * (w - fit.mean_volume) / (n - 1);
  const double excess = fit.mean_volume - minimum_volume;
  // Volumes equal to round-off (a lattice) have no spread: k is infinite rather than 1e26, and the
  // scale, var / excess, is 0 (it would be 0 / 0 for a lattice of smallest possible cells).
  const bool equal = std::sqrt(fit.volume_variance) <= 1e-12 * std::abs(fit.mean_volume);
  fit.k = equal ? std::numeric_limits<double>::infinity() : excess * excess / fit.volume_variance;
  fit.k_error = std::sqrt(2 * fit.k * (fit.k + 1) / n);
  fit.scale = equal ? 0.0 : fit.volume_variance / excess;
  return fit;
}

double k_gamma_density(const KGammaResult& fit, double volume) {
  if (volume <= fit.minimum_volume) return 0;
  return boost::math::pdf(boost::math::gamma_distribution<double>(fit.k, fit.scale), volume - fit.minimum_volume);
}

const KGammaResult& KGammaFit::compute(const Packing& packing, const VoronoiResult& voronoi,
                                       std::span<const std::uint8_t> cells) {
  if (voronoi.volume.size() != packing.size() || !(cells.empty() || cells.size() == packing.size()))
    throw std::invalid_argument("k-Gamma fit: the tessellation is not of this packing");
  std::vector<double> volumes;
  for (std::size_t i = 0; i < packing.size(); ++i)
    if (voronoi.volume[i] > 0 && (cells.empty() || cells[i])) volumes.push_back(voronoi.volume[i]);
  if (volumes.empty()) throw std::invalid_argument("k-Gamma fit: no cells");
  double minimum = options_.given_minimum;
  if (options_.minimum == KGammaOptions::Minimum::sample_minimum) {
    minimum = *std::min_element(volumes.begin(), volumes.end());
  } else if (options_.minimum == KGammaOptions::Minimum::smallest_possible_cell) {
    const auto [smallest, largest] = std::minmax_element(packing.radii.begin(), packing.radii.end());
    if (*largest - *smallest > 1e-12 * *largest)
      throw std::invalid_argument("k-Gamma fit: the smallest possible cell needs equal radii; give W_min instead");
    minimum = smallest_possible_cell(packing.dimension, *largest);
  }
  result_ = fit_k_gamma(volumes, minimum);
  return result_;
}

}  // namespace hardpack
