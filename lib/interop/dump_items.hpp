#pragma once
// The "ITEM:" structure that LAMMPS dump files share, per-atom (dump custom) and local (dump local).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "interop/text_lines.hpp"

namespace hardpack {

// Advances to the next "ITEM:" line, skipping blank lines and the UNITS and TIME items (which neither
// reader needs), and returns its words after "ITEM:"; nothing at the end of the file. A line that is
// not an item fails.
std::optional<std::vector<std::string>> next_dump_item(TextLines& lines);

// The count alone on the line after an item ("the timestep", "the number of atoms").
std::uint64_t dump_item_count(TextLines& lines, const std::string& what);

}  // namespace hardpack
