#pragma once
// The dynamical matrix of a static soft-sphere packing (O'Hern, Silbert, Liu & Nagel, PRE 68, 011306
// (2003)): the Hessian M = d2V / dx dx of V = sum (epsilon / alpha) (1 - r / sigma_ij)^alpha, unit
// masses, and its spectrum. Each overlapping pair image, s = x_j - x_i + shift, r = |s|, n = s / r,
// adds the d x d block
//   K = V''(r) n n^T + (V'(r) / r) (I - n n^T),   V'' = (alpha - 1) (epsilon / sigma^2) u^(alpha - 2),
//   V' / r = -(epsilon / sigma) u^(alpha - 1) / r   (u = 1 - r / sigma; negative: repulsion),
// as +K to the (i, i) and (j, j) blocks and -K to (i, j) and (j, i); a particle's overlap with its own
// image adds nothing. Rows are particle-major (d per particle), over the particles kept: all, or the
// mechanical backbone (rattlers removed iteratively, analysis/contact_network.hpp, contacts the
// overlapping pairs) with every pair that touches a rattler left out.
// Spectrum: the eigenvalues lambda (Eigen's dense SelfAdjointEigenSolver, ascending); a mode is zero
// when |lambda| <= zero_mode_tolerance lambda_max (lambda_max the largest |lambda|), negative or positive
// beyond it; frequencies omega = sqrt(lambda) of the positive modes; D(omega) their histogram on
// [0, omega_max] in equal bins, normalised so that sum D dw = 1. Units: lambda in epsilon / length^2,
// omega in (epsilon / (m length^2))^(1/2), m = 1, length the packing's.
// Dense: dN x dN doubles, twice over in the solver, so N is limited to max_dynamical_matrix_particles.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/packing.hpp"
#include "soft/soft_potential.hpp"

namespace hardpack::soft {

inline constexpr std::size_t max_dynamical_matrix_particles = 2000;

// Bytes the spectrum of an n x n dynamical matrix needs: the matrix and the solver's copy.
double dynamical_matrix_bytes(std::size_t rows);

// Throws std::invalid_argument for more than max_dynamical_matrix_particles particles, ValidationError
// (core/validation_error.hpp) when the machine has less memory than it needs, both with the memory
// the matrix would need; caller names who asks.
void check_dynamical_matrix_size(const Packing& packing, const char* caller);

// The Hessian over the particles whose `removed` flag is 0 (an empty `removed`: every particle), in
// their order. Throws what check_dynamical_matrix_size throws, std::invalid_argument for a packing or
// potential the soft system refuses or a `removed` of the wrong length, std::runtime_error for two
// coincident centres.
Eigen::MatrixXd dynamical_matrix(const Packing& packing, const SoftPotential& potential,
                                 const std::vector<std::uint8_t>& removed = {});

struct DynamicalMatrixOptions {
  bool remove_rattlers = true;        // the iterative backbone of the overlapping pairs
  double zero_mode_tolerance = 1e-10; // relative to lambda_max
  int histogram_bins = 40;            // D(omega), >= 1
};

struct VibrationalSpectrum {
  std::size_t particles = 0;           // N' in the matrix
  std::size_t rattlers = 0;            // removed (0 unless remove_rattlers)
  double zero_mode_tolerance = 0;      // relative, as asked
  std::vector<double> eigenvalues;     // d N', ascending
  std::size_t zero_modes = 0;          // |lambda| <= tolerance lambda_max
  std::size_t negative_modes = 0;      // lambda < -tolerance lambda_max: not a minimum
  std::vector<double> frequencies;     // sqrt(lambda) of the positive modes, ascending
  std::vector<double> density_edges;   // histogram_bins + 1 edges from 0 to the largest frequency
  std::vector<double> density;         // D(omega) per bin, sum D dw = 1 (empty without positive modes)
  double seconds = 0;                  // CPU time, matrix and eigenvalues
};

// Throws std::invalid_argument naming the option that is out of range.
void check_dynamical_matrix_options(const DynamicalMatrixOptions& options);

// Throws std::invalid_argument for bad options (naming them) and what dynamical_matrix throws.
VibrationalSpectrum compute_vibrational_spectrum(const Packing& packing, const SoftPotential& potential,
                                                 const DynamicalMatrixOptions& options = {});

// Spectra along a soft schedule (compression_series.hpp): after the minimisation of each listed step
// (0-based indices into the schedule).
struct SeriesSpectra {
  std::vector<std::size_t> steps;
  DynamicalMatrixOptions options;
  bool computes(std::size_t step) const;
};

// Before a schedule of `steps` steps starts: throws std::invalid_argument for a listed step beyond it,
// bad options, or a packing too large (check_dynamical_matrix_size), so that nothing is minimised in vain.
void check_series_spectra(const SeriesSpectra& spectra, std::size_t steps, const Packing& packing);

}  // namespace hardpack::soft
