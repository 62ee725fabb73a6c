#pragma once
// Fabric tensor of a contact network: the second moment of the contact normals. One compute(), plain
// array results.
#include <vector>

#include "analysis/contact_network.hpp"
#include "core/packing.hpp"

namespace hardpack {

struct FabricOptions {
  // Leave out the rattlers and the contact ends that do not count under their rule: sums and averages
  // run over the other particles and their counted contacts. Null: every particle and contact counts.
  const RattlerClassification* rattlers = nullptr;
};

// With n_c the unit normal of contact c (minimum image) and C_p the contacts of particle p:
//   number fabric  F   = (1/N) sum_p sum_{c in C_p} n_c n_c^T, so tr F = C, the mean coordination;
//   volume fabric  F_V = (1/V) sum_p V_p sum_{c in C_p} n_c n_c^T (V the box volume, V_p the particle
//   volume; Madadi et al. 2004), so tr F_V = g nu C with nu the packing fraction of the particles
//   counted and g = (sum_p V_p C_p / sum_p V_p) / C, the volume-weighted over the number-weighted
//   mean coordination. g = 1 exactly for monodisperse packings. An isotropic network has F = (C/d) I.
// Contacts of a particle with its own image (boxes narrower than about two diameters) are left out.
struct Fabric {
  int dimension;
  std::vector<double> number_tensor;  // F, dimension x dimension, row-major
  std::vector<double> volume_tensor;  // F_V, row-major
  std::vector<double> eigenvalues;    // of F, ascending
  double number_trace;                // tr F = C
  double volume_trace;                // tr F_V
  double contact_ends;                // sum_p C_p over the particles counted
  double mean_coordination;           // C over the particles counted
  double packing_fraction;            // nu of the particles counted
  double size_factor;                 // g = tr F_V / (nu C); NaN without contacts
};

Fabric compute_fabric(const Packing& packing, const ContactNetwork& network, const FabricOptions& options = {});

}  // namespace hardpack
