#include "protocols/packing_forces.hpp"

#include <limits>

#include "analysis/contact_network.hpp"
#include "analysis/packing_metrics.hpp"
#include "interop/contact_forces.hpp"

namespace hardpack {

const char* force_source_name(ForceSource source) {
  switch (source) {
    case ForceSource::contact_forces: return "contact_forces";
    case ForceSource::overlaps: return "overlaps";
    case ForceSource::certificate: return "certificate";
  }
  return "";
}

ForceSource force_source(const Packing& packing, const nlohmann::json& document, double gap_tolerance) {
  if (document.contains("contact_forces")) return ForceSource::contact_forces;
  if (!find_overlaps(packing, gap_tolerance).empty()) return ForceSource::overlaps;
  return ForceSource::certificate;
}

PackingForces packing_forces(const Packing& packing, const nlohmann::json& document, double gap_tolerance,
                             const CertificateRequest& certificate) {
  const ForceSource source = force_source(packing, document, gap_tolerance);
  if (source == ForceSource::contact_forces)
    return {contact_force_vectors_from_json(document.at("contact_forces"), packing), source, {}};
  if (source == ForceSource::overlaps) {
    PackingForces pairs{{}, source, {}};
    for (const Overlap& o : find_overlaps(packing, gap_tolerance)) pairs.contacts.push_back(minimum_image_contact(packing, o.i, o.j, 1));
    return pairs;
  }
  const AvailableCertificate available = certificate();
  if (!available.certificate) throw ForcesUnavailable("no contact_forces in the file, and the certificate: " + available.failure);
  const JammingCertificate& c = *available.certificate;
  if (!c.forces_balanced)
    throw ForcesUnavailable("no contact_forces in the file, and the certificate's forces do not balance (verdict " + c.verdict_text +
                            (c.reason.empty() ? "" : ": " + c.reason) + ")");
  return {contact_force_vectors(packing, c.force_balance), source, wall_force_vectors(packing, c.force_balance)};
}

PackingForceNetwork packing_force_network(const Packing& packing, const nlohmann::json& document, double gap_tolerance,
                                          const CertificateRequest& certificate, const ForceNetworkOptions& options) {
  PackingForceNetwork r{packing_forces(packing, document, gap_tolerance, certificate), {}, {}};
  const int d = packing.dimension;
  ForceNetworkAnalysis analysis(options);
  r.network = analysis.compute(packing, r.forces.contacts, r.forces.walls);
  ForceNetwork& network = r.network;
  if (network.force_bearing_contacts == 0) throw ForcesUnavailable("no contact carries a force");
  r.stress_unit = "the file's force unit per length^" + std::to_string(d - 1);
  if (r.forces.source == ForceSource::overlaps) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    network.thresholds.clear(), network.beta_0.clear(), network.components.clear();
    network.stress.clear(), network.deviator.clear();
    network.mean_force = network.pressure = network.deviator_norm = network.largest_net_force = nan;
    r.stress_unit.clear();
    return r;
  }
  if (r.forces.source != ForceSource::certificate) return r;
  if (!packing.boundary.fully_periodic(d)) {
    r.stress_unit = "the certificate's mean force per length^" + std::to_string(d - 1) +
                    ", averaged over the container volume, wall contacts included";
    return r;
  }
  const auto pressure = recorded_reduced_pressure(document);
  if (!pressure || *pressure <= 1) {
    r.stress_unit = "the certificate's mean force per length^" + std::to_string(d - 1) + " (no metrics.reduced_pressure to scale to)";
    return r;
  }
  const double scale = (*pressure - 1) / network.pressure;
  for (std::vector<double>* tensor : {&network.stress, &network.deviator})
    for (double& s : *tensor) s *= scale;
  network.pressure *= scale;
  network.deviator_norm *= scale;
  r.stress_unit = "N k T / V: the certificate's forces scaled so that tr(sigma)/d = metrics.reduced_pressure - 1, the collision "
                  "part of the measured PV/(NkT)";
  return r;
}

}  // namespace hardpack
