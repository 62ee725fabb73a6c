#include "interop/imported_packing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/geometry.hpp"
#include "interop/text_lines.hpp"
#include "scene/scene.hpp"

namespace hardpack {

std::string ImportedPacking::where(std::size_t particle) const {
  if (particle >= origins.size()) return "particle " + std::to_string(particle);
  return (origins_are_bytes ? "byte " : "line ") + std::to_string(origins[particle]);
}

std::optional<std::string> ImportedPacking::append(const double* x, double radius, std::uint64_t origin, bool wrap) {
  static constexpr const char* axis_names = "xyz";
  if (!(radius > 0)) return "radius must be > 0, got " + format_double(radius);
  const std::size_t first = packing.positions.size();
  for (int a = 0; a < packing.dimension; ++a) {
    const double length = packing.box[a];
    double coordinate = x[a];
    if (!packing.boundary.periodic[a]) {
      if (!(coordinate >= 0 && coordinate <= length)) {
        packing.positions.resize(first);
        return std::string(1, axis_names[a]) + " = " + format_double(coordinate) + " lies outside the walls at 0 and " +
               format_double(length) + " (relative to the box's lower corner; the axis is not periodic)";
      }
      packing.positions.push_back(coordinate);
      continue;
    }
    if (wrap) coordinate = wrap_into_box(coordinate, length);
    if (!(coordinate >= 0 && coordinate < length)) {
      packing.positions.resize(first);
      return std::string(1, axis_names[a]) + " = " + format_double(coordinate) + " lies outside the periodic box [0, " +
             format_double(length) + ") (relative to the box's lower corner; --wrap folds it back in)";
    }
    packing.positions.push_back(coordinate);
  }
  packing.radii.push_back(radius);
  origins.push_back(origin);
  return std::nullopt;
}

void sort_by_id(std::vector<ParticleRecord>& records, const std::string& path, const std::string& id_name) {
  std::stable_sort(records.begin(), records.end(), [](const ParticleRecord& a, const ParticleRecord& b) { return a.id < b.id; });
  for (std::size_t k = 1; k < records.size(); ++k)
    if (records[k].id == records[k - 1].id)
      fail_at_line(path, std::max(records[k].line, records[k - 1].line),
                   id_name + " " + std::to_string(records[k].id) + " appears twice");
}

namespace {

// The box lengths hi - lo, or options.box in their place where they agree to the written digits; a
// warning when bounds written at low precision are taken as written.
std::vector<double> box_lengths(const BoxBounds& bounds, int dimension, const std::string& path, const ReadOptions& options,
                                std::vector<std::string>& warnings) {
  std::vector<double> lengths;
  if (!options.box.empty() && static_cast<int>(options.box.size()) != dimension)
    throw ValidationError(path + ": --box gives " + std::to_string(options.box.size()) + " lengths for a " +
                          std::to_string(dimension) + "D packing");
  std::string imprecise;
  for (int a = 0; a < dimension; ++a) {
    const double written = bounds.hi[a] - bounds.lo[a];
    const std::string axis(1, "xyz"[a]);
    if (bounds.lo_text[a].empty()) {
      if (!options.box.empty()) throw ValidationError(path + ": --box does not apply: the file's box is used");
      lengths.push_back(written);
      continue;
    }
    const WrittenPrecision lo = written_precision(bounds.lo_text[a]), hi = written_precision(bounds.hi_text[a]);
    if (options.box.empty()) {
      if (!lo.full_precision || !hi.full_precision)
        imprecise += (imprecise.empty() ? "" : ", ") + axis + " '" + bounds.lo_text[a] + " " + bounds.hi_text[a] + "'";
      lengths.push_back(written);
      continue;
    }
    const double given = options.box[a];
    const double bound = lo.half_unit + hi.half_unit +
                         4 * std::numeric_limits<double>::epsilon() * std::max({std::abs(bounds.lo[a]), std::abs(bounds.hi[a]), given});
    if (!(std::abs(given - written) <= bound))
      fail_at_line(path, bounds.line[a],
                   "--box length " + format_double(given) + " along " + axis + " disagrees with the file's bounds '" +
                       bounds.lo_text[a] + " " + bounds.hi_text[a] + "' (length " + format_double(written) +
                       ", written to +-" + format_double(bound) + ")");
    lengths.push_back(given);
  }
  if (!imprecise.empty())
    warnings.push_back(path + ": the box bounds are written with fewer digits than a double holds (" + imprecise +
                       "), so the box is known only to those digits (LIGGGHTS dumps write 6 significant digits); "
                       "pass the exact lengths with --box L1,L2[,L3]");
  return lengths;
}

}  // namespace

ImportedPacking packing_from_records(const std::vector<ParticleRecord>& records, const BoxBounds& bounds,
                                     const std::string& path, const ReadOptions& options) {
  const bool flat = bounds.lo[2] < 0 && bounds.hi[2] > 0 &&
                    std::all_of(records.begin(), records.end(), [](const ParticleRecord& r) { return r.x[2] == 0.0; });
  ImportedPacking result;
  result.packing.dimension = flat ? 2 : 3;
  result.packing.box = box_lengths(bounds, result.packing.dimension, path, options, result.warnings);
  for (int a = 0; a < result.packing.dimension; ++a) result.packing.boundary.periodic[a] = bounds.periodic[a];
  result.packing.positions.reserve(records.size() * result.packing.dimension);
  result.packing.radii.reserve(records.size());
  result.ids.reserve(records.size());
  for (const ParticleRecord& record : records) {
    const double relative[3] = {record.x[0] - bounds.lo[0], record.x[1] - bounds.lo[1], record.x[2] - bounds.lo[2]};
    if (const auto error = result.append(relative, record.radius, record.line, options.wrap))
      fail_at_line(path, record.line, *error);
    result.ids.push_back(record.id);
  }
  if (flat) result.note = "every z is 0 in a z range straddling 0: read as a 2D packing";
  if (options.container) {
    result.packing.boundary.container = options.container;
    try {
      check_boundary(result.packing.boundary, result.packing.box);
    } catch (const std::invalid_argument& error) {
      throw ValidationError(path + ": --container: " + error.what());
    }
  }
  return result;
}

}  // namespace hardpack
