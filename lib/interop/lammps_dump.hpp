#pragma once
// LAMMPS dump files ("dump custom ... id x y z radius"): how a packing relaxed in LAMMPS or LIGGGHTS
// comes back. Orthogonal boxes only; per axis "pp" is periodic and two of f, s, m (fixed,
// shrink-wrapped, shrink-wrapped with a minimum) are walls at the bounds. A shrink-wrapped bound
// follows the atoms' centres, not the walls: a particle that then crosses it is refused naming the
// BOX BOUNDS line. A dump holds no container: ReadOptions::container gives it. The last snapshot of
// the file is read, its atoms ordered by id.
#include <string>

#include "core/packing.hpp"
#include "interop/imported_packing.hpp"

namespace hardpack {

// One snapshot at timestep 0 with columns "id type x y z radius"; 2D as z = 0 with z bounds -0.5 0.5.
// Particles of another shape add "quatw quati quatj quatk", the body -> lab quaternion (2D: the
// rotation about z by the angle), the columns LAMMPS's ellipsoids dump and OVITO maps to Orientation.
std::string lammps_dump_text(const Packing& packing);

// Columns: id (optional), x or xu, y or yu, z or zu, and radius or diameter; others are ignored.
ImportedPacking read_lammps_dump(const std::string& path, const ReadOptions& options);

}  // namespace hardpack
