// analyze, section "fabric": the fabric tensors of the contact ends counted under --rattlers, and the
// trace relation tr F_V = g_3 nu C of Göncü, Durán and Luding (2010, Eq. 7), with g_3 from the radii by
// its definition (their Eq. 8) and by its moment approximation (their Eq. 9). tr F_V / (nu C) is
// reported beside them: it is the measured g_3, so tr F_V = (tr F_V / (nu C)) nu C is an identity.
#include <cmath>
#include <vector>

#include "analysis/fabric.hpp"
#include "analysis/fabric_size_factor.hpp"
#include "analysis_report.hpp"

namespace hardpack::cli {

SectionReport analyze_fabric(const AnalysisInput& input) {
  const Packing& packing = input.packing;
  // Rattlers carry no force: the tensors are those of the contact ends counted in M4 (--rattlers).
  const RattlerClassification rattlers = classify_rattlers(packing, input.network, input.options.rattlers);
  const Fabric fabric = compute_fabric(packing, input.network, {.rattlers = &rattlers});
  const double nu = packing.packing_fraction();
  const double c = fabric.contact_ends / packing.size();  // C = M4 / N
  std::vector<double> backbone_radii;
  for (std::size_t p = 0; p < packing.size(); ++p)
    if (!rattlers.rattler[p]) backbone_radii.push_back(packing.radii[p]);

  SectionReport report;
  nlohmann::json& s = report.summary;
  s = {{"volume_fabric", fabric.volume_tensor},
       {"trace_F_V", fabric.volume_trace},
       {"number_fabric", fabric.number_tensor},
       {"number_fabric_eigenvalues", fabric.eigenvalues},
       {"trace_F", fabric.number_trace},
       {"rattler_rule", rattler_rule_name(rattlers.rule)},
       {"nu", nu},
       {"C", c},
       {"trace_F_V_over_nu_C", fabric.volume_trace / (nu * c)}};
  nlohmann::json backbone = {{"nu_star", fabric.packing_fraction},
                             {"C_star", fabric.mean_coordination},
                             {"trace_F_V_over_nu_star_C_star", fabric.size_factor}};
  if (packing.dimension != 3) {
    report.skipped.push_back("g3: Göncü et al. (2010) Eqs. 8-9 are for spheres (3D)");
    s["backbone"] = backbone;
    return report;
  }
  const double definition = g3_definition(packing.radii), moments = g3_moments(packing.radii);
  s["g3_definition"] = definition;
  s["g3_moments"] = moments;
  s["g3_definition_nu_C"] = definition * nu * c;  // Eq. 7's tr F_V
  s["g3_moments_nu_C"] = moments * nu * c;
  s["relative_difference_definition"] = fabric.volume_trace / (definition * nu * c) - 1;
  s["relative_difference_moments"] = fabric.volume_trace / (moments * nu * c) - 1;
  // The same radius averages over the backbone alone: rattlers, mostly small particles, are one of
  // the causes of the remaining difference that the paper names.
  backbone["g3_definition"] = backbone_radii.empty() ? std::nan("") : g3_definition(backbone_radii);
  backbone["g3_moments"] = backbone_radii.empty() ? std::nan("") : g3_moments(backbone_radii);
  s["backbone"] = backbone;
  return report;
}

}  // namespace hardpack::cli
