#include "soft/series_fits.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

#include <Eigen/Dense>

namespace hardpack::soft {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// f(x; p), writing df/dp into gradient.
using Model = std::function<double(double x, const VectorXd& parameters, VectorXd& gradient)>;

struct LeastSquares {
  VectorXd parameters, standard_errors;
  double sum_of_squares = 0;
  bool converged = false;
};

constexpr int max_fit_iterations = 1000;
const std::string not_converged = "no convergence in " + std::to_string(max_fit_iterations) + " iterations";

// Levenberg–Marquardt with Marquardt's diagonal scaling (the header's rule).
LeastSquares levenberg_marquardt(const Model& model, const std::vector<double>& x, const std::vector<double>& y,
                                 VectorXd parameters, const std::function<bool(const VectorXd&)>& feasible) {
  const Eigen::Index n = static_cast<Eigen::Index>(x.size()), m = parameters.size();
  VectorXd gradient(m);
  const auto evaluate = [&](const VectorXd& p, VectorXd& residuals, MatrixXd& jacobian) {
    double sum = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      residuals[i] = y[i] - model(x[i], p, gradient);
      jacobian.row(i) = gradient.transpose();
      sum += residuals[i] * residuals[i];
    }
    return sum;
  };
  VectorXd residuals(n), trial_residuals(n);
  MatrixXd jacobian(n, m), trial_jacobian(n, m);
  double sum = evaluate(parameters, residuals, jacobian);
  if (!std::isfinite(sum)) throw std::runtime_error("a fit's model is not finite at its start");
  double lambda = 1e-3;
  bool converged = false;
  for (int iteration = 0; iteration < max_fit_iterations && !converged; ++iteration) {
    const MatrixXd normal = jacobian.transpose() * jacobian;
    const VectorXd downhill = jacobian.transpose() * residuals;
    bool accepted = false;
    for (; lambda < 1e16; lambda *= 10) {
      MatrixXd damped = normal;
      damped.diagonal() += lambda * normal.diagonal();
      const VectorXd step = damped.ldlt().solve(downhill);
      const VectorXd trial = parameters + step;
      if (!step.allFinite() || !feasible(trial)) continue;
      const double trial_sum = evaluate(trial, trial_residuals, trial_jacobian);
      if (!std::isfinite(trial_sum) || trial_sum > sum) continue;
      converged = (step.array().abs() <= 1e-10 * (trial.array().abs() + 1e-300)).all() || sum - trial_sum <= 1e-14 * sum;
      parameters = trial;
      residuals.swap(trial_residuals);
      jacobian.swap(trial_jacobian);
      sum = trial_sum;
      lambda = std::max(lambda / 10, 1e-12);
      accepted = true;
      break;
    }
    if (!accepted) converged = true;  // no step lowers the sum: a minimum to round-off
  }
  LeastSquares fit;
  fit.converged = converged;
  fit.parameters = parameters;
  fit.sum_of_squares = sum;
  const double variance = sum / static_cast<double>(n - m);
  const MatrixXd covariance = variance * (jacobian.transpose() * jacobian).ldlt().solve(MatrixXd::Identity(m, m));
  fit.standard_errors = covariance.diagonal().cwiseMax(0).cwiseSqrt();
  return fit;
}

FittedValue fitted(const LeastSquares& fit, Eigen::Index k) { return {fit.parameters[k], fit.standard_errors[k]}; }

double rms(const LeastSquares& fit, std::size_t points) { return std::sqrt(fit.sum_of_squares / static_cast<double>(points)); }

void check_pairs(const std::vector<double>& x, const std::vector<double>& y, std::size_t parameters, const std::string& name) {
  if (x.size() != y.size()) throw std::invalid_argument(name + " fit: x and y differ in length");
  if (x.size() <= parameters)
    throw std::invalid_argument(name + " fit: needs more than " + std::to_string(parameters) + " points, got " +
                                std::to_string(x.size()));
  for (std::size_t k = 0; k < x.size(); ++k)
    if (!std::isfinite(x[k]) || !std::isfinite(y[k])) throw std::invalid_argument(name + " fit: values must be finite");
}

