#include "interop/xyzd.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>

#include "analysis/pair_search.hpp"
#include "core/input_file.hpp"
#include "interop/text_lines.hpp"
#include "scene/scene.hpp"

namespace hardpack {
namespace {

constexpr std::size_t values_per_particle = 4;
constexpr std::size_t record_bytes = values_per_particle * sizeof(double);

void append_little_endian(std::string& out, double value) {
  auto bits = std::bit_cast<std::uint64_t>(value);
  for (int b = 0; b < 8; ++b, bits >>= 8) out.push_back(static_cast<char>(bits & 0xff));
}

double little_endian_at(const std::string& bytes, std::size_t offset) {
  std::uint64_t bits = 0;
  for (int b = 7; b >= 0; --b) bits = (bits << 8) | static_cast<unsigned char>(bytes[offset + b]);
  return std::bit_cast<double>(bits);
}

// "Key: values" lines of a .nfo or generation.conf, with their line numbers.
struct KeyedLine {
  std::size_t line;
  std::vector<std::string_view> values;
  std::string text;
};

std::map<std::string, KeyedLine> keyed_lines(const std::string& path) {
  std::map<std::string, KeyedLine> keyed;
  TextLines lines(path);
  while (lines.next()) {
    const std::size_t colon = lines.line().find(':');
    if (colon == std::string::npos) continue;
    const auto key_words = split_fields(std::string_view(lines.line()).substr(0, colon));
    std::string key;
    for (std::string_view w : key_words) {
      if (!key.empty()) key += ' ';
      key += w;
    }
    KeyedLine& entry = keyed[key];
    entry.line = lines.number();
    entry.text = lines.line().substr(colon + 1);
    entry.values = split_fields(entry.text);
  }
  return keyed;
}

// The first `count` values of a keyed line as numbers, failing with the file and line.
std::vector<double> numbers_of(const std::string& path, const std::map<std::string, KeyedLine>& keyed, const std::string& key,
                               std::size_t count) {
  const KeyedLine& entry = keyed.at(key);
  if (entry.values.size() < count)
    fail_at_line(path, entry.line, "expected " + std::to_string(count) + " number(s) after '" + key + ":'");
  std::vector<double> numbers;
  for (std::size_t k = 0; k < count; ++k) {
    const auto value = parse_finite(entry.values[k]);
    if (!value) fail_at_line(path, entry.line, "expected a number after '" + key + ":', got '" + std::string(entry.values[k]) + "'");
    numbers.push_back(*value);
  }
  return numbers;
}

struct RunDescription {
  std::vector<double> box;
  std::optional<double> final_porosity;
  std::string box_source;
};

RunDescription describe_run(const std::string& path, std::size_t count, const ReadOptions& options) {
  RunDescription run;
  const std::string nfo = nfo_path_for(path);
  const std::string conf = (std::filesystem::path(path).parent_path() / "generation.conf").string();
  if (std::filesystem::exists(nfo)) {
    const auto keyed = keyed_lines(nfo);
    if (keyed.count("N")) {
      const double n = numbers_of(nfo, keyed, "N", 1)[0];
      if (n != static_cast<double>(count))
        fail_at_line(nfo, keyed.at("N").line, "N is " + format_double(n) + " but " + path + " holds " + std::to_string(count) + " particles");
    }
    if (keyed.count("Dimensions")) {
      run.box = numbers_of(nfo, keyed, "Dimensions", 3);
      run.box_source = nfo;
    }
    if (keyed.count("Final Porosity")) run.final_porosity = numbers_of(nfo, keyed, "Final Porosity", 1)[0];
  }
  if (run.box.empty() && std::filesystem::exists(conf)) {
    const auto keyed = keyed_lines(conf);
    if (keyed.count("Packing size")) {
      run.box = numbers_of(conf, keyed, "Packing size", 3);
      run.box_source = conf;
    }
  }
  if (!options.box.empty()) {
    run.box = options.box;
    run.box_source = "the command line";
  }
  if (run.box.size() != 3)
    throw ValidationError(path + ": the box is not known: expected " + nfo + " with 'Dimensions: Lx Ly Lz', " + conf +
                          " with 'Packing size: Lx Ly Lz', or three lengths given with --box");
  for (double length : run.box)
    if (!(length > 0)) throw ValidationError(path + ": box lengths from " + run.box_source + " must be > 0");
  return run;
}

// min over pairs of |x_i - x_j| / (r_i + r_j): the factor by which all radii can grow until the
// closest pair touches.
double contact_scale(const Packing& packing) {
  double smallest = std::numeric_limits<double>::infinity();
  // The search widens until it finds a pair; a particle meets its own image once the range passes the box.
  for (double max_gap = 0.25; !std::isfinite(smallest); max_gap *= 4) {
    for_each_pair_below_gap(packing, max_gap, [&](std::uint32_t i, std::uint32_t j, const double* s) {
      smallest = std::min(smallest, 1 + relative_gap(packing, i, j, s));
    });
  }
  return smallest;
}

}  // namespace

std::string nfo_path_for(const std::string& xyzd_path) {
  return std::filesystem::path(xyzd_path).replace_extension(".nfo").string();
}

XyzdFiles xyzd_files(const Packing& packing) {
  if (packing.dimension != 3) throw ValidationError(".xyzd holds 3D packings only, got a 2D one");
  XyzdFiles files;
  files.xyzd.reserve(packing.size() * record_bytes);
  for (std::size_t i = 0; i < packing.size(); ++i) {
    for (int a = 0; a < 3; ++a) append_little_endian(files.xyzd, packing.position(i)[a]);
    append_little_endian(files.xyzd, 2 * packing.radii[i]);
  }
  const std::string porosity = format_double(1 - packing.packing_fraction());
  files.nfo = "N: " + std::to_string(packing.size()) + "\nDimensions: " + format_double(packing.box[0]) + " " +
              format_double(packing.box[1]) + " " + format_double(packing.box[2]) + "\nTheoretical Porosity: " + porosity +
              "\nFinal Porosity: " + porosity + "\n";
  return files;
}

ImportedPacking read_xyzd(const std::string& path, const ReadOptions& options) {
  std::ifstream in = open_input_file(path);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.empty() || bytes.size() % record_bytes != 0)
    throw ValidationError(path + ": " + std::to_string(bytes.size()) +
                          " bytes is not a positive multiple of 32 (four float64 x, y, z, d per particle); the last record starts at byte " +
                          std::to_string(bytes.size() / record_bytes * record_bytes));
  const std::size_t count = bytes.size() / record_bytes;
  const RunDescription run = describe_run(path, count, options);

