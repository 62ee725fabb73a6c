#include "interop/lammps_data.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <optional>
#include <stdexcept>

#include "interop/particle_orientation.hpp"
#include "interop/text_lines.hpp"

namespace hardpack {
namespace {

// The z bounds of a 2D packing: LAMMPS wants a z range that straddles 0 in 2D.
constexpr double flat_z_lo = -0.5, flat_z_hi = 0.5;

// The text of a line before any '#' comment.
std::string_view before_comment(const std::string& line) {
  return std::string_view(line).substr(0, line.find('#'));
}

struct Header {
  std::uint64_t atoms = 0;
  std::uint64_t atom_types = 0;
  bool has_atoms = false;
  BoxBounds bounds;
  bool has_axis[3] = {false, false, false};
};

void read_header_line(const TextLines& lines, const std::vector<std::string_view>& fields, Header& header) {
  static const char* const bounds[3][2] = {{"xlo", "xhi"}, {"ylo", "yhi"}, {"zlo", "zhi"}};
  for (int a = 0; a < 3; ++a) {
    if (fields.size() == 4 && fields[2] == bounds[a][0] && fields[3] == bounds[a][1]) {
      BoxBounds& box = header.bounds;
      box.lo[a] = lines.to_number(fields[0], bounds[a][0]);
      box.hi[a] = lines.to_number(fields[1], bounds[a][1]);
      if (!(box.hi[a] > box.lo[a])) lines.fail(std::string(bounds[a][1]) + " must be greater than " + bounds[a][0]);
      box.lo_text[a] = fields[0];
      box.hi_text[a] = fields[1];
      box.line[a] = lines.number();
      header.has_axis[a] = true;
      return;
    }
  }
  if (fields.size() >= 4 && fields[3] == "xy") lines.fail("triclinic boxes (xy xz yz tilt) are not supported");
  if (fields.size() == 2 && fields[1] == "atoms") {
    header.atoms = lines.to_count(fields[0], "the number of atoms");
    header.has_atoms = true;
  } else if (fields.size() == 3 && fields[1] == "atom" && fields[2] == "types") {
    header.atom_types = lines.to_count(fields[0], "the number of atom types");
  } else {
    // Other counts ("0 bonds", "2 extra bond per atom") concern styles hardpack does not write.
    lines.to_count(fields[0], "a header line: a count and a keyword, or box bounds");
  }
}

// Skips the blank line after a section keyword, then `count` entries.
void skip_section(TextLines& lines, std::uint64_t count, const std::string& section) {
  for (std::uint64_t k = 0; k < count;) {
    lines.require_next(std::to_string(count) + " lines of the " + section + " section");
    if (!split_fields(before_comment(lines.line())).empty()) ++k;
  }
}

std::vector<ParticleRecord> read_atoms(TextLines& lines, std::uint64_t count) {
  std::vector<ParticleRecord> atoms;
  atoms.reserve(count);
  while (atoms.size() < count) {
    lines.require_next(std::to_string(count) + " lines in the Atoms section (one per atom)");
    const auto fields = split_fields(before_comment(lines.line()));
    if (fields.empty()) continue;
    if (fields.size() != 7 && fields.size() != 10)
      lines.fail("expected 'atom-ID atom-type diameter density x y z' (atom_style sphere, optionally with 3 image flags), got " +
                 std::to_string(fields.size()) + " fields");
    ParticleRecord atom{};
    atom.id = lines.to_count(fields[0], "atom-ID");
    lines.to_count(fields[1], "atom-type");
    atom.radius = lines.to_number(fields[2], "diameter") / 2;
    if (!(atom.radius > 0)) lines.fail("diameter must be > 0 (0 is a point particle), got '" + std::string(fields[2]) + "'");
    lines.to_number(fields[3], "density");
    for (int a = 0; a < 3; ++a) atom.x[a] = lines.to_number(fields[4 + a], std::string(1, "xyz"[a]));
    atom.line = lines.number();
    atoms.push_back(atom);
  }
  return atoms;
}

// The boundary and container that hardpack writes into its title line ("... (boundary p p f,
// container cylinder z 3.5), ..."), or none for a title that another program wrote.
std::optional<Boundary> boundary_of_title(const TextLines& lines) {
  const std::string& title = lines.line();
  if (!title.starts_with("LAMMPS data file from hardpack:")) return std::nullopt;
  const std::size_t open = title.find("(boundary ");
  const std::size_t close = title.find(')', open);
  if (open == std::string::npos || close == std::string::npos) return std::nullopt;
  const auto fields = split_fields(std::string_view(title).substr(open + 1, close - open - 1), " ,");
  Boundary boundary;
  if (fields.size() < 4) lines.fail("hardpack's title must give three boundary flags after 'boundary'");
  for (int a = 0; a < 3; ++a) {
    if (fields[1 + a] != "p" && fields[1 + a] != "f") lines.fail("hardpack's title: boundary flags must be p or f");
    boundary.periodic[a] = fields[1 + a] == "p";
  }
  for (std::size_t k = 4; k < fields.size(); ++k) {
    if (fields[k] != "container") continue;
    Container container;
    const bool cylinder = k + 1 < fields.size() && fields[k + 1] == "cylinder";
    if (cylinder && k + 3 < fields.size() && fields[k + 2].size() == 1 && fields[k + 2][0] >= 'x' && fields[k + 2][0] <= 'z') {
      container.shape = Container::Shape::cylinder;
      container.axis = fields[k + 2][0] - 'x';
      container.radius = lines.to_number(fields[k + 3], "the container's radius");
    } else if (k + 2 < fields.size() && fields[k + 1] == "sphere") {
      container.radius = lines.to_number(fields[k + 2], "the container's radius");
    } else {
      lines.fail("hardpack's title: expected 'container cylinder AXIS R' or 'container sphere R'");
    }
    boundary.container = container;
  }
  return boundary;
}

// atom_style ellipsoid: "atom-ID atom-type ellipsoidflag density x y z", then per atom its three
// diameters along the body axes (an ellipse 2 aspect r, 2 r, and 2 r across the plane) and its
// quaternion w i j k (the rotation about z by the ellipse's angle).
std::string ellipsoid_sections(const Packing& packing, const std::string& density) {
  std::string text = "\nAtoms # ellipsoid\n\n";
  for (std::size_t i = 0; i < packing.size(); ++i) {
    text += std::to_string(i + 1) + " 1 1 " + density;
    append_xyz(text, packing, i);
    text += "\n";
  }
  text += "\nEllipsoids\n\n";
  for (std::size_t i = 0; i < packing.size(); ++i) {
    const double diameter = 2 * packing.radii[i];
    text += std::to_string(i + 1);
    for (double d : {packing.shape.aspect * diameter, diameter, diameter}) append_number(text, d);
    for (double q : orientation_quaternion(packing, i)) append_number(text, q);
    text += "\n";
  }
  return text;
}

}  // namespace

std::string lammps_boundary_flags(const Packing& packing, const std::string& periodic, const std::string& walled) {
  std::string flags;
  for (int a = 0; a < 3; ++a)
    flags += (a ? " " : "") + (a >= packing.dimension || packing.boundary.periodic[a] ? periodic : walled);
  return flags;
}

std::string lammps_data_text(const Packing& packing, const LammpsDataOptions& options) {
  const bool flat = packing.dimension == 2;
  const Boundary& boundary = packing.boundary;
  std::string container;
  if (boundary.container)
    container = boundary.container->shape == Container::Shape::cylinder
                    ? ", container cylinder " + std::string(1, "xyz"[boundary.container->axis]) + " " +
                          format_double(boundary.container->radius)
                    : ", container sphere " + format_double(boundary.container->radius);
  const bool ellipses = packing.shape.kind == ShapeKind::ellipse;
  if (!packing.shape.is_sphere() && !ellipses)
    throw std::invalid_argument("lammps_data_text: spheres or ellipses only (export_packing refuses the others)");
  const std::string particles = ellipses ? " ellipses" : flat ? " disks" : " spheres";
  std::string text = "LAMMPS data file from hardpack: " + std::string(flat ? "2D packing of " : "3D packing of ") +
                     std::to_string(packing.size()) + particles +
                     (ellipses ? " (aspect " + format_double(packing.shape.aspect) + ")" : "") + ", " +
                     (boundary.fully_periodic(packing.dimension) ? "periodic" : "walled") + " box (boundary " +
                     lammps_boundary_flags(packing, "p", "f") + (flat ? ", dimension 2" : "") + container +
                     "), atom_style " + (ellipses ? "ellipsoid" : "sphere") + "\n\n";
  text += std::to_string(packing.size()) + " atoms\n1 atom types\n";
  if (ellipses) text += std::to_string(packing.size()) + " ellipsoids\n";
  text += "\n";
  static const char* const bounds[3] = {"xlo xhi", "ylo yhi", "zlo zhi"};
  for (int a = 0; a < 3; ++a) {
    const bool planar_axis = a == 2 && flat;
    text += planar_axis ? format_double(flat_z_lo) + " " + format_double(flat_z_hi)
                        : "0 " + format_double(packing.box[a]);
    text += std::string(" ") + bounds[a] + "\n";
  }
  const std::string density = format_double(options.density);
  if (ellipses) return text + ellipsoid_sections(packing, density);
  text += "\nAtoms # sphere\n\n";
  for (std::size_t i = 0; i < packing.size(); ++i) {
    text += std::to_string(i + 1) + " 1 " + format_double(2 * packing.radii[i]) + " " + density;
    append_xyz(text, packing, i);
    text += "\n";
  }
  return text;
}

ImportedPacking read_lammps_data(const std::string& path, const ReadOptions& options) {
  TextLines lines(path);
  lines.require_next("a title line");
  Header header;
  const std::optional<Boundary> titled = boundary_of_title(lines);
  if (titled)
    for (int a = 0; a < 3; ++a) header.bounds.periodic[a] = titled->periodic[a];
  std::vector<ParticleRecord> atoms;
  bool has_atoms_section = false;
  while (lines.next()) {
    const auto fields = split_fields(before_comment(lines.line()));
    if (fields.empty()) continue;
    const bool section = std::isalpha(static_cast<unsigned char>(fields[0].front()));
    if (!section) {
      if (has_atoms_section) lines.fail("expected a section keyword, got '" + std::string(fields[0]) + "'");
      read_header_line(lines, fields, header);
      continue;
    }
    const std::string keyword(fields[0]);
    if (keyword == "Atoms") {
      const std::size_t comment = lines.line().find('#');
      const auto style_fields =
          split_fields(comment == std::string::npos ? std::string_view() : std::string_view(lines.line()).substr(comment + 1));
      if (!style_fields.empty() && style_fields[0] != "sphere")
        lines.fail("expected atom_style sphere, got 'Atoms # " + std::string(style_fields[0]) + "'");
      if (!header.has_atoms) lines.fail("the header must give the number of atoms before the Atoms section");
      for (int a = 0; a < 3; ++a)
        if (!header.has_axis[a]) lines.fail(std::string("the header must give the ") + "xyz"[a] + " box bounds before the Atoms section");
      atoms = read_atoms(lines, header.atoms);
      has_atoms_section = true;
    } else if (keyword == "Velocities") {
      skip_section(lines, header.atoms, keyword);
    } else if (keyword == "Masses") {
      skip_section(lines, header.atom_types, keyword);
    } else {
      lines.fail("section '" + keyword + "' is not supported (expected Atoms, Velocities or Masses of atom_style sphere)");
    }
  }
  if (!has_atoms_section) fail_at_line(path, lines.number(), "expected an Atoms section, got the end of the file");
  if (atoms.empty()) fail_at_line(path, lines.number(), "the file holds no atoms");

  sort_by_id(atoms, path, "atom-ID");
  ImportedPacking imported = packing_from_records(atoms, header.bounds, path, options);
  if (titled && titled->container) {
    if (options.container && options.container != titled->container)
      fail_at_line(path, 1, "--container disagrees with the container the title gives");
    imported.packing.boundary.container = titled->container;
    try {
      check_boundary(imported.packing.boundary, imported.packing.box);
    } catch (const std::invalid_argument& error) {
      fail_at_line(path, 1, std::string("the title's container: ") + error.what());
    }
  }
  return imported;
}

}  // namespace hardpack
