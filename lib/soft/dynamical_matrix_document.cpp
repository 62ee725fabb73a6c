#include "soft/dynamical_matrix_document.hpp"

namespace hardpack::soft {

nlohmann::json spectrum_to_json(const VibrationalSpectrum& spectrum) {
  return {{"particles", spectrum.particles},
          {"rattlers_removed", spectrum.rattlers},
          {"zero_mode_tolerance", spectrum.zero_mode_tolerance},
          {"zero_modes", spectrum.zero_modes},
          {"negative_modes", spectrum.negative_modes},
          {"positive_modes", spectrum.frequencies.size()},
          {"eigenvalues", spectrum.eigenvalues},
          {"density_of_states", {{"omega_edges", spectrum.density_edges}, {"density", spectrum.density}}},
          {"units", {{"eigenvalues", "epsilon / length^2 (unit masses)"},
                     {"omega", "(epsilon / length^2)^(1/2)"},
                     {"zero_mode_tolerance", "relative to the largest |eigenvalue|"}}},
          {"seconds", spectrum.seconds}};
}

}  // namespace hardpack::soft
