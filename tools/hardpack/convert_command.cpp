// hardpack convert: a packing from one file format to another (JSON, LAMMPS data and dump, extended
// XYZ, CSV and text columns, PackingGeneration's .xyzd), checked for overlaps before anything is written.
#include <chrono>
#include <cstdio>
#include <optional>

#include "command_line.hpp"
#include "commands.hpp"
#include "interop/format_dispatch.hpp"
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
  line.option({.name = "--box", .value = "L1,L2[,L3]", .help = "box lengths for inputs that may lack them (csv, text, xyzd)",
               .default_shown = "from the file",
               .set = [&](const std::string& v) {
                 for (const std::string& length : list_value(v)) o.read.box.push_back(number_value(length, positive));
                 if (o.read.box.size() != 2 && o.read.box.size() != 3)
                   throw ValidationError("must be L1,L2 or L1,L2,L3, got '" + v + "'");
               }});
  line.option({.name = "--wrap", .help = "fold positions outside the periodic box back in (else they are errors)",
               .set = set_to(o.read.wrap, true)});
  line.option({.name = "--xyzd-diameters", .value = choice_placeholder(choice_names(diameters)),
               .help = "the final diameters of a .xyzd file: scaled to the .nfo's final porosity, to the closest pair touching, or as "
                       "stored",
               .default_shown = "porosity when the .nfo gives it, else contact",
               .set = [&](const std::string& v) { o.read.xyzd_diameters = choice_value(v, diameters); }});
  line.option({.name = "--overlap-tolerance", .value = "X",
               .help = "relative gap below -X is an overlap, an error", .default_shown = shown(o.overlap_tolerance),
               .set = [&](const std::string& v) { o.overlap_tolerance = number_value(v, positive); }});
  line.option({.name = "--density", .value = "RHO", .help = "the density column of a LAMMPS data file",
               .default_shown = shown(o.density), .set = [&](const std::string& v) { o.density = number_value(v, positive); }});
  line.parse(args);
  // An option that the input's reader or the output's writer does not take would be silently ignored.
  if (line.given("--box") || line.given("--wrap") || line.given("--xyzd-diameters")) {
    const PackingFormat from = o.from ? *o.from : packing_format_of_path(o.input);
    const ReadOptionsTaken taken = read_options_taken(from);
    for (const auto& [option, applies] : {std::pair<std::string, bool>{"--box", taken.box}, {"--wrap", taken.wrap},
                                          {"--xyzd-diameters", taken.xyzd_diameters}})
      if (line.given(option) && !applies)
        throw ValidationError(option + ": does not apply to " + packing_format_name(from) + " input");
  }
  if (line.given("--density")) {
    const PackingFormat to = o.to ? *o.to : packing_format_of_path(o.output);
    if (to != PackingFormat::lammps_data)
      throw ValidationError("--density: does not apply to " + packing_format_name(to) + " output (lammps-data only)");
  }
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
