#include "shape_benchmark.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "analysis/contact_network.hpp"
#include "core/contact_tolerances.hpp"
#include "core/cpu_time.hpp"
#include "core/statistics.hpp"
#include "markdown_rows.hpp"
#include "mc/run_mc_growth.hpp"
#include "scene/scene.hpp"

namespace hardpack::bench {
namespace {

using nlohmann::json;

// A looser contact tolerance beside the MC one: a packing that the iterations have not jammed has few
// pairs within 1e-4, and its near-contacts show at 1e-2.
constexpr double kLooseContactTolerance = 1e-2;

struct Series {
  ShapeKind kind;
  int dimension;
  // The shape's aspect for an aspect ratio alpha = length / width.
  double aspect_of(double alpha) const {
    if (kind == ShapeKind::dimer) return alpha == 1 ? 1e-6 : alpha - 1;
    return alpha == 1 ? 1 + 1e-6 : alpha;
  }
};

Scene benchmark_scene(const Series& series, double aspect, std::size_t count, std::uint64_t iterations,
                      std::uint64_t seed) {
  Scene scene;
  scene.dimension = series.dimension;
  scene.count = count;
  scene.protocol = Scene::ProtocolKind::mc;
  scene.mc.iterations = iterations;
  scene.shape = {series.kind, aspect};
  scene.seed = seed;
  if (series.dimension == 2) {
    scene.distribution.kind = SizeDistribution::Kind::bidisperse;
    scene.distribution.ratio = 1.4;
  }
  return scene;
}

json statistic(const std::vector<double>& values) {
  const MeanAndError s = mean_and_standard_error(values);
  return {{"mean", s.mean}, {"standard_error", std::isfinite(s.standard_error) ? json(s.standard_error) : json()}};
}

std::string shown(const json& s, const char* format) {
  char text[64];
  std::snprintf(text, sizeof text, format, s["mean"].get<double>(),
                s["standard_error"].is_null() ? 0.0 : s["standard_error"].get<double>());
  return text;
}

}  // namespace

json run_shape_benchmark(const ShapeBenchmarkSettings& settings) {
  const std::size_t count = settings.quick ? 100 : 500;
  const std::uint64_t iterations = settings.quick ? 5000 : 30000;
  const int seeds = settings.quick ? 2 : 3;
  const std::vector<double> alphas =
      settings.quick ? std::vector<double>{1, 1.5, 2, 3} : std::vector<double>{1, 1.2, 1.4, 1.6, 2, 2.5, 3};
  std::printf("MC growth, N = %zu, %llu iterations, %d seeds per point; <z> of contacts within relative surface gaps "
              "%g (the MC contact tolerance) and %g, along the true surfaces, rattlers included; CPU s: the point's MC "
              "runs\n\n",
              count, static_cast<unsigned long long>(iterations), seeds, mc_contact_tolerance, kLooseContactTolerance);
  print_header({"shape", "alpha", "aspect", "phi", "<z> 1e-4", "<z> 1e-2", "2 d_f", "CPU s"});
  json report = {{"series", json::array()}};
  for (const Series& series : {Series{ShapeKind::ellipse, 2}, Series{ShapeKind::spherocylinder, 3}, Series{ShapeKind::dimer, 3}}) {
    json points = json::array();
    const std::string name = std::string(shape_kind_name(series.kind)) + (series.dimension == 2 ? " 2D" : " 3D");
    for (double alpha : alphas) {
      const double aspect = series.aspect_of(alpha);
      std::vector<double> phi, z, z_loose;
      double cpu = 0;
      for (int seed = 1; seed <= seeds; ++seed) {
        const double start = cpu_seconds();
        const McResult result = run_mc_growth(benchmark_scene(series, aspect, count, iterations, seed));
        cpu += cpu_seconds() - start;
        phi.push_back(result.packing.packing_fraction());
        z.push_back(compute_contact_network(result.packing, {mc_contact_tolerance}).mean_coordination);
        z_loose.push_back(compute_contact_network(result.packing, {kLooseContactTolerance}).mean_coordination);
      }
      const int isostatic = 2 * degrees_of_freedom(ParticleShape{series.kind, aspect}, series.dimension);
      json point = {{"alpha", alpha},       {"aspect", aspect},           {"phi", statistic(phi)},
                    {"z", statistic(z)},    {"z_loose", statistic(z_loose)}, {"isostatic_z", isostatic},
                    {"cpu_seconds", cpu}};
      char aspect_text[32], cpu_text[32];
      std::snprintf(aspect_text, sizeof aspect_text, "%g", aspect);
      std::snprintf(cpu_text, sizeof cpu_text, "%.1f", cpu);
      print_row({name, std::to_string(alpha).substr(0, 4), aspect_text, shown(point["phi"], "%.4f +- %.4f"),
                 shown(point["z"], "%.2f +- %.2f"), shown(point["z_loose"], "%.2f +- %.2f"), std::to_string(isostatic),
                 cpu_text});
      points.push_back(std::move(point));
    }
    report["series"].push_back({{"shape", name}, {"dimension", series.dimension}, {"count", count},
                                {"iterations", iterations}, {"points", std::move(points)}});
  }
  return report;
}

}  // namespace hardpack::bench
