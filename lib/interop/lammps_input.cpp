#include "interop/lammps_input.hpp"

#include "core/validation_error.hpp"
#include "interop/lammps_data.hpp"
#include "interop/text_lines.hpp"

namespace hardpack {
namespace {

std::string axis_name(int axis) { return std::string(1, "xyz"[axis]); }

// The box centre along axis a.
std::string centre(const Packing& packing, int axis) { return format_double(packing.box[axis] / 2); }

// The comment lines, `dimension 2`, `boundary` and `read_data`, shared by both programs.
std::string read_data_lines(const Packing& packing, const LammpsInputContext& context, const std::string& program,
                            const std::string& material) {
  const Boundary& boundary = packing.boundary;
  std::string walls;
  for (int a = 0; a < packing.dimension; ++a)
    if (!boundary.periodic[a]) walls += " " + axis_name(a);
  std::string container;
  if (boundary.container)
    container = boundary.container->shape == Container::Shape::cylinder
                    ? ", in a cylinder along " + axis_name(boundary.container->axis) + " of radius " +
                          format_double(boundary.container->radius)
                    : std::string(packing.dimension == 2 ? ", in a disk" : ", in a sphere") + " of radius " +
                          format_double(boundary.container->radius);
  std::string text = "# " + program + " input from hardpack convert: the boundary and granular walls of " + context.data_path +
                     "\n# (" + std::to_string(packing.size()) + (packing.dimension == 2 ? " disks" : " spheres") +
                     ", box [0, L] per axis, walled along" + (walls.empty() ? " none" : walls) + container +
                     "; include it in place of boundary and read_data).\n# Lengths: " + context.length_unit +
                     ".\n# Material properties are yours: " + material + "\n";
  if (packing.dimension == 2) text += "dimension 2\n";
  text += "boundary " + lammps_boundary_flags(packing, "p", "f") + "\nread_data " + context.data_path + "\n";
  return text;
}

}  // namespace

std::string liggghts_walls_input(const Packing& packing, const LammpsInputContext& context) {
  const Boundary& boundary = packing.boundary;
  if (boundary.container && boundary.container->shape == Container::Shape::sphere && packing.dimension == 3)
    throw ValidationError("--liggghts-input: LIGGGHTS's wall/gran primitives are planes and cylinders, none is a sphere: "
                          "the packing's sphere container has no LIGGGHTS wall (--lammps-input writes it as a region "
                          "sphere with fix wall/gran/region; in LIGGGHTS a mesh wall of your own)");
  const std::string wall = " all wall/gran model hertz tangential history primitive type 1 ";
  std::string text = read_data_lines(packing, context, "LIGGGHTS",
                                     "define the fixes property/global youngsModulus, poissonsRatio,\n# "
                                     "coefficientRestitution and coefficientFriction and the granular pair style; the "
                                     "walls are of atom type 1.");
  for (int a = 0; a < packing.dimension; ++a) {
    if (!boundary.has_planar_walls(a)) continue;
    text += "fix hardpack_wall_" + axis_name(a) + "_low" + wall + axis_name(a) + "plane 0\n";
    text += "fix hardpack_wall_" + axis_name(a) + "_high" + wall + axis_name(a) + "plane " + format_double(packing.box[a]) + "\n";
  }
  if (boundary.container) {
    // A disk container (2D) is the zcylinder through the box centre.
    const int axis = boundary.container->shape == Container::Shape::cylinder ? boundary.container->axis : 2;
    text += "fix hardpack_container" + wall + axis_name(axis) + "cylinder " + format_double(boundary.container->radius) + " " +
            centre(packing, (axis + 1) % 3) + " " + centre(packing, (axis + 2) % 3) + "\n";
  }
  return text;
}

std::string lammps_walls_input(const Packing& packing, const LammpsInputContext& context) {
  const Boundary& boundary = packing.boundary;
  const std::string model = " ${hardpack_wall_model} ";
  std::string text = read_data_lines(packing, context, "LAMMPS",
                                     "define the string variable hardpack_wall_model (the wall/gran\n# model and its "
                                     "coefficients, e.g. \"hooke/history 20000 NULL 50 NULL 0.5 1\") before the include.");
  for (int a = 0; a < packing.dimension; ++a)
    if (boundary.has_planar_walls(a))
      text += "fix hardpack_walls_" + axis_name(a) + " all wall/gran" + model + axis_name(a) + "plane 0 " +
              format_double(packing.box[a]) + "\n";
  if (boundary.container) {
    const Container& container = *boundary.container;
    const std::string radius = format_double(container.radius);
    if (container.shape == Container::Shape::sphere && packing.dimension == 3) {
      text += "region hardpack_container sphere " + centre(packing, 0) + " " + centre(packing, 1) + " " + centre(packing, 2) +
              " " + radius + " side in units box\n";
    } else {
      // LAMMPS's c1 c2 are the axis's position along the two other axes in x, y, z order; the caps
      // are open (planar walls, if any, are the fixes above).
      const int axis = container.shape == Container::Shape::cylinder ? container.axis : 2;
      const int first = axis == 0 ? 1 : 0, second = axis == 2 ? 1 : 2;
      text += "region hardpack_container cylinder " + axis_name(axis) + " " + centre(packing, first) + " " +
              centre(packing, second) + " " + radius + " INF INF side in open 1 open 2 units box\n";
    }
    text += "fix hardpack_container all wall/gran/region" + model + "region hardpack_container\n";
  }
  return text;
}

}  // namespace hardpack
