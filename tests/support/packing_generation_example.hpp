#pragma once
// The jammed monodisperse packing made by PackingGeneration (Lubachevsky-Stillinger, N = 10000) in
// shared/data/external, for tests that compare with a packing made by another code.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <vector>

#include "analysis/pair_search.hpp"
#include "core/geometry.hpp"
#include "core/packing.hpp"

namespace hardpack::testing {

// x, y, z, d as little-endian doubles in a cube of 20.0823593086113 (packing.nfo). The stored
// diameters are the initial ones: the final one is the closest centre distance. Empty when the file
// is absent.
inline std::optional<Packing> packing_generation_example() {
  const std::filesystem::path path = HARDPACK_SOURCE_DIR "/../shared/data/external/packing-generation-example/packing.xyzd";
  if (!std::filesystem::exists(path)) return std::nullopt;
  std::ifstream file(path, std::ios::binary);
  std::vector<double> values(std::filesystem::file_size(path) / sizeof(double));
  file.read(reinterpret_cast<char*>(values.data()), values.size() * sizeof(double));
  Packing p;
  p.dimension = 3;
  p.box.assign(3, 20.0823593086113);
  for (std::size_t i = 0; i < values.size() / 4; ++i) {
    for (int a = 0; a < 3; ++a) p.positions.push_back(wrap_into_box(values[4 * i + a], p.box[a]));
    p.radii.push_back(0.5);
  }
  double closest = p.box[0];
  for_each_pair_within(p, 2.0, [&](std::uint32_t, std::uint32_t, const double* s) {
    closest = std::min(closest, std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]));
  });
  for (double& r : p.radii) r = closest / 2;
  return p;
}

}  // namespace hardpack::testing
