#include "interop/format_dispatch.hpp"

#include <algorithm>
#include <array>
#include <filesystem>

#include "analysis/contact_network.hpp"
#include "core/box_fit.hpp"
#include "interop/extended_xyz.hpp"
#include "interop/lammps_data.hpp"
#include "interop/lammps_dump.hpp"
#include "interop/text_columns.hpp"
#include "interop/text_lines.hpp"
#include "interop/xyzd.hpp"
#include "io/atomic_file.hpp"
#include "io/packing_json.hpp"
#include "scene/scene.hpp"

namespace hardpack {
namespace {

struct FormatEntry {
  PackingFormat format;
  const char* name;
  std::vector<std::string> extensions;
};

const std::array<FormatEntry, 7>& format_table() {
  static const std::array<FormatEntry, 7> table = {{
      {PackingFormat::json, "json", {".json"}},
      {PackingFormat::lammps_data, "lammps-data", {".data", ".lammpsdata"}},
      {PackingFormat::lammps_dump, "lammps-dump", {".dump", ".lammpstrj"}},
      {PackingFormat::extended_xyz, "extxyz", {".xyz", ".extxyz"}},
      {PackingFormat::csv, "csv", {".csv"}},
      {PackingFormat::text, "text", {".txt", ".dat"}},
      {PackingFormat::xyzd, "xyzd", {".xyzd"}},
  }};
  return table;
}

const FormatEntry& entry_of(PackingFormat format) {
  return *std::find_if(format_table().begin(), format_table().end(), [&](const FormatEntry& e) { return e.format == format; });
}

}  // namespace

std::string packing_format_list() {
  std::string list;
  for (const FormatEntry& e : format_table()) {
    list += (list.empty() ? "" : ", ") + std::string(e.name) + " (";
    for (std::size_t k = 0; k < e.extensions.size(); ++k) list += (k ? " " : "") + e.extensions[k];
    list += ")";
  }
  return list;
}

PackingFormat packing_format_named(const std::string& name) {
  for (const FormatEntry& e : format_table())
    if (name == e.name) return e.format;
  throw ValidationError("unknown format '" + name + "': expected one of " + packing_format_list());
}

std::string packing_format_name(PackingFormat format) { return entry_of(format).name; }

PackingFormat packing_format_of_path(const std::string& path) {
  const std::string extension = std::filesystem::path(path).extension().string();
  for (const FormatEntry& e : format_table())
    if (std::find(e.extensions.begin(), e.extensions.end(), extension) != e.extensions.end()) return e.format;
  throw ValidationError(path + ": cannot tell the format from the extension '" + extension +
                        "': name it with --from or --to, one of " + packing_format_list());
}

namespace {

ImportedPacking read_packing(const std::string& path, PackingFormat format, const ReadOptions& options) {
  switch (format) {
    case PackingFormat::json: {
      ImportedPacking imported;
      PackingDocument loaded = load_packing_document(path);
      imported.packing = std::move(loaded.packing);
      const auto units = loaded.document.find("units");
      if (units != loaded.document.end() && units->is_object() && units->contains("length") && (*units)["length"].is_string())
        imported.length_unit = (*units)["length"].get<std::string>();
      return imported;
    }
    case PackingFormat::lammps_data: return read_lammps_data(path, options);
    case PackingFormat::lammps_dump: return read_lammps_dump(path, options);
    case PackingFormat::extended_xyz: return read_extended_xyz(path, options);
    case PackingFormat::csv:
    case PackingFormat::text: return read_text_columns(path, options);
    case PackingFormat::xyzd: return read_xyzd(path, options);
  }
  throw std::logic_error("import_packing: unhandled format");
}

void refuse(const std::string& option, const std::string& reason) { throw ValidationError(option + ": " + reason); }

}  // namespace

ImportedPacking import_packing(const std::string& path, PackingFormat format, const ReadOptions& options) {
  ImportedPacking imported = read_packing(path, format, options);
  // A json packing's reader has checked its walls already, at the file's own wall_overlap_tolerance.
  const auto crossing =
      format == PackingFormat::json ? std::nullopt : find_wall_crossing(imported.packing, options.wall_overlap_tolerance);
  if (crossing)
    throw ValidationError(path + ": " +
                          describe_wall_crossing(imported.packing, *crossing, imported.where(crossing->particle)) +
                          (imported.wall_crossing_hint.empty() ? "" : " (" + imported.wall_crossing_hint + ")"));
  if (const auto misfit = find_box_misfit(imported.packing))
    throw ValidationError(path + ": " + describe_box_misfit(*misfit, imported.where(misfit->particle)));
  if (options.scale != 1) scale_lengths(imported.packing, options.scale);
  return imported;
}

void check_options_apply(PackingFormat from, PackingFormat to, const ConversionRequest& request) {
  const std::string input = "does not apply to " + packing_format_name(from) + " input";
  if (request.read.wrap && (from == PackingFormat::json || from == PackingFormat::xyzd))
    refuse("--wrap", input + (from == PackingFormat::json ? " (its positions lie in [0, L))" : " (always wrapped)"));
  if (!request.read.box.empty() && (from == PackingFormat::json || from == PackingFormat::extended_xyz))
    refuse("--box", input + " (the file's box is used)");
  if (request.read.xyzd_diameters != XyzdDiameters::automatic && from != PackingFormat::xyzd)
    refuse("--xyzd-diameters", input + " (only to xyzd)");
  if (request.density && to != PackingFormat::lammps_data)
    refuse("--density", "does not apply to " + packing_format_name(to) + " output (only to lammps-data)");
  if (request.read.container && from != PackingFormat::lammps_dump && from != PackingFormat::lammps_data)
    refuse("--container", input + " (only to lammps-dump and lammps-data, which cannot hold one)");
  if (request.input_snippets && to != PackingFormat::lammps_data)
    refuse("--liggghts-input, --lammps-input", "do not apply to " + packing_format_name(to) +
                                                   " output (only to lammps-data, which they read)");
  if (request.contact_forces && from != PackingFormat::lammps_dump && from != PackingFormat::lammps_data)
    refuse("--contact-forces", input + ": the forces name atoms by their LAMMPS IDs, so the packing must be a lammps-dump or lammps-data file");
  if (request.contact_forces && to != PackingFormat::json)
    refuse("--contact-forces", "does not apply to " + packing_format_name(to) + " output: only a json packing holds contact forces");
}

void check_no_overlaps(const ImportedPacking& imported, const std::string& path, double tolerance) {
  const std::vector<Overlap> overlaps = find_overlaps(imported.packing, tolerance);
  if (overlaps.empty()) return;
  const Overlap& worst =
      *std::min_element(overlaps.begin(), overlaps.end(), [](const Overlap& a, const Overlap& b) { return a.gap < b.gap; });
  throw ValidationError(path + ": " + std::to_string(overlaps.size()) + " overlapping pair(s) (relative gap below -" +
                        format_double(tolerance) + "); the worst: particles " + std::to_string(worst.i) + " (" +
                        imported.where(worst.i) + ") and " + std::to_string(worst.j) + " (" + imported.where(worst.j) +
                        "), relative gap " + format_double(worst.gap) + " (--overlap-tolerance sets the bound)");
}

void export_packing(const std::string& path, PackingFormat format, const Packing& packing, const WriteOptions& options) {
  // Formats that cannot say what bounds the packing would lose it.
  const bool holds_walls = format == PackingFormat::json || format == PackingFormat::lammps_data ||
                           format == PackingFormat::lammps_dump;
  const bool holds_container = format == PackingFormat::json || format == PackingFormat::lammps_data;
  if (!holds_walls && !packing.boundary.fully_periodic(packing.dimension))
    throw ValidationError(path + ": " + packing_format_name(format) +
                          " files hold periodic packings only, and this one has walls: write json, lammps-data or "
                          "lammps-dump");
  if (!holds_container && packing.boundary.container)
    throw ValidationError(path + ": " + packing_format_name(format) +
                          " files cannot hold the packing's container: write json or lammps-data");
  // Formats without orientations hold spheres only; LAMMPS data files hold ellipses as ellipsoids.
  const ShapeKind kind = packing.shape.kind;
  const bool holds_shape = packing.shape.is_sphere() || format == PackingFormat::json || format == PackingFormat::lammps_dump ||
                           format == PackingFormat::extended_xyz || (format == PackingFormat::lammps_data && kind == ShapeKind::ellipse);
  if (!holds_shape)
    throw ValidationError(path + ": " + packing_format_name(format) + " files cannot hold " + shape_kind_name(kind) +
                          " particles (their orientations): write json, extxyz or lammps-dump" +
                          (kind == ShapeKind::ellipse ? ", or lammps-data" : ""));
  switch (format) {
    case PackingFormat::json: {
      nlohmann::json document = packing_to_json(packing);
      if (options.json_members.is_object()) document.update(options.json_members);
      // A packing relaxed with soft contacts may overlap its walls: the file says how deeply, or it
      // would not read back (io/packing_json.hpp).
      document.erase("wall_overlap_tolerance");
      if (const double overlap = deepest_wall_overlap(packing); overlap > box_fit_round_off)
        document["wall_overlap_tolerance"] = overlap;
      save_json(path, document);
      return;
    }
    case PackingFormat::lammps_data: return write_file_atomically(path, lammps_data_text(packing, {options.lammps_density}));
    case PackingFormat::lammps_dump: return write_file_atomically(path, lammps_dump_text(packing));
    case PackingFormat::extended_xyz: return write_file_atomically(path, extended_xyz_text(packing));
    case PackingFormat::csv: return write_file_atomically(path, text_columns_text(packing, ','));
    case PackingFormat::text: return write_file_atomically(path, text_columns_text(packing, ' '));
    case PackingFormat::xyzd: {
      const XyzdFiles files = xyzd_files(packing);
      write_file_atomically(path, files.xyzd);
      write_file_atomically(nfo_path_for(path), files.nfo);
      return;
    }
  }
  throw std::logic_error("export_packing: unhandled format");
}

}  // namespace hardpack
