#include "protocols/packing_forces.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "core/validation_error.hpp"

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

nlohmann::json protocol_force_members(const Packing& packing, const std::vector<BackbonePair>& rows, const std::vector<double>& forces) {
  constexpr double solver_zero = 1e-12;
  std::vector<ContactForce> pairs;
  nlohmann::json walls = nlohmann::json::array();
  for (std::size_t c = 0; c < rows.size(); ++c) {
    if (!(forces[c] > solver_zero)) continue;
    const BackbonePair& row = rows[c];
    if (row.is_wall()) walls.push_back({row.i, row.wall, forces[c]});
    else pairs.push_back({std::min(row.i, row.j), std::max(row.i, row.j), forces[c]});
  }
  std::ranges::sort(pairs, {}, [](const ContactForce& f) { return std::make_pair(f.i, f.j); });
  nlohmann::json members = {{"contact_forces", contact_forces_json(pairs)}};
  if (!packing.boundary.fully_periodic(packing.dimension)) members["wall_forces"] = std::move(walls);
  return members;
}

std::vector<WallForceVector> wall_force_vectors_from_json(const nlohmann::json& member, const Packing& packing) {
  if (!member.is_array()) throw ValidationError("wall_forces: expected an array of [i, wall, |f|]");
  std::vector<WallForceVector> walls;
  for (std::size_t k = 0; k < member.size(); ++k) {
    const nlohmann::json& entry = member[k];
    const std::string where = "wall_forces[" + std::to_string(k) + "]";
    if (!entry.is_array() || entry.size() != 3 || !entry[0].is_number_unsigned() || !entry[1].is_number_unsigned() ||
        !entry[2].is_number())
      throw ValidationError(where + ": expected [i, wall, |f|], a particle index, a wall id and a number, got " + entry.dump());
    const std::uint64_t i = entry[0].get<std::uint64_t>(), wall = entry[1].get<std::uint64_t>();
    const double magnitude = entry[2].get<double>();
    if (!(i < packing.size())) throw ValidationError(where + ": needs a particle index below " + std::to_string(packing.size()) + ", got " + entry.dump());
    if (!std::isfinite(magnitude) || !(magnitude > 0)) throw ValidationError(where + ": |f| must be finite and > 0, got " + entry.dump());
    const double r = packing.radii[i];
    const WallContacts touching =
        packing.boundary.wall_contacts(packing.box, packing.position(i), r, std::numeric_limits<double>::infinity());
    const auto found = std::ranges::find(touching, static_cast<int>(wall), &WallContact::wall);
    if (found == touching.end()) throw ValidationError(where + ": the packing has no wall " + std::to_string(wall) + " near particle " + std::to_string(i));
    WallForceVector vector{static_cast<std::uint32_t>(i), found->wall, {0, 0, 0}, magnitude};
    for (int a = 0; a < packing.dimension; ++a) vector.lever[a] = -found->normal[a] * r;
    walls.push_back(vector);
  }
  return walls;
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
    return {contact_force_vectors_from_json(document.at("contact_forces"), packing), source,
            document.contains("wall_forces") ? wall_force_vectors_from_json(document.at("wall_forces"), packing)
                                             : std::vector<WallForceVector>{}};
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
