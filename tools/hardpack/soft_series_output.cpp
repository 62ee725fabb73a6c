#include "soft_series_output.hpp"

#include <cmath>
#include <filesystem>

#include "io/atomic_file.hpp"
#include "protocols/packing_document.hpp"
#include "python_scripts.hpp"
#include "soft/series_document.hpp"

namespace hardpack::cli {

namespace {

namespace fs = std::filesystem;

std::string with_suffix(const std::string& series_path, const std::string& suffix) {
  const fs::path path(series_path);
  return (path.parent_path() / (path.stem().string() + suffix)).string();
}

std::string csv_path(const std::string& series_path) { return with_suffix(series_path, ".csv"); }

std::string packing_path(const std::string& series_path, std::uint64_t step) {
  return with_suffix(series_path, ".step-" + std::to_string(step) + ".json");
}

// A step's packing as a soft run's: the onset's bracket, the step's energy and pressure, and the
// step's row under metrics.soft_series_step.
PackingRun step_run(const PackingRun& onset, const Packing& packing, const nlohmann::json& row, std::uint64_t step) {
  SoftResult result = std::get<SoftResult>(onset.result);
  result.packing = packing;
  result.energy_per_particle = row.at("energy_per_particle").get<double>();
  result.pressure = row.at("pressure").get<double>() * std::pow(packing.mean_diameter(), packing.dimension);
  PackingRun run{.result = result};
  run.jams = false;
  run.metrics = onset.metrics;
  run.metrics["soft_series_step"] = row;
  run.metrics["soft_series_step"]["step"] = step;
  return run;
}

}  // namespace

std::vector<std::string> soft_series_files(const Scene& scene, const std::string& series_path) {
  std::vector<std::string> files = {csv_path(series_path)};
  for (const std::uint64_t step : scene.soft.series.value().packings_at) files.push_back(packing_path(series_path, step));
  return files;
}

const std::vector<std::string>& soft_series_plots() {
  static const std::vector<std::string> names = {"C_star", "phi_r", "pressure", "trace_F_V"};
  return names;
}

void write_soft_series(const std::string& series_path, const std::string& plots_directory, const Scene& scene,
                       const PackingRun& onset, const SoftSeriesRun& series, const nlohmann::json& provenance) {
  nlohmann::json document = {{"format", "hardpack-soft-series"}, {"version", 1}, {"scene", scene_to_json(scene)},
                             {"onset", onset.metrics.at("soft_onset")}};
  document.update(soft::series_to_json(series.steps));
  // Lengths in the series are the protocol's: the scene's initial mean diameter <sigma>_0.
  document["units"]["pressure"] = "epsilon / <sigma>_0^d (<sigma>_0: the scene's initial mean diameter)";
  document["units"]["bulk_modulus"] = document["units"]["pressure"];
  document["turn_step"] = series.turn_step;
  document["fits"] = soft::series_fits_to_json(series.fits);
  document["packings"] = nlohmann::json::array();
  const std::vector<std::uint64_t>& chosen = scene.soft.series.value().packings_at;
  PackingDocumentOptions packing_options;
  packing_options.certification = Certification::never;
  packing_options.provenance = [&] { return provenance; };
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    const std::string path = packing_path(series_path, chosen[k]);
    write_packing_document(path, scene, step_run(onset, series.packings[k], document["steps"][chosen[k]], chosen[k]),
                           packing_options);
    document["packings"].push_back({{"step", chosen[k]}, {"file", fs::path(path).filename().string()}});
  }
  document["provenance"] = provenance;
  write_file_atomically(csv_path(series_path), soft::series_csv(series.steps));
  write_file_atomically(series_path, document.dump(1) + "\n");
  if (plots_directory.empty()) return;
  const fs::path script = find_python_script("plot_soft_series.py", "HARDPACK_PLOT_SOFT_SERIES");
  fs::create_directories(plots_directory);
  for (const std::string& name : soft_series_plots())
    draw_with_python_script(script, {{"series", document}, {"plot", name}}, (fs::path(plots_directory) / (name + ".png")).string());
}

}  // namespace hardpack::cli
