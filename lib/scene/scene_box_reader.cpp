#include "scene/scene_box_reader.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "core/boundary_json.hpp"

namespace hardpack {
namespace {

using nlohmann::json;
using namespace json_fields;

std::string entry(const std::string& path, int index) { return path + "[" + std::to_string(index) + "]"; }

std::vector<double> read_lengths(const ObjectReader& box, std::string_view key, int dimension) {
  const json& value = box.required(key);
  const std::string path = box.path_of(key);
  if (!value.is_array() || value.size() != static_cast<std::size_t>(dimension))
    fail(path, "must be an array of " + std::to_string(dimension) + " numbers > 0 (one per dimension)", value);
  std::vector<double> numbers;
  for (int a = 0; a < dimension; ++a) numbers.push_back(read_number(value[a], entry(path, a), above(0)));
  return numbers;
}

void read_periodic(const ObjectReader& box, Scene& scene) {
  Boundary& boundary = scene.boundary;
  const json* value = box.find("periodic");
  const std::string path = box.path_of("periodic");
  for (int a = 0; a < scene.dimension; ++a) boundary.periodic[a] = !boundary.container_bounds(a);
  if (!value) return;
  if (value->is_boolean()) {
    boundary.periodic.fill(value->get<bool>());
  } else if (value->is_array() && value->size() == static_cast<std::size_t>(scene.dimension)) {
    for (int a = 0; a < scene.dimension; ++a) {
      if (!(*value)[a].is_boolean()) fail(entry(path, a), "must be a boolean", (*value)[a]);
      boundary.periodic[a] = (*value)[a].get<bool>();
    }
  } else {
    fail(path, "must be true, false or an array of " + std::to_string(scene.dimension) + " booleans (one per axis)", *value);
  }
  for (int a = 0; a < scene.dimension; ++a)
    if (boundary.periodic[a] && boundary.container_bounds(a))
      fail(value->is_array() ? entry(path, a) : path,
           std::string("must be false along ") + "xyz"[a] + ", which the container bounds (omit box.periodic for the "
           "container's default: walled across it, periodic along a cylinder's axis)", value->is_array() ? (*value)[a] : *value);
}

}  // namespace

void read_box_and_container(const ObjectReader& root, Scene& scene) {
  const ObjectReader box = root.object_or_empty("box");
  box.allow_only({"periodic", "aspect", "lengths"});
  if (root.find("container")) scene.boundary.container = read_container(root.object("container"), scene.dimension);
  read_periodic(box, scene);
  if (box.find("aspect") && box.find("lengths"))
    throw ValidationError("box.aspect and box.lengths: give one (box.lengths fixes the box, box.aspect only its shape)");
  if (box.find("aspect") && scene.boundary.container)
    throw ValidationError("box.aspect: does not apply with a container (its box is its bounding box, or box.lengths)");
  scene.aspect = box.find("aspect") ? read_lengths(box, "aspect", scene.dimension) : std::vector<double>(scene.dimension, 1.0);
  if (box.find("lengths")) scene.lengths = read_lengths(box, "lengths", scene.dimension);
  if (scene.boundary.container && !scene.lengths.empty()) {
    try {
      check_boundary(scene.boundary, scene.lengths);
    } catch (const std::invalid_argument& error) {
      throw ValidationError(root.path_of("container.radius") + ": " + error.what() + " (box.lengths)");
    }
  }
}

}  // namespace hardpack
