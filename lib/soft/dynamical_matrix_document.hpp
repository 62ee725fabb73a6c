#pragma once
// A vibrational spectrum (dynamical_matrix.hpp) as JSON, the "spectrum" of a series step
// (series_document.hpp): its counts, the relative zero-mode tolerance, every eigenvalue (ascending)
// and D(omega) as bin edges and densities, with units. Frequencies are not repeated: omega =
// sqrt(lambda) of the eigenvalues above the tolerance.
#include <nlohmann/json.hpp>

#include "soft/dynamical_matrix.hpp"

namespace hardpack::soft {

nlohmann::json spectrum_to_json(const VibrationalSpectrum& spectrum);

}  // namespace hardpack::soft
