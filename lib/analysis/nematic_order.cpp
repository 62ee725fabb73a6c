#include "analysis/nematic_order.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

#include "analysis/pair_search.hpp"
#include "shapes/with_shape.hpp"

namespace hardpack {
namespace {

template <int Dim>
std::vector<double> long_axes(const Packing& packing) {
  std::vector<double> axes;
  axes.reserve(packing.size() * Dim);
  shapes::with_shape<Dim>(packing.shape, [&](const auto& shape) {
    for (std::size_t i = 0; i < packing.size(); ++i) {
      const Vec<Dim> u = shape.axis(shapes::orientation_of<Dim>(packing, i));
      axes.insert(axes.end(), u.data(), u.data() + Dim);
    }
  });
  return axes;
}

}  // namespace

void NematicOrder::compute(const Packing& packing) {
  check_packing_arrays(packing, "nematic order");
  if (packing.shape.is_sphere())
    throw std::invalid_argument("nematic order: the particles are spheres, which have no orientation");
  shapes::check_orientations(packing, "nematic order");
  compute(packing.dimension, packing.dimension == 2 ? long_axes<2>(packing) : long_axes<3>(packing));
}

void NematicOrder::compute(int dimension, const std::vector<double>& axes) {
  if (dimension != 2 && dimension != 3)
    throw std::invalid_argument("nematic order: dimension must be 2 or 3, got " + std::to_string(dimension));
  if (axes.size() % dimension != 0)
    throw std::invalid_argument("nematic order: " + std::to_string(axes.size()) + " axis values are not a multiple of " +
                                std::to_string(dimension));
  axes_ = axes;
  const std::size_t count = axes.size() / dimension;
  const int d = dimension;
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(d, d);
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::Map<const Eigen::VectorXd> u(axes.data() + k * d, d);
    q += u * u.transpose();
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (count == 0) {
    order_ = nan;
    tensor_.assign(d * d, nan);
    director_.assign(d, nan);
    eigenvalues_.assign(d, nan);
    return;
  }
  q = (d * q / static_cast<double>(count) - Eigen::MatrixXd::Identity(d, d)) / (d - 1);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(q);
  Eigen::VectorXd director = solver.eigenvectors().col(d - 1);
  Eigen::Index largest;
  director.cwiseAbs().maxCoeff(&largest);
  if (director[largest] < 0) director = -director;
  order_ = solver.eigenvalues()[d - 1];
  director_.assign(director.data(), director.data() + d);
  eigenvalues_.assign(solver.eigenvalues().data(), solver.eigenvalues().data() + d);
  tensor_.resize(d * d);
  for (int a = 0; a < d; ++a)
    for (int b = 0; b < d; ++b) tensor_[a * d + b] = q(a, b);
}

}  // namespace hardpack
