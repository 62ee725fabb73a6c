#pragma once
// Force balance of a backbone: the non-negative contact forces that come closest to balancing every
// backbone particle, from a linear program (CLP). At jamming these are the hard-sphere contact forces:
// the time-averaged collision impulses of a packing compressed to p -> infinity balance exactly, and
// an isostatic network has one such set (d N' - d independent balance equations, d (N' - 1) + 1
// contacts: the self-stress is unique up to scale). A hypostatic network has none in general, and
// the smallest residual measures how far it is from one.
//
// The program: unknowns f_c >= 0 per backbone contact and r+, r- >= 0 per balance equation,
//   minimise sum (r+ + r-)  subject to  sum_c f_c n_c(i) + r+_i - r-_i = 0 (each particle, each axis),
//                                       mean f = 1.
// The normalisation keeps the zero solution out and fixes the force unit to the mean force.
// With walls (certify/backbone_pairs.hpp): a wall contact's force f_c >= 0 enters its particle's
// balance only, pushing it along the wall's inward normal; walls are fixed and need no balance. Its
// force counts in the mean like a pair's.
// A candidate set of forces (the certificate's self-stress from the rigidity factorisation, seconds
// at N = 1e4 where the program takes many minutes) is taken instead when it is non-negative and
// balances, both to the solver's tolerance (forces within it of zero are set to zero): it is then an
// optimum of the program, which need not run.
#include <cstddef>
#include <string>
#include <vector>

#include "analysis/force_network.hpp"
#include "certify/backbone_pairs.hpp"
#include "core/packing.hpp"

namespace hardpack {

struct ForceBalanceOptions {
  double histogram_bin_width = 0.1;  // of P(f / <f>)
  bool solve_program = true;         // false: the candidate or nothing (solved = false)
};

struct ForceBalance {
  std::vector<BackbonePair> contacts;  // backbone contacts, as the forces are ordered
  std::vector<double> forces;          // f_c / <f>, one per contact
  // Sum over particles and axes of |net force|, divided by the number of contacts (in units of the
  // mean force): 0 when balanced. NaN when the backbone has no contact or the program failed.
  double residual_per_contact = 0;
  double largest_particle_residual = 0;  // largest |net force| on one particle (Euclidean), same unit
  std::size_t zero_force_contacts = 0;   // contacts with f below zero_force_fraction <f> (a vertex
                                         // solution of a hyperstatic network leaves some at zero)
  std::vector<double> force_density;     // P(f / <f>) on bins [k w, (k + 1) w), w the bin width
  double bin_width = 0;
  bool solved = false;                   // an optimal solution: CLP's, or the candidate's
  std::string method;                    // "linear_algebra" (the candidate), "linear_program" or "none"
  double seconds = 0;                    // wall time of the solve
};

// member[i] != 0 marks the backbone; contacts are its pairs in contact: backbone_pairs at the
// contact tolerance the contact network used to find the backbone. A candidate has one force per
// contact, in the same order, with mean 1.
ForceBalance compute_force_balance(const Packing& packing, const std::vector<std::uint8_t>& member,
                                   std::vector<BackbonePair> contacts, const ForceBalanceOptions& options = {},
                                   const std::vector<double>& candidate = {});

// The balance's pair contacts with their forces, for the force network: the branch vector of a
// contact is its normal times the centre distance r_i + r_j + surface gap. Walls are left out (the
// force network is of particles; their forces are wall_forces'). Empty when not solved.
std::vector<ContactForceVector> contact_force_vectors(const Packing& packing, const ForceBalance& balance);

// The balance's wall contacts with their forces. Empty when not solved.
std::vector<WallForceVector> wall_force_vectors(const Packing& packing, const ForceBalance& balance);

}  // namespace hardpack
