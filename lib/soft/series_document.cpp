#include "soft/series_document.hpp"

#include <cmath>

#include "core/number_format.hpp"
#include "soft/dynamical_matrix_document.hpp"

namespace hardpack::soft {
namespace {

std::vector<double> row(const CompressionStep& s) {
  return {s.excess_packing_fraction, s.packing_fraction, s.energy_per_particle, s.pressure,
          s.all_contacts_coordination, s.coordination, s.backbone_coordination, s.rattler_fraction,
          s.iterative_backbone_coordination, s.isostatic_coordination, s.iterative_rattler_fraction,
          s.volume_fabric_trace, s.g3_nu_coordination, s.bulk_modulus, static_cast<double>(s.iterations), s.seconds};
}

}  // namespace

const std::vector<std::string>& series_columns() {
  static const std::vector<std::string> columns = {
      "dphi", "phi", "energy_per_particle", "pressure", "C_r", "C", "C_star", "phi_r", "z_backbone",
      "z_isostatic", "rattlers_iterative", "trace_F_V", "g3_nu_C", "bulk_modulus", "iterations", "seconds"};
  return columns;
}

nlohmann::json series_to_json(const std::vector<CompressionStep>& series) {
  nlohmann::json steps = nlohmann::json::array();
  for (const CompressionStep& step : series) {
    const std::vector<double> values = row(step);
    nlohmann::json entry = nlohmann::json::object();
    // JSON has no NaN: a value that is not a number (g3_nu_C in 2D, a lone step's modulus) is null.
    for (std::size_t k = 0; k < values.size(); ++k)
      entry[series_columns()[k]] = std::isfinite(values[k]) ? nlohmann::json(values[k]) : nlohmann::json(nullptr);
    if (step.spectrum) entry["spectrum"] = spectrum_to_json(*step.spectrum);
    steps.push_back(entry);
  }
  return {{"columns", series_columns()},
          {"units", {{"energy_per_particle", "epsilon"}, {"pressure", "epsilon / length^d"}, {"seconds", "CPU"}}},
          {"rattler_rules", {{"C, C_star, phi_r, trace_F_V", "once (fewer than d + 1 contacts)"},
                             {"z_backbone, rattlers_iterative", "iterative"}}},
          {"steps", steps}};
}

std::string series_csv(const std::vector<CompressionStep>& series) {
  std::string text;
  for (std::size_t k = 0; k < series_columns().size(); ++k) text += (k ? "," : "") + series_columns()[k];
  text += "\n";
  for (const CompressionStep& step : series) {
    const std::vector<double> values = row(step);
    for (std::size_t k = 0; k < values.size(); ++k) text += (k ? "," : "") + format_number("%.17g", values[k]);
    text += "\n";
  }
  return text;
}

}  // namespace hardpack::soft
