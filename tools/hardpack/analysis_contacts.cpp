// analyze, section "contacts": contact network, rattlers, coordination, P(z), isostaticity, C(r), and
// (3D) the compacity c_s and the C(r) it predicts (Göncü, Durán and Luding 2010, Eqs. 5-6).
#include <numeric>

#include "analysis/coordination_statistics.hpp"
#include "analysis/packing_metrics.hpp"
#include "analysis_report.hpp"

namespace hardpack::cli {

SectionReport analyze_contacts(const AnalysisInput& input) {
  const Packing& packing = input.packing;
  const ContactNetwork& network = input.network;
  const CoordinationStatistics s =
      compute_coordination_statistics(packing, network, {.size_classes = input.options.size_classes,
                                                         .rattlers = input.options.rattlers});

  std::vector<double> z(s.contact_distribution.size());
  std::iota(z.begin(), z.end(), 0.0);
  double class_sum = 0;  // sum_r n_r C(r) / N, which must give C back
  for (std::size_t k = 0; k < s.class_count.size(); ++k) class_sum += s.class_count[k] * s.class_coordination[k] / s.particles;

  // Isostaticity is a property of the mechanical backbone: always with rattlers removed iteratively.
  nlohmann::json isostatic = isostaticity_to_json(network, packing.dimension, !packing.boundary.fully_periodic(packing.dimension));
  isostatic["rattler_rule"] = rattler_rule_name(RattlerRule::iterative);
  SectionReport report;
  report.summary = {
      {"contact_tolerance", network.gap_tolerance},
      {"particles", s.particles},
      {"contacts", network.contacts.size()},
      {"rattler_rule", rattler_rule_name(s.rattler_rule)},
      {"rattlers", s.particles - s.backbone_particles},
      {"contact_ends_M", s.contact_ends},
      {"backbone_contact_ends_M4", s.backbone_contact_ends},
      {"backbone_particles_N4", s.backbone_particles},
      {"C_r", s.all_contacts_coordination},
      {"C", s.coordination},
      {"C_star", s.backbone_coordination},
      {"rattler_fraction", s.rattler_fraction},
      {"nu", s.packing_fraction},
      {"nu_star", s.backbone_packing_fraction},
      {"nu_r", s.rattler_packing_fraction},
      // Isostaticity is a property of the mechanical backbone: always with rattlers removed iteratively.
      {"isostatic", isostatic},
      {"P_z", {{"z", z}, {"all", s.contact_distribution}, {"backbone", s.backbone_contact_distribution}}},
      {"size_classes",
       {{"radius_lower", s.class_lower},
        {"radius_upper", s.class_upper},
        {"count", s.class_count},
        {"C", s.class_coordination},
        {"C_star", s.class_backbone_coordination},
        {"rattler_fraction", s.class_rattler_fraction},
        {"sum_n_C_over_N", class_sum}}},
  };

  Table particles("contacts", true);
  particles.add("radius", packing.radii);
  particles.add("contacts", as_doubles(network.coordination));
  particles.add("backbone_contacts", as_doubles(s.backbone_contacts));
  particles.add("rattler", as_doubles(s.rattler));
  Table distribution("contact_distribution");
  distribution.add("z", z);
  distribution.add("P_all", s.contact_distribution);
  distribution.add("P_backbone", s.backbone_contact_distribution);
  Table classes("size_classes");
  classes.add("radius_lower", s.class_lower);
  classes.add("radius_upper", s.class_upper);
  classes.add("count", as_doubles(s.class_count));
  classes.add("C", s.class_coordination);
  classes.add("C_star", s.class_backbone_coordination);
  classes.add("rattler_fraction", s.class_rattler_fraction);
  if (packing.dimension == 3) {  // Göncü et al. Eqs. 5-6
    report.summary["compacity"] = {{"c_s_C", s.compacity}, {"c_s_C_star", s.backbone_compacity}};
    nlohmann::json& by_class = report.summary["size_classes"];
    by_class["r_over_mean_r"] = s.class_mean_relative_radius;
    by_class["C_predicted"] = s.class_predicted_coordination;
    by_class["C_star_predicted"] = s.class_predicted_backbone_coordination;
    by_class["compacity"] = s.class_compacity;
    by_class["compacity_star"] = s.class_backbone_compacity;
    classes.add("r_over_mean_r", s.class_mean_relative_radius);
    classes.add("C_predicted", s.class_predicted_coordination);
    classes.add("C_star_predicted", s.class_predicted_backbone_coordination);
    classes.add("compacity", s.class_compacity);
    classes.add("compacity_star", s.class_backbone_compacity);
  }
  report.tables = {std::move(particles), std::move(distribution), std::move(classes)};
  return report;
}

}  // namespace hardpack::cli
