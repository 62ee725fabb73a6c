#include "certify/floppy_motion.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>
#include <boost/random/normal_distribution.hpp>

#include "certify/rigidity_matrix.hpp"
#include "certify/rigid_motion_gauge.hpp"
#include "certify/sparse_lp.hpp"
#include "certify/wall_curvature.hpp"
#include "core/interrupt.hpp"
#include "core/random.hpp"

namespace hardpack {

FloppyMotions find_floppy_motions(const Packing& packing, const std::vector<std::uint8_t>& member,
                                  const std::vector<int>& coordination, const CollectiveJammingOptions& collective,
                                  const FloppyMotionOptions& options) {
  if (!(options.shift > 0) || options.iterations < 1 || options.motions < 1 ||
      !(options.moved_fraction > lp_tolerance && options.moved_fraction < 1) || !(collective.displacement_bound > 0))
    throw std::invalid_argument(
        "floppy motions: shift and displacement_bound must be > 0, iterations and motions >= 1, moved_fraction in "
        "(1e-9, 1)");
  const auto start = std::chrono::steady_clock::now();
  const std::size_t n = packing.size();
  const int d = packing.dimension;
  FloppyMotions result;
  CollectiveJamming& found = result.found;
  found.objectives = options.motions;
  found.unjammed.assign(n, 0);
  found.largest_displacement.assign(n, std::numeric_limits<double>::quiet_NaN());
  const auto finish = [&] {
    found.unjammed_particles = static_cast<std::size_t>(std::count(found.unjammed.begin(), found.unjammed.end(), 1));
    found.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  };
  if (std::find(member.begin(), member.end(), 1) == member.end()) return finish();

  const double bound = collective.displacement_bound * packing.mean_diameter();
  found.displacement_bound = bound;
  const RigidMotionGauge gauge = rigid_motion_gauge(packing, member, coordination);
  found.pinned = gauge.pinned;
  const std::vector<BackbonePair> pairs = closable_pairs(packing, member, bound);
  found.constrained_pairs = pairs.size();
  const RigidityMatrix r = assemble_rigidity_matrix(d, pairs, member, gauge);
  const Eigen::Index columns = r.matrix.cols();
  if (columns == 0) return finish();  // one backbone particle: it is the pinned one
  Eigen::SparseMatrix<double> identity(columns, columns);
  identity.setIdentity();
  const Eigen::SparseMatrix<double> shifted = r.matrix.transpose() * r.matrix + options.shift * identity;

  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> factor;
  factor.cholmod().print = 0;
  factor.compute(shifted);
  if (factor.info() != Eigen::Success) return finish();
  result.factorised = true;

  RandomEngine engine = make_engine(options.seed, RandomStream::directions, 1);
  boost::random::normal_distribution<double> normal;
  Eigen::MatrixXd x(columns, options.motions);
  for (Eigen::Index m = 0; m < x.cols(); ++m)
    for (Eigen::Index k = 0; k < columns; ++k) x(k, m) = normal(engine);
  for (int it = 0; it < options.iterations; ++it) {
    throw_if_interrupted("the floppy motions");
    x = factor.solve(x);
    if (factor.info() != Eigen::Success || !x.allFinite()) return finish();
    x.colwise().normalize();
  }

  for (Eigen::Index m = 0; m < x.cols(); ++m) {
    const double largest = x.col(m).cwiseAbs().maxCoeff();
    if (!(largest > 0)) continue;
    const Eigen::VectorXd dx = x.col(m) * (bound / largest);
    // The program's constraints n . (dx_j - dx_i) >= -max(h, 0) without the gaps' slack, to its
    // tolerance (in units of D): closing no pair, the motion owes nothing to the gaps. A container
    // contact also closes by its curvature's second-order term, which a motion must not need either.
    if (r.matrix.rows() > 0) {
      Eigen::VectorXd opening = r.matrix * dx;
      for (std::size_t c = 0; c < pairs.size(); ++c)
        if (pairs[c].curvature > 0)
          opening[static_cast<Eigen::Index>(c)] -=
              container_second_order_closing(pairs[c], r.displacement(dx, pairs[c].i, d), packing.boundary, d);
      if (opening.minCoeff() < -lp_tolerance * bound) continue;
    }
    ++found.objectives_solved;
    std::vector<double>& motion = result.motions.emplace_back(n * static_cast<std::size_t>(d), 0.0);
    for (std::uint32_t i = 0; i < n; ++i) {
      if (!member[i]) continue;
      double moved = 0;
      const std::array<double, 3> displacement = r.displacement(dx, i, d);
      for (int a = 0; a < d; ++a) {
        motion[i * static_cast<std::size_t>(d) + static_cast<std::size_t>(a)] = displacement[a];
        moved = std::max(moved, std::abs(displacement[a]) / bound);
      }
      double& kept = found.largest_displacement[i];
      kept = std::isnan(kept) ? moved : std::max(kept, moved);
      if (moved > options.moved_fraction) found.unjammed[i] = 1;
    }
  }
  return finish();
}

}  // namespace hardpack
