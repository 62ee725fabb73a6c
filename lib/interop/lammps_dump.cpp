#include "interop/lammps_dump.hpp"

#include <algorithm>
#include <cstdint>
#include <optional>

#include "interop/dump_items.hpp"
#include "interop/lammps_data.hpp"
#include "interop/particle_orientation.hpp"
#include "interop/text_lines.hpp"

namespace hardpack {
namespace {

struct Snapshot {
  std::optional<std::uint64_t> atoms;
  std::optional<BoxBounds> bounds;
  std::optional<std::uint64_t> timestep;
  std::string shrink_wrapped;  // "z 'fs'" for the axes with an s or m bound, if any
  std::uint64_t bounds_line = 0;
};

BoxBounds read_box_bounds(TextLines& lines, const std::vector<std::string_view>& flags, Snapshot& snapshot) {
  snapshot.bounds_line = lines.number();
  if (std::find(flags.begin(), flags.end(), "xy") != flags.end()) lines.fail("triclinic boxes (xy xz yz tilt) are not supported");
  if (flags.size() != 3) lines.fail("expected three boundary flags after BOX BOUNDS, such as 'pp pp pp'");
  BoxBounds bounds;
  // LAMMPS's flags per axis: pp periodic; otherwise two of f (fixed), s (shrink-wrapped), m
  // (shrink-wrapped with a minimum) for the lower and upper bound: walls at the bounds.
  for (int a = 0; a < 3; ++a) {
    const std::string_view flag = flags[a];
    const auto walled = [](char c) { return c == 'f' || c == 's' || c == 'm'; };
    if (flag == "pp") continue;
    if (flag.size() != 2 || !walled(flag[0]) || !walled(flag[1]))
      lines.fail("boundary '" + std::string(flag) + "' along " + "xyz"[a] +
                 ": expected 'pp' (periodic) or two of f, s, m (walls at the bounds)");
    bounds.periodic[a] = false;
    if (flag != "ff")
      snapshot.shrink_wrapped += (snapshot.shrink_wrapped.empty() ? "" : ", ") + std::string(1, "xyz"[a]) + " '" +
                                 std::string(flag) + "'";
  }
  for (int a = 0; a < 3; ++a) {
    const std::string axis(1, "xyz"[a]);
    lines.require_next(axis + "lo " + axis + "hi");
    const auto fields = split_fields(lines.line());
    if (fields.size() != 2) lines.fail("expected '" + axis + "lo " + axis + "hi', got " + std::to_string(fields.size()) + " fields");
    bounds.lo[a] = lines.to_number(fields[0], axis + "lo");
    bounds.hi[a] = lines.to_number(fields[1], axis + "hi");
    if (!(bounds.hi[a] > bounds.lo[a])) lines.fail(axis + "hi must be greater than " + axis + "lo");
    bounds.lo_text[a] = fields[0];
    bounds.hi_text[a] = fields[1];
    bounds.line[a] = lines.number();
  }
  return bounds;
}

// Index of the first column named by one of the names, if any.
std::optional<std::size_t> column_of(const std::vector<std::string_view>& columns, std::initializer_list<std::string_view> names) {
  for (std::string_view name : names) {
    const auto found = std::find(columns.begin(), columns.end(), name);
    if (found != columns.end()) return static_cast<std::size_t>(found - columns.begin());
  }
  return std::nullopt;
}

ImportedPacking read_atoms(TextLines& lines, const std::vector<std::string_view>& header, const Snapshot& snapshot,
                           const ReadOptions& options) {
  if (!snapshot.atoms) lines.fail("expected 'ITEM: NUMBER OF ATOMS' before 'ITEM: ATOMS'");
  if (!snapshot.bounds) lines.fail("expected 'ITEM: BOX BOUNDS' before 'ITEM: ATOMS'");
  if (*snapshot.atoms == 0) lines.fail("the snapshot holds no atoms");
  const std::vector<std::string> columns_text(header.begin(), header.end());  // the line is about to change
  const std::vector<std::string_view> columns(columns_text.begin(), columns_text.end());
  const auto id = column_of(columns, {"id"});
  const std::optional<std::size_t> axis[3] = {column_of(columns, {"x", "xu"}), column_of(columns, {"y", "yu"}),
                                              column_of(columns, {"z", "zu"})};
  const auto radius = column_of(columns, {"radius"});
  const auto diameter = column_of(columns, {"diameter"});
  if (!axis[0] || !axis[1] || !axis[2] || !(radius || diameter))
    lines.fail("expected columns x y z (or xu yu zu) and radius (or diameter)");

  std::vector<ParticleRecord> atoms;
  atoms.reserve(*snapshot.atoms);
  for (std::uint64_t k = 0; k < *snapshot.atoms; ++k) {
    lines.require_next(std::to_string(*snapshot.atoms) + " atom lines");
    const auto fields = split_fields(lines.line());
    if (fields.size() != columns.size())
      lines.fail("expected " + std::to_string(columns.size()) + " columns (" + columns_text.front() + " ...), got " +
                 std::to_string(fields.size()));
    ParticleRecord record{};
    for (int a = 0; a < 3; ++a) record.x[a] = lines.to_number(fields[*axis[a]], std::string(columns[*axis[a]]));
    record.radius = radius ? lines.to_number(fields[*radius], "radius") : lines.to_number(fields[*diameter], "diameter") / 2;
    record.line = lines.number();
    record.id = id ? lines.to_count(fields[*id], "id") : k;
    atoms.push_back(record);
  }
  sort_by_id(atoms, lines.path(), "id");
  ImportedPacking result = packing_from_records(atoms, *snapshot.bounds, lines.path(), options);
  result.timestep = snapshot.timestep;
  if (!snapshot.shrink_wrapped.empty())
    result.wall_crossing_hint = "line " + std::to_string(snapshot.bounds_line) + ", BOX BOUNDS, is shrink-wrapped along " +
                                snapshot.shrink_wrapped +
                                ": such a bound follows the atoms' centres, not the walls; dump a run with f bounds at the walls";
  return result;
}

}  // namespace

std::string lammps_dump_text(const Packing& packing) {
  const bool flat = packing.dimension == 2;
  std::string text = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n" + std::to_string(packing.size()) + "\nITEM: BOX BOUNDS " +
                     lammps_boundary_flags(packing, "pp", "ff") + "\n";
  for (int a = 0; a < 2; ++a) text += "0 " + format_double(packing.box[a]) + "\n";
  text += flat ? "-0.5 0.5\n" : "0 " + format_double(packing.box[2]) + "\n";
  const bool shaped = !packing.shape.is_sphere();
  text += std::string("ITEM: ATOMS id type x y z radius") + (shaped ? " quatw quati quatj quatk" : "") + "\n";
  for (std::size_t i = 0; i < packing.size(); ++i) {
    text += std::to_string(i + 1) + " 1";
    append_xyz(text, packing, i);
    append_number(text, packing.radii[i]);
    if (shaped)
      for (double q : orientation_quaternion(packing, i)) append_number(text, q);
    text += '\n';
  }
  return text;
}

ImportedPacking read_lammps_dump(const std::string& path, const ReadOptions& options) {
  TextLines lines(path);
  std::optional<ImportedPacking> last;
  Snapshot snapshot;
  while (const auto words = next_dump_item(lines)) {
    const std::string item = words->empty() ? "" : (*words)[0];
    if (item == "TIMESTEP") {
      snapshot = {};
      snapshot.timestep = dump_item_count(lines, "the timestep");
    } else if (item == "NUMBER" && words->size() == 3 && (*words)[1] == "OF" && (*words)[2] == "ATOMS") {
      snapshot.atoms = dump_item_count(lines, "the number of atoms");
    } else if (item == "BOX" && words->size() >= 2 && (*words)[1] == "BOUNDS") {
      snapshot.bounds = read_box_bounds(lines, {words->begin() + 2, words->end()}, snapshot);
    } else if (item == "ATOMS") {
      last = read_atoms(lines, {words->begin() + 1, words->end()}, snapshot, options);
    } else {
      lines.fail("expected ITEM: TIMESTEP, NUMBER OF ATOMS, BOX BOUNDS or ATOMS, got '" + lines.line() + "'");
    }
  }
  if (!last) fail_at_line(path, lines.number(), "expected an 'ITEM: ATOMS' snapshot, got the end of the file");
  return std::move(*last);
}

}  // namespace hardpack
