#pragma once
// Fits of a soft schedule (compression_series.hpp) to the laws of Göncü, Durán & Luding (2010) and
// O'Hern et al. (2003), by least squares with standard errors:
//   Eq. 3  phi_r(nu) = phi_c exp[-phi_nu (nu / nu_c - 1)], nu_c given (the paper: "by other means");
//   Eq. 4  C*(nu) = C_0 + C_1 (nu / nu_c - 1)^alpha above nu_c, C_0 at and below it; nu_c free (below
//          the largest fitted nu), C_0 free or fixed;
//   p = A dphi^b, a straight line in log p against log dphi.
// Nonlinear fits: Levenberg–Marquardt on the residuals y - f(x), analytic derivatives, from the starts
// named below; converged when an accepted step changes no parameter by more than 1e-10 of itself or
// lowers the sum of squares by less than 1e-14 of it, or when no step lowers it (a minimum to round-off). Standard errors: the square roots of the
// diagonal of s^2 (J^T J)^-1 at the minimum, s^2 = (sum of squared residuals) / (n - parameters), the
// usual asymptotic ones, conditional on what is fixed.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "soft/compression_series.hpp"

namespace hardpack::soft {

struct FittedValue {
  double value = 0;
  double standard_error = 0;
};

struct PowerLawFit {
  FittedValue exponent, prefactor;  // y = prefactor x^exponent; the prefactor's error by propagation
  std::size_t points = 0;
};

struct RattlerFractionFit {          // Eq. 3
  FittedValue critical_fraction;     // phi_c
  FittedValue decay_rate;            // phi_nu
  double critical_packing_fraction = 0;  // nu_c, as given
  std::size_t points = 0;
  double rms_residual = 0;
};

struct CoordinationFit {             // Eq. 4
  FittedValue critical_coordination;      // C_0 (standard error 0 when fixed)
  FittedValue prefactor;                  // C_1
  FittedValue exponent;                   // alpha
  FittedValue critical_packing_fraction;  // nu_c
  bool critical_coordination_fixed = false;
  std::size_t points = 0;
  double rms_residual = 0;
};

// The least-squares line of log y on log x (all values > 0, two or more points; the errors need three).
// Throws std::invalid_argument otherwise.
PowerLawFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y);

// Eq. 3 at a given nu_c: start from the line of log phi_r on nu / nu_c - 1 through the points with
// phi_r > 0 (phi_nu 15 and the mean if fewer than two), then least squares on phi_r itself (points with
// no rattler count). Needs three or more points with nu >= nu_c; throws std::invalid_argument
// otherwise, std::runtime_error if the iteration does not converge.
RattlerFractionFit fit_rattler_fraction(const std::vector<double>& nu, const std::vector<double>& rattler_fraction,
                                        double critical_packing_fraction);

// Eq. 4: start at nu_c = nu_c_guess (moved to just below the smallest nu if not below it), alpha 1/2,
// and C_0, C_1 by linear least squares there; nu_c stays below the largest nu and alpha > 0. Points at
// or below nu_c count at C_0: a series whose first steps sit at the onset (C* within a few contacts
// of 2d, on either side) puts nu_c among them, where a model without that floor could only run nu_c
// onto the first point. With fixed_critical_coordination, C_0 is that value. Needs more points than
// free parameters; throws std::invalid_argument otherwise, std::runtime_error if the iteration does
// not converge.
CoordinationFit fit_coordination(const std::vector<double>& nu, const std::vector<double>& corrected_coordination,
                                 double nu_c_guess, std::optional<double> fixed_critical_coordination = std::nullopt);

// The fits of a series over the chosen steps (indices into it): Eq. 4 to C* with C_0 free and with
// C_0 = 2d, Eq. 3 to phi_r at the nu_c of the C_0 = 2d fit (the steps from it on), p against dphi over the chosen steps
// with dphi > 0 and p > 0, and C* - 2d against dphi (O'Hern et al.'s form, nu_c = phi_J) over those
// with dphi > 0 and C* > 2d. A fit that cannot be made holds its reason instead.
struct SeriesFits {
  std::vector<std::size_t> steps;
  std::optional<CoordinationFit> coordination, isostatic_coordination;
  std::optional<RattlerFractionFit> rattler_fraction;
  std::optional<PowerLawFit> pressure, excess_coordination;
  std::string coordination_failure, isostatic_coordination_failure, rattler_fraction_failure, pressure_failure,
      excess_coordination_failure;
};

SeriesFits fit_series(const std::vector<CompressionStep>& series, const std::vector<std::size_t>& steps, int dimension,
                      double nu_c_guess);

// {"steps": [...], "C_star": {...}, "C_star_isostatic": {...}, "phi_r": {...}, "pressure": {...},
// "C_star_excess": {...}}, each
// fit with its values and standard errors ({"value": v, "standard_error": e}), or {"failed": reason}.
nlohmann::json series_fits_to_json(const SeriesFits& fits);

}  // namespace hardpack::soft
