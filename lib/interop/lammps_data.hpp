#pragma once
// LAMMPS data files for atom_style sphere ("atom-ID atom-type diameter density x y z"), which LAMMPS
// and LIGGGHTS read with read_data. The box is [0, L) on each axis; a data file cannot say whether it
// is periodic, so the title line says which boundary command to use: "boundary p p p", or f along
// walled axes ("boundary p p f"), and a container after it ("container cylinder z 3.5", "container
// sphere 4": centred on the box; the programs need walls for it: interop/lammps_input.hpp writes them). read_lammps_data takes the boundary and container back from a title hardpack wrote
// ("LAMMPS data file from hardpack: ..."); any other file is read as periodic. 2D packings are
// written for "dimension 2": z = 0 and z bounds -0.5 0.5, periodic along z as LAMMPS requires.
// Ellipses are written for atom_style ellipsoid (LAMMPS's ASPHERE package): an Atoms section
// "atom-ID atom-type 1 density x y z" and an Ellipsoids section "atom-ID shapex shapey shapez quatw
// quati quatj quatk" (diameters 2 aspect r, 2 r, 2 r; the rotation about z), which read_data takes as
// LAMMPS's test reads it back; other shapes are refused (lammps-dump holds their quaternions). Only
// atom_style sphere files are read.
#include <string>

#include "core/packing.hpp"
#include "interop/imported_packing.hpp"

namespace hardpack {

struct LammpsDataOptions {
  // Density column: LAMMPS sets each mass to density x (4/3) pi r^3 (also in 2D, as of 2021), LIGGGHTS
  // to density x pi r^2 in 2D.
  double density = 1.0;
};

std::string lammps_data_text(const Packing& packing, const LammpsDataOptions& options);

// LAMMPS's boundary flags of the packing's three axes, joined by spaces: `periodic` or `walled` per
// axis (z of a 2D packing is periodic): "p p f" for a data file's title, "pp pp ff" for a dump.
std::string lammps_boundary_flags(const Packing& packing, const std::string& periodic, const std::string& walled);

// Reads the header (atoms, box bounds; a triclinic tilt is rejected) and the Atoms section (style
// sphere, image flags ignored), ordered by atom ID; Velocities and Masses are skipped.
ImportedPacking read_lammps_data(const std::string& path, const ReadOptions& options);

}  // namespace hardpack
