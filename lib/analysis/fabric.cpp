#include "analysis/fabric.hpp"

#include <limits>
#include <stdexcept>

#include <Eigen/Dense>

#include "core/geometry.hpp"

namespace hardpack {

Fabric compute_fabric(const Packing& packing, const ContactNetwork& network, const FabricOptions& options) {
  const int d = packing.dimension;
  if (d != 2 && d != 3) throw std::invalid_argument("fabric: dimension must be 2 or 3");
  if (network.coordination.size() != packing.size() || network.rattler.size() != packing.size())
    throw std::invalid_argument("fabric: the contact network must belong to the packing");
  if (options.rattlers && options.rattlers->rattler.size() != packing.size())
    throw std::invalid_argument("fabric: the rattlers must belong to the packing");
  const auto counted = [&](std::size_t p) { return !options.rattlers || !options.rattlers->rattler[p]; };
  const auto end_counts = [&](std::uint32_t p, std::uint32_t other) {
    return !options.rattlers || options.rattlers->counts(p, other);
  };

  Eigen::MatrixXd number_sum = Eigen::MatrixXd::Zero(d, d);  // sum_p sum_c n n^T
  Eigen::MatrixXd volume_sum = Eigen::MatrixXd::Zero(d, d);  // sum_p V_p sum_c n n^T
  double contact_ends = 0;                                   // sum_p C_p
  for (const Contact& c : network.contacts) {
    const double end_i = end_counts(c.i, c.j), end_j = end_counts(c.j, c.i);
    if (c.i == c.j || end_i + end_j == 0) continue;
    Eigen::VectorXd normal(d);
    for (int a = 0; a < d; ++a)
      normal[a] = minimum_image(packing.position(c.j)[a] - packing.position(c.i)[a], packing.box[a]);
    normal.normalize();
    const Eigen::MatrixXd dyad = normal * normal.transpose();
    number_sum += (end_i + end_j) * dyad;
    volume_sum += (end_i * ball_volume(d, packing.radii[c.i]) + end_j * ball_volume(d, packing.radii[c.j])) * dyad;
    contact_ends += end_i + end_j;
  }
  double particles = 0, particle_volume = 0;
  for (std::size_t p = 0; p < packing.size(); ++p) {
    if (!counted(p)) continue;
    particles += 1;
    particle_volume += ball_volume(d, packing.radii[p]);
  }

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::MatrixXd number_tensor = particles > 0 ? Eigen::MatrixXd(number_sum / particles) : Eigen::MatrixXd::Constant(d, d, nan);
  const Eigen::MatrixXd volume_tensor = volume_sum / packing.box_volume();
  Fabric result;
  result.dimension = d;
  // Row-major copies: Eigen stores column-major, and both tensors are symmetric.
  result.number_tensor.assign(number_tensor.data(), number_tensor.data() + d * d);
  result.volume_tensor.assign(volume_tensor.data(), volume_tensor.data() + d * d);
  const Eigen::VectorXd eigenvalues = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(number_tensor).eigenvalues();
  result.eigenvalues.assign(eigenvalues.data(), eigenvalues.data() + d);
  result.number_trace = number_tensor.trace();
  result.volume_trace = volume_tensor.trace();
  result.contact_ends = contact_ends;
  result.mean_coordination = particles > 0 ? contact_ends / particles : nan;
  result.packing_fraction = particle_volume / packing.box_volume();
  result.size_factor = contact_ends > 0 ? result.volume_trace / (result.packing_fraction * result.mean_coordination) : nan;
  return result;
}

}  // namespace hardpack
