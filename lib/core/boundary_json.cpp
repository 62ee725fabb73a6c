#include "core/boundary_json.hpp"

#include <algorithm>

namespace hardpack {

using nlohmann::json;
using namespace json_fields;

json container_to_json(const Container& container) {
  const auto name_of = [](const auto& names, const auto& value) {
    return std::ranges::find_if(names, [&](const auto& entry) { return entry.second == value; })->first;
  };
  json out = {{"type", name_of(container_shape_names, container.shape)}};
  if (container.shape == Container::Shape::cylinder) out["axis"] = name_of(axis_names, container.axis);
  out["radius"] = container.radius;
  return out;
}

Container read_container(const ObjectReader& reader, int dimension) {
  Container container;
  container.shape = read_name(reader.required("type"), reader.path_of("type"), container_shape_names);
  if (container.shape == Container::Shape::cylinder) {
    if (dimension != 3)
      fail(reader.path_of("type"), "must be \"sphere\" in 2D (a disk): a cylinder needs dimension 3", reader.required("type"));
    reader.allow_only({"type", "axis", "radius"});
    if (const json* axis = reader.find("axis")) {
      if (axis->is_number()) {
        const double index = axis->get<double>();
        if (index != 0 && index != 1 && index != 2) fail(reader.path_of("axis"), "must be \"x\", \"y\", \"z\" or 0, 1, 2", *axis);
        container.axis = static_cast<int>(index);
      } else {
        container.axis = read_name(*axis, reader.path_of("axis"), axis_names);
      }
    }
  } else {
    reader.allow_only({"type", "radius"});
  }
  container.radius = read_number(reader.required("radius"), reader.path_of("radius"), above(0));
  return container;
}

}  // namespace hardpack
