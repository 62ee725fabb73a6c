// hardpack convert: a packing from one file format to another (JSON, LAMMPS data and dump, extended
// XYZ, CSV and text columns, PackingGeneration's .xyzd), checked for overlaps before anything is written;
// optionally with the contact forces of a LAMMPS/LIGGGHTS dump local file, and for a LAMMPS data file
// the input snippets that read it with its walls.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>

#include "command_line.hpp"
#include "commands.hpp"
#include "core/boundary_json.hpp"
#include "interop/contact_forces.hpp"
#include "interop/format_dispatch.hpp"
#include "interop/lammps_input.hpp"
#include "interop/text_lines.hpp"
#include "io/atomic_file.hpp"
#include "io/output_claim.hpp"
#include "provenance.hpp"
#include "scene/scene.hpp"

namespace hardpack::cli {
namespace {

struct ConvertOptions {
  std::string input, output;
  std::optional<PackingFormat> from, to;  // as given; parse() resolves them from the file names
  ConversionRequest request;
  double overlap_tolerance = 1e-6;
  double density = 1.0;
  std::string contact_forces;
  std::string liggghts_input, lammps_input;  // input snippets beside the data file (interop/lammps_input.hpp)
};

// "cylinder,AXIS,R" or "sphere,R" (the names of core/boundary_json.hpp).
Container container_value(const std::string& text) {
  const std::vector<std::string> items = list_value(text);
  Container container;
  if (items.size() == 3 && items[0] == "cylinder") {
    const auto axis = std::find_if(std::begin(axis_names), std::end(axis_names), [&](const auto& a) { return a.first == items[1]; });
    if (axis == std::end(axis_names)) throw ValidationError("the cylinder's axis must be x, y or z, got '" + items[1] + "'");
    container = {Container::Shape::cylinder, axis->second, number_value(items[2], positive)};
  } else if (items.size() == 2 && items[0] == "sphere") {
    container = {Container::Shape::sphere, 2, number_value(items[1], positive)};
  } else {
    throw ValidationError("must be cylinder,AXIS,R or sphere,R, got '" + text + "'");
  }
  return container;
}

// What one length of the written file is: the input's unit (a json packing's units.length), times --scale.
std::string length_unit_text(const ImportedPacking& imported, const ConvertOptions& o) {
  std::string unit = imported.length_unit.empty() ? "the length unit of " + o.input
                                                  : "units.length \"" + imported.length_unit + "\" of " + o.input;
  if (o.request.read.scale != 1) unit += " x " + format_double(o.request.read.scale) + " (convert --scale)";
  return unit;
}

ConvertOptions parse(const Arguments& args) {
  ConvertOptions o;
  const Choices<XyzdDiameters> diameters = {
      {"porosity", XyzdDiameters::porosity}, {"contact", XyzdDiameters::contact}, {"stored", XyzdDiameters::stored}};
  CommandLine line("convert");
  line.describe("Formats (by extension unless named): " + packing_format_list() +
                ". The packing is checked for overlaps before anything is written.");
  line.argument({.name = "IN", .help = "the packing to read", .set = store(o.input)});
  line.argument({.name = "OUT", .help = "the file to write (atomically)", .set = store(o.output)});
  line.option({.name = "--from", .value = "FMT", .help = "the input format", .default_shown = "by IN's extension",
               .set = [&](const std::string& v) { o.from = packing_format_named(v); }});
  line.option({.name = "--to", .value = "FMT", .help = "the output format", .default_shown = "by OUT's extension",
               .set = [&](const std::string& v) { o.to = packing_format_named(v); }});
  line.option({.name = "--box", .value = "L1,L2[,L3]", .help = "box lengths for inputs that may lack them (csv, text, xyzd) or hold them at low precision (LAMMPS data, dump)",
               .default_shown = "from the file",
               .set = [&](const std::string& v) {
                 for (const std::string& length : list_value(v)) o.request.read.box.push_back(number_value(length, positive));
                 if (o.request.read.box.size() != 2 && o.request.read.box.size() != 3)
                   throw ValidationError("must be L1,L2 or L1,L2,L3, got '" + v + "'");
               }});
  line.option({.name = "--wrap", .help = "fold positions outside the periodic box back in (else they are errors)",
               .set = set_to(o.request.read.wrap, true)});
  line.option({.name = "--xyzd-diameters", .value = choice_placeholder(choice_names(diameters)),
               .help = "the final diameters of a .xyzd file: scaled to the .nfo's final porosity, to the closest pair touching, or as "
                       "stored",
               .default_shown = "porosity when the .nfo gives it, else contact",
               .set = [&](const std::string& v) { o.request.read.xyzd_diameters = choice_value(v, diameters); }});
  line.option({.name = "--overlap-tolerance", .value = "X",
               .help = "relative gap below -X is an overlap, an error", .default_shown = shown(o.overlap_tolerance),
               .set = [&](const std::string& v) { o.overlap_tolerance = number_value(v, positive); }});
  line.option({.name = "--density", .value = "RHO", .help = "the density column of a LAMMPS data file",
               .default_shown = shown(o.density), .set = [&](const std::string& v) {
                 o.density = number_value(v, positive);
                 o.request.density = true;
               }});
  line.option({.name = "--scale", .value = "S",
               .help = "multiply every length (box, positions from the box's lower corner, radii) by S", .default_shown = "1",
               .set = [&](const std::string& v) { o.request.read.scale = number_value(v, positive); }});
  line.option({.name = "--contact-forces", .value = "LOCAL.dump",
               .help = "the contact forces of a LAMMPS/LIGGGHTS dump local file, into the json packing's contact_forces",
               .set = [&](const std::string& v) {
                 o.contact_forces = v;
                 o.request.contact_forces = true;
               }});
  line.option({.name = "--container", .value = "CONTAINER",
               .help = "cylinder,AXIS,R or sphere,R: the container of a LAMMPS dump, or of a data file whose title gives none "
                       "(neither can hold one); centred on the box, R in the input's units",
               .set = [&](const std::string& v) { o.request.read.container = container_value(v); }});
  line.option({.name = "--liggghts-input", .value = "FILE",
               .help = "also write a LIGGGHTS input snippet: boundary, read_data OUT and a fix wall/gran per wall",
               .set = [&](const std::string& v) {
                 o.liggghts_input = v;
                 o.request.input_snippets = true;
               }});
  line.option({.name = "--lammps-input", .value = "FILE",
               .help = "also write a LAMMPS input snippet: boundary, read_data OUT and a fix wall/gran per walled axis "
                       "(wall/gran/region for a container)",
               .set = [&](const std::string& v) {
                 o.lammps_input = v;
                 o.request.input_snippets = true;
               }});
  line.parse(args);
  o.request.read.wall_overlap_tolerance = o.overlap_tolerance;
  o.from = o.from ? *o.from : packing_format_of_path(o.input);
  o.to = o.to ? *o.to : packing_format_of_path(o.output);
  check_options_apply(*o.from, *o.to, o.request);
  return o;
}

}  // namespace

int convert(const Arguments& args) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  const ConvertOptions o = parse(args);
  std::vector<std::string> outputs = {o.output};
  for (const std::string& snippet : {o.liggghts_input, o.lammps_input})
    if (!snippet.empty()) outputs.push_back(snippet);
  const OutputClaim claim({o.input, o.contact_forces}, outputs);
  const PackingFormat from = *o.from, to = *o.to;  // resolved by parse()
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
  // The snippets' text first: one that cannot be written (a sphere for LIGGGHTS) leaves nothing written.
  const LammpsInputContext context{o.output, length_unit_text(imported, o)};
  const std::string liggghts_text = o.liggghts_input.empty() ? "" : liggghts_walls_input(imported.packing, context);
  const std::string lammps_text = o.lammps_input.empty() ? "" : lammps_walls_input(imported.packing, context);
  export_packing(o.output, to, imported.packing, write);
  if (!o.liggghts_input.empty()) write_file_atomically(o.liggghts_input, liggghts_text);
  if (!o.lammps_input.empty()) write_file_atomically(o.lammps_input, lammps_text);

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