nlohmann::json value_json(const FittedValue& v) { return {{"value", v.value}, {"standard_error", v.standard_error}}; }

}  // namespace

PowerLawFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2) throw std::invalid_argument("power-law fit: need two or more (x, y) pairs");
  const std::size_t n = x.size();
  std::vector<double> log_x(n), log_y(n);
  double mean_x = 0, mean_y = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (!(x[k] > 0) || !(y[k] > 0)) throw std::invalid_argument("power-law fit: values must be > 0");
    mean_x += (log_x[k] = std::log(x[k])) / static_cast<double>(n);
    mean_y += (log_y[k] = std::log(y[k])) / static_cast<double>(n);
  }
  double sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    sxx += (log_x[k] - mean_x) * (log_x[k] - mean_x);
    sxy += (log_x[k] - mean_x) * (log_y[k] - mean_y);
  }
  if (!(sxx > 0)) throw std::invalid_argument("power-law fit: needs two distinct x");
  const double slope = sxy / sxx, intercept = mean_y - slope * mean_x;
  double residuals = 0;
  for (std::size_t k = 0; k < n; ++k) residuals += std::pow(log_y[k] - intercept - slope * log_x[k], 2);
  const double variance = n > 2 ? residuals / static_cast<double>(n - 2) : std::numeric_limits<double>::quiet_NaN();
  const double intercept_error = std::sqrt(variance * (1.0 / static_cast<double>(n) + mean_x * mean_x / sxx));
  return {{slope, std::sqrt(variance / sxx)}, {std::exp(intercept), std::exp(intercept) * intercept_error}, n};
}

RattlerFractionFit fit_rattler_fraction(const std::vector<double>& nu, const std::vector<double>& rattler_fraction,
                                        double critical_packing_fraction) {
  check_pairs(nu, rattler_fraction, 2, "Eq. 3 (phi_r)");
  if (!(critical_packing_fraction > 0)) throw std::invalid_argument("Eq. 3 (phi_r) fit: nu_c must be > 0");
  std::vector<double> distance;
  for (const double v : nu) {
    if (v < critical_packing_fraction) throw std::invalid_argument("Eq. 3 (phi_r) fit: every nu must be >= nu_c");
    distance.push_back(v / critical_packing_fraction - 1);
  }
  // The start: log phi_r = log phi_c - phi_nu t over the points with rattlers.
  std::vector<double> t_with, log_with;
  double mean = 0;
  for (std::size_t k = 0; k < nu.size(); ++k) {
    mean += rattler_fraction[k] / static_cast<double>(nu.size());
    if (rattler_fraction[k] > 0) {
      t_with.push_back(distance[k]);
      log_with.push_back(std::log(rattler_fraction[k]));
    }
  }
  VectorXd start(2);
  start << mean, 15;
  if (t_with.size() >= 2 && *std::max_element(t_with.begin(), t_with.end()) > *std::min_element(t_with.begin(), t_with.end())) {
    double mt = 0, ml = 0, stt = 0, stl = 0;
    for (std::size_t k = 0; k < t_with.size(); ++k) mt += t_with[k] / t_with.size(), ml += log_with[k] / t_with.size();
    for (std::size_t k = 0; k < t_with.size(); ++k) stt += (t_with[k] - mt) * (t_with[k] - mt), stl += (t_with[k] - mt) * (log_with[k] - ml);
    start << std::exp(ml - stl / stt * mt), -stl / stt;
  }
  const Model model = [](double t, const VectorXd& p, VectorXd& gradient) {
    const double decay = std::exp(-p[1] * t);
    gradient << decay, -p[0] * t * decay;
    return p[0] * decay;
  };
  const LeastSquares fit = levenberg_marquardt(model, distance, rattler_fraction, start, [](const VectorXd&) { return true; });
  if (!fit.converged) throw std::runtime_error("Eq. 3 (phi_r) fit: " + not_converged);
  return {fitted(fit, 0), fitted(fit, 1), critical_packing_fraction, nu.size(), rms(fit, nu.size())};
}

