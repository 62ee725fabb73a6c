#pragma once
// Static soft-sphere packings along a schedule of packing fractions, each step minimised from the last
// one (radii scaled at a fixed box), with the contact statistics of Göncü, Durán & Luding (2010) per
// step: above jamming from an onset (jamming_onset.hpp) on a dphi grid, or any schedule, such as the
// paper's linear nu 0.5 -> 0.9 -> 0.5 with decompression. Pressure: the virial P = sum r_ij f_ij / (d V).
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "core/packing.hpp"
#include "soft/dynamical_matrix.hpp"
#include "soft/jamming_onset.hpp"

namespace hardpack::soft {

struct CompressionStep {
  double excess_packing_fraction = 0;  // dphi = phi - phi_J
  double packing_fraction = 0;
  double energy_per_particle = 0;      // in epsilon
  double pressure = 0;
  // Contacts are the overlapping pairs. The paper's single pass (fewer than d + 1 contacts: rattler):
  double all_contacts_coordination = 0;  // C^r = M / N
  double coordination = 0;               // C = M4 / N
  double backbone_coordination = 0;      // C* = M4 / N4
  double rattler_fraction = 0;           // phi_r = (N - N4) / N
  // Rattlers removed until none is left (the mechanical backbone):
  double iterative_backbone_coordination = 0;  // 2 M' / N'
  double isostatic_coordination = 0;           // 2 (d (N' - 1) + 1) / N', the backbone's z at jamming
  double iterative_rattler_fraction = 0;       // rattlers / N
  double volume_fabric_trace = 0;  // tr F_V over the one-pass non-rattlers (analysis/fabric.hpp)
  double g3_nu_coordination = 0;   // g_3 nu C (their Eq. 7, g_3 by Eq. 8 from the radii); NaN in 2D
  double bulk_modulus = 0;         // phi dP/dphi by differences with the neighbouring steps (NaN alone)
  std::size_t iterations = 0;
  double seconds = 0;
  std::optional<VibrationalSpectrum> spectrum;  // at the steps SeriesSpectra lists (dynamical_matrix.hpp)
};

// n_per_decade + 1 ... values from first to last (> 0), evenly spaced in log10: a dphi grid.
std::vector<double> logarithmic_grid(double first, double last, int per_decade);

// first, first + step, ... up to turn, then back down to last (both directions when turn > first >
// last is not asked): the paper's linear schedule, e.g. 0.5 -> 0.9 -> 0.5 by 0.01.
std::vector<double> linear_schedule(double first, double turn, double last, double step);

// Minimises `start` at each packing fraction in turn (any order, each > 0); dphi is measured from
// reference_phi (the onset's phi_J, or NaN when there is none); the vibrational spectrum at the steps
// `spectra` lists. Throws std::invalid_argument for an empty schedule, phi <= 0 or what
// check_series_spectra refuses, std::runtime_error naming phi when a step does not converge; Interrupted.
std::vector<CompressionStep> minimise_along(const Packing& start, const SoftPotential& potential,
                                            const std::vector<double>& packing_fractions, double reference_phi,
                                            const SoftMinimisationOptions& minimisation = {},
                                            const std::function<void(const CompressionStep&)>& on_step = {},
                                            const SeriesSpectra& spectra = {});

// minimise_along from the onset's packing at phi_J + dphi, phi_J its jammed end. Throws
// std::invalid_argument for a grid that is empty, not positive or not ascending.
std::vector<CompressionStep> compress_above_jamming(const JammingOnset& onset, const SoftPotential& potential,
                                                    const std::vector<double>& excess_packing_fractions,
                                                    const SoftMinimisationOptions& minimisation = {},
                                                    const std::function<void(const CompressionStep&)>& on_step = {},
                                                    const SeriesSpectra& spectra = {});

// Least-squares slope of log y against log x (all values > 0): the exponent of y ~ x^b.
double power_law_exponent(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace hardpack::soft
