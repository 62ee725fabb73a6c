// analyze, section "shapes" (packings of ellipses, spherocylinders or dimers; the other sections assume
// spheres): contacts along the true surfaces within the contact tolerance (analysis/shape_contacts.hpp),
// rattlers (fewer than d_f + 1 contacts, removed iteratively), the backbone's mean coordination z
// against the isostatic 2 d_f, P(z), phi, and the nematic order S with its director
// (analysis/nematic_order.hpp).
#include <cmath>
#include <numeric>

#include "analysis/backbone_count.hpp"
#include "analysis/coordination_statistics.hpp"
#include "analysis/nematic_order.hpp"
#include "analysis_report.hpp"

namespace hardpack::cli {

SectionReport analyze_shapes(const AnalysisInput& input) {
  const Packing& packing = input.packing;
  if (packing.shape.is_sphere()) throw SectionSkipped("the packing's particles are spheres (the other sections describe them)");
  const ContactNetwork& network = input.network;
  const int d = packing.dimension, freedom = degrees_of_freedom(packing.shape, d);
  const CoordinationStatistics s = compute_coordination_statistics(packing, network, {.rattlers = RattlerRule::iterative});
  NematicOrder nematic;
  nematic.compute(packing);

  std::vector<double> z(s.contact_distribution.size());
  std::iota(z.begin(), z.end(), 0.0);
  const long excess = excess_contacts(network.backbone_contacts, network.isostatic_contacts);
  const auto finite_or_null = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  SectionReport report;
  report.summary = {
      {"shape", {{"type", shape_kind_name(packing.shape.kind)}, {"aspect", packing.shape.aspect}}},
      {"contact_tolerance", network.gap_tolerance},
      {"packing_fraction", packing.packing_fraction()},
      {"backbone_packing_fraction", s.backbone_packing_fraction},
      {"degrees_of_freedom", freedom},
      {"isostatic_coordination", 2 * freedom},
      {"particles", packing.size()},
      {"contacts", network.contacts.size()},
      {"mean_coordination", finite_or_null(network.mean_coordination)},
      {"rattler_rule", rattler_rule_name(RattlerRule::iterative)},
      {"rattlers", network.rattlers},
      {"rattler_fraction", finite_or_null(s.rattler_fraction)},
      {"backbone_particles", network.backbone_particles},
      {"backbone_contacts", network.backbone_contacts},
      {"backbone_coordination", finite_or_null(network.backbone_coordination)},
      {"isostatic",
       {{"required", network.isostatic_contacts},
        {"excess_contacts", excess},
        {"backbone", backbone_stability(network.backbone_particles, excess)}}},
      {"P_z", {{"z", z}, {"all", s.contact_distribution}, {"backbone", s.backbone_contact_distribution}}},
      {"nematic",
       {{"S", finite_or_null(nematic.order())},
        {"director", nematic.director()},
        {"Q", nematic.tensor()},
        {"eigenvalues", nematic.eigenvalues()}}}};

  Table particles("shapes", true);
  particles.add("radius", packing.radii);
  particles.add("contacts", as_doubles(network.coordination));
  particles.add("rattler", as_doubles(network.rattler));
  const char* axis_names[] = {"axis_x", "axis_y", "axis_z"};
  for (int a = 0; a < d; ++a) {
    std::vector<double> column(packing.size());
    for (std::size_t i = 0; i < packing.size(); ++i) column[i] = nematic.axes()[i * d + a];
    particles.add(axis_names[a], std::move(column));
  }
  report.tables.push_back(std::move(particles));
  return report;
}

}  // namespace hardpack::cli
