#include "mc/run_mc_growth.hpp"

#include <chrono>
#include <cmath>
#include <numbers>

#include <boost/random/uniform_real_distribution.hpp>

#include "core/random.hpp"
#include "scene/initial_conditions.hpp"
#include "jamming/sequential_lp_jamming.hpp"

namespace hardpack {

namespace {

// Uniform orientations, drawn after the positions: angles uniform in [0, 2 pi) (2D); unit quaternions
// uniform over rotations (3D, Shoemake's three uniforms); none for spheres.
std::vector<double> random_orientations(const ParticleShape& shape, int dimension, std::size_t count,
                                        RandomEngine& random) {
  std::vector<double> orientations;
  if (shape.is_sphere()) return orientations;
  const auto uniform = [&](double high) { return boost::random::uniform_real_distribution<double>(0.0, high)(random); };
  constexpr double turn = 2 * std::numbers::pi;
  for (std::size_t i = 0; i < count; ++i) {
    if (dimension == 2) {
      orientations.push_back(uniform(turn));
      continue;
    }
    const double u = uniform(1), a = uniform(turn), b = uniform(turn);
    const double p = std::sqrt(1 - u), q = std::sqrt(u);
    orientations.insert(orientations.end(), {p * std::cos(a), p * std::sin(a), q * std::cos(b), q * std::sin(b)});
  }
  return orientations;
}

}  // namespace

McResult run_mc_growth(const Scene& scene, std::uint64_t trial_index,
                       const std::function<void(const McProgress&)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  check_box_holds_growth(scene);
  std::vector<double> radii = make_relative_radii(scene);
  const std::vector<double> box = box_lengths(scene, radii, box_packing_fraction(scene));

  RandomEngine random = make_engine(scene.seed, RandomStream::monte_carlo, trial_index);
  std::vector<double> positions(radii.size() * scene.dimension);
  for (std::size_t k = 0; k < positions.size(); ++k)
    positions[k] = boost::random::uniform_real_distribution<double>(0.0, box[k % scene.dimension])(random);

  const std::vector<double> orientations = random_orientations(scene.shape, scene.dimension, radii.size(), random);

  McOptions options;
  options.iterations = scene.mc.iterations;
  options.tolerance = scene.mc.tolerance;
  options.acceptance_target = scene.mc.acceptance_target;
  McGrowth growth(scene.dimension, box, std::move(radii), positions, options, scene.shape, orientations);
  const McRunSummary summary = growth.run(random, progress);

  McResult result;
  result.packing = growth.packing();
  result.iterations = summary.iterations;
  result.last_relative_growth = summary.last_relative_growth;
  result.acceptance = summary.acceptance;
  result.displacement = growth.displacement();
  result.rotation_acceptance = summary.rotation_acceptance;
  result.rotation_step = growth.rotation_step();
  result.interrupted = summary.interrupted;
  if (scene.mc.finish == JammingFinish::linear_programming && !result.interrupted) {
    const SequentialLpJamming jammed = jam_by_sequential_lp(result.packing);
    result.interrupted = jammed.interrupted;
    result.packing = jammed.packing;
    if (jammed.converged) result.contact_tolerance = sequential_lp_contact_tolerance;
    result.finish_programs = jammed.programs;
    result.finish_growth = jammed.total_growth;
  }
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace hardpack
