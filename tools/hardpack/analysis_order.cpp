// analyze, section "order": bond-orientational order on each neighbour definition (contacts, k
// nearest neighbours, Voronoi neighbours weighted by facet area, from the shared tessellation). 3D: Steinhardt
// q_l and normalised w_l, local and global Q6, fcc-like and hcp-like fractions, the half-height of
// the w6 distribution. 2D: the hexatic psi_6. With walls, on the inner region (--margin).
#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "analysis/bond_order.hpp"
#include "analysis_report.hpp"
#include "voronoi/voronoi_neighbours.hpp"

namespace hardpack::cli {
namespace {

// The lattice values behind the fcc-like and hcp-like windows are those of 12 neighbours; a jammed
// packing has about 6 contacts per particle, so its contact classification means little.
constexpr const char* contact_classification_warning =
    "contacts: fcc-like and hcp-like fractions on contact neighbours (about 2d per particle) compare "
    "with lattice values of 12 neighbours; read them on 'nearest' or 'voronoi'";

struct NeighbourDefinition {
  std::string name, description;
  std::function<WeightedNeighbourList()> build;  // throws std::invalid_argument when it cannot apply
};

// The empirical cumulative distribution of the finite values on `points` + 1 equally spaced values
// from their smallest to their largest: {"values", "cdf"} (empty without finite values).
nlohmann::json cumulative_distribution(std::vector<double> values, std::size_t points) {
  std::erase_if(values, [](double v) { return !std::isfinite(v); });
  std::ranges::sort(values);
  nlohmann::json out = {{"values", nlohmann::json::array()}, {"cdf", nlohmann::json::array()}};
  if (values.empty()) return out;
  const double lower = values.front(), upper = values.back();
  const std::size_t steps = lower < upper ? std::max<std::size_t>(points, 1) : 0;
  for (std::size_t k = 0; k <= steps; ++k) {
    const double x = steps == 0 ? lower : lower + (upper - lower) * static_cast<double>(k) / static_cast<double>(steps);
    const auto below = std::upper_bound(values.begin(), values.end(), x) - values.begin();
    out["values"].push_back(x);
    out["cdf"].push_back(static_cast<double>(below) / static_cast<double>(values.size()));
  }
  return out;
}

double mean_of_finite(const std::vector<double>& values) {
  double sum = 0;
  std::size_t count = 0;
  for (double v : values)
    if (std::isfinite(v)) sum += v, ++count;
  return count > 0 ? sum / count : std::nan("");
}

nlohmann::json steinhardt(const AnalysisInput& input, const WeightedNeighbourList& list, const std::string& name,
                          Table& table) {
  const BondOrderOptions options{
      .degrees = input.options.degrees, .windows = input.options.crystal_windows, .region = described_region(input)};
  const BondOrder order = compute_bond_order(input.packing, list, options);
  nlohmann::json out = {{"degrees", order.degrees}, {"global_q", order.global_q}, {"global_w", order.global_w}};
  std::vector<double> mean_q;
  for (std::size_t k = 0; k < order.degrees.size(); ++k) {
    const std::string l = std::to_string(order.degrees[k]);
    mean_q.push_back(mean_of_finite(order.q[k]));
    table.add(name + "_q" + l, order.q[k]);
    table.add(name + "_w" + l, order.w[k]);
  }
  out["mean_local_q"] = mean_q;
  if (std::find(order.degrees.begin(), order.degrees.end(), 6) != order.degrees.end()) {
    out["Q6_local"] = mean_of_finite(order.local_q(6));
    out["Q6_global"] = order.global_q[std::find(order.degrees.begin(), order.degrees.end(), 6) - order.degrees.begin()];
    const CrystalWindows& windows = options.windows;
    out["fcc_fraction"] = order.fcc_fraction;
    out["hcp_fraction"] = order.hcp_fraction;
    out["fcc_fraction_joint"] = order.fcc_fraction_joint;
    out["hcp_fraction_joint"] = order.hcp_fraction_joint;
    out["classification"] = {{"fcc_q6", windows.fcc_q6}, {"hcp_q6", windows.hcp_q6}, {"q6_tolerance", windows.q6_tolerance},
                             {"fcc_q4", windows.fcc_q4}, {"hcp_q4", windows.hcp_q4}, {"q4_tolerance", windows.q4_tolerance}};
    out["w6_half_point"] = order.w6_half_point;
    out["w6_cdf"] = cumulative_distribution(order.local_w(6), input.options.histogram_bins);
    out["q6_histogram"] = histogram_json(order.local_q(6), 0, 1, input.options.histogram_bins);
  }
  return out;
}

nlohmann::json hexatic(const AnalysisInput& input, const WeightedNeighbourList& list, const std::string& name, Table& table) {
  const HexaticOrder order = compute_hexatic_order(input.packing, list, {.region = described_region(input)});
  table.add(name + "_psi6", order.local);
  return {{"symmetry", 6},
          {"global_psi6", order.global},
          {"mean_local_psi6", mean_of_finite(order.local)},
          {"psi6_histogram", histogram_json(order.local, 0, 1, input.options.histogram_bins)}};
}

}  // namespace

SectionReport analyze_order(const AnalysisInput& input) {
  const Packing& packing = input.packing;
  const int k = input.options.nearest > 0 ? input.options.nearest : (packing.dimension == 3 ? 12 : 6);
  const std::vector<NeighbourDefinition> definitions = {
      {"contacts", "contacts at the contact tolerance", [&] { return contact_neighbours(input.network); }},
      {"nearest", "the " + std::to_string(k) + " nearest neighbours", [&] { return nearest_neighbours(packing, k); }},
      {"voronoi",
       packing.dimension == 3 ? "Voronoi neighbours weighted by facet area (Mickel et al. 2013)"
                              : "Voronoi neighbours weighted by edge length (Mickel et al. 2013)",
       [&] {
         if (!input.voronoi) throw std::invalid_argument("voronoi neighbours: " + input.voronoi_failure);
         return voronoi_neighbours(packing, *input.voronoi);
       }},
  };

  SectionReport report;
  Table table("order", true);
  for (const NeighbourDefinition& definition : definitions) {
    try {
      const WeightedNeighbourList list = definition.build();
      nlohmann::json out = packing.dimension == 3 ? steinhardt(input, list, definition.name, table)
                                                  : hexatic(input, list, definition.name, table);
      out["neighbours"] = definition.description;
      if (definition.name == "contacts" && packing.dimension == 3)
        report.warnings.push_back(contact_classification_warning);
      report.summary[definition.name] = std::move(out);
    } catch (const std::invalid_argument& e) {
      report.skipped.push_back(e.what());  // the message names the neighbour definition
    }
  }
  if (!packing.boundary.fully_periodic(packing.dimension)) {
    const std::vector<std::uint8_t> region = described_region(input);
    report.summary["inner_region"] = {{"margin_mean_diameters", input.options.margin},
                                      {"particles", std::count(region.begin(), region.end(), 1)}};
  }
  if (!table.columns.empty()) report.tables = {std::move(table)};
  return report;
}

}  // namespace hardpack::cli
