#pragma once
// The Song–Wang–Makse equation of state of frictionless jammed spheres (Nature 453, 629, 2008): the
// mean reduced Voronoi free volume w = 2 sqrt(3) / Z, so phi = 1 / (1 + w) = Z / (Z + 2 sqrt(3)), with
// Z the mean coordination of the force-bearing backbone. Derived for 3D.
#include <cmath>

namespace hardpack {

inline double song_wang_makse_free_volume(double coordination) { return 2 * std::sqrt(3.0) / coordination; }

inline double song_wang_makse_packing_fraction(double coordination) {
  return coordination / (coordination + 2 * std::sqrt(3.0));
}

// The same relation solved for Z: Z = 2 sqrt(3) phi / (1 - phi), which Hanifpour et al. (2015) fit to
// their geometrical coordination, Z_g = alpha 2 sqrt(3) phi / (1 - phi) with alpha about 1.1.
inline double song_wang_makse_coordination(double packing_fraction) {
  return 2 * std::sqrt(3.0) * packing_fraction / (1 - packing_fraction);
}

}  // namespace hardpack
