#pragma once
// The MC growth engine's margins, shared by the engine and its pair rules.
#include <limits>

namespace hardpack::mc {

// The cell side exceeds the largest contact distance by this much, so that the grid is rebuilt
// only after the radii have grown by as much.
inline constexpr double kCellMargin = 0.1;

// d^2 >= (q kRoundOffMargin) w^2 implies d^2 / w^2 >= q in floating point: the factor exceeds the
// round-off of both sides (two products against one quotient).
inline constexpr double kRoundOffMargin = 1 + 4 * std::numeric_limits<double>::epsilon();

// The first growth of shapes starts from this fraction of the scale at which the largest particle
// touches its own image: its particles meet only if two random points lie within about 1e-9 of the
// box length (mc/shape_contact.hpp takes each pair's next touching from the current scale).
inline constexpr double kFirstGrowthFraction = 1e-9;

}  // namespace hardpack::mc
