#pragma once
// The size factor g_3 of the fabric-trace relation tr F_V = g_3 nu C of Göncü, Durán and Luding (Acta
// Mech. 2010, Eq. 7; after Durán et al.), from the radii alone. Both rest on C(r) = 4 pi c_s / Omega(r)
// with a compacity c_s independent of r (their Eq. 5, analysis/compacity.hpp). 3D only. For radii
// uniform of width w = 3 the definition gives 1.224976 and the moment approximation 1.224823; both
// tend to about 1.62 for large w.
#include <vector>

namespace hardpack {

// Their Eq. 8, g_3 = <r^3>_Omega / <r^3> = int r^3 f/Omega dr / (<r^3> int f/Omega dr), with the
// distribution f the sample's radii (the integrals become sums over particles) and <r> its mean:
//   g_3 = sum_p r_p^3 / Omega(r_p) / (<r^3> sum_p 1 / Omega(r_p)).
// Exactly 1 when all radii are equal. Throws std::invalid_argument for no radii.
double g3_definition(const std::vector<double>& radii);

// Their Eq. 9, the moment approximation (moments up to the fifth, x = r/<r>, A_k = <x^k>):
//   g_3 = [1 - B_2 + C_2 + (B_2 - 2 C_2) A_4 / A_3 + C_2 A_5 / A_3] / [1 + C_2 (A_2 - 1)]
// with B_2, C_2 of analysis/compacity.hpp. Exactly 1 when all radii are equal.
double g3_moments(const std::vector<double>& radii);

}  // namespace hardpack
