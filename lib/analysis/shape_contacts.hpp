#pragma once
// Contacts of a packing of non-spherical particles along their true surfaces: a pair image is a
// contact when its relative surface gap, surface_gap / (r_i + r_j) (shapes/*.hpp: the shortest
// distance between the two surfaces, negative when they overlap), is below a tolerance. For spheres
// this is the relative gap |x_j - x_i| / (r_i + r_j) - 1 of analysis/contact_network.hpp, which calls
// this for every packing whose shape is not a sphere.
#include <vector>

#include "analysis/contact_network.hpp"
#include "core/packing.hpp"

namespace hardpack {

// Every pair image (i <= j; i == j a particle and its own image) with relative surface gap below
// max_gap, in no particular order. Throws std::invalid_argument when the orientations do not match the
// shape (core/particle_shape.hpp's orientation_width per particle) or the packing has walls or a
// container (shape-wall contacts are not implemented).
std::vector<Contact> shape_contacts(const Packing& packing, double max_gap);

}  // namespace hardpack
