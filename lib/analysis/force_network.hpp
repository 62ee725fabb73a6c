#pragma once
// The force network of a packing (Hanifpour et al., Phys. Rev. E 91, 062202, 2015, Sec. V): the
// mechanical coordination Z_m, the zeroth Betti number beta_0 of the network of contacts above a
// force threshold, and the contact stress tensor. One compute(), plain array results.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/packing.hpp"

namespace hardpack {

// A contact force below this fraction of the mean force is no force: a contact carrying it is not
// force-bearing (the jamming certificate's zero-force count uses the same rule).
inline constexpr double zero_force_fraction = 1e-9;

// One contact: particles i < j, the branch vector from i to the image of j that touches it (its
// length is the centre distance), and the magnitude F >= 0 of the normal force, repulsive, along it.
struct ContactForceVector {
  std::uint32_t i, j;
  std::array<double, 3> branch;  // first `dimension` entries
  double force;
};

// A wall contact with its force (packings with walls): the lever from the particle's centre to the
// contact point (r_i times the unit vector towards the wall) and the force F >= 0 with which the
// wall pushes the particle along minus the lever.
struct WallForceVector {
  std::uint32_t particle;
  int wall;                      // core/boundary.hpp's id
  std::array<double, 3> lever;   // first `dimension` entries
  double force;
};

// The contact of an imported (i, j, |F|): the branch vector is the minimum image of x_j - x_i.
ContactForceVector minimum_image_contact(const Packing& packing, std::uint32_t i, std::uint32_t j, double force);

// The force-bearing ones among the contacts: F > 0 and F >= zero_force_fraction times the mean of
// all given forces.
std::vector<ContactForceVector> force_bearing(const std::vector<ContactForceVector>& contacts);

struct ForceNetworkOptions {
  // beta_0 on the thresholds f_th = k * threshold_step, k = 0 .. thresholds - 1 (in mean forces).
  double threshold_step = 0.05;
  std::size_t thresholds = 101;
};

// With M_f the force-bearing contacts (F >= zero_force_fraction * the mean of all given forces) and
// <F> the mean force over them:
//   z_m[p]   the force-bearing contacts of particle p;
//   Z_m      sum_p z_m[p] / N = 2 M_f / N, over all particles (Hanifpour et al. average it over the
//            grains of a subset, counting overlaps);
//   Z_m_loaded  2 M_f / N_f over the N_f particles with z_m > 0 (on a certified hard-sphere
//            packing whose forces load every backbone contact: the backbone coordination);
//   beta_0(f_th)  the number of connected clusters of at least two particles joined by contacts with
//            F / <F> >= f_th, the paper's count ("isolated clusters formed by mutually connected
//            particles with f_n >= f_th"; particles left without such a contact are eliminated);
//   components(f_th)  the graph's connected components on all N particles, isolated ones included
//            (the graph-theoretic Betti number: beta_0 plus the isolated particles);
//   stress   sigma = (1/V) sum_c l_c (x) F_c n_c, l_c the branch vector and n_c = l_c / |l_c|: the
//            contact part of the Cauchy stress, compression positive (symmetric by construction);
//            V is the container volume (the box's in a periodic box), and with walls each wall contact adds its lever l (x) F l / |l|
//            (Love's formula: its particle's end only);
//   pressure tr(sigma) / d, and deviator sigma - pressure I;
//   largest_net_force  the largest |sum_c F_c n_c| on one particle over <F>, wall forces included: 0
//            when every particle is in force balance.
// Wall contacts count in nothing else (z_m, beta_0 and <F> are of the particle network).
// Forces enter in their own unit: sigma is in that unit per length^(d-1).
struct ForceNetwork {
  std::vector<int> z_m;
  std::size_t force_bearing_contacts = 0, loaded_particles = 0;
  double z_m_mean = 0, z_m_loaded = 0;  // Z_m and Z_m_loaded (NaN when no particle is loaded)
  double mean_force = 0;                // <F> over the force-bearing contacts (NaN without any)
  std::vector<double> thresholds, beta_0, components;
  std::vector<double> stress, deviator;  // d x d, row-major
  double pressure = 0;
  double deviator_norm = 0;  // sqrt(s : s), s the deviator
  double largest_net_force = 0;
};

class ForceNetworkAnalysis {
 public:
  explicit ForceNetworkAnalysis(ForceNetworkOptions options = {}) : options_(options) {}
  // Throws std::invalid_argument when a contact names a particle outside the packing, a force is
  // negative or not finite, or a branch vector is zero.
  const ForceNetwork& compute(const Packing& packing, const std::vector<ContactForceVector>& contacts,
                              const std::vector<WallForceVector>& walls = {});
  const ForceNetwork& result() const { return result_; }

 private:
  ForceNetworkOptions options_;
  ForceNetwork result_;
};

}  // namespace hardpack
