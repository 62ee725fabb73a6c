#pragma once
// Reading a scene's box and container (parse_scene's part for "box" and "container").
#include "core/json_fields.hpp"
#include "scene/scene.hpp"

namespace hardpack {

// Reads box.periodic, box.aspect, box.lengths and container into scene.aspect, scene.lengths and
// scene.boundary, with the checks that need nothing else of the scene:
// - box.periodic: true (every axis, the default without a container), false (every axis walled),
//   or one boolean per axis. Without it and with a container, the axes the container bounds are
//   walled and a cylinder's axis is periodic. An axis the container bounds cannot be periodic.
// - box.lengths (initial mean diameters, one per axis, > 0) excludes box.aspect; a container excludes
//   box.aspect (its box is its bounding box unless box.lengths gives one).
// - container: {"type": "cylinder", "axis": "x" | "y" | "z" | 0 | 1 | 2 (default "z"), "radius": R}
//   (3D only) or {"type": "sphere", "radius": R}; R > 0 in initial mean diameters, fitting
//   box.lengths (2 R <= L) along the axes it bounds.
void read_box_and_container(const json_fields::ObjectReader& root, Scene& scene);

}  // namespace hardpack
