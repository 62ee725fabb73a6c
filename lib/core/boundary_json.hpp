#pragma once
// The container as scene and packing files write it, one reader and one writer for both:
// {"type": "cylinder", "axis": "x" | "y" | "z", "radius": R} or {"type": "sphere", "radius": R}.
// The reader also takes the axis as 0, 1 or 2 and defaults it to "z".
#include <string_view>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/boundary.hpp"
#include "core/json_fields.hpp"

namespace hardpack {

inline constexpr std::pair<std::string_view, Container::Shape> container_shape_names[] = {
    {"cylinder", Container::Shape::cylinder}, {"sphere", Container::Shape::sphere}};
inline constexpr std::pair<std::string_view, int> axis_names[] = {{"x", 0}, {"y", 1}, {"z", 2}};

nlohmann::json container_to_json(const Container& container);

// Throws ValidationError naming the key (container.type, container.axis, container.radius): an
// unknown type or key, a cylinder outside 3D, an axis other than x, y, z, 0, 1, 2, a radius not > 0.
Container read_container(const json_fields::ObjectReader& reader, int dimension);

}  // namespace hardpack
