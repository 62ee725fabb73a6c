#include "mc/mc_growth.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <variant>

#include "core/geometry.hpp"
#include "core/interrupt.hpp"
#include "mc/growth_engine.hpp"

namespace hardpack {

namespace {

template <int Dim>
mc::GrowthEngine<Dim> make_engine_for(const std::vector<double>& box, std::vector<double> relative_radii,
                                      const std::vector<double>& positions, double displacement) {
  if (positions.size() != relative_radii.size() * Dim)
    throw std::invalid_argument("MC growth: positions must hold N * dimension values");
  const Vec<Dim> lengths = Eigen::Map<const Vec<Dim>>(box.data());
  if (!(lengths.minCoeff() > 0)) throw std::invalid_argument("MC growth: box lengths must be > 0");
  std::vector<Vec<Dim>> points(relative_radii.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int a = 0; a < Dim; ++a) points[i][a] = wrap_into_box(positions[i * Dim + a], lengths[a]);
  return mc::GrowthEngine<Dim>(lengths, std::move(relative_radii), std::move(points), displacement);
}

using DimensionEngine = std::variant<mc::GrowthEngine<2>, mc::GrowthEngine<3>>;

DimensionEngine make_dimension_engine(int dimension, const std::vector<double>& box,
                                      std::vector<double> relative_radii,
                                      const std::vector<double>& positions, double displacement) {
  if (dimension != 2 && dimension != 3) throw std::invalid_argument("MC growth: dimension must be 2 or 3");
  if (box.size() != static_cast<std::size_t>(dimension))
    throw std::invalid_argument("MC growth: need one box length per dimension");
  for (double rho : relative_radii)
    if (!(rho > 0)) throw std::invalid_argument("MC growth: radii must be > 0");
  if (dimension == 2) return make_engine_for<2>(box, std::move(relative_radii), positions, displacement);
  return make_engine_for<3>(box, std::move(relative_radii), positions, displacement);
}

}  // namespace

struct McGrowth::State {
  DimensionEngine engine;
  McOptions options;
  std::uint64_t iterations = 0;
  std::uint64_t accepted_moves = 0;
  double last_relative_growth = std::numeric_limits<double>::quiet_NaN();
};

McGrowth::McGrowth(int dimension, const std::vector<double>& box, std::vector<double> relative_radii,
                   const std::vector<double>& positions, McOptions options)
    : state_(std::make_unique<State>(State{make_dimension_engine(dimension, box, std::move(relative_radii),
                                                                 positions, options.initial_displacement),
                                           options})) {}

McGrowth::~McGrowth() = default;
McGrowth::McGrowth(McGrowth&&) noexcept = default;
McGrowth& McGrowth::operator=(McGrowth&&) noexcept = default;

McProgress McGrowth::iterate(RandomEngine& random) {
  State& s = *state_;
  return std::visit(
      [&](auto& engine) {
        const std::size_t accepted = engine.sweep(random);
        const double growth = engine.grow();
        const double acceptance = static_cast<double>(accepted) / engine.positions().size();
        engine.adapt_displacement(acceptance, s.options.acceptance_target);
        s.accepted_moves += accepted;
        s.last_relative_growth = growth;
        return McProgress{++s.iterations, engine.packing_fraction(), growth, acceptance,
                          engine.displacement()};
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
  return {s.iterations, s.last_relative_growth,
          attempted > 0 ? s.accepted_moves / attempted : std::numeric_limits<double>::quiet_NaN()};
}

Packing McGrowth::packing() const {
  return std::visit(
      [](const auto& engine) {
        constexpr int dim = std::decay_t<decltype(engine.box())>::RowsAtCompileTime;
        Packing packing;
        packing.dimension = dim;
        packing.box.assign(engine.box().data(), engine.box().data() + dim);
        for (const auto& x : engine.positions())
          packing.positions.insert(packing.positions.end(), x.data(), x.data() + dim);
        for (double rho : engine.relative_radii()) packing.radii.push_back(engine.scale() * rho);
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

}  // namespace hardpack
