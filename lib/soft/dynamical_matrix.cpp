#include "soft/dynamical_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

#include "analysis/contact_network.hpp"
#include "analysis/pair_search.hpp"
#include "core/cpu_time.hpp"
#include "core/memory_limit.hpp"
#include "soft/soft_system.hpp"

namespace hardpack::soft {

double dynamical_matrix_bytes(std::size_t rows) {
  const double n = static_cast<double>(rows);
  return 2 * n * n * sizeof(double);
}

void check_dynamical_matrix_size(const Packing& packing, const char* caller) {
  const std::size_t rows = packing.size() * static_cast<std::size_t>(packing.dimension);
  if (packing.size() > max_dynamical_matrix_particles) {
    char needed[160];
    std::snprintf(needed, sizeof needed, "%zu x %zu doubles, twice over: %.3g GB", rows, rows,
                  dynamical_matrix_bytes(rows) / 1e9);
    throw std::invalid_argument(std::string(caller) + ": the dense dynamical matrix is limited to " +
                                std::to_string(max_dynamical_matrix_particles) + " particles, got " +
                                std::to_string(packing.size()) + " (it would need " + needed + ")");
  }
  require_memory_for(std::string(caller) + ": dynamical matrix", packing.size(),
                     packing.size() ? dynamical_matrix_bytes(rows) / static_cast<double>(packing.size()) : 0);
}

Eigen::MatrixXd dynamical_matrix(const Packing& packing, const SoftPotential& potential,
                                 const std::vector<std::uint8_t>& removed) {
  check_dynamical_matrix_size(packing, "dynamical matrix");
  // The matrix holds the pair terms only: a wall's stiffness is not in it yet.
  check_periodic_packing(packing, "dynamical matrix");
  if (!removed.empty() && removed.size() != packing.size())
    throw std::invalid_argument("dynamical matrix: " + std::to_string(removed.size()) + " removal flags for " +
                                std::to_string(packing.size()) + " particles");
  const int d = packing.dimension;
  // Only the pairs overlapping now count: any skin gives them; a small one keeps the list short.
  SoftSystem system(packing, potential, 1e-3 * packing.mean_diameter());
  std::vector<Eigen::Index> row(packing.size(), -1);
  Eigen::Index kept = 0;
  for (std::size_t i = 0; i < packing.size(); ++i)
    if (removed.empty() || !removed[i]) row[i] = d * kept++;
  Eigen::MatrixXd matrix = Eigen::MatrixXd::Zero(d * kept, d * kept);
  for (const OverlappingPair& pair : system.overlapping_pairs(packing.positions)) {
    if (pair.i == pair.j || row[pair.i] < 0 || row[pair.j] < 0) continue;
    if (pair.r == 0)
      throw std::runtime_error("dynamical matrix: particles " + std::to_string(pair.i) + " and " +
                               std::to_string(pair.j) + " have coincident centres (no direction)");
    const double overlap = 1 - pair.r / pair.sigma;
    const double radial = pair_radial_stiffness(potential, overlap, pair.sigma);
    const double tangential = -pair_interaction(potential, overlap, 1 / pair.sigma).force / pair.r;  // V' / r
    const Eigen::Index i = row[pair.i], j = row[pair.j];
    for (int a = 0; a < d; ++a)
      for (int b = 0; b < d; ++b) {
        const double entry = (a == b ? tangential : 0) +
                             (radial - tangential) * pair.separation[a] * pair.separation[b] / (pair.r * pair.r);
        matrix(i + a, i + b) += entry;
        matrix(j + a, j + b) += entry;
        matrix(i + a, j + b) -= entry;
        matrix(j + a, i + b) -= entry;
      }
  }
  return matrix;
}

void check_dynamical_matrix_options(const DynamicalMatrixOptions& options) {
  if (!(options.zero_mode_tolerance >= 0) || !(options.zero_mode_tolerance < 1))
    throw std::invalid_argument("vibrational spectrum: zero_mode_tolerance must be in [0, 1)");
  if (options.histogram_bins < 1) throw std::invalid_argument("vibrational spectrum: histogram_bins must be >= 1");
}

VibrationalSpectrum compute_vibrational_spectrum(const Packing& packing, const SoftPotential& potential,
                                                 const DynamicalMatrixOptions& options) {
  check_dynamical_matrix_options(options);
  const double started = thread_cpu_seconds();
  VibrationalSpectrum spectrum;
  spectrum.zero_mode_tolerance = options.zero_mode_tolerance;
  std::vector<std::uint8_t> removed;
  if (options.remove_rattlers) {
    ContactNetworkOptions overlapping;
    overlapping.gap_tolerance = 0;
    const ContactNetwork network = compute_contact_network(packing, overlapping);
    removed = network.rattler;
    spectrum.rattlers = network.rattlers;
  }
  spectrum.particles = packing.size() - spectrum.rattlers;

  Eigen::MatrixXd matrix = dynamical_matrix(packing, potential, removed);
  if (matrix.size() > 0) {  // Eigen's solver does not take an empty matrix (every particle a rattler)
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(matrix, Eigen::EigenvaluesOnly);
    if (solver.info() != Eigen::Success) throw std::runtime_error("vibrational spectrum: the eigensolver did not converge");
    const Eigen::VectorXd& values = solver.eigenvalues();
    spectrum.eigenvalues.assign(values.data(), values.data() + values.size());
  }
  double largest = 0;
  for (const double lambda : spectrum.eigenvalues) largest = std::max(largest, std::abs(lambda));
  const double zero = options.zero_mode_tolerance * largest;
  for (const double lambda : spectrum.eigenvalues) {
    if (lambda < -zero)
      ++spectrum.negative_modes;
    else if (lambda <= zero)
      ++spectrum.zero_modes;
    else
      spectrum.frequencies.push_back(std::sqrt(lambda));
  }

  if (!spectrum.frequencies.empty()) {
    const double top = spectrum.frequencies.back(), width = top / options.histogram_bins;
    for (int k = 0; k <= options.histogram_bins; ++k) spectrum.density_edges.push_back(k == options.histogram_bins ? top : k * width);
    spectrum.density.assign(options.histogram_bins, 0.0);
    for (const double omega : spectrum.frequencies)
      spectrum.density[std::min<std::size_t>(static_cast<std::size_t>(omega / width), options.histogram_bins - 1)] += 1;
    for (double& weight : spectrum.density) weight /= static_cast<double>(spectrum.frequencies.size()) * width;
  }
  spectrum.seconds = thread_cpu_seconds() - started;
  return spectrum;
}

bool SeriesSpectra::computes(std::size_t step) const {
  return std::find(steps.begin(), steps.end(), step) != steps.end();
}

void check_series_spectra(const SeriesSpectra& spectra, std::size_t steps, const Packing& packing) {
  if (spectra.steps.empty()) return;
  for (const std::size_t step : spectra.steps)
    if (step >= steps)
      throw std::invalid_argument("soft schedule: spectrum at step " + std::to_string(step) + ", but the schedule has " +
                                  std::to_string(steps) + " steps (0-based)");
  check_dynamical_matrix_options(spectra.options);
  check_dynamical_matrix_size(packing, "soft schedule");
}

}  // namespace hardpack::soft
