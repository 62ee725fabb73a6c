#include "io/output_units.hpp"

#include "io/packing_json.hpp"

namespace hardpack {

nlohmann::json packing_to_json_in_unit(const Packing& run_packing, LengthUnit unit) {
  const double unit_length = unit == LengthUnit::final_mean_diameter ? run_packing.mean_diameter() : 1.0;
  Packing written = run_packing;
  if (unit_length != 1.0) scale_lengths(written, 1.0 / unit_length);
  nlohmann::json document = packing_to_json(written);
  document["units"] = {{"length", length_unit_name(unit)},
                       {"initial_mean_diameter", 1.0 / unit_length},
                       {"to_initial_mean_diameter", unit_length}};
  return document;
}

}  // namespace hardpack