CoordinationFit fit_coordination(const std::vector<double>& nu, const std::vector<double>& corrected_coordination,
                                 double nu_c_guess, std::optional<double> fixed_critical_coordination) {
  const bool fixed = fixed_critical_coordination.has_value();
  check_pairs(nu, corrected_coordination, fixed ? 3 : 4, "Eq. 4 (C*)");
  const double smallest = *std::min_element(nu.begin(), nu.end());
  if (!(smallest > 0)) throw std::invalid_argument("Eq. 4 (C*) fit: nu must be > 0");
  const double nu_c = nu_c_guess > 0 && nu_c_guess < smallest ? nu_c_guess : smallest * (1 - 1e-6);
  // Parameters: [C_1, alpha, nu_c] and, when free, C_0 last.
  const auto power = [&](double v, double alpha, double critical) { return std::pow(v / critical - 1, alpha); };
  // C_0 and C_1 at alpha 1/2 by linear least squares (C_1 alone when C_0 is fixed).
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(nu.size());
  for (std::size_t k = 0; k < nu.size(); ++k) {
    const double s = power(nu[k], 0.5, nu_c), c = corrected_coordination[k] - (fixed ? *fixed_critical_coordination : 0);
    sx += s, sy += c, sxx += s * s, sxy += s * c;
  }
  VectorXd start(fixed ? 3 : 4);
  if (fixed) {
    start << sxy / sxx, 0.5, nu_c;
  } else {
    const double c1 = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    start << c1, 0.5, nu_c, (sy - c1 * sx) / n;
  }
  const double c0 = fixed ? *fixed_critical_coordination : 0;
  // C_0 at and below nu_c: a step that jams just below the fitted nu_c (C* ~ 2d there) counts at C_0.
  const Model model = [fixed, c0](double v, const VectorXd& p, VectorXd& gradient) {
    const double t = v / p[2] - 1;
    if (t <= 0) {
      gradient[0] = gradient[1] = gradient[2] = 0;
      if (!fixed) gradient[3] = 1;
      return fixed ? c0 : p[3];
    }
    const double s = std::pow(t, p[1]);
    gradient[0] = s;
    gradient[1] = p[0] * s * std::log(t);
    gradient[2] = -p[0] * p[1] * s / t * v / (p[2] * p[2]);
    if (!fixed) gradient[3] = 1;
    return (fixed ? c0 : p[3]) + p[0] * s;
  };
  const double largest = *std::max_element(nu.begin(), nu.end());
  const auto feasible = [largest](const VectorXd& p) { return p[1] > 0 && p[2] > 0 && p[2] < largest; };
  const LeastSquares fit = levenberg_marquardt(model, nu, corrected_coordination, start, feasible);
  if (!fit.converged) throw std::runtime_error("Eq. 4 (C*) fit: " + not_converged);
  CoordinationFit result;
  result.critical_coordination = fixed ? FittedValue{c0, 0} : fitted(fit, 3);
  result.prefactor = fitted(fit, 0);
  result.exponent = fitted(fit, 1);
  result.critical_packing_fraction = fitted(fit, 2);
  result.critical_coordination_fixed = fixed;
  result.points = nu.size();
  result.rms_residual = rms(fit, nu.size());
  return result;
}

