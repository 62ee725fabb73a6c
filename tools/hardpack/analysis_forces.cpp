// analyze, section "forces": the force network (analysis/force_network.hpp; Hanifpour et al., PRE
// 91, 062202, 2015, Sec. V): Z_m, beta_0(f_th) / N and the contact stress tensor, of the forces
// protocols/packing_forces.hpp picks: the file's contact_forces, else its overlapping pairs (Z_m
// alone, no beta_0 or stress), else the jamming certificate's, the stress scaled to the file's
// measured pressure.
#include <string>
#include <utility>
#include <vector>

#include "analysis/force_network.hpp"
#include "analysis_report.hpp"
#include "protocols/packing_forces.hpp"

namespace hardpack::cli {
namespace {

nlohmann::json square_matrix(const std::vector<double>& values, int d) {
  nlohmann::json rows = nlohmann::json::array();
  for (int a = 0; a < d; ++a) rows.push_back(std::vector<double>(values.begin() + a * d, values.begin() + (a + 1) * d));
  return rows;
}

// The rule is protocols/packing_forces.hpp's; the certificate is the one shared with section certify.
CertificateRequest shared_certificate_request(const AnalysisInput& input) {
  return [&input] {
    const SharedCertificate& shared = input.certificate;
    return AvailableCertificate{shared.certificate ? &*shared.certificate : nullptr, shared.failure};
  };
}

}  // namespace

AnalysisForces analysis_forces(const AnalysisInput& input) {
  try {
    PackingForces forces = packing_forces(input.packing, input.document, input.network.gap_tolerance, shared_certificate_request(input));
    return {std::move(forces.contacts), force_source_name(forces.source)};
  } catch (const ForcesUnavailable& e) {
    throw SectionSkipped(e.what());
  }
}

SectionReport analyze_forces(const AnalysisInput& input) {
  const Packing& packing = input.packing;
  const int d = packing.dimension;
  const PackingForceNetwork computed = [&] {
    try {
      return packing_force_network(packing, input.document, input.network.gap_tolerance, shared_certificate_request(input));
    } catch (const ForcesUnavailable& e) {
      throw SectionSkipped(e.what());
    }
  }();
  const std::vector<ContactForceVector>& contacts = computed.forces.contacts;
  const std::string source = force_source_name(computed.forces.source);
  const ForceNetwork& network = computed.network;
  if (computed.forces.source == ForceSource::overlaps) {
    SectionReport report;
    report.summary = {{"source", source},
                      {"force_bearing_contacts", network.force_bearing_contacts},
                      {"loaded_particles", network.loaded_particles},
                      {"Z_m", network.z_m_mean},
                      {"Z_m_loaded", network.z_m_loaded}};
    report.skipped.push_back("beta_0, stress: the file has overlapping pairs but no contact_forces (import them with convert "
                             "--contact-forces): Z_m counts the overlapping pairs");
    Table per_particle("forces_particles", true);
    per_particle.add("z_m", as_doubles(network.z_m));
    report.tables = {std::move(per_particle)};
    return report;
  }

  const double n = static_cast<double>(packing.size());
  std::vector<double> beta_0_per_n, components_per_n;
  for (std::size_t k = 0; k < network.thresholds.size(); ++k) {
    beta_0_per_n.push_back(network.beta_0[k] / n);
    components_per_n.push_back(network.components[k] / n);
  }
  SectionReport report;
  report.summary = {{"source", source},
                    {"force_bearing_contacts", network.force_bearing_contacts},
                    {"loaded_particles", network.loaded_particles},
                    {"Z_m", network.z_m_mean},
                    {"Z_m_loaded", network.z_m_loaded},
                    {"largest_net_force", network.largest_net_force},
                    {"beta_0", {{"f_th", network.thresholds}, {"beta_0_over_N", beta_0_per_n},
                                {"components_over_N", components_per_n}}},
                    {"stress", {{"unit", computed.stress_unit}, {"tensor", square_matrix(network.stress, d)}, {"pressure", network.pressure},
                                {"deviator", square_matrix(network.deviator, d)}, {"deviator_norm", network.deviator_norm},
                                {"deviator_norm_over_pressure", network.deviator_norm / network.pressure}}}};
  if (computed.forces.source == ForceSource::contact_forces) report.summary["mean_force"] = network.mean_force;

  Table per_particle("forces_particles", true);
  per_particle.add("z_m", as_doubles(network.z_m));
  Table per_contact("forces");
  std::vector<double> i, j, force;
  std::vector<std::vector<double>> branch(d);
  for (const ContactForceVector& c : contacts) {
    i.push_back(c.i), j.push_back(c.j), force.push_back(c.force / network.mean_force);
    for (int a = 0; a < d; ++a) branch[a].push_back(c.branch[a]);
  }
  per_contact.add("i", i);
  per_contact.add("j", j);
  for (int a = 0; a < d; ++a) per_contact.add(std::string("branch_") + "xyz"[a], branch[a]);
  per_contact.add("f_over_mean", force);
  Table thresholds("force_thresholds");
  thresholds.add("f_th", network.thresholds);
  thresholds.add("beta_0_over_N", beta_0_per_n);
  thresholds.add("components_over_N", components_per_n);
  report.tables = {std::move(per_particle), std::move(per_contact), std::move(thresholds)};
  return report;
}

}  // namespace hardpack::cli
