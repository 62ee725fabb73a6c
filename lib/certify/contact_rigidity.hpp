#pragma once
// First-order rigidity of a contact network, by sparse linear algebra: the fast way to prove a
// packing collectively jammed.
//
// Contacts c = (i, j, n_c) give the rigidity matrix R: (R dx)_c = n_c . (dx_j - dx_i), the first-order
// change of the contact's length. If the network carries a self-stress f > 0 on every contact
// (R^T f = 0, the force balance) then any motion that opens no contact, R dx >= 0, has
// f . R dx = 0 and so closes none either: R dx = 0. If moreover R has no kernel beyond the d
// translations (rigid to first order), the only such motion is a translation: the packing is
// collectively jammed, with the contacts taken as closed (the rigidity argument behind the linear
// program of Donev, Torquato, Stillinger & Connelly, J. Comput. Phys. 197, 139 (2004): a strictly
// positive stress turns its inequalities into equalities). This settles the jammed case in seconds
// where the randomised linear program takes minutes (N = 1e4); the program remains the test that
// finds floppy particles.
//
// The kernel test: with one particle pinned (the translations removed; with walls, the components of
// certify/rigid_motion_gauge.hpp that remove the boundary's free rigid motions), K = R^T R is
// positive definite exactly when R has no other kernel. A wall's row constrains its particle alone. K is factorised (CHOLMOD's supernodal Cholesky) and its smallest
// eigenvalue estimated by inverse iteration from a random start. The estimate is a Rayleigh quotient,
// so it is >= lambda_min and converges from above; a floppy mode (lambda = 0 but for round-off,
// ~1e-16 ||K||) is amplified by ~1e8 or more per iteration over the rest of the spectrum and shows
// after the first. K has unit normals, so ||K|| <= 2 z_max. Measured lambda_min: 2.7e-2 for FCC
// (N = 108), 4.6e-4 for an isostatic LS packing at N = 64 and 6.6e-7 at N = 1000 (a marginal
// network's soft modes fall fast with N). Rigid means the estimate exceeds eigenvalue_tolerance (1e-10): 4 orders
// above round-off, 4 below the N = 1000 packing.
//
// The same factorisation gives a self-stress: the projection of equal forces onto the stresses
// (the kernel of R^T), f = 1 - R K^-1 R^T 1. An isostatic network has one stress, and this is it; a
// crystal's equal forces balance, and this gives them back. When it is positive on every contact the
// certificate has both its force balance and its proof without a linear program.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "certify/backbone_pairs.hpp"
#include "certify/rigid_motion_gauge.hpp"
#include "core/packing.hpp"

namespace hardpack {

struct ContactRigidityOptions {
  double eigenvalue_tolerance = 1e-10;  // of K = R^T R (unit normals): rigid above it
  int iterations = 6;                   // of the inverse iteration
  std::uint64_t seed = 1;               // of its random start
};

struct ContactRigidity {
  bool rigid = false;               // factorised, and the smallest eigenvalue above the tolerance
  double smallest_eigenvalue = 0;   // the inverse-iteration estimate (>= the true lambda_min); 0 if
                                    // fewer contacts than degrees of freedom, or K could not be
                                    // factorised (singular to working precision)
  std::size_t contacts = 0;         // rows of R
  std::size_t degrees_of_freedom = 0;  // columns of R: d per member particle, less the gauge's components
  std::vector<double> self_stress;  // when rigid: f as above per contact, mean 1 (empty if it vanishes)
  double seconds = 0;               // wall time: assembly, factorisation, iterations
};

// member[i] != 0 marks the particles of the network (every contact's ends must be members); the
// gauge's components (of members) are held at zero.
ContactRigidity compute_contact_rigidity(const Packing& packing, const std::vector<BackbonePair>& contacts,
                                         const std::vector<std::uint8_t>& member, const RigidMotionGauge& gauge,
                                         const ContactRigidityOptions& options = {});

}  // namespace hardpack
