#pragma once
// The contact forces of a packing document, and their force network (analysis/force_network.hpp):
// one rule for `hardpack analyze` (sections forces and subsets) and hardpack.analysis.ForceNetwork.
//
// The forces come from the first of these that the document has:
//   contact_forces  its "contact_forces" member (imported from a soft-contact simulation by convert
//                   --contact-forces, in the simulation's force unit; or written by a protocol that
//                   computed them, protocol_force_members), with its "wall_forces" member when it has one;
//   overlaps        pairs that overlap by more than the contact tolerance (find_overlaps: a soft
//                   packing imported without its forces), each given force 1: they count (Z_m, as
//                   Hanifpour et al. count overlaps in tomography), their forces are unknown;
//   certificate     the jamming certificate's balanced forces (certify/force_balance.hpp), in mean
//                   forces; none when there is no certificate or its forces do not balance.
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/force_network.hpp"
#include "certify/backbone_pairs.hpp"
#include "certify/jamming_certificate.hpp"
#include "core/packing.hpp"

namespace hardpack {

enum class ForceSource { contact_forces, overlaps, certificate };
const char* force_source_name(ForceSource source);  // "contact_forces", "overlaps", "certificate"

// The source the rule picks for this document, without the certificate (which it only names): for a
// caller that computes the certificate beforehand, and shares it.
ForceSource force_source(const Packing& packing, const nlohmann::json& document, double gap_tolerance);

// The packing's jamming certificate, asked for only when the forces come from it: the certificate
// (owned by the caller), or null and `failure` saying why there is none.
struct AvailableCertificate {
  const JammingCertificate* certificate = nullptr;
  std::string failure;
};
using CertificateRequest = std::function<AvailableCertificate()>;

// Thrown when a packing has no forces: the message says why.
class ForcesUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The document members of forces a protocol computed (a compacted deposition's, in weights m g):
// "contact_forces", the pairs [i, j, |f|] (interop/contact_forces.hpp's format), and "wall_forces",
// [i, wall, |f|] with the wall's id (core/boundary.hpp), of the rows whose force exceeds 1e-12 (the
// solver's zero).
nlohmann::json protocol_force_members(const Packing& packing, const std::vector<BackbonePair>& rows, const std::vector<double>& forces);

// The "wall_forces" member back, each wall's lever r_i times the unit vector to it
// (Boundary::wall_contacts). Throws ValidationError naming the entry (wall_forces[k]): a particle index
// out of range, a wall the packing does not have, |f| not finite and > 0.
std::vector<WallForceVector> wall_force_vectors_from_json(const nlohmann::json& member, const Packing& packing);

struct PackingForces {
  std::vector<ContactForceVector> contacts;
  ForceSource source;
  std::vector<WallForceVector> walls;  // packings with walls: the certificate's wall contacts, or the wall_forces member
};

// The forces of the rule's source. Throws ForcesUnavailable (certificate source: none, or its forces
// do not balance), ValidationError (a malformed contact_forces member, naming the entry).
PackingForces packing_forces(const Packing& packing, const nlohmann::json& document, double gap_tolerance,
                             const CertificateRequest& certificate);

// The force network of packing_forces, with its stress in the unit stress_unit names:
//   contact_forces  as computed: the file's force unit per length^(d-1);
//   certificate     with metrics.reduced_pressure p > 1 recorded, sigma, its pressure, its deviator
//                   and the deviator's norm multiplied by (p - 1) / pressure, so that tr(sigma) / d =
//                   p - 1 in units of N k T / V. Hard-sphere forces are the time-averaged collision
//                   impulses, and the collision virial gives PV/(NkT) - 1 = V tr(sigma) / (d N k T).
//                   Without it, as computed: in mean forces per length^(d-1). With walls, the
//                   stress is the average over the container volume V_c (Boundary::container_volume),
//                   sigma = (1/V_c) [sum_pairs l_c (x) F_c n_c + sum_walls F_w r_i nu (x) nu] (Love's
//                   formula: a wall contact's lever is r_i nu, nu the unit vector to the wall), in
//                   mean forces per length^(d-1), not scaled (a recorded reduced pressure is then
//                   not the bulk's collision virial); largest_net_force counts the wall forces;
//   overlaps        only the counts, z_m, Z_m and Z_m_loaded: the forces, beta_0, components and the
//                   stress are left empty, mean_force, pressure, deviator_norm, largest_net_force NaN.
// Throws as packing_forces, and ForcesUnavailable when no contact carries a force.
struct PackingForceNetwork {
  PackingForces forces;
  ForceNetwork network;
  std::string stress_unit;
};
PackingForceNetwork packing_force_network(const Packing& packing, const nlohmann::json& document, double gap_tolerance,
                                          const CertificateRequest& certificate, const ForceNetworkOptions& options = {});

}  // namespace hardpack
