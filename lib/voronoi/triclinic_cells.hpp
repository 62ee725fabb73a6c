#pragma once
// Triclinic cells of a 3D packing, from the tetrahedra of its regular (weighted Delaunay)
// triangulation: each four-sphere cell is classified by how many of its three angles are relaxed
// beyond the close-packed value, i.e. by its degrees of freedom. In the fcc crystal the cell spanned
// by three touching neighbours has all three angles at pi/3 (no freedom); each angle opened gives
// one degree of freedom. The fractions x_0 ... x_3 are compared with the line x_i = i/6 (weights
// proportional to the number of degrees of freedom, 0 + 1 + 2 + 3 = 6).
//
// The rule, exactly:
// - Tetrahedra: every tetrahedron of the regular triangulation of the periodic packing (the dual of
//   the radical tessellation; for equal spheres the Delaunay triangulation), each periodic one once
//   (VoronoiResult::tetrahedra). Five or more cospherical centres (fcc octahedra, sc cubes) are split
//   by CGAL's symbolic perturbation; an fcc octahedron becomes four tetrahedra around one diagonal.
// - Cells: every corner of every tetrahedron is one cell: the corner sphere A and the other three,
//   B, C, D, whose centre vectors AB, AC, AD span the triclinic cell. 4 cells per tetrahedron
//   (Corners::all), or only the corners whose three edges are contacts, |AB| <= (1 + contact_tolerance)
//   (r_A + r_B) (Corners::contacts): the cells of the model proper, whose angles cannot close below
//   the reference.
// - Angles: the three angles at A, BAC, CAD and DAB.
// - Reference angle of BAC: the angle at which B and C, both touching A, touch each other: law of
//   cosines with sides r_A + r_B, r_A + r_C, r_B + r_C; pi/3 for equal spheres.
// - An angle is relaxed when it exceeds its reference angle by more than angle_tolerance (radians).
//   Angles below the reference (possible only when an edge is longer than a contact, such as the
//   diagonal of a split fcc octahedron) are not relaxed.
// - Type (degrees of freedom): the number of relaxed angles, except that a cell with any angle larger
//   than pi/2 by more than angle_tolerance is type 3. Martin & Bordia (PRE 77, 031307 (2008), Sec. VI) bound each
//   relaxed angle by pi/2 in types 1 and 2 ("pi/3 < alpha <= pi/2") and "include in the definition of
//   this fourth cell those which only form cells with one or more angles" beyond that bound (printed
//   "smaller than pi/2", which would put every cell into the fourth type; read as "larger").
//   Angles at exactly pi/2 (sc, the quarter octahedra of fcc) are thus relaxed, not obtuse. For
//   unequal spheres whose reference angle exceeds pi/2 (a small sphere between two large ones that
//   touch) the bound is the reference angle itself, so that a closed cell is never obtuse.
// Worked by hand: fcc and hcp (per sphere 2 regular tetrahedra and 1 octahedron = 4 quarter
// tetrahedra) give x_0 = 2/3, x_1 = 1/3 with all corners: the regular tetrahedra's 8 corners have no
// relaxed angle; of a quarter tetrahedron's corners the two on the diagonal have angles pi/4, pi/4,
// pi/3 (none relaxed) and the two others pi/2, pi/3, pi/3 (one). With contact corners only, the
// diagonal's ends drop out: x_0 = x_1 = 1/2. bcc (touching along the body diagonal): all tetrahedra
// are congruent, every corner has angles arccos(1/3) (relaxed) and twice arccos(1/sqrt 3) < pi/3,
// so x_1 = 1; no corner has three contacts. sc: a contact corner (the cube split into a corner
// tetrahedron) has three right angles, type 3.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/packing.hpp"
#include "voronoi/radical_voronoi.hpp"

namespace hardpack {

// The smallest angle tolerance that contact gaps up to contact_tolerance (relative) cannot exceed on
// their own: when the three sides of an equilateral cell change by relative tau, its angle changes by
// at most 4 tau / sqrt(3) = 2.31 tau; 4 tau leaves room for unequal radii. A tolerance below this
// counts round-off and contact gaps as relaxed angles.
inline double smallest_angle_tolerance(double contact_tolerance) { return 4 * contact_tolerance; }

struct TriclinicCellOptions {
  enum class Corners { all, contacts };
  Corners corners = Corners::all;
  double angle_tolerance = 0.01;     // radians (0.57 degrees); absorbs round-off and near-contacts
  double contact_tolerance = 1e-3;   // relative gap below which an edge is a contact (Corners::contacts)
};

// One cell's angles BAC, CAD, DAB and, for each, the angle at which its two neighbours, both touching
// A, touch each other (the reference).
struct TriclinicCellAngles {
  std::array<double, 3> angle;
  std::array<double, 3> touching;
};

// The rule above: 3 when an angle exceeds both pi/2 and its reference by more than angle_tolerance,
// else the number of angles exceeding their reference by more than angle_tolerance.
int triclinic_cell_type(const TriclinicCellAngles& cell, double angle_tolerance);

struct TriclinicFractions {
  std::size_t cells = 0;
  std::array<std::size_t, 4> count{};          // cells of type i (i degrees of freedom)
  std::size_t obtuse = 0;                      // of count[3], the cells there because of an angle above pi/2
  std::array<double, 4> probability{};         // x_i = count[i] / cells; NaN without cells
  std::array<double, 4> probability_error{};   // sqrt(x_i (1 - x_i) / cells), cells taken as independent
};

// The fractions of the cells' types at angle_tolerance (a tolerance scan reclassifies the same cells).
TriclinicFractions triclinic_fractions(const std::vector<TriclinicCellAngles>& cells, double angle_tolerance);

// x_i = i/6: Martin & Bordia's line, x_i proportional to the degrees of freedom (0 + 1 + 2 + 3 = 6).
inline constexpr std::array<double, 4> equipartition_line{0.0, 1.0 / 6, 2.0 / 6, 3.0 / 6};

struct TriclinicCellResult {
  // Per corner, 4 per tetrahedron in the order of VoronoiResult::tetrahedra and their corners: the
  // type, or 255 for a corner that is not a cell (Corners::contacts, or a corner left out by compute's `corners`).
  std::vector<std::uint8_t> degrees_of_freedom;
  std::vector<TriclinicCellAngles> cell_angles;  // per cell, in the order of the corners
  std::size_t tetrahedra = 0;
  TriclinicFractions fractions;  // at the options' angle_tolerance
};

class TriclinicCells {
 public:
  explicit TriclinicCells(TriclinicCellOptions options = {});
  // `voronoi` must be this 3D packing's tessellation computed with VoronoiOptions::tetrahedra = true.
  // `corners`: 1 per particle that may be a cell's corner A (e.g. analysis/wall_profiles.hpp's inner
  // region); a corner that may not is not a cell (255). Empty: all.
  const TriclinicCellResult& compute(const Packing& packing, const VoronoiResult& voronoi,
                                     std::span<const std::uint8_t> corners = {});
  const TriclinicCellResult& result() const { return result_; }

 private:
  TriclinicCellOptions options_;
  TriclinicCellResult result_;
};

}  // namespace hardpack
