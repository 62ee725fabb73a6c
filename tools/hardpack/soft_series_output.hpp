#pragma once
// The files of `generate --series SERIES.json` (a soft scene with protocol.series, docs/soft.md):
//   SERIES.json         format "hardpack-soft-series": the scene, the onset, the columns and their units,
//                       one object per step, the turn's index, the fits, the packing files, provenance;
//   SERIES.csv          the same steps as a table (soft/series_document.hpp), beside it;
//   SERIES.step-K.json  the minimised packing of step K, for each K in protocol.series.packings_at;
//   with --plots DIR:   DIR/C_star.png, phi_r.png, pressure.png, trace_F_V.png against nu, drawn by
//                       tools/plot_soft_series.py ($HARDPACK_PLOT_SOFT_SERIES), with the fits' curves.
// Every file is written atomically.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "protocols/make_packing.hpp"
#include "protocols/soft_series_run.hpp"
#include "scene/scene.hpp"

namespace hardpack::cli {

// SERIES.csv and the SERIES.step-K.json of the scene's packings_at (the outputs to claim).
std::vector<std::string> soft_series_files(const Scene& scene, const std::string& series_path);

// The plots' names, in order (without .png).
const std::vector<std::string>& soft_series_plots();

void write_soft_series(const std::string& series_path, const std::string& plots_directory, const Scene& scene,
                       const PackingRun& onset, const SoftSeriesRun& series, const nlohmann::json& provenance);

}  // namespace hardpack::cli
