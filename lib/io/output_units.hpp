#pragma once
// The length unit of a generated packing file. The run's packing is in initial mean diameters
// <sigma>_0 (the scene's unit); the file holds it in the scene's output.length_unit:
// - initial_mean_diameter: as run, every length multiplied by 1;
// - final_mean_diameter: every length (box, positions, radii) multiplied by 1 / D, D the written
//   packing's number-mean diameter in <sigma>_0 (core/packing.hpp's scale_lengths), so that its
//   mean diameter is 1 to round-off.
// Relative gaps, packing fraction, reduced pressure and the jamming certificate are dimensionless;
// times (metrics.simulated_time, measured_time) stay in <sigma>_0 sqrt(m/kT).
#include <nlohmann/json.hpp>

#include "core/packing.hpp"
#include "scene/scene.hpp"

namespace hardpack {

// The run's packing (in <sigma>_0) written in `unit`: packing_to_json's members plus
//   "units": {"length": unit's name, "initial_mean_diameter": <sigma>_0 in this unit (1 / D or 1),
//             "to_initial_mean_diameter": the factor that takes every length back to <sigma>_0
//             (D or 1; `hardpack convert --scale` with it recovers the run's packing to round-off)}.
nlohmann::json packing_to_json_in_unit(const Packing& run_packing, LengthUnit unit);

}  // namespace hardpack
