#include "jamming/gravity_settling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <ClpSimplex.hpp>

#include "analysis/pair_search.hpp"
#include "certify/sparse_lp.hpp"
#include "certify/wall_curvature.hpp"
#include "core/interrupt.hpp"

namespace hardpack {
namespace {

constexpr double smallest_step = 1e-13;  // in mean diameters, as the jamming finish
constexpr double largest_step = 0.5;     // in mean diameters

struct SettlingStep {
  std::vector<double> displacement;  // dx, particle-major
  double largest_fall = 0;           // max_i of -dx_i,down / D
  double largest_move = 0;           // max_i,a of |dx_i,a| / D
  std::vector<BackbonePair> rows;
  std::vector<double> duals;         // per pair row, in units of the mean weight
};

SettlingStep solve_settling_step(const Packing& packing, double bound, const std::vector<double>& weight) {
  const std::size_t n = packing.size();
  const int d = packing.dimension;
  SparseLp lp;
  // y = dx / D; the objective sum_i (m_i / <m>) y_i,down, down the last axis.
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < d; ++a) lp.add_column(-1, 1, a == d - 1 ? weight[i] : 0.0);
  SettlingStep step;
  const SurfaceGapBound reach{.absolute = 2 * std::sqrt(static_cast<double>(d)) * bound};
  step.rows = backbone_pairs(packing, std::vector<std::uint8_t>(n, 1), reach);
  for (const BackbonePair& pair : step.rows) {
    const int row = lp.add_row(-std::max(pair.surface_gap, 0.0) / bound, lp_infinity);
    for (int a = 0; a < d; ++a) {
      if (pair.normal[a] == 0) continue;
      lp.add_entry(row, static_cast<int>(pair.i) * d + a, -pair.normal[a]);
      if (!pair.is_wall()) lp.add_entry(row, static_cast<int>(pair.j) * d + a, pair.normal[a]);
    }
  }
  // The curvature rows come after every contact row, so that the duals of the first rows are the contacts'.
  for (std::size_t k = 0; k < step.rows.size(); ++k)
    if (step.rows[k].curvature > 0)
      add_container_curvature(lp, static_cast<int>(k), step.rows[k], static_cast<int>(step.rows[k].i) * d,
                              packing.boundary, d, bound);
  // The lateral cost: t_ia >= |y_ia| along the axes across gravity, t_ia in the objective.
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a + 1 < d; ++a) {
      const int y = static_cast<int>(i) * d + a, t = lp.add_column(0, 1, gravity_settling_lateral_cost);
      for (const double sign : {1.0, -1.0}) {
        const int row = lp.add_row(-lp_infinity, 0);
        lp.add_entry(row, y, sign);
        lp.add_entry(row, t, -1);
      }
    }
  auto model = make_clp_model(lp);
  model->dual();
  throw_if_interrupted("gravity settling");
  if (!model->isProvenOptimal()) throw std::runtime_error("gravity settling: the solver found no optimum");
  const double* y = model->primalColumnSolution();
  const double* dual = model->dualRowSolution();
  step.displacement.resize(n * static_cast<std::size_t>(d));
  for (std::size_t c = 0; c < step.displacement.size(); ++c) {
    step.displacement[c] = y[c] * bound;
    if (static_cast<int>(c % d) == d - 1) step.largest_fall = std::max(step.largest_fall, -y[c]);
    step.largest_move = std::max(step.largest_move, std::abs(y[c]));
  }
  step.duals.assign(dual, dual + step.rows.size());
  return step;
}

// Whether the packing moved by `fraction` of the step keeps every row's pair and every wall apart
// (true distances, to round-off).
bool overlap_free(const Packing& packing, const SettlingStep& step, double fraction, Packing& moved) {
  const int d = packing.dimension;
  moved = packing;
  for (std::size_t c = 0; c < moved.positions.size(); ++c) moved.positions[c] += fraction * step.displacement[c];
  for (std::size_t i = 0; i < moved.size(); ++i)
    if (moved.boundary.penetrates(moved.box, moved.position(i), moved.radii[i], 1e-12)) return false;
  for (const BackbonePair& pair : step.rows) {
    if (pair.is_wall()) continue;
    double squared = 0;
    for (int a = 0; a < d; ++a) {
      const double s = pair.normal[a] * (pair.surface_gap + packing.radii[pair.i] + packing.radii[pair.j]) +
                       fraction * (step.displacement[pair.j * d + a] - step.displacement[pair.i * d + a]);
      squared += s * s;
    }
    if (std::sqrt(squared) < (packing.radii[pair.i] + packing.radii[pair.j]) * (1 - 1e-12)) return false;
  }
  for (std::size_t i = 0; i < moved.size(); ++i) moved.boundary.wrap(moved.box, moved.positions.data() + i * d);
  return true;
}

}  // namespace

GravitySettling settle_under_gravity(const Packing& start, const GravitySettlingOptions& options) {
  if (!(options.initial_step > 0) || !(options.energy_tolerance > 0) || options.max_programs < 1)
    throw std::invalid_argument("gravity settling: initial_step and energy_tolerance must be > 0, max_programs >= 1");
  check_packing_arrays(start, "gravity settling");
  check_boundary(start.boundary, start.box);
  if (start.boundary.periodic[start.dimension - 1] && !start.boundary.container_bounds(start.dimension - 1))
    throw std::invalid_argument("gravity settling: the last axis (down) must have a floor: walled, or bounded by the container");
  const int d = start.dimension;
  GravitySettling result;
  result.packing = start;
  Packing& packing = result.packing;
  const double mean_diameter = packing.mean_diameter();
  std::vector<double> weight(packing.size());
  double total = 0;
  for (std::size_t i = 0; i < weight.size(); ++i)
    total += weight[i] = options.masses == SettlingMasses::equal ? 1.0 : std::pow(packing.radii[i], d);
  for (double& w : weight) w /= total / static_cast<double>(weight.size());
  double bound = options.initial_step * mean_diameter;
  while (result.programs < options.max_programs) {
    const SettlingStep step = solve_settling_step(packing, bound, weight);
    ++result.programs;
    result.contacts = step.rows;
    result.forces = step.duals;
    double fraction = 1;
    Packing moved;
    while (fraction > 1e-6 && !overlap_free(packing, step, fraction, moved)) fraction /= 2;
    if (!(fraction > 1e-6)) break;  // no overlap-free step (an overlapping start): not converged
    double decrease = 0;
    for (std::size_t i = 0; i < packing.size(); ++i) decrease -= weight[i] * fraction * step.displacement[i * d + d - 1];
    packing = std::move(moved);
    result.energy_decrease += decrease / mean_diameter;
    result.converged = decrease < options.energy_tolerance * mean_diameter * static_cast<double>(packing.size());
    if (result.converged) break;
    if (fraction < 1 || step.largest_move < 0.5) {
      bound = std::max(bound / 2, smallest_step * mean_diameter);
    } else if (step.largest_fall == 1) {
      bound = std::min(2 * bound, largest_step * mean_diameter);  // a free fall: longer steps
    }
  }
  return result;
}

}  // namespace hardpack
