#include "interop/extended_xyz.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <map>
#include <optional>

#include "interop/particle_orientation.hpp"
#include "interop/text_lines.hpp"

namespace hardpack {
namespace {

std::string lowercase(std::string_view text) {
  std::string result(text);
  std::transform(result.begin(), result.end(), result.begin(), [](unsigned char c) { return std::tolower(c); });
  return result;
}

// The key=value pairs of the comment line, keys in lower case; values may be "quoted"; a bare key
// has the value "T".
std::map<std::string, std::string> comment_pairs(const TextLines& lines) {
  const std::string_view text = lines.line();
  std::map<std::string, std::string> pairs;
  std::size_t k = 0;
  auto skip_spaces = [&] { while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) ++k; };
  for (skip_spaces(); k < text.size(); skip_spaces()) {
    const std::size_t key_start = k;
    while (k < text.size() && text[k] != '=' && !std::isspace(static_cast<unsigned char>(text[k]))) ++k;
    const std::string key = lowercase(text.substr(key_start, k - key_start));
    skip_spaces();
    if (k == text.size() || text[k] != '=') {
      pairs[key] = "T";
      continue;
    }
    ++k;
    skip_spaces();
    std::size_t value_start = k;
    if (k < text.size() && text[k] == '"') {
      value_start = ++k;
      k = text.find('"', k);
      if (k == std::string_view::npos) lines.fail("the value of " + key + " opens a quote that is never closed");
      pairs[key] = text.substr(value_start, k - value_start);
      ++k;
    } else {
      while (k < text.size() && !std::isspace(static_cast<unsigned char>(text[k]))) ++k;
      pairs[key] = text.substr(value_start, k - value_start);
    }
  }
  return pairs;
}

struct Columns {
  std::size_t count = 0;      // fields per particle line
  std::optional<std::size_t> position, radius;
};

Columns columns_of(const TextLines& lines, const std::string& properties) {
  const auto parts = split_fields(properties, ":");
  if (parts.size() % 3 != 0) lines.fail("Properties must be name:type:count triples, got '" + properties + "'");
  Columns columns;
  for (std::size_t p = 0; p < parts.size(); p += 3) {
    const std::string name = lowercase(parts[p]), type = lowercase(parts[p + 1]);
    const std::uint64_t width = lines.to_count(parts[p + 2], "the column count of property " + std::string(parts[p]));
    if (name == "pos") {
      if (type != "r" || width != 3) lines.fail("expected pos:R:3 in Properties, got pos:" + std::string(parts[p + 1]) + ":" + std::string(parts[p + 2]));
      columns.position = columns.count;
    } else if (name == "radius") {
      if (type != "r" || width != 1) lines.fail("expected radius:R:1 in Properties");
      columns.radius = columns.count;
    }
    columns.count += width;
  }
  if (!columns.position || !columns.radius) lines.fail("expected Properties with pos:R:3 and radius:R:1, got '" + properties + "'");
  return columns;
}

std::vector<bool> periodicity_of(const TextLines& lines, const std::map<std::string, std::string>& pairs) {
  const auto found = pairs.find("pbc");
  if (found == pairs.end()) return {true, true, true};  // the convention when a Lattice is given
  const auto flags = split_fields(found->second);
  if (flags.size() != 3) lines.fail("expected pbc=\"T T T\" (three flags), got '" + found->second + "'");
  std::vector<bool> periodic;
  for (std::string_view flag : flags) {
    const std::string f = lowercase(flag);
    if (f != "t" && f != "true" && f != "1" && f != "f" && f != "false" && f != "0")
      lines.fail("expected T or F in pbc, got '" + std::string(flag) + "'");
    periodic.push_back(f == "t" || f == "true" || f == "1");
  }
  if (!periodic[0] || !periodic[1])
    lines.fail("pbc must be T along x and y: hardpack packings are periodic (F along z only for a 2D packing)");
  return periodic;
}

// OVITO's Aspherical Shape: an ellipse's semi-axes (aspect r, r, r); for a spherocylinder (OVITO's
// spherocylinder shape) the radius and the length of the cylindrical part, (r, r, L), along body z.
std::array<double, 3> extended_xyz_shape(const Packing& packing, std::size_t i) {
  const double r = packing.radii[i];
  if (packing.shape.kind == ShapeKind::spherocylinder) return {r, r, 2 * r * (packing.shape.aspect - 1)};
  return {packing.shape.aspect * r, r, r};
}

}  // namespace

