#pragma once
// Input snippets that read a hardpack LAMMPS data file with the boundary and the granular walls of
// its packing (core/boundary.hpp), for `include` in place of `boundary` and `read_data`:
// `dimension 2` (2D), the `boundary` line (f along walled axes, p otherwise; z of a 2D packing p),
// `read_data`, then one wall per wall of the packing:
// - LIGGGHTS 3.x: `fix hardpack_wall_z_low all wall/gran model hertz tangential history primitive
//   type 1 zplane 0` per plane (x_low at 0, x_high at L_x, ...), and for a cylinder along axis a
//   `{x,y,z}cylinder R c1 c2`, c1 c2 the box centre along the two other axes in cyclic order (z: x y,
//   x: y z, y: z x; checked with LIGGGHTS: a particle rebounds at the cylinder). A disk container (2D
//   sphere) is a zcylinder. LIGGGHTS has no sphere primitive: a 3D sphere container is refused. The
//   walls' material is atom type 1's, from the fixes property/global the user defines.
// - LAMMPS (2021): `fix hardpack_walls_z all wall/gran ${hardpack_wall_model} zplane 0 L` per
//   walled axis the container does not bound, and a container as `region hardpack_container cylinder|sphere ... side in units box` (its caps
//   open) with `fix hardpack_container all wall/gran/region ${hardpack_wall_model} region
//   hardpack_container`: LAMMPS's own zcylinder is centred on x = y = 0, not on the box. The user
//   defines the string variable hardpack_wall_model (the contact model and its coefficients) first.
// The header comments state the packing, the length unit and that the material is the user's.
#include <string>

#include "core/packing.hpp"

namespace hardpack {

struct LammpsInputContext {
  std::string data_path;    // what read_data reads, as given
  std::string length_unit;  // what one length unit is, e.g. "the input's unit x 0.001 (--scale)"
};

// ValidationError naming --liggghts-input for a 3D sphere container.
std::string liggghts_walls_input(const Packing& packing, const LammpsInputContext& context);
std::string lammps_walls_input(const Packing& packing, const LammpsInputContext& context);

}  // namespace hardpack
