#pragma once
// A concave wall (a cylinder's or a sphere's surface, core/boundary.hpp) lies inside its tangent
// plane, so the linearised gap of a container contact, h - rhohat . drho, overestimates the gap after
// the move, and a program on it could push a particle through the wall. The exact bound that makes it
// conservative: with rho the particle centre's offset from the container's axis or centre (over the
// k axes the container bounds), rho = |rho| and any displacement drho with |drho| <= rho,
//   |rho + drho| <= rho + rhohat . drho + |drho|^2 / (2 rho)
// (the right side squared exceeds |rho + drho|^2 = rho^2 + 2 rho rhohat . drho + |drho|^2 by
// (rhohat . drho + |drho|^2 / (2 rho))^2 >= 0, and it is >= 0), and, when every |drho_a| <= D,
//   |drho|^2 <= D sum_a |drho_a|.
// So the clearance after the move is at least R - rho - rhohat . drho - (D / (2 rho)) sum_a |drho_a|:
// linear in drho and in t_a >= |drho_a|, and exact at drho = 0, so the zero step stays feasible at
// contact. The programs (unknowns y = dx / D) carry t_a in [0, 1] with t_a - y_a >= 0, t_a + y_a >= 0,
// and the term -(curvature D / 2) sum_a t_a in the contact's row (in units of D). The bound needs
// rho >= sqrt(k) D, far below any container contact but of a particle nearly as wide as the container.
#include <array>
#include <vector>

#include "certify/backbone_pairs.hpp"
#include "certify/sparse_lp.hpp"
#include "core/boundary.hpp"

namespace hardpack {

// Adds the term above to `row`, a container contact's row (wall.curvature > 0) in a program whose
// particle i has the columns first_column + a (y = dx / D, bounded by 1) along the axes a the
// container bounds. Throws std::invalid_argument when rho < sqrt(k) D.
void add_container_curvature(SparseLp& lp, int row, const BackbonePair& wall, int first_column, const Boundary& boundary,
                             int dimension, double bound);

// The most a known displacement dx_i (d values) closes a container contact beyond its first-order
// change -n . dx_i: curvature |drho|^2 / 2 (the first bound above); 0 for pairs and planes.
double container_second_order_closing(const BackbonePair& wall, const std::array<double, 3>& dx_i,
                                      const Boundary& boundary, int dimension);

}  // namespace hardpack