SeriesFits fit_series(const std::vector<CompressionStep>& series, const std::vector<std::size_t>& steps, int dimension,
                      double nu_c_guess) {
  SeriesFits fits;
  fits.steps = steps;
  std::vector<double> nu, corrected, rattlers, excess, pressure, excess_at, excess_coordination;
  for (const std::size_t k : steps) {
    const CompressionStep& step = series.at(k);
    nu.push_back(step.packing_fraction);
    corrected.push_back(step.backbone_coordination);
    rattlers.push_back(step.rattler_fraction);
    if (step.excess_packing_fraction > 0 && step.pressure > 0) {
      excess.push_back(step.excess_packing_fraction);
      pressure.push_back(step.pressure);
    }
    if (step.excess_packing_fraction > 0 && step.backbone_coordination > 2.0 * dimension) {
      excess_at.push_back(step.excess_packing_fraction);
      excess_coordination.push_back(step.backbone_coordination - 2.0 * dimension);
    }
  }
  const auto attempt = [](auto&& fit, auto& into, std::string& failure) {
    try {
      into = fit();
    } catch (const std::exception& error) {
      failure = error.what();
    }
  };
  attempt([&] { return fit_coordination(nu, corrected, nu_c_guess); }, fits.coordination, fits.coordination_failure);
  attempt([&] { return fit_coordination(nu, corrected, nu_c_guess, 2.0 * dimension); }, fits.isostatic_coordination,
          fits.isostatic_coordination_failure);
  if (fits.isostatic_coordination) {
    // Eq. 3 holds from nu_c on.
    const double nu_c = fits.isostatic_coordination->critical_packing_fraction.value;
    std::vector<double> above, above_rattlers;
    for (std::size_t k = 0; k < nu.size(); ++k)
      if (nu[k] >= nu_c) above.push_back(nu[k]), above_rattlers.push_back(rattlers[k]);
    attempt([&] { return fit_rattler_fraction(above, above_rattlers, nu_c); }, fits.rattler_fraction,
            fits.rattler_fraction_failure);
  }
  else
    fits.rattler_fraction_failure = "needs nu_c from the C_0 = 2d fit of Eq. 4, which failed";
  attempt([&] { return fit_power_law(excess, pressure); }, fits.pressure, fits.pressure_failure);
  attempt([&] { return fit_power_law(excess_at, excess_coordination); }, fits.excess_coordination,
          fits.excess_coordination_failure);
  return fits;
}

nlohmann::json series_fits_to_json(const SeriesFits& fits) {
  const auto coordination_json = [](const std::optional<CoordinationFit>& fit, const std::string& failure) -> nlohmann::json {
    if (!fit) return {{"failed", failure}};
    nlohmann::json c0 = value_json(fit->critical_coordination);
    if (fit->critical_coordination_fixed) c0 = {{"value", fit->critical_coordination.value}, {"fixed", true}};
    return {{"law", "C_star = C_0 + C_1 (nu / nu_c - 1)^alpha (Goncu et al. Eq. 4)"}, {"C_0", c0},
            {"C_1", value_json(fit->prefactor)}, {"alpha", value_json(fit->exponent)},
            {"nu_c", value_json(fit->critical_packing_fraction)}, {"points", fit->points}, {"rms_residual", fit->rms_residual}};
  };
  nlohmann::json document = {{"steps", fits.steps},
                             {"C_star", coordination_json(fits.coordination, fits.coordination_failure)},
                             {"C_star_isostatic", coordination_json(fits.isostatic_coordination, fits.isostatic_coordination_failure)}};
  if (const auto& fit = fits.rattler_fraction)
    document["phi_r"] = {{"law", "phi_r = phi_c exp[-phi_nu (nu / nu_c - 1)] (Goncu et al. Eq. 3), nu_c from C_star_isostatic"},
                         {"phi_c", value_json(fit->critical_fraction)}, {"phi_nu", value_json(fit->decay_rate)},
                         {"nu_c", fit->critical_packing_fraction}, {"points", fit->points}, {"rms_residual", fit->rms_residual}};
  else
    document["phi_r"] = {{"failed", fits.rattler_fraction_failure}};
  if (const auto& fit = fits.pressure)
    document["pressure"] = {{"law", "pressure = A dphi^b (least squares in log-log, dphi > 0)"}, {"b", value_json(fit->exponent)},
                            {"A", value_json(fit->prefactor)}, {"points", fit->points}};
  else
    document["pressure"] = {{"failed", fits.pressure_failure}};
  if (const auto& fit = fits.excess_coordination)
    document["C_star_excess"] = {{"law", "C_star - 2d = A dphi^a (least squares in log-log, dphi > 0, C_star > 2d)"},
                                 {"a", value_json(fit->exponent)}, {"A", value_json(fit->prefactor)}, {"points", fit->points}};
  else
    document["C_star_excess"] = {{"failed", fits.excess_coordination_failure}};
  return document;
}

}  // namespace hardpack::soft
