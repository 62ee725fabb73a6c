#include "io/packing_json.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "core/boundary_json.hpp"
#include "core/box_fit.hpp"
#include "io/atomic_file.hpp"
#include "scene/scene.hpp"

namespace hardpack {
namespace {

using nlohmann::json;

constexpr const char* format_name = "hardpack-packing";
constexpr int format_version = 1;

// A value as it appears in an error message: JSON text, cut short when long.
std::string describe(const json& value) {
  constexpr std::size_t longest = 60;
  if (value.is_number_float() && !std::isfinite(value.get<double>())) {
    const double x = value.get<double>();
    return std::isnan(x) ? "nan" : x > 0 ? "inf" : "-inf";
  }
  std::string text = value.dump();
  if (text.size() > longest) text = text.substr(0, longest) + "...";
  return text;
}

[[noreturn]] void reject(const std::string& path, const std::string& requirement, const json& value) {
  throw ValidationError(path + ": " + requirement + ", got " + describe(value));
}

std::string entry_path(const std::string& path, std::size_t index) { return path + "[" + std::to_string(index) + "]"; }

const json& member(const json& object, const std::string& path, const std::string& key) {
  const std::string full = path.empty() ? key : path + "." + key;
  if (!object.is_object()) reject(path, "must be an object", object);
  const auto found = object.find(key);
  if (found == object.end()) throw ValidationError(full + ": is required");
  return *found;
}

const json& array_of(const json& value, const std::string& path, std::optional<std::size_t> entries = {}) {
  if (!value.is_array()) reject(path, "must be an array", value);
  if (entries && value.size() != *entries)
    throw ValidationError(path + ": must have " + std::to_string(*entries) + " entries, got " +
                          std::to_string(value.size()));
  return value;
}

double finite_number(const json& value, const std::string& path) {
  if (!value.is_number()) reject(path, "must be a number", value);
  const double x = value.get<double>();
  if (!std::isfinite(x)) reject(path, "must be finite", value);
  return x;
}

// A member that must equal one accepted value, such as the format name.
template <class T>
void require_equal(const json& document, const std::string& key, const T& expected) {
  const json& value = member(document, "", key);
  if (value != json(expected)) reject(key, "must be " + json(expected).dump(), value);
}

// box.lengths and box.periodic, and the container (optional) with its checks (core/boundary.hpp).
void box_from_json(const json& document, Packing& packing) {
  const json& box = member(document, "", "box");
  const json& lengths = array_of(member(box, "box", "lengths"), "box.lengths", packing.dimension);
  const json& periodic = array_of(member(box, "box", "periodic"), "box.periodic", packing.dimension);
  for (std::size_t a = 0; a < lengths.size(); ++a) {
    const std::string path = entry_path("box.lengths", a);
    const double length = finite_number(lengths[a], path);
    if (!(length > 0)) reject(path, "must be > 0", lengths[a]);
    packing.box.push_back(length);
    if (!periodic[a].is_boolean()) reject(entry_path("box.periodic", a), "must be a boolean", periodic[a]);
    packing.boundary.periodic[a] = periodic[a].get<bool>();
  }
  if (const auto container = document.find("container"); container != document.end())
    packing.boundary.container = read_container(json_fields::ObjectReader(*container, "container"), packing.dimension);
  try {
    check_boundary(packing.boundary, packing.box);
  } catch (const std::invalid_argument& error) {
    throw ValidationError(std::string(packing.boundary.container ? "container" : "box") + ": " + error.what());
  }
}

std::vector<double> radii_from_json(const json& particles) {
  const json& radii = array_of(member(particles, "particles", "radii"), "particles.radii");
  if (radii.empty()) throw ValidationError("particles.radii: must not be empty");
  std::vector<double> result;
  result.reserve(radii.size());
  for (std::size_t i = 0; i < radii.size(); ++i) {
    const std::string path = entry_path("particles.radii", i);
    const double radius = finite_number(radii[i], path);
    if (!(radius > 0)) reject(path, "must be > 0", radii[i]);
    result.push_back(radius);
  }
  return result;
}

// Along a periodic axis in [0, L); along a walled one in [0, L].
std::vector<double> positions_from_json(const json& particles, const Packing& packing) {
  const std::vector<double>& box = packing.box;
  const std::size_t count = packing.radii.size();
  const json& positions = member(particles, "particles", "positions");
  if (!positions.is_array()) reject("particles.positions", "must be an array", positions);
  if (positions.size() != count)
    throw ValidationError("particles.positions: must have " + std::to_string(count) +
                          " entries (one per radius), got " + std::to_string(positions.size()));
  std::vector<double> result;
  result.reserve(count * box.size());
  for (std::size_t i = 0; i < count; ++i) {
    const std::string path = entry_path("particles.positions", i);
    const json& position = array_of(positions[i], path, box.size());
    for (std::size_t a = 0; a < box.size(); ++a) {
      const std::string component = entry_path(path, a);
      const double x = finite_number(position[a], component);
      if (packing.boundary.periodic[a] ? !(x >= 0 && x < box[a]) : !(x >= 0 && x <= box[a]))
        reject(component, std::string("must lie in ") + (packing.boundary.periodic[a] ? "[0, L)" : "[0, L] (walled)") +
                              " with L = " + json(box[a]).dump(), position[a]);
      result.push_back(x);
    }
  }
  return result;
}

// particles.orientations: absent for spheres; else one angle (2D) or one unit quaternion [w, x, y, z]
// (3D) per particle, the norm within orientation_norm_tolerance of 1, read as written.
std::vector<double> orientations_from_json(const json& particles, const Packing& packing) {
  const std::string path = "particles.orientations";
  const int width = orientation_width(packing.shape, packing.dimension);
  const auto found = particles.find("orientations");
  if (width == 0) {
    if (found != particles.end())
      throw ValidationError(path + ": spheres have no orientations (the packing has no \"shape\" other than \"sphere\")");
    return {};
  }
  if (found == particles.end())
    throw ValidationError(path + ": is required for shape \"" + shape_kind_name(packing.shape.kind) + "\"");
  const json& orientations = array_of(*found, path);
  if (orientations.size() != packing.size())
    throw ValidationError(path + ": must have " + std::to_string(packing.size()) + " entries (one per radius), got " +
                          std::to_string(orientations.size()));
  std::vector<double> result;
  result.reserve(packing.size() * width);
  for (std::size_t i = 0; i < orientations.size(); ++i) {
    const std::string entry = entry_path(path, i);
    if (width == 1) {
      result.push_back(finite_number(orientations[i], entry + " (an angle in radians)"));
      continue;
    }
    const json& quaternion = array_of(orientations[i], entry + " (a quaternion [w, x, y, z])", 4);
    double norm_squared = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      const double q = finite_number(quaternion[k], entry_path(entry, k));
      norm_squared += q * q;
      result.push_back(q);
    }
    if (!(std::abs(std::sqrt(norm_squared) - 1) <= orientation_norm_tolerance))
      reject(entry, "must be a unit quaternion (norm within " + json(orientation_norm_tolerance).dump() + " of 1)", quaternion);
  }
  return result;
}

// Arrays of numbers, strings or booleans that fit on a line (a position, a box) are written on one
// line; everything else one entry per line.
bool fits_on_one_line(const json& value) {
  constexpr std::size_t widest = 100;
  if (!value.is_array() || value.size() > widest / 2) return false;
  for (const json& entry : value)
    if (entry.is_structured()) return false;
  return value.dump().size() <= widest;
}

void write_readable(const json& value, int depth, std::string& out) {
  if (!value.is_structured() || value.empty()) {
    out += value.dump();
    return;
  }
  const bool object = value.is_object();
  out += object ? '{' : '[';
  if (fits_on_one_line(value)) {
    for (std::size_t k = 0; k < value.size(); ++k) out += (k ? ", " : "") + value[k].dump();
    out += ']';
    return;
  }
  const std::string indent(2 * (depth + 1), ' ');
  bool first = true;
  for (auto entry = value.begin(); entry != value.end(); ++entry, first = false) {
    out += (first ? "\n" : ",\n") + indent;
    if (object) out += json(entry.key()).dump() + ": ";
    write_readable(entry.value(), depth + 1, out);
  }
  out += '\n' + std::string(2 * depth, ' ') + (object ? '}' : ']');
}

// The optional "wall_overlap_tolerance" (a finite number in [0, 1)), else box_fit_round_off.
double wall_overlap_tolerance(const json& document) {
  const auto found = document.find("wall_overlap_tolerance");
  if (found == document.end()) return box_fit_round_off;
  const double tolerance = finite_number(*found, "wall_overlap_tolerance");
  if (!(tolerance >= 0 && tolerance < 1)) reject("wall_overlap_tolerance", "must lie in [0, 1)", *found);
  return std::max(tolerance, box_fit_round_off);
}

}  // namespace

