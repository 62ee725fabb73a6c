#pragma once
// `hardpack render` of particles other than spheres: each particle's outline in the picture's xy
// plane, handed to tools/render_packing.py in the panel.
#include <nlohmann/json.hpp>

#include "core/packing.hpp"

namespace hardpack::cli {

// Adds "outlines" (per particle, its polygons as [[dx, dy], ...] offsets from its centre) and "reach"
// (per particle, the largest offset: how far its periodic images reach into the box) to the panel:
//   ellipse          its boundary;
//   dimer            its two circles (2D), or its spheres' silhouettes seen along z (3D);
//   spherocylinder   its silhouette seen along z: the capsule around the axis projected on xy.
// Spheres add nothing.
void add_shape_outlines(nlohmann::json& panel, const Packing& packing);

}  // namespace hardpack::cli
