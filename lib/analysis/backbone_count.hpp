#pragma once
// How a mechanical backbone's contact count compares with isostaticity. Frictionless spheres: d
// (N' - 1) + 1 contacts (ContactNetwork::isostatic_contacts, mean Z -> 2d). The frictional reference,
// Z = d + 1, counts d (d + 1) / 2 degrees of freedom per particle (translations and rotations) against
// d constraints per contact: N' (d + 1) / 2 contacts.
#include <cstddef>
#include <string>

namespace hardpack {

// Backbone contacts minus the frictionless isostatic count: > 0 hyperstatic, 0 isostatic, < 0 hypostatic.
inline long excess_contacts(std::size_t backbone_contacts, std::size_t isostatic_contacts) {
  return static_cast<long>(backbone_contacts) - static_cast<long>(isostatic_contacts);
}

// "hyperstatic", "isostatic" or "hypostatic" by the sign of the excess; "unjammed" without a backbone
// (every particle a rattler).
inline std::string backbone_stability(std::size_t backbone_particles, long excess) {
  if (backbone_particles == 0) return "unjammed";
  return excess == 0 ? "isostatic" : excess > 0 ? "hyperstatic" : "hypostatic";
}

inline double frictional_isostatic_contacts(std::size_t backbone_particles, int dimension) {
  return static_cast<double>(backbone_particles) * (dimension + 1) / 2;
}

}  // namespace hardpack
