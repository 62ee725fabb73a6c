// hardpack convert: a packing from one file format to another (JSON, LAMMPS data and dump, extended
// XYZ, CSV and text columns, PackingGeneration's .xyzd), checked for overlaps before anything is written;
// optionally with the contact forces of a LAMMPS/LIGGGHTS dump local file.
#include <chrono>
#include <cstdio>

#include "commands.hpp"
#include "interop/contact_forces.hpp"
#include "interop/format_dispatch.hpp"
#include "interop/text_lines.hpp"
#include "provenance.hpp"
#include "scene/scene.hpp"

namespace hardpack::cli {
namespace {

struct ConvertOptions {
  std::string input, output;
  std::optional<PackingFormat> from, to;
  ConversionRequest request;
  double overlap_tolerance = 1e-6;
  double density = 1.0;
  std::string contact_forces;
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
    else if (a == "--box") o.request.read.box = box_lengths_of(value("--box"));
    else if (a == "--wrap") o.request.read.wrap = true;
    else if (a == "--xyzd-diameters") o.request.read.xyzd_diameters = xyzd_diameters_named(value("--xyzd-diameters"));
    else if (a == "--scale") o.request.read.scale = positive_number(value("--scale"), "--scale");
    else if (a == "--overlap-tolerance") o.overlap_tolerance = positive_number(value("--overlap-tolerance"), "--overlap-tolerance");
    else if (a == "--density") o.density = positive_number(value("--density"), "--density"), o.request.density = true;
    else if (a == "--contact-forces") o.contact_forces = value("--contact-forces"), o.request.contact_forces = true;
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
  const PackingFormat from = o.from ? *o.from : packing_format_of_path(o.input);
  const PackingFormat to = o.to ? *o.to : packing_format_of_path(o.output);

  check_options_apply(from, to, o.request);

  const ImportedPacking imported = import_packing(o.input, from, o.request.read);
  for (const std::string& warning : imported.warnings) std::fprintf(stderr, "hardpack convert: warning: %s\n", warning.c_str());
  check_no_overlaps(imported, o.input, o.overlap_tolerance);
  std::optional<ContactForces> forces;
  if (o.request.contact_forces) forces = read_contact_forces(o.contact_forces, imported, o.input);

  WriteOptions write;
  write.lammps_density = o.density;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  write.json_members["provenance"] = provenance("convert", wall, cpu_seconds() - cpu_start);
  write.json_members["provenance"]["inputs"] = {o.input};
  write.json_members["provenance"]["input_format"] = packing_format_name(from);
  if (!imported.note.empty()) write.json_members["provenance"]["import_note"] = imported.note;
  if (!imported.warnings.empty()) write.json_members["provenance"]["import_warnings"] = imported.warnings;
  if (o.request.read.scale != 1) write.json_members["provenance"]["length_scale"] = o.request.read.scale;
  if (forces) {
    write.json_members["contact_forces"] = contact_forces_json(forces->contacts);
    write.json_members["provenance"]["inputs"].push_back(o.contact_forces);
  }
  export_packing(o.output, to, imported.packing, write);

  std::fprintf(stderr, "hardpack convert: %zu particles (%dD, phi = %.6f) from %s (%s) to %s (%s)%s%s\n",
               imported.packing.size(), imported.packing.dimension, imported.packing.packing_fraction(), o.input.c_str(),
               packing_format_name(from).c_str(), o.output.c_str(), packing_format_name(to).c_str(),
               imported.note.empty() ? "" : "; ", imported.note.c_str());
  if (forces)
    std::fprintf(stderr, "hardpack convert: %zu contact forces from %s (timestep %llu; %zu pairs listed twice, counted once)\n",
                 forces->contacts.size(), o.contact_forces.c_str(), static_cast<unsigned long long>(forces->timestep),
                 forces->duplicates);
  return 0;
}

}  // namespace hardpack::cli
