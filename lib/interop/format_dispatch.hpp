#pragma once
// Packing file formats by name or file extension, and reading and writing any of them.
#include <string>

#include <nlohmann/json.hpp>

#include "core/packing.hpp"
#include "interop/imported_packing.hpp"

namespace hardpack {

enum class PackingFormat { json, lammps_data, lammps_dump, extended_xyz, csv, text, xyzd };

// "json", "lammps-data", "lammps-dump", "extxyz", "csv", "text", "xyzd"; ValidationError otherwise.
PackingFormat packing_format_named(const std::string& name);
std::string packing_format_name(PackingFormat format);

// By extension: .json; .data, .lammpsdata; .dump, .lammpstrj; .xyz, .extxyz; .csv; .txt, .dat; .xyzd.
PackingFormat packing_format_of_path(const std::string& path);

// "json, lammps-data (.data .lammpsdata), ...": for usage and error messages.
std::string packing_format_list();

// Reads any format, then multiplies every length by options.scale (scale_lengths). A particle wider
// than the box, or one crossing a wall by more than options.wall_overlap_tolerance (core/box_fit.hpp;
// a json packing: by more than its own wall_overlap_tolerance), is a ValidationError naming the
// file, the particle and where it is in the file.
ImportedPacking import_packing(const std::string& path, PackingFormat format, const ReadOptions& options);

// What a conversion asks of the formats besides reading and writing them.
struct ConversionRequest {
  ReadOptions read;
  bool density = false;         // a LAMMPS data density was given
  bool contact_forces = false;  // a dump local file of contact forces is to be imported
  bool input_snippets = false;  // a LIGGGHTS or LAMMPS input with the walls is to be written (interop/lammps_input.hpp)
};

// Options that do not apply to the input or output format are errors, never ignored: ValidationError
// naming the option and the format. --wrap: every input but json and xyzd (which are in [0, L) or
// always wrapped); --box: every input but json and extxyz; --xyzd-diameters: xyzd input; --density:
// lammps-data output; contact forces: lammps-dump or lammps-data input (their atom IDs) to json output;
// --container: lammps-dump or lammps-data input; input snippets: lammps-data output.
void check_options_apply(PackingFormat from, PackingFormat to, const ConversionRequest& request);

// Overlaps are errors for a hard-particle packing: throws ValidationError naming the file, the
// count of pairs whose relative gap is below -tolerance, and the worst pair with where it is in the file.
void check_no_overlaps(const ImportedPacking& imported, const std::string& path, double tolerance);

struct WriteOptions {
  double lammps_density = 1.0;       // density column of LAMMPS data files
  nlohmann::json json_members;       // extra members of a JSON packing (provenance, source)
};

// Writes atomically; .xyzd also writes the .nfo beside it. Particles other than spheres go to json,
// extxyz and lammps-dump (with their orientations), ellipses also to lammps-data; csv, text and xyzd
// refuse them, naming the formats that hold them. A json packing whose particles overlap
// its walls by more than box_fit_round_off gets wall_overlap_tolerance, the deepest overlap
// (deepest_wall_overlap), so that it reads back.
void export_packing(const std::string& path, PackingFormat format, const Packing& packing, const WriteOptions& options);

}  // namespace hardpack
