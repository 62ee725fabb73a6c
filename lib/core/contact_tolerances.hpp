#pragma once
// Every rule for the relative gap h = |x_i - x_j| / (r_i + r_j) - 1 below which a pair counts as a
// contact, in one place: each protocol records the one that fits how its packing was made (the
// packing file's metrics.contact_tolerance), and the readers of packing files choose among them with
// choose_contact_tolerance (analysis/packing_metrics.hpp).
#include <algorithm>

namespace hardpack {

// Contacts of a packing jammed by the exact finish's programs close to round-off (relative gaps
// <= ~1e-13), while the nearest non-contacts of a random packing lie at ~1e-8 and beyond: this
// tolerance separates them (jamming/sequential_lp_jamming.hpp).
inline constexpr double sequential_lp_contact_tolerance = 1e-9;

// A packing that records none (a file from another program) is taken as the exact finish's.
inline constexpr double default_contact_tolerance = sequential_lp_contact_tolerance;

// MC growth leaves the closest pair touching and the other contacts with gaps that shrink with the
// number of iterations (mc/run_mc_growth.hpp).
inline constexpr double mc_contact_tolerance = 1e-4;

// A soft packing at its jamming onset shrunk to contact (soft/shrunk_to_contact.hpp): the former
// overlaps, ~1e-8 of sigma (harmonic) or ~4e-7 (Hertzian) at V/N = 1e-16, become gaps below this,
// and the next pairs of a random packing lie far beyond it.
inline constexpr double shrunk_soft_contact_tolerance = 1e-6;

// From the reduced pressure of an LS compression: in a packing equilibrated at pressure p the gaps
// of force-bearing pairs are ~ 1/p (free-volume theory, p ~ d / gap), so 1e3/p takes them all while
// pairs outside the network, whose gaps stay finite as p diverges, are left out. Bounded to
// [1e-12, 1e-3].
inline double contact_tolerance_for_pressure(double reduced_pressure) {
  return std::clamp(1e3 / reduced_pressure, 1e-12, 1e-3);
}

}  // namespace hardpack
