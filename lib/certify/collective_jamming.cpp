#include "certify/collective_jamming.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <ClpSimplex.hpp>
#include <boost/random/normal_distribution.hpp>

#include "certify/backbone_pairs.hpp"
#include "certify/rigid_motion_gauge.hpp"
#include "certify/sparse_lp.hpp"
#include "certify/wall_curvature.hpp"
#include "core/interrupt.hpp"
#include "core/random.hpp"

namespace hardpack {

std::uint32_t most_coordinated(const std::vector<std::uint8_t>& member, const std::vector<int>& coordination) {
  std::uint32_t best = 0;
  for (std::uint32_t i = 0; i < member.size(); ++i)
    if (member[i] && (!member[best] || coordination[i] > coordination[best])) best = i;
  return best;
}

std::vector<BackbonePair> closable_pairs(const Packing& packing, const std::vector<std::uint8_t>& member, double bound) {
  const double closable_gap = 2 * std::sqrt(static_cast<double>(packing.dimension)) * bound;
  return backbone_pairs(packing, member, SurfaceGapBound{.absolute = closable_gap});
}

CollectiveJamming compute_collective_jamming(const Packing& packing, const std::vector<std::uint8_t>& member,
                                             const std::vector<int>& coordination,
                                             const CollectiveJammingOptions& options) {
  if (!(options.displacement_bound > 0) || !(options.unjammed_fraction > 0 && options.unjammed_fraction < 1) ||
      options.objectives < 1)
    throw std::invalid_argument(
        "collective jamming: displacement_bound must be > 0, unjammed_fraction in (0, 1), objectives >= 1");
  const auto start = std::chrono::steady_clock::now();
  const std::size_t n = packing.size();
  const int d = packing.dimension;
  CollectiveJamming result;
  result.objectives = options.objectives;
  result.unjammed.assign(n, 0);
  result.largest_displacement.assign(n, std::numeric_limits<double>::quiet_NaN());
  if (std::find(member.begin(), member.end(), 1) == member.end()) return result;

  const double bound = options.displacement_bound * packing.mean_diameter();
  result.displacement_bound = bound;
  const RigidMotionGauge gauge = rigid_motion_gauge(packing, member, coordination);
  result.pinned = gauge.pinned;

  // Columns y = dx / D, d per backbone particle; the gauge's components are held at zero: an axis by
  // its column's bounds (the pinned particle of a periodic box), another direction by an equality row.
  SparseLp lp;
  std::vector<int> first_column(n, -1);
  std::vector<std::array<double, 3>> held_axes(n, {0, 0, 0});
  for (const FixedComponent& fixed : gauge.fixed)
    for (int a = 0; a < d; ++a)
      if (std::abs(fixed.direction[a]) == 1) held_axes[fixed.particle][a] = 1;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!member[i]) continue;
    first_column[i] = static_cast<int>(lp.objective.size());
    for (int a = 0; a < d; ++a) {
      const double limit = held_axes[i][a] == 1 ? 0.0 : 1.0;
      lp.add_column(-limit, limit, 0);
    }
  }
  const int particle_columns = static_cast<int>(lp.objective.size());
  for (const FixedComponent& fixed : gauge.fixed) {
    if (std::count(fixed.direction.begin(), fixed.direction.end(), 0.0) == 2) continue;  // a (unit) axis: held above
    const int row = lp.add_row(0, 0);
    for (int a = 0; a < d; ++a)
      if (fixed.direction[a] != 0) lp.add_entry(row, first_column[fixed.particle] + a, fixed.direction[a]);
  }
  // A wall's row has particle i's columns only (certify/backbone_pairs.hpp), a container's the
  // curvature term that makes it conservative (certify/wall_curvature.hpp).
  for (const BackbonePair& pair : closable_pairs(packing, member, bound)) {
    const int row = lp.add_row(-std::max(pair.surface_gap, 0.0) / bound, lp_infinity);
    for (int a = 0; a < d; ++a) {
      if (pair.normal[a] == 0) continue;
      lp.add_entry(row, first_column[pair.i] + a, -pair.normal[a]);
      if (!pair.is_wall()) lp.add_entry(row, first_column[pair.j] + a, pair.normal[a]);
    }
    if (pair.curvature > 0) add_container_curvature(lp, row, pair, first_column[pair.i], packing.boundary, d, bound);
    ++result.constrained_pairs;
  }

  auto model = make_clp_model(lp);
  model->setOptimizationDirection(-1);  // maximise
  for (int k = 0; k < options.objectives; ++k) {
    RandomEngine engine = make_engine(options.seed, RandomStream::trial, static_cast<std::uint64_t>(k));
    boost::random::normal_distribution<double> normal;
    // On the displacements only: the curvature terms' bounds t_a carry no cost.
    for (int c = 0; c < particle_columns; ++c) model->setObjectiveCoefficient(c, normal(engine));
    // The primal simplex: dx = 0 is feasible (gaps >= 0), and only the objective changes from one
    // solve to the next, so each later solve starts from the previous optimal basis, still feasible,
    // and needs tens of pivots instead of thousands (measured, 3D N = 1000: 6758 for the first, 12-24
    // for the others; the dual simplex from the bounds needs ~2x more for the first).
    model->primal();
    throw_if_interrupted("the collective-jamming program");
    if (model->isProvenOptimal()) {
      ++result.objectives_solved;
      const double* y = model->primalColumnSolution();
      for (std::uint32_t i = 0; i < n; ++i) {
        if (!member[i]) continue;
        double largest = 0;
        for (int a = 0; a < d; ++a) largest = std::max(largest, std::abs(y[first_column[i] + a]));
        double& kept = result.largest_displacement[i];
        kept = std::isnan(kept) ? largest : std::max(kept, largest);
      }
    }
  }
  for (std::uint32_t i = 0; i < n; ++i)
    if (member[i] && result.largest_displacement[i] > options.unjammed_fraction) result.unjammed[i] = 1;
  result.unjammed_particles = static_cast<std::size_t>(std::count(result.unjammed.begin(), result.unjammed.end(), 1));
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace hardpack
