#pragma once
// What every importer returns: the packing, where each particle came from in the file (for messages
// about overlaps found later), and how the file was interpreted.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/box_fit.hpp"
#include "core/packing.hpp"

namespace hardpack {

// How a .xyzd importer sets the final diameters (the file stores the initial ones).
enum class XyzdDiameters {
  automatic,  // porosity when the .nfo gives a final porosity, else contact
  porosity,   // scaled so that the packing fraction is 1 - "Final Porosity" of the .nfo
  contact,    // scaled so that the closest pair just touches
  stored,     // as stored
};

struct ReadOptions {
  bool wrap = false;           // fold positions outside the periodic box back in, instead of rejecting them
  // Box lengths, in the file's units: for formats that may lack them (text columns, .xyzd), and in
  // place of LAMMPS box bounds written with fewer digits than a double holds (they must agree).
  std::vector<double> box;
  XyzdDiameters xyzd_diameters = XyzdDiameters::automatic;
  double scale = 1;            // every length read is multiplied by this (scale_lengths)
  // A particle crossing a wall by more than this of its radius (relative gap below minus it) is
  // refused (core/box_fit.hpp): box_fit_round_off for hard particles, more for soft relaxations.
  double wall_overlap_tolerance = box_fit_round_off;
  // The container of a LAMMPS dump or of a data file whose title gives none (neither can hold one),
  // in the file's units, centred on its box.
  std::optional<Container> container;
};

struct ImportedPacking {
  Packing packing;
  std::vector<std::uint64_t> origins;  // per particle: its line, or its byte offset in a binary file
  bool origins_are_bytes = false;
  std::vector<std::uint64_t> ids;      // per particle: its atom ID in a LAMMPS file (empty for other formats)
  std::optional<std::uint64_t> timestep;  // of the snapshot read from a LAMMPS dump
  std::string note;                    // how the importer read the file, when it had to choose
  std::vector<std::string> warnings;   // what the user should know about the file's precision
  std::string length_unit;             // a json packing's units.length ("final_mean_diameter"), if it names one
  std::string wall_crossing_hint;      // why a particle may cross a wall, for the refusal (a shrink-wrapped dump)

  // "line 12", "byte 320", or "particle 3" when origins are not known.
  std::string where(std::size_t particle) const;

  // Appends a particle at x (box-relative, dimension values, the origin already subtracted). Returns
  // an error message when the radius is not > 0, when a coordinate along a periodic axis lies outside
  // [0, L) without wrapping, or when one along a walled axis (packing.boundary) lies outside [0, L]
  // (never wrapped).
  std::optional<std::string> append(const double* x, double radius, std::uint64_t origin, bool wrap);
};

// A particle as the three-coordinate formats (LAMMPS, extended XYZ) hold it, its line and its ID
// (the record's index where the format has none).
struct ParticleRecord {
  double x[3];
  double radius;
  std::uint64_t line;
  std::uint64_t id;
};

// Orders records by ID; an ID that appears twice fails with "path:line: <id_name> N appears twice",
// the later of its lines.
void sort_by_id(std::vector<ParticleRecord>& records, const std::string& path, const std::string& id_name);

// The box [lo, hi) per axis, and for LAMMPS files the bounds' text and line, which tell how
// precisely the file wrote them (an empty text: not known), and whether each axis is periodic (a
// non-periodic one has hard walls at lo and hi).
struct BoxBounds {
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  bool periodic[3] = {true, true, true};
  std::string lo_text[3], hi_text[3];
  std::uint64_t line[3] = {0, 0, 0};
};

// The packing of records in the box: positions relative to lo, in the records' order. A 2D packing
// travels through these formats with every z exactly 0 in a z range that straddles 0; such a file is
// read as 2D. A record that does not fit fails with "path:line: ...".
// options.box, when given, replaces each length hi - lo and must agree with it to the written
// digits: |L - (hi - lo)| <= half_unit(lo) + half_unit(hi) (plus 4 ulp); bounds without their text
// (extended XYZ) refuse it. Without it, bounds that are not written at full precision leave a
// warning that says to pass --box. The packing's boundary is periodic along bounds.periodic, with
// options.container (check_boundary refusing it: "path: --container: ...").
ImportedPacking packing_from_records(const std::vector<ParticleRecord>& records, const BoxBounds& bounds,
                                     const std::string& path, const ReadOptions& options);

}  // namespace hardpack
