#pragma once
// Extended XYZ, as OVITO and ASE read and write it: a count line, a comment line of key=value pairs
// (Lattice="Lx 0 0 0 Ly 0 0 0 Lz" Properties=species:S:1:pos:R:3:radius:R:1 pbc="T T T"), then one
// line per particle. 2D packings are written with z = 0 and pbc="T T F" (the third lattice vector,
// one largest diameter long, only gives viewers a thickness); such a file reads back as 2D.
// Shapes, as OVITO shows them: ellipses and spherocylinders add orientation:R:4 (OVITO's quaternion
// order x, y, z, w; 2D: the rotation about z) and aspherical_shape:R:3 (ellipse: semi-axes aspect r,
// r, r; spherocylinder: r, r and the cylinder length L, OVITO's spherocylinder convention); a dimer
// is written as its two spheres, each line with dimer:I:1, the dimer's number from 1. The comment line
// then also says shape=... aspect=.... Reading gives spheres only (orientations and dimers are not read back).
#include <string>

#include "core/packing.hpp"
#include "interop/imported_packing.hpp"

namespace hardpack {

std::string extended_xyz_text(const Packing& packing);

// One frame. Needs a diagonal Lattice, Properties with pos:R:3 and a real radius column (any case),
// and periodic x and y (and z, unless the file is 2D); an Origin key shifts the box.
ImportedPacking read_extended_xyz(const std::string& path, const ReadOptions& options);

}  // namespace hardpack
