#pragma once
// The shielding geometry and compacity of Göncü, Durán and Luding (Acta Mech. 2010, Eqs. 5-6, after
// Durán et al.): a sphere of radius r whose neighbours all have the mean radius <r>. 3D only.
#include <vector>

namespace hardpack {

// Solid angle shielded by one neighbour of radius <r> touching a sphere of radius r (their Eq. 5):
// sin alpha = 1 / (r/<r> + 1), Omega(r) = 2 pi (1 - cos alpha). x = r/<r>; Omega(1) = 2 pi (1 - sqrt3/2).
double shielded_solid_angle(double x);

// Durán's quadratic approximation 4 pi a_2 / Omega(r) = 1 + B_2 (x - 1) + C_2 (x - 1)^2 + O((x - 1)^3):
// a_2 = Omega(<r>) / (4 pi) = (1 - sqrt3/2) / 2, B_2 = sqrt3 / (24 a_2), C_2 = B_2 (B_2 - 5/6). The
// printed "sqrt3/24a_2" is read as sqrt3 / (24 a_2): it is the Taylor coefficient (the other reading
// is not), and with it their Eq. 9 reproduces their Eq. 8.
struct ShieldingConstants {
  double a_2, b_2, c_2;
};
ShieldingConstants shielding_constants();

// Their Eq. 6: the compacity (shielded fraction of a particle's surface, taken independent of r) for
// which C(r) = 4 pi c_s / Omega(r) (Eq. 5) averages to the coordination C over the radii, with
// 4 pi / Omega in the quadratic approximation: c_s(C) = a_2 C / (1 - C_2 + C_2 r^_2), r^_2 = <r^2>/<r>^2
// over the radii given (all particles'). Throws std::invalid_argument for no radii.
double compacity(double coordination, const std::vector<double>& radii);

// Their Eq. 5: C(r) = 4 pi c_s / Omega(r), x = r/<r>.
double predicted_coordination(double compacity, double x);

// The compacity of one particle with z contacts: z Omega(x) / (4 pi) (Eq. 5 solved for c_s).
double particle_compacity(int contacts, double x);

}  // namespace hardpack
