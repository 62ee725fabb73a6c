#pragma once
// The rigid motions a boundary leaves free (Boundary::free_rigid_motions) are zero modes of every
// contact network in it: the certificate removes them by holding components of a few particles'
// displacements at zero, dx_p . u = 0, one per free motion, chosen so that no combination of the free
// motions survives them. Then "the network admits no motion but the free ones" is "R restricted to
// the remaining displacements has no kernel", and the collective program's optimum is not a drift.
//
// The components held (p the most coordinated member, so that it lies in the rigid part when there is
// one; q the member farthest from the container's axis or centre, rho_q its offset from it over the
// axes the container bounds):
//   - a translation along each periodic axis a the container does not bound: dx_p . e_a = 0 (all d
//     axes in a periodic box: p pinned, as before walls existed);
//   - a cylinder's rotation about its axis e_c (a rigid rotation keeps every pair distance and every
//     distance from the axis, so it is a genuine floppy motion of any cylinder packing):
//     dx_q . (e_c x rho_q) / |rho_q| = 0, the farthest particle's tangential motion;
//   - a disk container's rotation: dx_q . t_q = 0, t_q the tangent at q;
//   - a sphere's three rotations: both components of dx_q perpendicular to rho_q (a rotation omega
//     moves q by omega x rho_q, held only for omega parallel to rho_q), and, for the particle s with
//     the largest |rhohat_q x rho_s|, dx_s . (rhohat_q x rho_s) / |rhohat_q x rho_s| = 0 (the rotation
//     about rho_q moves s along that direction by |omega| |rhohat_q x rho_s|).
// Walls fix the translations along their axes themselves: no component is held there.
#include <array>
#include <cstdint>
#include <vector>

#include "core/packing.hpp"

namespace hardpack {

struct FixedComponent {
  std::uint32_t particle;
  std::array<double, 3> direction;  // unit vector (first `dimension` entries)
};

struct RigidMotionGauge {
  std::vector<FixedComponent> fixed;  // as many as the boundary's free rigid motions
  std::uint32_t pinned = 0;           // p: the particle whose translations are held (reported)
};

// Every component of `particle`: the pinned particle of a periodic box.
RigidMotionGauge pin_particle(int dimension, std::uint32_t particle);

// The gauge above for the members (member[i] != 0) of a packing in its boundary; coordination per particle.
RigidMotionGauge rigid_motion_gauge(const Packing& packing, const std::vector<std::uint8_t>& member,
                                    const std::vector<int>& coordination);

}  // namespace hardpack
