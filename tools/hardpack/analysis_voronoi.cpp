// analyze, section "voronoi": radical (power) Voronoi cells. Per particle the cell volume W, local
// packing fraction and reduced free volume omega = (W - V_g) / V_g and the number of faces; the
// particles' mean omega and P(omega) (for unequal sizes the mean differs from 1/phi - 1, which is the
// volume-weighted omega, equal to it by construction since the cells tile the box: reported as an
// identity, a check of the tessellation's total volume). The k-Gamma fit of the cell
// volumes (Aste and Di Matteo 2008), the orientational free volume omega^s with its distribution
// P_>(omega^s) (Song, Wang and Makse 2008) and beside it P_>(omega^r) of the Voronoi neighbours' pair
// distances (Liu et al. 2015).
//
// With walls or a container the cells are bounded by them (voronoi/radical_voronoi.hpp) and the
// statistics are over the cells of the inner region (--margin from every wall); the volume identity
// holds over all cells when they tile the box (planar walls) and not with a container, whose cut
// cells overhang it: then the overhang is reported instead.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis_report.hpp"
#include "core/geometry.hpp"
#include "core/statistics.hpp"
#include "voronoi/k_gamma_fit.hpp"
#include "voronoi/orientational_free_volume.hpp"
#include "voronoi/pair_free_volume.hpp"

namespace hardpack::cli {
namespace {

using nlohmann::json;

constexpr std::size_t curve_points = 200;  // of the fitted k-Gamma density, for the plot

// W_min as the options ask; the smallest possible cell needs equal radii, otherwise the sample's
// smallest cell stands in and the rule says so.
std::pair<KGammaOptions, std::string> k_gamma_minimum(const AnalysisInput& input) {
  using Minimum = AnalyzeOptions::CellMinimum;
  const auto [smallest, largest] = std::minmax_element(input.packing.radii.begin(), input.packing.radii.end());
  const bool equal_radii = *largest - *smallest <= 1e-12 * *largest;
  switch (input.options.k_gamma_minimum) {
    case Minimum::given:
      return {{.minimum = KGammaOptions::Minimum::given, .given_minimum = input.options.k_gamma_given_minimum},
              "given (--k-gamma-minimum)"};
    case Minimum::sample:
      return {{.minimum = KGammaOptions::Minimum::sample_minimum}, "the sample's smallest cell"};
    case Minimum::smallest_possible:
      if (!equal_radii)
        return {{.minimum = KGammaOptions::Minimum::sample_minimum},
                "the sample's smallest cell (the smallest possible cell is defined for equal radii only)"};
      return {{.minimum = KGammaOptions::Minimum::smallest_possible_cell},
              input.packing.dimension == 3 ? "the smallest possible cell: regular dodecahedron of inradius r"
                                           : "the smallest possible cell: regular hexagon of inradius r"};
  }
  throw std::logic_error("unknown k-Gamma minimum");
}

// The cells the statistics use: `region` as described_region gives it (empty: all).
struct UsedCells {
  const std::vector<std::uint8_t>& region;
  bool operator()(std::size_t i) const { return region.empty() || region[i]; }
  std::vector<double> of(const std::vector<double>& values) const {
    if (region.empty()) return values;
    std::vector<double> used;
    for (std::size_t i = 0; i < values.size(); ++i)
      if (region[i]) used.push_back(values[i]);
    return used;
  }
};

json k_gamma_report(const AnalysisInput& input, const VoronoiResult& cells, const UsedCells& used) {
  const auto [options, rule] = k_gamma_minimum(input);
  KGammaFit fitter(options);
  const KGammaResult& fit = fitter.compute(input.packing, cells, used.region);
  const bool finite = std::isfinite(fit.k);
  json out = {{"form", "f(W) = k^k/Gamma(k) (W - W_min)^(k-1) / (<W> - W_min)^k exp(-k (W - W_min)/(<W> - W_min))"},
              {"estimator", "method of moments: k = (<W> - W_min)^2 / var(W); k_error = sqrt(2 k (k + 1) / n)"},
              {"minimum_rule", rule},
              {"minimum_volume", fit.minimum_volume},
              {"mean_volume", fit.mean_volume},
              {"volume_variance", fit.volume_variance},
              {"cells", fit.cells},
              // JSON has no infinity: k and its error are null then, and the note says why.
              {"k", finite ? json(fit.k) : json(nullptr)},
              {"k_error", finite ? json(fit.k_error) : json(nullptr)},
              {"scale", finite ? json(fit.scale) : json(nullptr)}};
  if (!finite) {
    out["note"] = "k is infinite: every cell has the same volume (relative spread below 1e-12), as in a lattice";
    return out;
  }
  const std::vector<double> volumes = used.of(cells.volume);
  const double largest = *std::max_element(volumes.begin(), volumes.end());
  std::vector<double> volume, density;
  for (std::size_t k = 0; k <= curve_points; ++k) {
    volume.push_back(fit.minimum_volume + (largest - fit.minimum_volume) * k / curve_points);
    density.push_back(k_gamma_density(fit, volume.back()));
  }
  out["curve"] = {{"volume", volume}, {"density", density}};
  return out;
}

json free_volume_report(const AnalysisInput& input, const VoronoiResult& cells, const UsedCells& used,
                        std::vector<double>& particle_means, std::vector<Table>& tables) {
  const int directions = input.options.free_volume_directions;
  OrientationalFreeVolume free_volume({.directions = directions, .seed = input.options.free_volume_seed});
  const OrientationalFreeVolumeResult& result = free_volume.compute(input.packing, cells, used.region);
  // Each particle's directions come from its own stream, so the particles' means are independent:
  // the standard error of the overall mean is that of the particles' means.
  const std::size_t n = input.packing.size();
  particle_means.assign(n, 0.0);
  std::size_t finite = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0, count = 0;
    for (int m = 0; m < directions; ++m) {
      const double sample = result.samples[i * directions + m];
      if (std::isfinite(sample)) sum += sample, ++count;
    }
    particle_means[i] = sum / count;  // NaN when no direction had a boundary distance
    finite += static_cast<std::size_t>(count);
  }
  const double standard_error = mean_and_standard_error(used.of(particle_means)).standard_error;

