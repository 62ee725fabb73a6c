#include "jamming/sequential_lp_jamming.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <tuple>

#include <ClpSimplex.hpp>

#include "analysis/pair_search.hpp"
#include "certify/backbone_pairs.hpp"
#include "certify/sparse_lp.hpp"
#include "certify/wall_curvature.hpp"
#include "core/cpu_time.hpp"
#include "core/interrupt.hpp"

namespace hardpack {
namespace {

// Steps stop shrinking here (in mean diameters): below it a program resolves nothing but round-off.
constexpr double smallest_step = 1e-13;

struct Step {
  std::vector<double> displacement;  // dx, particle-major
  double growth = 0;                 // eps
  double largest_fraction = 0;       // max |dx_i,a| / D
  std::size_t pairs = 0;
  double radius_factor = 1;          // 1 + eps, lowered to the closest constrained pair after the move
  // The largest bound at which the container's curvature term is negligible, (curvature / 2) D^2 <=
  // growth tolerance x r_i on every container row (infinite without one).
  double resolving_step = std::numeric_limits<double>::infinity();
  long iterations = 0;               // of the simplex
  double solver_seconds = 0;         // CPU seconds of the simplex
};

using RowKey = std::tuple<std::uint32_t, std::uint32_t, int>;

// The optimal basis of the previous program, to start the next one from: the programs of successive
// steps differ by small changes of the normals and gaps, so the old basis is nearly optimal.
struct Basis {
  std::vector<ClpSimplex::Status> columns;   // the displacements' and the growth's
  std::map<RowKey, ClpSimplex::Status> rows;  // by row_keys'
  std::map<RowKey, ClpSimplex::Status> curvature_columns;  // by (i, 0, axis)
};

// The j of the curvature rows' keys (certify/wall_curvature.hpp), below wall_partner: no particle.
constexpr std::uint32_t curvature_rows = wall_partner - 1;

// Pairs keyed by (i, j, rank among the images of the same pair, nearest first); walls by (i,
// wall_partner, wall id).
std::vector<RowKey> pair_keys(const std::vector<BackbonePair>& pairs) {
  std::vector<RowKey> keys(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const bool same = k > 0 && pairs[k].i == pairs[k - 1].i && pairs[k].j == pairs[k - 1].j;
    keys[k] = {pairs[k].i, pairs[k].j, pairs[k].is_wall() ? pairs[k].wall : same ? std::get<2>(keys[k - 1]) + 1 : 0};
  }
  return keys;
}

// One program at step bound D around the current packing; none when an interrupt stopped the solver.
std::optional<Step> solve_step(const Packing& packing, double bound, double growth_tolerance, Basis& basis) {
  const std::size_t n = packing.size();
  const int d = packing.dimension;
  const double mean_diameter = packing.mean_diameter();

  // Unknowns y = dx / D in [-1, 1] and e = eps * mean diameter / D in [0, e_max]. A pair closes by at
  // most `reach`; a pair whose surface gap exceeds `reach` plus the largest growth of its own contact
  // distance, e_max (D / mean diameter) (r_i + r_j), cannot constrain the step, so only nearer pairs
  // enter the program (a bound by the pair's own contact distance: with the largest one for every
  // pair, wide size distributions would bring in (r_max / r_min)^d times too many).
  const double reach = 2 * std::sqrt(static_cast<double>(d)) * bound;
  const double largest_e = 2 * std::sqrt(static_cast<double>(d));
  const SurfaceGapBound could_constrain{.absolute = reach, .relative = largest_e * bound / mean_diameter};

  SparseLp lp;
  for (std::size_t c = 0; c < n * static_cast<std::size_t>(d); ++c) lp.add_column(-1, 1, 0);
  const int growth_column = lp.add_column(0, largest_e, 1);
  const std::vector<BackbonePair> pairs = backbone_pairs(packing, std::vector<std::uint8_t>(n, 1), could_constrain);
  const std::vector<RowKey> pair_rows = pair_keys(pairs);
  std::vector<RowKey> keys, curvature_keys;  // per row; per curvature column
  std::vector<int> row_pair;                 // per row: its pair, -1 for a curvature row
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const BackbonePair& pair = pairs[k];
    // n . (y_j - y_i) - (sigma_ij / mean diameter) e >= -h_ij / D; an overlap from round-off counts as
    // touching, so the zero step stays feasible. A wall (y_j = 0, sigma = r_i): -n . y_i - (r_i /
    // mean diameter) e >= -h / D, a container's with its curvature term.
    const int row = lp.add_row(-std::max(pair.surface_gap, 0.0) / bound, lp_infinity);
    keys.push_back(pair_rows[k]);
    row_pair.push_back(static_cast<int>(k));
    for (int a = 0; a < d; ++a) {
      if (pair.normal[a] == 0) continue;
      lp.add_entry(row, static_cast<int>(pair.i) * d + a, -pair.normal[a]);
      if (!pair.is_wall()) lp.add_entry(row, static_cast<int>(pair.j) * d + a, pair.normal[a]);
    }
    lp.add_entry(row, growth_column, -pair.contact_distance(packing.radii) / mean_diameter);
    if (pair.curvature > 0) {
      const std::size_t first_row = lp.row_lower.size(), first_column = lp.objective.size();
      add_container_curvature(lp, row, pair, static_cast<int>(pair.i) * d, packing.boundary, d, bound);
      for (std::size_t r = first_row; r < lp.row_lower.size(); ++r) {
        keys.emplace_back(pair.i, curvature_rows, static_cast<int>(r - first_row));
        row_pair.push_back(-1);
      }
      for (std::size_t c = first_column; c < lp.objective.size(); ++c)
        curvature_keys.emplace_back(pair.i, 0, static_cast<int>(c - first_column));
    }
  }

