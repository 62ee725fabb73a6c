// hardpack analyze: a packing in, its structure out (contacts, fabric, radial structure, bond order,
// Voronoi cells, triclinic cells, equation of state), as JSON, CSV tables and plots.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "analysis/contact_network.hpp"
#include "analysis_output.hpp"
#include "analysis_report.hpp"
#include "commands.hpp"
#include "core/interrupt.hpp"
#include "io/packing_json.hpp"
#include "provenance.hpp"
#include "scene/scene.hpp"
#include "voronoi/radical_voronoi.hpp"

namespace hardpack::cli {

namespace {

using nlohmann::json;

// Used when neither --gap-tolerance nor the packing file gives a contact tolerance.
constexpr double default_gap_tolerance = 1e-9;

struct Section {
  const char* name;
  SectionReport (*analyze)(const AnalysisInput&);
};
constexpr Section sections[] = {{"contacts", analyze_contacts}, {"fabric", analyze_fabric},
                                {"radial", analyze_radial},     {"order", analyze_order},
                                {"voronoi", analyze_voronoi},   {"triclinic", analyze_triclinic},
                                {"eos", analyze_equation_of_state},   {"certify", analyze_certify}};
// The sections that read the radical tessellation (computed once for all of them).
constexpr const char* tessellation_users[] = {"order", "voronoi", "triclinic"};

std::string section_names() {
  std::string names;
  for (const Section& section : sections) names += (names.empty() ? "" : ", ") + std::string(section.name);
  return names;
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

double number_option(const std::string& text, const char* option) {
  try {
    std::size_t used = 0;
    const double value = std::stod(text, &used);
    if (used == text.size()) return value;
  } catch (const std::exception&) {
  }
  throw ValidationError(std::string(option) + ": must be a number, got '" + text + "'");
}

long integer_option(const std::string& text, const char* option, long lowest, long highest) {
  const double value = number_option(text, option);
  if (value != static_cast<long>(value) || value < lowest || value > highest)
    throw ValidationError(std::string(option) + ": must be an integer in [" + std::to_string(lowest) + ", " +
                          std::to_string(highest) + "], got '" + text + "'");
  return static_cast<long>(value);
}

AnalyzeOptions parse(const Arguments& args) {
  AnalyzeOptions o;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    auto value = [&](const char* name) { return option_value(args, k, name); };
    if (a == "-o" || a == "--output") o.output_path = value("-o");
    else if (a == "--csv") o.csv_dir = value("--csv");
    else if (a == "--plots") o.plots_dir = value("--plots");
    else if (a == "--only") o.only = split_list(value("--only"));
    else if (a == "--per-particle") o.per_particle = true;
    else if (a == "--quiet" || a == "-q") o.quiet = true;
    else if (a == "--gap-tolerance") {
      o.gap_tolerance = number_option(value("--gap-tolerance"), "--gap-tolerance");
      if (!(o.gap_tolerance > 0 && o.gap_tolerance < 1)) throw ValidationError("--gap-tolerance: must lie in (0, 1)");
    } else if (a == "--nearest") o.nearest = static_cast<int>(integer_option(value("--nearest"), "--nearest", 1, 1000));
    else if (a == "--degrees") {
      o.degrees.clear();
      for (const std::string& l : split_list(value("--degrees")))
        o.degrees.push_back(static_cast<int>(integer_option(l, "--degrees", 2, 12)));
      if (o.degrees.empty()) throw ValidationError("--degrees: needs at least one l in [2, 12]");
    } else if (a == "--size-classes") o.size_classes = integer_option(value("--size-classes"), "--size-classes", 1, 10000);
    else if (a == "--rdf-range") {
      o.rdf_range = number_option(value("--rdf-range"), "--rdf-range");
      if (!(o.rdf_range > 1)) throw ValidationError("--rdf-range: must be > 1 (in contact distances)");
    } else if (a == "--rdf-bins") o.rdf_bins = integer_option(value("--rdf-bins"), "--rdf-bins", 10, 1000000);
    else if (a == "--k-gamma-minimum") {
      const std::string& minimum = value("--k-gamma-minimum");
      if (minimum == "cell") o.k_gamma_minimum = AnalyzeOptions::CellMinimum::smallest_possible;
      else if (minimum == "sample") o.k_gamma_minimum = AnalyzeOptions::CellMinimum::sample;
      else {
        o.k_gamma_minimum = AnalyzeOptions::CellMinimum::given;
        o.k_gamma_given_minimum = number_option(minimum, "--k-gamma-minimum (cell, sample or a volume)");
        if (!(o.k_gamma_given_minimum >= 0)) throw ValidationError("--k-gamma-minimum: a volume must be >= 0");
      }
    } else if (a == "--free-volume-directions")
      o.free_volume_directions =
          static_cast<int>(integer_option(value("--free-volume-directions"), "--free-volume-directions", 1, 100000));
    else if (a == "--free-volume-seed")
      o.free_volume_seed = integer_option(value("--free-volume-seed"), "--free-volume-seed", 0, 1L << 52);
    else if (a == "--triclinic-corners") {
      const std::string& corners = value("--triclinic-corners");
      if (corners == "all") o.triclinic_corners = AnalyzeOptions::TriclinicCorners::all;
      else if (corners == "contacts") o.triclinic_corners = AnalyzeOptions::TriclinicCorners::contacts;
      else throw ValidationError("--triclinic-corners: must be all or contacts, got '" + corners + "'");
    } else if (a == "--triclinic-tolerance") {
      o.triclinic_tolerance = number_option(value("--triclinic-tolerance"), "--triclinic-tolerance");
      if (!(o.triclinic_tolerance >= 0 && o.triclinic_tolerance < 1))
        throw ValidationError("--triclinic-tolerance: must lie in [0, 1) radians");
    }
    else if (!a.empty() && a[0] == '-') throw ValidationError("unknown option " + a);
    else if (o.input_path.empty()) o.input_path = a;
    else throw ValidationError("unexpected argument " + a);
  }
  if (o.input_path.empty()) throw ValidationError("a PACKING.json is required");
  for (const std::string& name : o.only) {
    const bool known = std::any_of(std::begin(sections), std::end(sections), [&](const Section& s) { return name == s.name; });
    if (!known)
      throw ValidationError("--only: unknown section '" + name + "' (sections: " + section_names() + ")");
  }
  return o;
}

// The contact tolerance and where it came from.
std::pair<double, std::string> contact_tolerance(const AnalyzeOptions& options, const json& document) {
  if (options.gap_tolerance > 0) return {options.gap_tolerance, "--gap-tolerance"};
  const json* metrics = document.contains("metrics") ? &document["metrics"] : nullptr;
  if (metrics && metrics->is_object() && metrics->contains("contact_tolerance") && (*metrics)["contact_tolerance"].is_number()) {
    const double tolerance = (*metrics)["contact_tolerance"].get<double>();
    if (tolerance > 0 && tolerance < 1) return {tolerance, "packing file (metrics.contact_tolerance)"};
  }
  return {default_gap_tolerance, "default"};
}

// Overlaps deeper than the contact tolerance: a warning with their number and the deepest.
std::optional<std::string> overlap_warning(const Packing& packing, double tolerance, json& record) {
  const std::vector<Overlap> overlaps = find_overlaps(packing, tolerance);
  record = {{"tolerance", tolerance}, {"pairs", overlaps.size()}};
  if (overlaps.empty()) return std::nullopt;
  const Overlap deepest = *std::min_element(overlaps.begin(), overlaps.end(),
                                            [](const Overlap& a, const Overlap& b) { return a.gap < b.gap; });
  record["deepest"] = {{"i", deepest.i}, {"j", deepest.j}, {"relative_gap", deepest.gap}};
  char text[256];
  std::snprintf(text, sizeof text,
                "%zu pairs overlap by more than the contact tolerance %.3g; the deepest, particles %u and %u, by %.3g of "
                "r_i + r_j (relative gap %.3g)",
                overlaps.size(), tolerance, deepest.i, deepest.j, -deepest.gap, deepest.gap);
  return text;
}

bool selected(const AnalyzeOptions& options, const std::string& name) {
  return options.only.empty() || std::find(options.only.begin(), options.only.end(), name) != options.only.end();
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool tessellation_needed(const AnalyzeOptions& options) {
  return std::any_of(std::begin(tessellation_users), std::end(tessellation_users),
                     [&](const char* name) { return selected(options, name); });
}

}  // namespace

const VoronoiResult& tessellation(const AnalysisInput& input) {
  if (!input.voronoi) throw SectionSkipped(input.voronoi_failure);
  return *input.voronoi;
}

int analyze(const Arguments& args) {
  const AnalyzeOptions options = parse(args);
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  std::vector<std::string> warnings;
  const auto warn = [&](const std::string& text) {
    warnings.push_back(text);
    if (!options.quiet) std::fprintf(stderr, "hardpack analyze: warning: %s\n", text.c_str());
  };

  json timings;
  auto clock = std::chrono::steady_clock::now();
  const json document = load_json(options.input_path);
  Packing packing;
  try {
    packing = packing_from_json(document);
  } catch (const ValidationError& e) {
    throw ValidationError(options.input_path + ": not a valid hardpack packing: " + e.what());
  }
  timings["read"] = seconds_since(clock);

  const auto [tolerance, tolerance_source] = contact_tolerance(options, document);
  clock = std::chrono::steady_clock::now();
  json overlaps;
  if (const auto text = overlap_warning(packing, tolerance, overlaps)) warn(*text);
  const ContactNetwork network = compute_contact_network(packing, {.gap_tolerance = tolerance});
  timings["contact_network"] = seconds_since(clock);
  // One tessellation for every section that reads it; its tetrahedra only for the triclinic cells.
  RadicalVoronoi tessellator({.tetrahedra = packing.dimension == 3 && selected(options, "triclinic")});
  const VoronoiResult* voronoi = nullptr;
  std::string tessellation_failure;
  if (tessellation_needed(options)) {
    clock = std::chrono::steady_clock::now();
    try {
      voronoi = &tessellator.compute(packing);
    } catch (const std::exception& e) {
      tessellation_failure = std::string("the radical tessellation failed: ") + e.what();
    }
    timings["tessellation"] = seconds_since(clock);
  }

  json analysis = {{"format", "hardpack-analysis"},
                   {"version", 1},
                   {"input", options.input_path},
                   {"dimension", packing.dimension},
                   {"particles", packing.size()},
                   {"box", packing.box},
                   {"packing_fraction", packing.packing_fraction()},
                   {"tolerances", {{"contact_gap", tolerance}, {"contact_gap_source", tolerance_source}}},
                   {"overlaps", overlaps}};
  json skipped = json::object();
  std::vector<Table> tables;
  const AnalysisInput input{options, packing, network, voronoi, tessellation_failure};
  std::size_t sections_run = 0;
  const auto skip = [&](const std::string& name, const std::string& reason) {
    skipped[name] = reason;
    warn(name + ": skipped: " + reason);
  };
  for (const Section& section : sections) {
    if (!selected(options, section.name)) continue;
    clock = std::chrono::steady_clock::now();
    try {
      SectionReport report = section.analyze(input);
      for (const std::string& part : report.skipped) warn(std::string(section.name) + ": skipped " + part);
      if (!report.skipped.empty()) report.summary["skipped"] = report.skipped;
      for (Table& table : report.tables) {
        if (options.per_particle && table.per_particle)
          for (std::size_t c = 0; c < table.headers.size(); ++c)
            report.summary["per_particle"][table.headers[c]] = table.columns[c];
        tables.push_back(std::move(table));
      }
      analysis[section.name] = std::move(report.summary);
      ++sections_run;
    } catch (const SectionSkipped& e) {
      skip(section.name, e.what());
    } catch (const std::invalid_argument& e) {  // the library's own check of what it can analyse
      skip(section.name, e.what());
    }
    timings[section.name] = seconds_since(clock);
  }
  analysis["skipped"] = skipped;
  analysis["warnings"] = warnings;
  analysis["timings_seconds"] = timings;
  analysis["provenance"] = provenance("analyze", seconds_since(wall_start), cpu_seconds() - cpu_start);

  defer_interrupts();  // the outputs are written whole
  if (options.output_path.empty()) std::cout << analysis.dump(2) << '\n';
  else save_json(options.output_path, analysis);
  if (!options.csv_dir.empty()) write_csv_tables(options.csv_dir, tables);
  if (!options.plots_dir.empty()) run_plot_script(analysis, options.plots_dir);
  if (!options.quiet)
    std::fprintf(stderr, "N %zu  phi %.6f  C* %.4f  rattlers %zu  %zu sections run, %zu skipped  %.2f s\n",
                 packing.size(), packing.packing_fraction(), network.backbone_coordination, network.rattlers,
                 sections_run, skipped.size(), seconds_since(wall_start));
  return 0;
}

}  // namespace hardpack::cli