  Table curve("orientational_free_volume");
  curve.add("omega_s", result.omega);
  curve.add("P_greater", result.survival);
  tables.push_back(std::move(curve));
  return {{"definition", "omega^s = (l(s) / r)^d - 1, l(s) the distance from the centre to the cell boundary along s"},
          {"directions", directions},
          {"seed", input.options.free_volume_seed},
          {"direction_sampling", "uniform on the sphere (circle in 2D), each particle's own random stream"},
          {"samples", finite},
          {"mean", result.mean},
          {"standard_error", standard_error},
          // The sample mean estimates the particles' mean omega_i (the section's omega_mean).
          {"omega_mean", mean_and_standard_error(used.of(cells.reduced_free_volume)).mean},
          {"P_greater", {{"omega_s", result.omega}, {"P", result.survival}}}};
}

json pair_free_volume_report(const AnalysisInput& input, const VoronoiResult& cells, const UsedCells& used,
                             std::vector<Table>& tables) {
  const PairFreeVolumeResult result = pair_free_volume(input.packing, cells, 201, used.region);
  Table curve("pair_free_volume");
  curve.add("omega_r", result.omega);
  curve.add("P_greater", result.survival);
  tables.push_back(std::move(curve));
  return {{"definition", "omega^r = (r / (r_i + r_j))^d - 1, r the centre distance of a pair; Liu et al.'s "
                         "(r / 2 r_p)^3 - 1 for equal spheres"},
          {"pairs", "radical Voronoi neighbours: every listed face of every cell (each pair from both sides)"},
          {"samples", result.samples.size()},
          {"mean", result.mean},
          {"P_greater", {{"omega_r", result.omega}, {"P", result.survival}}}};
}


// The identity sum (W - V_g) / sum V_g = 1/phi - 1 where the cells tile the box; with a container the
// cut cells' overhang instead.
json volume_identity(const Packing& packing, const VoronoiResult& cells) {
  const double omega_from_phi = 1 / packing.packing_fraction() - 1;
  if (packing.boundary.container) {
    const double container = packing.boundary.container_volume(packing.box);
    return {{"identity", "not an identity with a container: each cell is cut by the container's tangent plane at the "
                         "point nearest its particle (Voro++'s rule), so the cells cover the container and overhang it; "
                         "the overhang is sum W - container volume"},
            {"container_volume", container},
            {"overhang", cells.total_volume - container},
            {"relative_overhang", cells.total_volume / container - 1},
            {"omega_volume_weighted", cells.mean_reduced_free_volume},
            {"omega_from_phi", omega_from_phi}};
  }
  const bool periodic = packing.boundary.fully_periodic(packing.dimension);
  return {{"identity", std::string(periodic ? "the cells tile the box" : "the cells, cut by the walls' planes, tile the box") +
                           ", so sum (W - V_g) / sum V_g = 1/phi - 1 by construction: the difference measures the "
                           "tessellation's volume round-off"},
          {"omega_volume_weighted", cells.mean_reduced_free_volume},
          {"omega_from_phi", omega_from_phi},
          {"relative_difference", cells.mean_reduced_free_volume / omega_from_phi - 1}};
}

}  // namespace