  auto model = make_clp_model(lp);
  model->setOptimizationDirection(-1);  // maximise e
  const int columns = growth_column + 1;
  const double solve_start = thread_cpu_seconds();
  if (!basis.columns.empty()) {
    for (int c = 0; c < columns; ++c) model->setColumnStatus(c, basis.columns[c]);
    for (std::size_t k = 0; k < curvature_keys.size(); ++k) {
      const auto found = basis.curvature_columns.find(curvature_keys[k]);
      model->setColumnStatus(columns + static_cast<int>(k),
                             found == basis.curvature_columns.end() ? ClpSimplex::basic : found->second);
    }
    for (std::size_t k = 0; k < keys.size(); ++k) {
      const auto found = basis.rows.find(keys[k]);
      model->setRowStatus(static_cast<int>(k), found == basis.rows.end() ? ClpSimplex::basic : found->second);
    }
    model->dual();  // the old basis, dual feasible or nearly so after small changes of the gaps
  } else {
    // From dx = 0, e = 0 (feasible), with the pairs already touching taken as tight: the packing
    // starts near jamming, so they are most of the optimal basis's tight rows, and the primal
    // simplex starts where the slack basis would arrive only after as many pivots (3D N = 1000 from
    // LS at p = 1e12: 1849 iterations and 1.6 s instead of 6277 and 3.7 s). The statuses need not
    // form a basis (fewer tight rows than columns, dependent ones): CLP makes one of them before its
    // first factorisation.
    for (int c = 0; c < static_cast<int>(lp.objective.size()); ++c) model->setColumnStatus(c, ClpSimplex::basic);
    for (std::size_t k = 0; k < keys.size(); ++k) {
      const bool touching = row_pair[k] >= 0 && pairs[row_pair[k]].relative_gap < sequential_lp_contact_tolerance;
      model->setRowStatus(static_cast<int>(k), touching ? ClpSimplex::atLowerBound : ClpSimplex::basic);
    }
    model->primal();
  }
  const double solver_seconds = thread_cpu_seconds() - solve_start;
  if (interrupt_requested()) return std::nullopt;
  basis.columns.resize(columns);
  for (int c = 0; c < columns; ++c) basis.columns[c] = model->getColumnStatus(c);
  basis.curvature_columns.clear();
  for (std::size_t k = 0; k < curvature_keys.size(); ++k)
    basis.curvature_columns[curvature_keys[k]] = model->getColumnStatus(columns + static_cast<int>(k));
  basis.rows.clear();
  for (std::size_t k = 0; k < keys.size(); ++k) basis.rows[keys[k]] = model->getRowStatus(static_cast<int>(k));
  if (!model->isProvenOptimal()) throw std::runtime_error("sequential LP jamming: the solver found no optimum");
  const double* y = model->primalColumnSolution();

