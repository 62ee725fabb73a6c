#include "certify/force_balance.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

#include <ClpSimplex.hpp>
#include <Eigen/Core>

#include "certify/sparse_lp.hpp"
#include "core/interrupt.hpp"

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
      if (!pair.is_wall()) net(a, pair.j) += forces[c] * pair.normal[a];
    }
  }
  return {net.cwiseAbs().sum(), net.colwise().norm().maxCoeff()};
}

// The program on the given contacts: CLP's forces, one per contact, and whether they are optimal.
std::pair<bool, std::vector<double>> solve_force_program(const Packing& packing, const std::vector<std::uint8_t>& member,
                                                         const std::vector<BackbonePair>& contacts) {
  const int d = packing.dimension;
  // Balance rows: one per backbone particle and axis, numbered in particle order.
  std::vector<int> first_row(packing.size(), -1);
  SparseLp lp;
  for (std::size_t i = 0; i < packing.size(); ++i) {
    if (!member[i]) continue;
    first_row[i] = static_cast<int>(lp.row_lower.size());
    for (int a = 0; a < d; ++a) lp.add_row(0, 0);
  }
  const int balance_rows = static_cast<int>(lp.row_lower.size());
  const double count = static_cast<double>(contacts.size());
  const int normalisation = lp.add_row(count, count);
  for (const BackbonePair& c : contacts) {
    const int column = lp.add_column(0, lp_infinity, 0);
    // A repulsive force f pushes j along +n and i along -n; a wall needs no balance.
    for (int a = 0; a < d; ++a) {
      if (c.normal[a] == 0) continue;
      lp.add_entry(first_row[c.i] + a, column, -c.normal[a]);
      if (!c.is_wall()) lp.add_entry(first_row[c.j] + a, column, c.normal[a]);
    }
    lp.add_entry(normalisation, column, 1);
  }
  for (int row = 0; row < balance_rows; ++row) {
    lp.add_entry(row, lp.add_column(0, lp_infinity, 1), 1);
    lp.add_entry(row, lp.add_column(0, lp_infinity, 1), -1);
  }
  auto model = make_clp_model(lp);
  // Every cost is >= 0 (0 on forces, 1 on residuals), so the slack basis with every column at zero
  // is dual feasible: the dual simplex starts there (measured ~4x fewer iterations than the primal).
  model->dual();
  throw_if_interrupted("the force-balance program");
  const double* solution = model->primalColumnSolution();
  return {model->isProvenOptimal(), std::vector<double>(solution, solution + contacts.size())};
}

}  // namespace

ForceBalance compute_force_balance(const Packing& packing, const std::vector<std::uint8_t>& member,
                                   std::vector<BackbonePair> contacts, const ForceBalanceOptions& options,
                                   const std::vector<double>& candidate) {
  const auto start = std::chrono::steady_clock::now();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const int d = packing.dimension;
  ForceBalance result;
  result.bin_width = options.histogram_bin_width;
  result.contacts = std::move(contacts);
  const std::size_t contact_count = result.contacts.size();
  if (contact_count == 0) {
    result.residual_per_contact = result.largest_particle_residual = nan;
    return result;
  }
  const double count = static_cast<double>(contact_count);

  // The residuals from the forces themselves, not from the program's slacks, so that they hold
  // whatever CLP's tolerances let through. A candidate that is non-negative and balances to the
  // solver's tolerance is an optimum of the program (residual zero): the program is not needed.
  // Non-negative to the solver's feasibility tolerance, as CLP would take it: a stress that vanishes
  // on some contacts leaves them at round-off of either sign (3D N = 2000 from the exact finish: 9
  // contacts within 1e-14 of zero, 4 of them negative, the next at 2.6e-4), and those count as zero
  // (the balance is checked on the forces so reported).
  std::pair<double, double> residuals{nan, nan};
  if (candidate.size() == contact_count &&
      std::all_of(candidate.begin(), candidate.end(), [](double f) { return f >= -lp_tolerance; })) {
    std::vector<double> forces = candidate;
    for (double& f : forces) f = std::max(f, 0.0);
    residuals = net_force_residuals(result.contacts, forces, packing.size(), d);
    if (residuals.first / count <= lp_tolerance) {
      result.forces = std::move(forces);
      result.solved = true;
      result.method = "linear_algebra";
    }
  }
  if (!result.solved && !options.solve_program) {
    result.method = "none";  // no forces: residuals NaN, no histogram
  } else if (!result.solved) {
    std::tie(result.solved, result.forces) = solve_force_program(packing, member, result.contacts);
    result.method = "linear_program";
    if (result.solved) residuals = net_force_residuals(result.contacts, result.forces, packing.size(), d);
  }
  result.residual_per_contact = result.solved ? residuals.first / count : nan;
  result.largest_particle_residual = result.solved ? residuals.second : nan;
  result.zero_force_contacts = static_cast<std::size_t>(
      std::count_if(result.forces.begin(), result.forces.end(), [](double f) { return f < zero_force_fraction; }));
  result.force_density = histogram_density(result.forces, options.histogram_bin_width);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::vector<ContactForceVector> contact_force_vectors(const Packing& packing, const ForceBalance& balance) {
  std::vector<ContactForceVector> vectors;
  if (!balance.solved) return vectors;
  for (std::size_t c = 0; c < balance.contacts.size(); ++c) {
    const BackbonePair& pair = balance.contacts[c];
    if (pair.is_wall()) continue;
    const double distance = packing.radii[pair.i] + packing.radii[pair.j] + pair.surface_gap;
    ContactForceVector vector{pair.i, pair.j, {0, 0, 0}, balance.forces[c]};
    for (int a = 0; a < packing.dimension; ++a) vector.branch[a] = pair.normal[a] * distance;
    vectors.push_back(vector);
  }
  return vectors;
}

std::vector<WallForceVector> wall_force_vectors(const Packing& packing, const ForceBalance& balance) {
  std::vector<WallForceVector> vectors;
  if (!balance.solved) return vectors;
  for (std::size_t c = 0; c < balance.contacts.size(); ++c) {
    const BackbonePair& pair = balance.contacts[c];
    if (!pair.is_wall()) continue;
    WallForceVector vector{pair.i, pair.wall, {0, 0, 0}, balance.forces[c]};
    for (int a = 0; a < packing.dimension; ++a) vector.lever[a] = pair.normal[a] * packing.radii[pair.i];
    vectors.push_back(vector);
  }
  return vectors;
}

}  // namespace hardpack