json packing_to_json(const Packing& packing) {
  json positions = json::array();
  for (std::size_t i = 0; i < packing.size(); ++i)
    positions.push_back(std::vector<double>(packing.position(i), packing.position(i) + packing.dimension));
  json document = {
      {"format", format_name},
      {"version", format_version},
      {"dimension", packing.dimension},
      {"box", {{"lengths", packing.box},
               {"periodic", std::vector<bool>(packing.boundary.periodic.begin(),
                                              packing.boundary.periodic.begin() + packing.dimension)}}},
      {"particles", {{"positions", std::move(positions)}, {"radii", packing.radii}}},
  };
  if (packing.boundary.container) document["container"] = container_to_json(*packing.boundary.container);
  // Spheres write neither, so that their files stay as before.
  if (!packing.shape.is_sphere()) {
    document["shape"] = shape_to_json(packing.shape);
    const int width = orientation_width(packing.shape, packing.dimension);
    json orientations = json::array();
    for (std::size_t i = 0; i < packing.size(); ++i) {
      const double* o = packing.orientations.data() + i * width;
      orientations.push_back(width == 1 ? json(*o) : json(std::vector<double>(o, o + width)));
    }
    document["particles"]["orientations"] = std::move(orientations);
  }
  return document;
}

Packing packing_from_json(const json& document) {
  if (!document.is_object()) throw ValidationError("packing document: must be a JSON object, got " + describe(document));
  require_equal(document, "format", format_name);
  require_equal(document, "version", format_version);
  const json& dimension = member(document, "", "dimension");
  if (dimension != json(2) && dimension != json(3)) reject("dimension", "must be 2 or 3", dimension);

  Packing packing;
  packing.dimension = dimension.get<int>();
  box_from_json(document, packing);
  const json& particles = member(document, "", "particles");
  packing.radii = radii_from_json(particles);
  packing.positions = positions_from_json(particles, packing);
  if (const auto shape = document.find("shape"); shape != document.end())
    packing.shape = shape_from_json(*shape, "shape", packing.dimension);
  packing.orientations = orientations_from_json(particles, packing);
  if (const auto crossing = find_wall_crossing(packing, wall_overlap_tolerance(document)))
    throw ValidationError(entry_path("particles.positions", crossing->particle) + ": " +
                          describe_wall_crossing(packing, *crossing));
  if (const auto misfit = find_box_misfit(packing))
    throw ValidationError(entry_path("particles.radii", misfit->particle) + ": " + describe_box_misfit(*misfit));
  return packing;
}

PackingDocument load_packing_document(const std::string& path) {
  PackingDocument loaded{load_json(path), {}};
  try {
    loaded.packing = packing_from_json(loaded.document);
  } catch (const ValidationError& e) {
    throw ValidationError(path + ": " + e.what());
  }
  return loaded;
}

Packing load_packing(const std::string& path) { return load_packing_document(path).packing; }

void save_json(const std::string& path, const json& document) {
  std::string text;
  write_readable(document, 0, text);
  text += '\n';
  write_file_atomically(path, text);
}

}  // namespace hardpack