  Step step;
  step.pairs = pairs.size();
  for (const BackbonePair& pair : pairs)
    if (pair.curvature > 0)
      step.resolving_step =
          std::min(step.resolving_step, std::sqrt(2 * growth_tolerance * packing.radii[pair.i] / pair.curvature));
  step.iterations = model->numberIterations();
  step.solver_seconds = solver_seconds;
  step.growth = std::max(0.0, y[growth_column]) * bound / mean_diameter;
  step.displacement.resize(n * static_cast<std::size_t>(d));
  for (std::size_t c = 0; c < step.displacement.size(); ++c) {
    step.displacement[c] = y[c] * bound;
    step.largest_fraction = std::max(step.largest_fraction, std::abs(y[c]));
  }
  // The tangent planes guarantee the growth up to the solver's tolerance; the true distances after the
  // move decide the exact factor, so that no pair ends closer than touching, and no particle closer to
  // a wall than its radius (the true clearance, Boundary::clearance, of every particle).
  step.radius_factor = 1 + step.growth;
  if (!packing.boundary.fully_periodic(d)) {
    for (std::size_t i = 0; i < n; ++i) {
      std::array<double, 3> moved{0, 0, 0};
      for (int a = 0; a < d; ++a) moved[a] = packing.position(i)[a] + step.displacement[i * d + a];
      step.radius_factor = std::min(step.radius_factor, packing.boundary.clearance(packing.box, moved.data()) / packing.radii[i]);
    }
  }
  for (const BackbonePair& pair : pairs) {
    if (pair.is_wall()) continue;
    double squared = 0;
    for (int a = 0; a < d; ++a) {
      const double s = pair.normal[a] * (pair.surface_gap + packing.radii[pair.i] + packing.radii[pair.j]) +
                       step.displacement[pair.j * d + a] - step.displacement[pair.i * d + a];
      squared += s * s;
    }
    step.radius_factor = std::min(step.radius_factor, std::sqrt(squared) / (packing.radii[pair.i] + packing.radii[pair.j]));
  }
  return step;
}

void apply_step(Packing& packing, const Step& step) {
  const int d = packing.dimension;
  for (std::size_t c = 0; c < packing.positions.size(); ++c) {
    const double length = packing.box[c % d];
    double x = packing.positions[c] + step.displacement[c];
    x -= length * std::floor(x / length);
    packing.positions[c] = x < length ? x : 0.0;  // floor can leave x == length by round-off
  }
  for (double& r : packing.radii) r *= step.radius_factor;
}

}  // namespace

SequentialLpJamming jam_by_sequential_lp(const Packing& start, const SequentialLpJammingOptions& options) {
  if (!(options.initial_step > 0) || !(options.growth_tolerance > 0) || options.max_programs < 1)
    throw std::invalid_argument("sequential LP jamming: initial_step and growth_tolerance must be > 0, max_programs >= 1");
  check_packing_arrays(start, "sequential LP jamming");
  check_boundary(start.boundary, start.box);
  const auto begin = std::chrono::steady_clock::now();
  SequentialLpJamming result;
  result.packing = start;
  Packing& packing = result.packing;
  const double mean_diameter = packing.mean_diameter();
  double bound = options.initial_step * mean_diameter;
  double factor = 1;
  Basis basis;
  while (result.programs < options.max_programs) {
    const std::optional<Step> solved = interrupt_requested() ? std::nullopt : solve_step(packing, bound, options.growth_tolerance, basis);
    if (!solved) {
      result.interrupted = true;
      break;
    }
    const Step& step = *solved;
    ++result.programs;
    if (result.programs == 1) {
      result.first_program_iterations = step.iterations;
      result.first_program_solver_seconds = step.solver_seconds;
    } else {
      result.warm_iterations += step.iterations;
      result.warm_solver_seconds += step.solver_seconds;
    }
    result.last_growth = step.growth;
    result.last_step = bound;
    result.last_pairs = step.pairs;
    if (step.radius_factor > 1) {
      apply_step(packing, step);
      factor *= step.radius_factor;
    }
    result.total_growth = factor - 1;
    // A container's conservative term costs a slide along it (curvature / 2) D |drho|: the growth may
    // vanish only because D is too wide, so the finish ends once it vanishes at a bound that makes
    // that cost negligible.
    const bool resolved = bound <= step.resolving_step;
    result.converged = step.growth < options.growth_tolerance && resolved;
    if (options.after_program) options.after_program(result);
    if (result.converged) break;
    // A step inside its bound, or one the round-off undid, asks for a smaller bound.
    if (step.radius_factor <= 1 || step.largest_fraction < 0.5 || step.growth < options.growth_tolerance)
      bound = std::max(bound / 2, smallest_step * mean_diameter);
  }
  result.total_growth = factor - 1;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return result;
}

}  // namespace hardpack
