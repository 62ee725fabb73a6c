#pragma once
// The shape every particle of a packing shares, scaled by its radius r_i (the size distribution's
// value), and its orientation convention. Spheres and disks have no orientation.
//   ellipse (2D):        semi-axes aspect r (along the body x axis) and r; area pi aspect r^2.
//   spherocylinder (3D): radius r, cylinder length L = 2 r (aspect - 1) along the body z axis, so
//                        aspect = (L + D) / D with D = 2 r.
//   dimer (2D and 3D):   two spheres of radius r whose centres lie at -/+ aspect r along the body
//                        x axis (2D) or z axis (3D): aspect = centre distance / sphere diameter, in (0, ...].
// Orientations: one angle (radians, body x axis from the lab x axis) per particle in 2D; one unit
// quaternion (w, x, y, z), body to lab, per particle in 3D.
#include <string>

namespace hardpack {

enum class ShapeKind { sphere, ellipse, spherocylinder, dimer };

struct ParticleShape {
  ShapeKind kind = ShapeKind::sphere;
  double aspect = 1;  // meaning per kind, above; 1 for spheres

  bool is_sphere() const { return kind == ShapeKind::sphere; }
};

// "sphere", "ellipse", "spherocylinder", "dimer": the scene's and packing file's spelling.
const char* shape_kind_name(ShapeKind kind);
// Throws std::invalid_argument naming the accepted spellings.
ShapeKind shape_kind_from_name(const std::string& name);

// Orientation values per particle: 0 for spheres, 1 (an angle) in 2D, 4 (a quaternion) in 3D.
int orientation_width(const ParticleShape& shape, int dimension);

// Throws std::invalid_argument when the shape does not exist in this dimension (an ellipse in 3D, a
// spherocylinder in 2D) or its aspect is out of range (ellipse and spherocylinder >= 1, dimer > 0),
// naming the kind and the value.
void validate_shape(const ParticleShape& shape, int dimension);

// The volume (area in 2D) of one particle of radius r: the rule Packing::packing_fraction uses.
// A dimer with aspect < 1 counts its two spheres' overlap once.
double particle_volume(const ParticleShape& shape, int dimension, double radius);

// The degrees of freedom of one particle: d translations plus the rotations that move its surface
// (0 for spheres, 1 for a 2D ellipse or dimer, 2 for an axisymmetric 3D spherocylinder or dimer):
// d_f of the isostatic count 2 d_f.
int degrees_of_freedom(const ParticleShape& shape, int dimension);

}  // namespace hardpack
