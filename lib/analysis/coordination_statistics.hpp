#pragma once
// Coordination statistics of a contact network in the notation of Göncü, Durán and Luding (frictionless
// polydisperse packings): contact counts with and without rattlers, the rattlers' share of particles
// and volume, the distribution P(z) and the contact number per size class C(r). One compute(), plain
// array results.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "analysis/contact_network.hpp"
#include "core/packing.hpp"

namespace hardpack {

struct CoordinationStatisticsOptions {
  // Size classes: each distinct radius is its own class when there are at most this many (equal to a
  // relative 1e-9); otherwise this many classes of equal width in r between the smallest and largest.
  std::size_t size_classes = 10;
  // Which particles are rattlers and which contacts count (analysis/contact_network.hpp): the paper's
  // single pass by default.
  RattlerRule rattlers = RattlerRule::once;
};

// M counts contact ends (each contact twice, once per particle), so that M / N is the mean number of
// contacts per particle. Rattlers have fewer than d + 1 contacts, under the options' rule (counted
// once, or removed iteratively); N4 counts the other particles, the backbone, and M4 their contact
// ends that count under the rule (once: all of theirs; iterative: those with backbone particles).
//   C^r = M / N, C = M4 / N, C* = M4 / N4,
//   phi_r = (N - N4) / N (number fraction of rattlers),
//   nu = packing fraction, nu_r = volume fraction of the rattlers, nu* = nu - nu_r.
// Per size class k (radii in [lower_k, upper_k]): n_k particles, C(r_k) = backbone contact ends of the
// class / n_k, so that sum_k n_k C(r_k) / N = C; C*(r_k) the same over the class's backbone particles.
struct CoordinationStatistics {
  std::size_t particles = 0, backbone_particles = 0;
  std::size_t contact_ends = 0, backbone_contact_ends = 0;  // M, M4
  double all_contacts_coordination;  // C^r
  double coordination;               // C
  double backbone_coordination;      // C*; NaN when N4 = 0
  double rattler_fraction;           // phi_r
  double packing_fraction, backbone_packing_fraction, rattler_packing_fraction;  // nu, nu*, nu_r
  RattlerRule rattler_rule;
  std::vector<std::uint8_t> rattler;   // per particle, under the rule
  std::vector<int> backbone_contacts;  // per particle: its contact ends counted in M4 (0 for rattlers)
  // P(z) for z = 0, 1, ..., max z: over all particles with all contacts, and over backbone particles
  // with backbone contacts (NaN entries when N4 = 0).
  std::vector<double> contact_distribution, backbone_contact_distribution;
  std::vector<double> class_lower, class_upper;  // radius range of each size class
  std::vector<std::size_t> class_count;
  std::vector<double> class_coordination;           // C(r)
  std::vector<double> class_backbone_coordination;  // C*(r); NaN for a class without backbone particles
  std::vector<double> class_rattler_fraction;
  // 3D only (NaN and empty in 2D):
  double compacity, backbone_compacity;  // c_s(C), c_s(C*)
  std::vector<double> class_mean_relative_radius;                                     // mean x_p
  std::vector<double> class_predicted_coordination, class_predicted_backbone_coordination;  // Eq. 5
  std::vector<double> class_compacity, class_backbone_compacity;                      // measured
};

CoordinationStatistics compute_coordination_statistics(const Packing& packing, const ContactNetwork& network,
                                                       const CoordinationStatisticsOptions& options = {});

}  // namespace hardpack
