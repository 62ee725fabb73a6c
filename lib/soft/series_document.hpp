#pragma once
// A soft schedule (compression_series.hpp) as one document: JSON (an object with the columns' names
// and units and one object per step) and CSV (a header line, then one line per step, the same
// columns in the same order, 17 significant digits so that every double reads back exactly). A step
// with a vibrational spectrum has it in JSON only, as its "spectrum" (dynamical_matrix_document.hpp).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "soft/compression_series.hpp"

namespace hardpack::soft {

// Column names, in order: dphi, phi, energy_per_particle, pressure, C_r, C, C_star, phi_r,
// z_backbone, z_isostatic, rattlers_iterative, trace_F_V, g3_nu_C, bulk_modulus, iterations, seconds.
const std::vector<std::string>& series_columns();

nlohmann::json series_to_json(const std::vector<CompressionStep>& series);
std::string series_csv(const std::vector<CompressionStep>& series);

}  // namespace hardpack::soft
