#include "soft/compression_series.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "analysis/contact_network.hpp"
#include "analysis/coordination_statistics.hpp"
#include "analysis/fabric.hpp"
#include "analysis/fabric_size_factor.hpp"

namespace hardpack::soft {

std::vector<double> logarithmic_grid(double first, double last, int per_decade) {
  if (!(first > 0) || !(last >= first) || per_decade < 1 || !std::isfinite(last))
    throw std::invalid_argument("logarithmic grid: need 0 < first <= last and per_decade >= 1");
  const double decades = std::log10(last / first);
  const int steps = static_cast<int>(std::ceil(decades * per_decade - 1e-9));
  std::vector<double> grid;
  for (int k = 0; k <= steps; ++k) grid.push_back(k == steps ? last : first * std::pow(10.0, k / double(per_decade)));
  return grid;
}

std::vector<double> linear_schedule(double first, double turn, double last, double step) {
  if (!(first > 0) || !(turn >= first) || !(last > 0) || !(last <= turn) || !(step > 0) || !std::isfinite(turn))
    throw std::invalid_argument("linear schedule: need 0 < first <= turn, 0 < last <= turn and step > 0");
  std::vector<double> schedule;
  const long up = std::lround((turn - first) / step), down = std::lround((turn - last) / step);
  for (long k = 0; k <= up; ++k) schedule.push_back(k == up ? turn : first + k * step);
  for (long k = 1; k <= down; ++k) schedule.push_back(k == down ? last : turn - k * step);
  return schedule;
}

std::vector<CompressionStep> minimise_along(const Packing& start, const SoftPotential& potential,
                                            const std::vector<double>& packing_fractions, double reference_phi,
                                            const SoftMinimisationOptions& minimisation,
                                            const std::function<void(const CompressionStep&)>& on_step,
                                            const SeriesSpectra& spectra) {
  if (packing_fractions.empty()) throw std::invalid_argument("soft schedule: no packing fractions");
  for (const double phi : packing_fractions)
    if (!(phi > 0) || !std::isfinite(phi)) throw std::invalid_argument("soft schedule: packing fractions must be > 0");
  check_series_spectra(spectra, packing_fractions.size(), start);
  Packing packing = start;
  std::vector<CompressionStep> series;
  ContactNetworkOptions overlapping;
  overlapping.gap_tolerance = 0;
  const double g3 = packing.dimension == 3 ? g3_definition(packing.radii) : std::numeric_limits<double>::quiet_NaN();
  for (const double phi : packing_fractions) {
    set_packing_fraction(packing, phi);
    const SoftMinimisation result = minimise_soft(packing, potential, minimisation);
    if (!result.converged()) {
      std::ostringstream message;
      message.precision(10);
      message << "soft schedule: the minimisation at phi = " << phi << " did not converge ("
              << fire_outcome_name(result.outcome) << " after " << result.iterations << " iterations, largest force "
              << result.max_force << " F_0)";
      throw std::runtime_error(message.str());
    }
    const ContactNetwork network = compute_contact_network(packing, overlapping);
    const CoordinationStatistics once = compute_coordination_statistics(packing, network);
    const RattlerClassification rattlers = classify_rattlers(packing, network, RattlerRule::once);
    FabricOptions fabric_options;
    fabric_options.rattlers = &rattlers;
    CompressionStep step;
    step.excess_packing_fraction = phi - reference_phi;
    step.packing_fraction = packing.packing_fraction();
    step.energy_per_particle = result.energy_per_particle;
    step.pressure = result.pressure;
    step.all_contacts_coordination = once.all_contacts_coordination;
    step.coordination = once.coordination;
    step.backbone_coordination = once.backbone_coordination;
    step.rattler_fraction = once.rattler_fraction;
    step.iterative_backbone_coordination = network.backbone_coordination;
    step.isostatic_coordination =
        2.0 * static_cast<double>(network.isostatic_contacts) / static_cast<double>(network.backbone_particles);
    step.iterative_rattler_fraction = static_cast<double>(network.rattlers) / static_cast<double>(packing.size());
    step.volume_fabric_trace = compute_fabric(packing, network, fabric_options).volume_trace;
    step.g3_nu_coordination = g3 * step.packing_fraction * step.coordination;
    step.iterations = result.iterations;
    step.seconds = result.seconds;
    if (spectra.computes(series.size())) step.spectrum = compute_vibrational_spectrum(packing, potential, spectra.options);
    series.push_back(step);
    if (on_step) on_step(step);
  }
  // phi dP/dphi: central differences inside, one-sided at the ends.
  for (std::size_t k = 0; k < series.size(); ++k) {
    const std::size_t before = k > 0 ? k - 1 : k, after = k + 1 < series.size() ? k + 1 : k;
    const double dphi = series[after].packing_fraction - series[before].packing_fraction;
    series[k].bulk_modulus = dphi != 0 ? series[k].packing_fraction * (series[after].pressure - series[before].pressure) / dphi
                                       : std::numeric_limits<double>::quiet_NaN();
  }
  return series;
}

std::vector<CompressionStep> compress_above_jamming(const JammingOnset& onset, const SoftPotential& potential,
                                                    const std::vector<double>& excess_packing_fractions,
                                                    const SoftMinimisationOptions& minimisation,
                                                    const std::function<void(const CompressionStep&)>& on_step,
                                                    const SeriesSpectra& spectra) {
  if (excess_packing_fractions.empty()) throw std::invalid_argument("compression series: no dphi steps");
  for (std::size_t k = 0; k < excess_packing_fractions.size(); ++k)
    if (!(excess_packing_fractions[k] > 0) || (k > 0 && !(excess_packing_fractions[k] > excess_packing_fractions[k - 1])))
      throw std::invalid_argument("compression series: dphi steps must be > 0 and ascending");
  const double phi_j = onset.jammed_packing_fraction;
  std::vector<double> schedule;
  for (const double excess : excess_packing_fractions) schedule.push_back(phi_j + excess);
  return minimise_along(onset.packing, potential, schedule, phi_j, minimisation, on_step, spectra);
}

double power_law_exponent(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2) throw std::invalid_argument("power-law fit: need two or more (x, y) pairs");
  double mx = 0, my = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (!(x[k] > 0) || !(y[k] > 0)) throw std::invalid_argument("power-law fit: values must be > 0");
    mx += std::log(x[k]);
    my += std::log(y[k]);
  }
  mx /= x.size();
  my /= y.size();
  double sxy = 0, sxx = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxy += (std::log(x[k]) - mx) * (std::log(y[k]) - my);
    sxx += (std::log(x[k]) - mx) * (std::log(x[k]) - mx);
  }
  return sxy / sxx;
}

}  // namespace hardpack::soft