std::string extended_xyz_text(const Packing& packing) {
  const bool flat = packing.dimension == 2;
  const ShapeKind kind = packing.shape.kind;
  const double thickness = 2 * *std::max_element(packing.radii.begin(), packing.radii.end());
  const std::string lx = format_double(packing.box[0]), ly = format_double(packing.box[1]);
  const std::string lz = format_double(flat ? thickness : packing.box[2]);
  // Dimers as their two spheres each, numbered by the dimer they belong to.
  const std::size_t lines = kind == ShapeKind::dimer ? 2 * packing.size() : packing.size();
  std::string properties = "species:S:1:pos:R:3:radius:R:1";
  if (kind == ShapeKind::ellipse || kind == ShapeKind::spherocylinder) properties += ":orientation:R:4:aspherical_shape:R:3";
  if (kind == ShapeKind::dimer) properties += ":dimer:I:1";
  std::string text = std::to_string(lines) + "\n";
  text += "Lattice=\"" + lx + " 0 0 0 " + ly + " 0 0 0 " + lz + "\" Properties=" + properties + " pbc=\"T T " +
          (flat ? "F" : "T") + "\"";
  if (!packing.shape.is_sphere())
    text += std::string(" shape=") + shape_kind_name(kind) + " aspect=" + format_double(packing.shape.aspect);
  text += "\n";
  for (std::size_t i = 0; i < packing.size(); ++i) {
    if (kind == ShapeKind::dimer) {
      for (const auto& centre : dimer_sphere_centres(packing, i)) {
        text += "D";
        for (double x : centre) append_number(text, x);
        append_number(text, packing.radii[i]);
        text += " " + std::to_string(i + 1) + "\n";
      }
      continue;
    }
    text += "X";
    append_xyz(text, packing, i);
    append_number(text, packing.radii[i]);
    if (!packing.shape.is_sphere()) {
      // OVITO's order: x, y, z, w.
      const auto [w, x, y, z] = orientation_quaternion(packing, i);
      for (double q : {x, y, z, w}) append_number(text, q);
      for (double semi_axis : extended_xyz_shape(packing, i)) append_number(text, semi_axis);
    }
    text += '\n';
  }
  return text;
}

ImportedPacking read_extended_xyz(const std::string& path, const ReadOptions& options) {
  TextLines lines(path);
  lines.require_next("the number of particles");
  const auto count_fields = split_fields(lines.line());
  if (count_fields.size() != 1) lines.fail("expected the number of particles alone on the first line");
  const std::uint64_t count = lines.to_count(count_fields[0], "the number of particles");
  if (count == 0) lines.fail("the file holds no particles");

  lines.require_next("the comment line with Lattice and Properties");
  const auto pairs = comment_pairs(lines);
  const auto lattice = pairs.find("lattice");
  if (lattice == pairs.end()) lines.fail("expected a Lattice=\"...\" key: the periodic box");
  const auto properties = pairs.find("properties");
  if (properties == pairs.end()) lines.fail("expected a Properties=... key naming pos and radius");
  const Columns columns = columns_of(lines, properties->second);
  const std::vector<bool> periodic = periodicity_of(lines, pairs);

  const auto cell = split_fields(lattice->second);
  if (cell.size() != 9) lines.fail("expected nine numbers in Lattice, got " + std::to_string(cell.size()));
  BoxBounds bounds;
  double* lo = bounds.lo;
  double* hi = bounds.hi;
  for (int a = 0; a < 9; ++a) {
    const double value = lines.to_number(cell[a], "a Lattice component");
    if (a % 4 == 0 && !(value > 0)) lines.fail("the Lattice's diagonal must be > 0, got '" + std::string(cell[a]) + "'");
    if (a % 4 != 0 && value != 0) lines.fail("only orthorhombic boxes are supported: the Lattice must be diagonal");
    if (a % 4 == 0) hi[a / 4] = value;
  }
  if (const auto origin = pairs.find("origin"); origin != pairs.end()) {
    const auto shift = split_fields(origin->second);
    if (shift.size() != 3) lines.fail("expected three numbers in Origin");
    for (int a = 0; a < 3; ++a) {
      lo[a] = lines.to_number(shift[a], "an Origin component");
      hi[a] += lo[a];
    }
  }
  // Not periodic along z: a 2D packing, for which the z range only has to straddle z = 0.
  if (!periodic[2]) lo[2] = -1, hi[2] = 1;
  const std::size_t comment_line = lines.number();

  std::vector<ParticleRecord> records;
  records.reserve(count);
  for (std::uint64_t k = 0; k < count; ++k) {
    lines.require_next(std::to_string(count) + " particle lines");
    const auto fields = split_fields(lines.line());
    if (fields.size() != columns.count)
      lines.fail("expected " + std::to_string(columns.count) + " fields as Properties says, got " + std::to_string(fields.size()));
    ParticleRecord record{};
    for (int a = 0; a < 3; ++a) record.x[a] = lines.to_number(fields[*columns.position + a], std::string(1, "xyz"[a]));
    record.radius = lines.to_number(fields[*columns.radius], "radius");
    record.line = lines.number();
    record.id = k;
    records.push_back(record);
  }
  while (lines.next())
    if (!split_fields(lines.line()).empty())
      lines.fail("expected the end of the file after " + std::to_string(count) + " particles (files of several frames are not supported)");

  ImportedPacking result = packing_from_records(records, bounds, path, options);
  if (!periodic[2] && result.packing.dimension != 2)
    fail_at_line(path, comment_line, "pbc is F along z but not every z is 0: only a 2D packing may be non-periodic along z");
  return result;
}

}  // namespace hardpack
