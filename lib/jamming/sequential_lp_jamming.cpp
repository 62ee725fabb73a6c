#include "jamming/sequential_lp_jamming.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>
#include <tuple>

#include <ClpSimplex.hpp>

#include "analysis/pair_search.hpp"
#include "certify/backbone_pairs.hpp"
#include "certify/sparse_lp.hpp"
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
  long iterations = 0;               // of the simplex
  double solver_seconds = 0;         // CPU seconds of the simplex
};

// The optimal basis of the previous program, to start the next one from: the programs of successive
// steps differ by small changes of the normals and gaps, so the old basis is nearly optimal.
struct Basis {
  std::vector<ClpSimplex::Status> columns;
  std::map<std::tuple<std::uint32_t, std::uint32_t, int>, ClpSimplex::Status> rows;  // by (i, j, image rank)
};

// Pairs keyed by (i, j, rank among the images of the same pair, nearest first).
std::vector<std::tuple<std::uint32_t, std::uint32_t, int>> pair_keys(const std::vector<BackbonePair>& pairs) {
  std::vector<std::tuple<std::uint32_t, std::uint32_t, int>> keys(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const bool same = k > 0 && pairs[k].i == pairs[k - 1].i && pairs[k].j == pairs[k - 1].j;
    keys[k] = {pairs[k].i, pairs[k].j, same ? std::get<2>(keys[k - 1]) + 1 : 0};
  }
  return keys;
}

// One program at step bound D around the current packing; none when an interrupt stopped the solver.
std::optional<Step> solve_step(const Packing& packing, double bound, Basis& basis) {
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
  for (const BackbonePair& pair : pairs) {
    // n . (y_j - y_i) - (sigma_ij / mean diameter) e >= -h_ij / D; an overlap from round-off counts as
    // touching, so the zero step stays feasible.
    const int row = lp.add_row(-std::max(pair.surface_gap, 0.0) / bound, lp_infinity);
    for (int a = 0; a < d; ++a) {
      if (pair.normal[a] == 0) continue;
      lp.add_entry(row, static_cast<int>(pair.i) * d + a, -pair.normal[a]);
      lp.add_entry(row, static_cast<int>(pair.j) * d + a, pair.normal[a]);
    }
    lp.add_entry(row, growth_column, -(packing.radii[pair.i] + packing.radii[pair.j]) / mean_diameter);
  }

  auto model = make_clp_model(lp);
  model->setOptimizationDirection(-1);  // maximise e
  const auto keys = pair_keys(pairs);
  const int columns = static_cast<int>(lp.objective.size());
  const double solve_start = thread_cpu_seconds();
  if (!basis.columns.empty()) {
    for (int c = 0; c < columns; ++c) model->setColumnStatus(c, basis.columns[c]);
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
    for (int c = 0; c < columns; ++c) model->setColumnStatus(c, ClpSimplex::basic);
    for (std::size_t k = 0; k < pairs.size(); ++k)
      model->setRowStatus(static_cast<int>(k), pairs[k].relative_gap < sequential_lp_contact_tolerance
                                                   ? ClpSimplex::atLowerBound
                                                   : ClpSimplex::basic);
    model->primal();
  }
  const double solver_seconds = thread_cpu_seconds() - solve_start;
  if (interrupt_requested()) return std::nullopt;
  basis.columns.resize(columns);
  for (int c = 0; c < columns; ++c) basis.columns[c] = model->getColumnStatus(c);
  basis.rows.clear();
  for (std::size_t k = 0; k < keys.size(); ++k) basis.rows[keys[k]] = model->getRowStatus(static_cast<int>(k));
  if (!model->isProvenOptimal()) throw std::runtime_error("sequential LP jamming: the solver found no optimum");
  const double* y = model->primalColumnSolution();

  Step step;
  step.pairs = pairs.size();
  step.iterations = model->numberIterations();
  step.solver_seconds = solver_seconds;
  step.growth = std::max(0.0, y[growth_column]) * bound / mean_diameter;
  step.displacement.resize(n * static_cast<std::size_t>(d));
  for (std::size_t c = 0; c < step.displacement.size(); ++c) {
    step.displacement[c] = y[c] * bound;
    step.largest_fraction = std::max(step.largest_fraction, std::abs(y[c]));
  }
  // The tangent planes guarantee the growth up to the solver's tolerance; the true distances after the
  // move decide the exact factor, so that no pair ends closer than touching.
  step.radius_factor = 1 + step.growth;
  for (const BackbonePair& pair : pairs) {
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
  check_periodic_packing(start, "sequential LP jamming");
  const auto begin = std::chrono::steady_clock::now();
  SequentialLpJamming result;
  result.packing = start;
  Packing& packing = result.packing;
  const double mean_diameter = packing.mean_diameter();
  double bound = options.initial_step * mean_diameter;
  double factor = 1;
  Basis basis;
  while (result.programs < options.max_programs) {
    const std::optional<Step> solved = interrupt_requested() ? std::nullopt : solve_step(packing, bound, basis);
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
    result.converged = step.growth < options.growth_tolerance;
    if (options.after_program) options.after_program(result);
    if (result.converged) break;
    // A step inside its bound, or one the round-off undid, asks for a smaller bound.
    if (step.radius_factor <= 1 || step.largest_fraction < 0.5) bound = std::max(bound / 2, smallest_step * mean_diameter);
  }
  result.total_growth = factor - 1;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return result;
}

}  // namespace hardpack
