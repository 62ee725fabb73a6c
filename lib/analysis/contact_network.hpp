#pragma once
// Contact network of a packing: contacts by relative gap, rattlers removed iteratively (or counted
// once, as Göncü et al. do), coordination and the isostatic count. One compute(), plain array results.
// A packing of another shape than spheres has its contacts along the true surfaces
// (analysis/shape_contacts.hpp) and d_f, its particles' degrees of freedom (core/particle_shape.hpp),
// in place of d in the rattler rule and the isostatic count.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/contact_tolerances.hpp"
#include "core/packing.hpp"

namespace hardpack {

struct Contact {
  std::uint32_t i, j;  // i < j
  double gap;          // relative gap h = |x_i - x_j| / (r_i + r_j) - 1 (minimum image); may be slightly < 0;
                       // for other shapes than spheres, the surface gap over r_i + r_j
};

// A particle touching a wall of the packing's boundary (core/boundary.hpp): the wall's id and the
// relative gap clearance / r - 1.
struct ParticleWallContact {
  std::uint32_t particle;
  int wall;
  double gap;
};

struct ContactNetworkOptions {
  double gap_tolerance = default_contact_tolerance;  // a pair is in contact when its relative gap is below this
};

struct ContactNetwork {
  double gap_tolerance = 0;
  std::vector<Contact> contacts;          // all contacts, rattlers included, sorted by (i, j)
  std::vector<int> coordination;          // per particle: number of contacts (rattlers included)
  // Walls within gap_tolerance (Boundary::wall_contacts), by particle then wall id; empty in a
  // periodic box. A wall contact holds a particle like a pair contact does: it counts in the
  // rattler rule and the isostatic count, but not in contacts, coordination or the coordinations.
  std::vector<ParticleWallContact> wall_contacts;
  std::vector<int> wall_coordination;     // per particle: its wall contacts
  std::size_t backbone_wall_contacts = 0; // wall contacts of backbone particles
  std::vector<std::uint8_t> rattler;      // per particle: 1 if removed as a rattler
  std::size_t rattlers = 0;
  std::size_t backbone_particles = 0;     // N' = N - rattlers
  std::size_t backbone_contacts = 0;      // contacts between backbone particles
  // d_f N' - f + 1 with f the boundary's free rigid motions (Boundary::free_rigid_motions): d (N' - 1)
  // + 1 for spheres in a periodic box; 0 when N' = 0. Compared with backbone_contacts + backbone_wall_contacts.
  std::size_t isostatic_contacts = 0;
  double mean_coordination = 0;           // 2 M / N over all particles
  double backbone_coordination = 0;       // 2 M' / N' over the backbone (NaN when N' = 0)
};

// Rattlers: particles with fewer than d_f + 1 contacts to non-rattlers and walls, removed until none is left.
ContactNetwork compute_contact_network(const Packing& packing, const ContactNetworkOptions& options);

// Two rules for rattlers. once: Göncü, Durán and Luding (2010, Sec. 3) count contacts in one pass:
// a particle with fewer than d_f + 1 contacts, walls included (their "fewer than four", 3D), is a rattler, and a
// non-rattler's contacts all count, those with rattlers included (their M_4, "total number of
// contacts of particles with at least 4 contacts"). iterative: the network's rule above, rattlers
// removed until none is left, and only contacts between non-rattlers count (the mechanical
// backbone; a particle held only through rattlers becomes one).
enum class RattlerRule { once, iterative };

// "once" or "iterative", the rule's name in options and reports.
const char* rattler_rule_name(RattlerRule rule);

struct RattlerClassification {
  RattlerRule rule;
  std::vector<std::uint8_t> rattler;  // per particle
  std::size_t rattlers = 0;
  // Whether the end at particle p of a contact between p and other counts.
  bool counts(std::uint32_t p, std::uint32_t other) const {
    return !rattler[p] && (rule == RattlerRule::once || !rattler[other]);
  }
};

RattlerClassification classify_rattlers(const Packing& packing, const ContactNetwork& network, RattlerRule rule);

// Pairs whose relative gap is below -tolerance (i.e. overlap by more than tolerance * sigma_ij), found
// with a cell list. For input validation; tests use an independent brute-force check.
struct Overlap {
  std::uint32_t i, j;
  double gap;
};
std::vector<Overlap> find_overlaps(const Packing& packing, double tolerance);

}  // namespace hardpack