SectionReport analyze_voronoi(const AnalysisInput& input) {
  const Packing& packing = input.packing;
  const VoronoiResult& cells = tessellation(input);
  const std::size_t n = packing.size();
  const std::vector<std::uint8_t> region = described_region(input);
  const UsedCells used{region};
  std::vector<double> faces(n);  // per particle, wall faces included
  std::size_t hidden = 0, used_count = 0, touching_walls = 0;
  double total_faces = 0, used_cell_volume = 0, used_particle_volume = 0;
  for (std::size_t i = 0; i < n; ++i) {
    faces[i] = cells.face_count(i) + cells.wall_face_count(i);
    if (!used(i)) continue;
    ++used_count;
    total_faces += faces[i];
    hidden += cells.volume[i] == 0;
    touching_walls += cells.wall_face_count(i) > 0;
    used_cell_volume += cells.volume[i];
    used_particle_volume += ball_volume(packing.dimension, packing.radii[i]);
  }
  if (used_count == 0) throw SectionSkipped("the inner region holds no particle: lower --margin");
  const std::vector<double> local_packing_fraction = used.of(cells.local_packing_fraction);
  const std::vector<double> volume = used.of(cells.volume);
  const std::vector<double> omega = used.of(cells.reduced_free_volume);
  const auto [lowest, highest] = std::minmax_element(local_packing_fraction.begin(), local_packing_fraction.end());
  const auto [smallest_cell, largest_cell] = std::minmax_element(volume.begin(), volume.end());
  const std::size_t bins = input.options.histogram_bins;
  double omega_low = INFINITY, omega_high = -INFINITY;  // over the finite omega_i (hidden particles: NaN)
  for (double w : omega)
    if (std::isfinite(w)) omega_low = std::min(omega_low, w), omega_high = std::max(omega_high, w);
  const auto [omega_mean, omega_error] = mean_and_standard_error(omega);

  SectionReport report;
  report.summary = {
      {"kernel", "inexact (exact predicates)"},
      {"total_cell_volume", cells.total_volume},
      {"box_volume", packing.box_volume()},
      {"mean_cell_volume", cells.total_volume / n},
      {"omega_mean", omega_mean},
      {"omega_mean_error", omega_error},
      {"omega_histogram", histogram_json(omega, omega_low, omega_high, bins)},
      {"volume_identity", volume_identity(packing, cells)},
      {"hidden_particles", hidden},
      {"mean_faces", total_faces / used_count},
      {"local_packing_fraction_histogram",
       histogram_json(local_packing_fraction, std::isfinite(*lowest) ? *lowest : 0,
                      std::isfinite(*highest) ? *highest : 1, bins)},
      {"cell_volume_histogram", histogram_json(volume, *smallest_cell, *largest_cell, bins)},
  };
  if (!region.empty())
    report.summary["cells_used"] = {
        {"rule", "the cells of the particles whose centre is at least --margin from every wall (the walls section's "
                 "inner region); omega, the histograms, hidden_particles, mean_faces (wall faces counted), the k-Gamma "
                 "fit and the free volumes are over these cells; total_cell_volume, mean_cell_volume and "
                 "volume_identity over all"},
        {"margin_mean_diameters", input.options.margin},
        {"margin", margin_length(input)},
        {"cells", used_count},
        {"cells_with_wall_faces", touching_walls},
        {"packing_fraction", used_particle_volume / used_cell_volume},
        {"packing_fraction_rule", "sum V_g / sum W over these cells"}};
  try {
    report.summary["k_gamma_fit"] = k_gamma_report(input, cells, used);
  } catch (const std::invalid_argument& e) {  // fewer than two cells, or a given W_min above a cell
    report.skipped.push_back(e.what());
  }
  std::vector<double> omega_s_means;
  report.summary["orientational_free_volume"] = free_volume_report(input, cells, used, omega_s_means, report.tables);
  report.summary["pair_free_volume"] = pair_free_volume_report(input, cells, used, report.tables);

  Table table("voronoi", true);
  table.add("cell_volume", cells.volume);
  table.add("local_packing_fraction", cells.local_packing_fraction);
  table.add("omega", cells.reduced_free_volume);
  table.add("faces", faces);
  table.add("omega_s_mean", std::move(omega_s_means));
  if (!region.empty()) table.add("inner_region", as_doubles(region));
  report.tables.push_back(std::move(table));
  return report;
}

}  // namespace hardpack::cli
