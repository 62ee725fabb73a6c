#pragma once
// A soft packing as a hard-sphere packing: every radius scaled by (1 + h_min)(1 - 1e-15), where h_min
// is the deepest relative overlap (the most negative relative gap), so that the deepest overlap just
// closes and no pair overlaps. Near the jamming onset the overlaps are ~1e-8 of sigma (V/N ~ 1e-16),
// (Hertzian ~4e-7), so the former overlaps become gaps below shrunk_soft_contact_tolerance
// (core/contact_tolerances.hpp).
#include "core/packing.hpp"

namespace hardpack::soft {

// A packing without overlaps is returned unchanged.
Packing shrunk_to_contact(const Packing& packing);

}  // namespace hardpack::soft
