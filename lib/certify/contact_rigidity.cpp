#include "certify/contact_rigidity.hpp"

#include <chrono>
#include <stdexcept>

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>
#include <boost/random/normal_distribution.hpp>

#include "certify/rigidity_matrix.hpp"
#include "core/random.hpp"

namespace hardpack {

ContactRigidity compute_contact_rigidity(const Packing& packing, const std::vector<BackbonePair>& contacts,
                                         const std::vector<std::uint8_t>& member, const RigidMotionGauge& gauge,
                                         const ContactRigidityOptions& options) {
  if (!(options.eigenvalue_tolerance > 0) || options.iterations < 1)
    throw std::invalid_argument("contact rigidity: eigenvalue_tolerance must be > 0 and iterations >= 1");
  const auto start = std::chrono::steady_clock::now();
  const int d = packing.dimension;
  ContactRigidity result;
  result.contacts = contacts.size();

  const RigidityMatrix assembled = assemble_rigidity_matrix(d, contacts, member, gauge);
  const Eigen::SparseMatrix<double>& rigidity = assembled.matrix;
  const Eigen::Index columns = rigidity.cols();
  result.degrees_of_freedom = static_cast<std::size_t>(columns);
  if (columns == 0) {  // a single particle: nothing can move but the translation
    result.rigid = true;
    result.smallest_eigenvalue = 0;
    return result;
  }
  const auto finish = [&] {
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  };
  // Fewer contacts than degrees of freedom: R has a kernel by rank-nullity, nothing to factorise.
  if (rigidity.rows() < columns) return finish();
  const Eigen::SparseMatrix<double> stiffness = rigidity.transpose() * rigidity;

  // CHOLMOD's supernodal Cholesky: 12 s at N = 1e4 in 3D, against 46 s for Eigen's simplicial LDL^T.
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> factor;
  factor.cholmod().print = 0;  // "not positive definite" is an answer here, not a warning
  factor.compute(stiffness);
  if (factor.info() != Eigen::Success) return finish();  // not positive definite: a floppy mode

  RandomEngine engine = make_engine(options.seed, RandomStream::directions);
  boost::random::normal_distribution<double> normal;
  Eigen::VectorXd x(columns);
  for (Eigen::Index k = 0; k < x.size(); ++k) x[k] = normal(engine);
  x.normalize();
  for (int k = 0; k < options.iterations; ++k) {
    x = factor.solve(x);
    if (factor.info() != Eigen::Success || !x.allFinite()) return finish();
    x.normalize();
  }
  result.smallest_eigenvalue = (rigidity * x).squaredNorm();  // x^T K x, x a unit vector
  result.rigid = result.smallest_eigenvalue > options.eigenvalue_tolerance;
  if (!result.rigid) return finish();

  // The self-stress nearest to equal forces: f = 1 - R z with K z = R^T 1 (least squares), so that
  // R^T f = 0. Each pass solves for what the last left of R^T f, formed from R itself (not from K,
  // whose round-off would remain): the first solves, two more bring R^T f to round-off.
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(contacts.size()));
  Eigen::VectorXd z = Eigen::VectorXd::Zero(columns);
  for (int pass = 0; pass < 3; ++pass) z += factor.solve(Eigen::VectorXd(rigidity.transpose() * (ones - rigidity * z)));
  const Eigen::VectorXd stress = ones - rigidity * z;
  const double mean = stress.mean();
  // A network without a stress leaves f at round-off: no stress to report.
  if (stress.allFinite() && mean > 1e-9) {
    result.self_stress.resize(contacts.size());
    for (std::size_t c = 0; c < contacts.size(); ++c) result.self_stress[c] = stress[static_cast<Eigen::Index>(c)] / mean;
  }
  return finish();
}

}  // namespace hardpack
