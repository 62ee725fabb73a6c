#include "mc/mc_growth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <variant>

#include "core/geometry.hpp"
#include "core/interrupt.hpp"
#include "mc/growth_engine.hpp"
#include "mc/shape_contact.hpp"
#include "mc/sphere_contact.hpp"
#include "shapes/with_shape.hpp"

namespace hardpack {

namespace {

// One engine per dimension and shape; spheres keep their squared-ratio rule (mc/sphere_contact.hpp).
using DimensionEngine =
    std::variant<mc::GrowthEngine<2, mc::SphereContact<2>>, mc::GrowthEngine<3, mc::SphereContact<3>>,
                 mc::GrowthEngine<2, mc::ShapeContact<2, shapes::Ellipse>>,
                 mc::GrowthEngine<2, mc::ShapeContact<2, shapes::Dimer<2>>>,
                 mc::GrowthEngine<3, mc::ShapeContact<3, shapes::Spherocylinder>>,
                 mc::GrowthEngine<3, mc::ShapeContact<3, shapes::Dimer<3>>>>;

// Packing::orientations as the engine's, checked (angles finite, quaternions normalised here).
template <int Dim>
std::vector<shapes::Orientation<Dim>> engine_orientations(const std::vector<double>& values, std::size_t count) {
  constexpr int width = Dim == 2 ? 1 : 4;
  if (values.size() != count * width)
    throw std::invalid_argument("MC growth: orientations must hold N * " + std::to_string(width) + " values");
  std::vector<shapes::Orientation<Dim>> orientations(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double* o = values.data() + i * width;
    if (!std::all_of(o, o + width, [](double x) { return std::isfinite(x); }))
      throw std::invalid_argument("MC growth: orientations must be finite");
    if constexpr (Dim == 2) {
      orientations[i] = *o;
    } else {
      const Eigen::Quaterniond q(o[0], o[1], o[2], o[3]);
      if (!(q.norm() > 0)) throw std::invalid_argument("MC growth: a quaternion is zero");
      orientations[i] = q.normalized();
    }
  }
  return orientations;
}

template <int Dim>
DimensionEngine make_engine_for(const std::vector<double>& box, std::vector<double> relative_radii,
                                const std::vector<double>& positions, const ParticleShape& shape,
                                const std::vector<double>& orientations, const McOptions& options) {
  if (positions.size() != relative_radii.size() * Dim)
    throw std::invalid_argument("MC growth: positions must hold N * dimension values");
  const Vec<Dim> lengths = Eigen::Map<const Vec<Dim>>(box.data());
  if (!(lengths.minCoeff() > 0)) throw std::invalid_argument("MC growth: box lengths must be > 0");
  std::vector<Vec<Dim>> points(relative_radii.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int a = 0; a < Dim; ++a) points[i][a] = wrap_into_box(positions[i * Dim + a], lengths[a]);
  return shapes::with_shape<Dim>(shape, [&](const auto& object) -> DimensionEngine {
    using Shape = std::decay_t<decltype(object)>;
    if constexpr (std::is_same_v<Shape, shapes::Sphere<Dim>>) {
      if (!orientations.empty()) throw std::invalid_argument("MC growth: spheres take no orientations");
      return mc::GrowthEngine<Dim, mc::SphereContact<Dim>>(lengths, std::move(relative_radii), std::move(points), {},
                                                           options.initial_displacement, options.initial_rotation_step);
    } else {
      const std::size_t count = relative_radii.size();
      return mc::GrowthEngine<Dim, mc::ShapeContact<Dim, Shape>>(
          lengths, std::move(relative_radii), std::move(points), engine_orientations<Dim>(orientations, count),
          options.initial_displacement, options.initial_rotation_step, mc::ShapeContact<Dim, Shape>{object});
    }
  });
}

DimensionEngine make_dimension_engine(int dimension, const std::vector<double>& box,
                                      std::vector<double> relative_radii, const std::vector<double>& positions,
                                      const ParticleShape& shape, const std::vector<double>& orientations,
                                      const McOptions& options) {
  if (dimension != 2 && dimension != 3) throw std::invalid_argument("MC growth: dimension must be 2 or 3");
  if (box.size() != static_cast<std::size_t>(dimension))
    throw std::invalid_argument("MC growth: need one box length per dimension");
  for (double rho : relative_radii)
    if (!(rho > 0)) throw std::invalid_argument("MC growth: radii must be > 0");
  if (dimension == 2)
    return make_engine_for<2>(box, std::move(relative_radii), positions, shape, orientations, options);
  return make_engine_for<3>(box, std::move(relative_radii), positions, shape, orientations, options);
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

struct McGrowth::State {
  DimensionEngine engine;
  McOptions options;
  ParticleShape shape;
  std::uint64_t iterations = 0;
  std::uint64_t accepted_moves = 0;
  std::uint64_t accepted_rotations = 0;
  double last_relative_growth = kNaN;
};

McGrowth::McGrowth(int dimension, const std::vector<double>& box, std::vector<double> relative_radii,
                   const std::vector<double>& positions, McOptions options, const ParticleShape& shape,
                   const std::vector<double>& orientations)
    : state_(std::make_unique<State>(State{
          make_dimension_engine(dimension, box, std::move(relative_radii), positions, shape, orientations, options),
          options, shape})) {}

McGrowth::~McGrowth() = default;
McGrowth::McGrowth(McGrowth&&) noexcept = default;
McGrowth& McGrowth::operator=(McGrowth&&) noexcept = default;

McProgress McGrowth::iterate(RandomEngine& random) {
  State& s = *state_;
  return std::visit(
      [&](auto& engine) {
        const mc::SweepCounts accepted = engine.sweep(random);
        const double growth = engine.grow();
        const double count = static_cast<double>(engine.positions().size());
        const double acceptance = static_cast<double>(accepted.translations) / count;
        engine.adapt_displacement(acceptance, s.options.acceptance_target);
        double rotation_acceptance = kNaN, rotation_step = kNaN;
        if constexpr (std::decay_t<decltype(engine)>::oriented) {
          rotation_acceptance = static_cast<double>(accepted.rotations) / count;
          engine.adapt_rotation_step(rotation_acceptance, s.options.acceptance_target);
          rotation_step = engine.rotation_step();
        }
        s.accepted_moves += accepted.translations;
        s.accepted_rotations += accepted.rotations;
        s.last_relative_growth = growth;
        return McProgress{++s.iterations, engine.packing_fraction(), growth, acceptance, engine.displacement(),
                          rotation_acceptance, rotation_step};
      },
      s.engine);
}

McRunSummary McGrowth::run(RandomEngine& random, const std::function<void(const McProgress&)>& progress) {
  const McOptions& options = state_->options;
  const auto scale = [&] {
    return std::visit([](const auto& engine) { return engine.scale(); }, state_->engine);
  };
  // Radius scale after each of the last tolerance_window iterations, oldest at the cursor.
  std::vector<double> window(std::max<std::uint64_t>(options.tolerance_window, 1), 0.0);
  for (std::uint64_t done = 0; state_->iterations < options.iterations; ++done) {
    if (interrupt_requested()) {
      McRunSummary stopped = summary();
      stopped.interrupted = true;
      return stopped;
    }
    const McProgress step = iterate(random);
    if (progress) progress(step);
    double& oldest = window[done % window.size()];
    if (done >= window.size() && scale() / oldest - 1 < options.tolerance) break;
    oldest = scale();
  }
  return summary();
}

McRunSummary McGrowth::summary() const {
  const State& s = *state_;
  const std::size_t n = std::visit([](const auto& engine) { return engine.positions().size(); }, s.engine);
  const double attempted = static_cast<double>(s.iterations) * n;
  McRunSummary summary{s.iterations, s.last_relative_growth, attempted > 0 ? s.accepted_moves / attempted : kNaN};
  if (!s.shape.is_sphere()) summary.rotation_acceptance = attempted > 0 ? s.accepted_rotations / attempted : kNaN;
  return summary;
}

Packing McGrowth::packing() const {
  return std::visit(
      [&](const auto& engine) {
        constexpr int dim = std::decay_t<decltype(engine)>::dimension;
        Packing packing;
        packing.dimension = dim;
        packing.box.assign(engine.box().data(), engine.box().data() + dim);
        for (const auto& x : engine.positions())
          packing.positions.insert(packing.positions.end(), x.data(), x.data() + dim);
        for (double rho : engine.relative_radii()) packing.radii.push_back(engine.scale() * rho);
        packing.shape = state_->shape;
        if constexpr (std::decay_t<decltype(engine)>::oriented) {
          for (const auto& o : engine.orientations()) {
            if constexpr (dim == 2)
              packing.orientations.push_back(o);
            else
              packing.orientations.insert(packing.orientations.end(), {o.w(), o.x(), o.y(), o.z()});
          }
        }
        return packing;
      },
      state_->engine);
}

double McGrowth::packing_fraction() const {
  return std::visit([](const auto& engine) { return engine.packing_fraction(); }, state_->engine);
}

double McGrowth::displacement() const {
  return std::visit([](const auto& engine) { return engine.displacement(); }, state_->engine);
}

double McGrowth::rotation_step() const {
  return std::visit(
      [](const auto& engine) {
        if constexpr (std::decay_t<decltype(engine)>::oriented) return engine.rotation_step();
        return kNaN;
      },
      state_->engine);
}

}  // namespace hardpack
