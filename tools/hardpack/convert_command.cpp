// hardpack convert: a packing from one file format to another (JSON, LAMMPS data and dump, extended
// XYZ, CSV and text columns, PackingGeneration's .xyzd), checked for overlaps before anything is written.
#include <chrono>
#include <cstdio>

#include "commands.hpp"
#include "interop/format_dispatch.hpp"
#include "interop/text_lines.hpp"
#include "io/output_claim.hpp"
#include "provenance.hpp"
#include "scene/scene.hpp"

namespace hardpack::cli {
namespace {

struct ConvertOptions {
  std::string input, output;
  std::optional<PackingFormat> from, to;
  ReadOptions read;
  double overlap_tolerance = 1e-6;
  double density = 1.0;
};

double positive_number(const std::string& text, const std::string& option) {
  const auto value = parse_finite(text);
  if (!value || !(*value > 0)) throw ValidationError(option + ": must be a number > 0, got '" + text + "'");
  return *value;
}

std::vector<double> box_lengths_of(const std::string& text) {
  std::vector<double> box;
  for (std::string_view field : split_fields(text, ",")) box.push_back(positive_number(std::string(field), "--box"));
  if (box.size() != 2 && box.size() != 3) throw ValidationError("--box: must be L1,L2 or L1,L2,L3, got '" + text + "'");
  return box;
}

XyzdDiameters xyzd_diameters_named(const std::string& name) {
  if (name == "porosity") return XyzdDiameters::porosity;
  if (name == "contact") return XyzdDiameters::contact;
  if (name == "stored") return XyzdDiameters::stored;
  throw ValidationError("--xyzd-diameters: must be porosity, contact or stored, got '" + name + "'");
}

ConvertOptions parse(const Arguments& args) {
  ConvertOptions o;
  std::vector<std::string> files;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    auto value = [&](const char* name) { return option_value(args, k, name); };
    if (a == "--from") o.from = packing_format_named(value("--from"));
    else if (a == "--to") o.to = packing_format_named(value("--to"));
    else if (a == "--box") o.read.box = box_lengths_of(value("--box"));
    else if (a == "--wrap") o.read.wrap = true;
    else if (a == "--xyzd-diameters") o.read.xyzd_diameters = xyzd_diameters_named(value("--xyzd-diameters"));
    else if (a == "--overlap-tolerance") o.overlap_tolerance = positive_number(value("--overlap-tolerance"), "--overlap-tolerance");
    else if (a == "--density") o.density = positive_number(value("--density"), "--density");
    else if (!a.empty() && a[0] == '-') throw ValidationError("unknown option " + a);
    else files.push_back(a);
  }
  if (files.size() != 2) throw ValidationError("expected IN and OUT files, got " + std::to_string(files.size()) + " file name(s)");
  o.input = files[0];
  o.output = files[1];
  return o;
}

}  // namespace

int convert(const Arguments& args) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  const ConvertOptions o = parse(args);
  const OutputClaim claim({o.input}, {o.output});
  const PackingFormat from = o.from ? *o.from : packing_format_of_path(o.input);
  const PackingFormat to = o.to ? *o.to : packing_format_of_path(o.output);

  const ImportedPacking imported = import_packing(o.input, from, o.read);
  check_no_overlaps(imported, o.input, o.overlap_tolerance);

  WriteOptions write;
  write.lammps_density = o.density;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  write.json_members["provenance"] = provenance("convert", wall, cpu_seconds() - cpu_start);
  write.json_members["provenance"]["inputs"] = {o.input};
  write.json_members["provenance"]["input_format"] = packing_format_name(from);
  if (!imported.note.empty()) write.json_members["provenance"]["import_note"] = imported.note;
  export_packing(o.output, to, imported.packing, write);

  std::fprintf(stderr, "hardpack convert: %zu particles (%dD, phi = %.6f) from %s (%s) to %s (%s)%s%s\n",
               imported.packing.size(), imported.packing.dimension, imported.packing.packing_fraction(), o.input.c_str(),
               packing_format_name(from).c_str(), o.output.c_str(), packing_format_name(to).c_str(),
               imported.note.empty() ? "" : "; ", imported.note.c_str());
  return 0;
}

}  // namespace hardpack::cli