  ImportedPacking result;
  result.packing.dimension = 3;
  result.packing.box = run.box;
  result.origins_are_bytes = true;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t offset = i * record_bytes;
    double values[values_per_particle];
    for (std::size_t k = 0; k < values_per_particle; ++k) {
      values[k] = little_endian_at(bytes, offset + k * sizeof(double));
      if (!std::isfinite(values[k]))
        throw ValidationError(path + ": byte " + std::to_string(offset + k * sizeof(double)) + ": expected a finite " +
                              std::string(k < 3 ? std::string(1, "xyz"[k]) : "d") + ", got " + format_double(values[k]));
    }
    // The generator leaves coordinates slightly outside [0, L): wrapping is the format's convention.
    if (const auto error = result.append(values, values[3] / 2, offset, true))
      throw ValidationError(path + ": byte " + std::to_string(offset) + ": " + *error);
  }

  XyzdDiameters method = options.xyzd_diameters;
  if (method == XyzdDiameters::automatic) method = run.final_porosity ? XyzdDiameters::porosity : XyzdDiameters::contact;
  double scale = 1;
  if (method == XyzdDiameters::porosity) {
    if (!run.final_porosity) throw ValidationError(path + ": the porosity method needs 'Final Porosity:' in " + nfo_path_for(path));
    scale = std::cbrt((1 - *run.final_porosity) / result.packing.packing_fraction());
  } else if (method == XyzdDiameters::contact) {
    scale = contact_scale(result.packing);
  }
  for (double& r : result.packing.radii) r *= scale;
  const char* names[] = {"automatic", "porosity", "contact", "stored"};
  result.note = "box from " + run.box_source + "; diameters: " + names[static_cast<int>(method)] + " (stored ones x " +
                format_double(scale) + "); closest pair at " + format_double(contact_scale(result.packing)) +
                " x (r_i + r_j)";
  return result;
}

}  // namespace hardpack
