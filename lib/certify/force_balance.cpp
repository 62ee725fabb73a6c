#include "certify/force_balance.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

#include <ClpSimplex.hpp>
#include <Eigen/Core>

#include "certify/sparse_lp.hpp"

namespace hardpack {
namespace {

std::vector<double> histogram_density(const std::vector<double>& values, double bin_width) {
  if (values.empty()) return {};
  const double largest = *std::max_element(values.begin(), values.end());
  std::vector<double> density(static_cast<std::size_t>(largest / bin_width) + 1, 0.0);
  for (const double v : values) density[static_cast<std::size_t>(std::max(v, 0.0) / bin_width)] += 1;
  for (double& p : density) p /= static_cast<double>(values.size()) * bin_width;
  return density;
}

// Sum over particles and axes of |net force|, and the largest net force on one particle.
std::pair<double, double> net_force_residuals(const std::vector<BackbonePair>& contacts, const std::vector<double>& forces,
                                              std::size_t particles, int d) {
  Eigen::MatrixXd net = Eigen::MatrixXd::Zero(d, static_cast<Eigen::Index>(particles));
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const BackbonePair& pair = contacts[c];
    for (int a = 0; a < d; ++a) {
      net(a, pair.i) -= forces[c] * pair.normal[a];
      net(a, pair.j) += forces[c] * pair.normal[a];
    }
  }
  return {net.cwiseAbs().sum(), net.colwise().norm().maxCoeff()};
}

}  // namespace

ForceBalance compute_force_balance(const Packing& packing, const std::vector<std::uint8_t>& member,
                                   double contact_tolerance, const ForceBalanceOptions& options,
                                   const std::vector<double>& candidate) {
  const auto start = std::chrono::steady_clock::now();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const int d = packing.dimension;
  ForceBalance result;
  result.bin_width = options.histogram_bin_width;
  result.contacts = backbone_pairs(packing, member, contact_tolerance);
  const std::size_t contact_count = result.contacts.size();
  if (contact_count == 0) {
    result.residual_per_contact = result.largest_particle_residual = nan;
    return result;
  }

  // Balance rows: one per backbone particle and axis, numbered in particle order.
  std::vector<int> first_row(packing.size(), -1);
  SparseLp lp;
  for (std::size_t i = 0; i < packing.size(); ++i) {
    if (!member[i]) continue;
    first_row[i] = static_cast<int>(lp.row_lower.size());
    for (int a = 0; a < d; ++a) lp.add_row(0, 0);
  }
  const int balance_rows = static_cast<int>(lp.row_lower.size());
  const double contacts = static_cast<double>(contact_count);
  const int normalisation = lp.add_row(contacts, contacts);
  for (const BackbonePair& c : result.contacts) {
    const int column = lp.add_column(0, lp_infinity, 0);
    // A repulsive force f pushes j along +n and i along -n.
    for (int a = 0; a < d; ++a) {
      if (c.normal[a] == 0) continue;
      lp.add_entry(first_row[c.i] + a, column, -c.normal[a]);
      lp.add_entry(first_row[c.j] + a, column, c.normal[a]);
    }
    lp.add_entry(normalisation, column, 1);
  }
  for (int row = 0; row < balance_rows; ++row) {
    lp.add_entry(row, lp.add_column(0, lp_infinity, 1), 1);
    lp.add_entry(row, lp.add_column(0, lp_infinity, 1), -1);
  }

  // A candidate that is non-negative and balances to the solver's tolerance is an optimum of the
  // program (residual zero): the program is not needed. Otherwise it decides.
  if (candidate.size() == contact_count && std::all_of(candidate.begin(), candidate.end(), [](double f) { return f >= 0; }) &&
      net_force_residuals(result.contacts, candidate, packing.size(), d).first / contacts <= lp_tolerance) {
    result.forces = candidate;
    result.solved = true;
    result.method = "linear_algebra";
  }
  if (!result.solved && !options.solve_program) {
    result.method = "none";  // no forces: residuals NaN, no histogram
  } else if (!result.solved) {
    auto model = make_clp_model(lp);
    // Every cost is >= 0 (0 on forces, 1 on residuals), so the slack basis with every column at zero
    // is dual feasible: the dual simplex starts there (measured ~4x fewer iterations than the primal).
    model->dual();
    result.solved = model->isProvenOptimal();
    const double* solution = model->primalColumnSolution();
    result.forces.assign(solution, solution + contact_count);
    result.method = "linear_program";
  }

  // The residual from the forces themselves, not from the slacks, so that it holds whatever CLP's
  // tolerances let through.
  result.residual_per_contact = result.largest_particle_residual = nan;
  if (result.solved) {
    const auto [residual_sum, largest_residual] = net_force_residuals(result.contacts, result.forces, packing.size(), d);
    result.residual_per_contact = residual_sum / contacts;
    result.largest_particle_residual = largest_residual;
  }
  result.zero_force_contacts = static_cast<std::size_t>(
      std::count_if(result.forces.begin(), result.forces.end(), [](double f) { return f < 1e-9; }));
  result.force_density = histogram_density(result.forces, options.histogram_bin_width);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace hardpack
