// hardpack analyze: a packing in, its structure out (contacts, fabric, radial structure, bond order,
// Voronoi cells, triclinic cells, equation of state; for non-spherical particles the shapes section),
// as JSON, CSV tables and plots.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>

#include "analysis/contact_network.hpp"
#include "analysis/packing_metrics.hpp"
#include "analysis_output.hpp"
#include "analysis_report.hpp"
#include "analysis_summary.hpp"
#include "backbone_text.hpp"
#include "certify/jamming_certificate.hpp"
#include "command_line.hpp"
#include "commands.hpp"
#include "core/cpu_time.hpp"
#include "core/interrupt.hpp"
#include "io/atomic_file.hpp"
#include "io/output_claim.hpp"
#include "io/packing_json.hpp"
#include "protocols/packing_forces.hpp"
#include "provenance.hpp"
#include "core/number_format.hpp"
#include "scene/scene.hpp"
#include "voronoi/radical_voronoi.hpp"
#include "voronoi/triclinic_cells.hpp"

namespace hardpack::cli {

namespace {

using nlohmann::json;


struct Section {
  const char* name;
  SectionReport (*analyze)(const AnalysisInput&);
};
constexpr Section sections[] = {{"contacts", analyze_contacts}, {"fabric", analyze_fabric},
                                {"radial", analyze_radial},     {"order", analyze_order},
                                {"voronoi", analyze_voronoi},   {"triclinic", analyze_triclinic},
                                {"eos", analyze_equation_of_state},   {"certify", analyze_certify},
                                {"forces", analyze_forces},         {"subsets", analyze_subsets},
                                {"walls", analyze_walls},   {"shapes", analyze_shapes}};
// The sections that read the radical tessellation (computed once for all of them).
constexpr const char* tessellation_users[] = {"order", "voronoi", "triclinic", "subsets"};

std::string section_names() {
  std::string names;
  for (const Section& section : sections) names += (names.empty() ? "" : ", ") + std::string(section.name);
  return names;
}

bool selected(const AnalyzeOptions& options, const std::string& name);

AnalyzeOptions parse(const Arguments& args) {
  AnalyzeOptions o;
  using CellMinimum = AnalyzeOptions::CellMinimum;
  using TriclinicCorners = AnalyzeOptions::TriclinicCorners;
  const Choices<TriclinicCorners> corners = {{"all", TriclinicCorners::all}, {"contacts", TriclinicCorners::contacts}};
  std::vector<std::string> names;
  for (const Section& section : sections) names.push_back(section.name);
  std::string degrees;
  for (const int l : o.degrees) degrees += (degrees.empty() ? std::string() : ",") + std::to_string(l);
  CommandLine line("analyze");
  line.describe("The jamming certificate runs up to N = " + std::to_string(certify_by_linear_algebra_up_to) +
                " unless --only asks for it (above N = " + std::to_string(certify_by_default_up_to) +
                " by linear algebra alone, which may leave it undecided). Output: JSON (stdout without -o), CSV tables, "
                "PNG plots.");
  line.argument({.name = "PACKING.json",
                 .help = "the packing; several with --table",
                 .count = Positional::Count::one_or_more,
                 .set = [&](const std::string& v) { o.input_paths.push_back(v); }});
  line.option({.name = "--output", .alias = "-o", .value = "ANALYSIS.json", .help = "the analysis", .default_shown = "stdout",
               .set = store(o.output_path)});
  line.option({.name = "--csv", .value = "DIR", .help = "the tables, one CSV file each", .set = store(o.csv_dir)});
  line.option({.name = "--plots", .value = "DIR", .help = "PNG plots (needs python3-matplotlib)", .set = store(o.plots_dir)});
  line.option({.name = "--only", .value = "SECTION,...", .help = "the sections to run: " + section_names(),
               .default_shown = "all",
               .set = [&](const std::string& v) {
                 o.only = list_value(v);
                 for (const std::string& name : o.only)
                   if (std::find(names.begin(), names.end(), name) == names.end())
                     throw ValidationError("unknown section '" + name + "' (sections: " + section_names() + ")");
               }});
  line.option({.name = "--per-particle", .help = "per-particle arrays in the JSON too (they are always in the CSV files)",
               .set = set_to(o.per_particle, true)});
  line.option({.name = "--gap-tolerance", .value = "X", .help = "relative gap of a contact",
               .default_shown = "the packing file's metrics.contact_tolerance, else the rule from its metrics.reduced_pressure, else " +
                                shown(default_contact_tolerance),
               .set = [&](const std::string& v) { o.gap_tolerance = number_value(v, {0, 1, true, true}); }});
  line.option({.name = "--nearest", .value = "K", .help = "order: k of the k-nearest-neighbour bond order",
               .default_shown = "12 in 3D, 6 in 2D",
               .set = [&](const std::string& v) { o.nearest = static_cast<int>(integer_value(v, 1, 1000)); }});
  line.option({.name = "--degrees", .value = "L,...", .help = "order: the degrees l of q_l", .default_shown = degrees,
               .set = [&](const std::string& v) {
                 o.degrees.clear();
                 for (const std::string& l : list_value(v)) o.degrees.push_back(static_cast<int>(integer_value(l, 2, 12)));
                 if (o.degrees.empty()) throw ValidationError("needs at least one l in [2, 12]");
               }});
  const auto window = [](const std::string& v) { return number_value(v, {0, 1}); };
  line.option({.name = "--fcc-q6", .value = "Q", .help = "order: centre of the fcc-like q6 window",
               .default_shown = shown(o.crystal_windows.fcc_q6),
               .set = [&](const std::string& v) { o.crystal_windows.fcc_q6 = window(v); }});
  line.option({.name = "--hcp-q6", .value = "Q", .help = "order: centre of the hcp-like q6 window",
               .default_shown = shown(o.crystal_windows.hcp_q6),
               .set = [&](const std::string& v) { o.crystal_windows.hcp_q6 = window(v); }});
  line.option({.name = "--q6-window", .value = "X", .help = "order: half-width of the q6 windows",
               .default_shown = shown(o.crystal_windows.q6_tolerance),
               .set = [&](const std::string& v) { o.crystal_windows.q6_tolerance = window(v); }});
  line.option({.name = "--q4-window", .value = "X", .help = "order: half-width of the q4 windows of the joint criterion",
               .default_shown = shown(o.crystal_windows.q4_tolerance),
               .set = [&](const std::string& v) { o.crystal_windows.q4_tolerance = window(v); }});
  line.option({.name = "--size-classes", .value = "K", .help = "contacts: classes of particle size for P(z) by size",
               .default_shown = std::to_string(o.size_classes),
               .set = [&](const std::string& v) { o.size_classes = static_cast<std::size_t>(integer_value(v, 1, 10000)); }});
  line.option({.name = "--rdf-range", .value = "X", .help = "radial: g(r) up to X contact distances (at most half the box)",
               .default_shown = shown(o.rdf_range),
               .set = [&](const std::string& v) { o.rdf_range = number_value(v, {1, unbounded, true, false}); }});
  line.option({.name = "--rdf-bins", .value = "B", .help = "radial: bins of g(r)", .default_shown = std::to_string(o.rdf_bins),
               .set = [&](const std::string& v) { o.rdf_bins = static_cast<std::size_t>(integer_value(v, 10, 1000000)); }});
  line.option({.name = "--zr-fit-range", .value = "X",
               .help = "radial: the fit Z = Z_m + gamma (r/d - 1)^alpha on [d, X d] (> 1; Hanifpour et al. Eq. 6)",
               .default_shown = shown(o.zr_fit_upper),
               .set = [&](const std::string& v) { o.zr_fit_upper = number_value(v, {1, unbounded, true, false}); }});
  line.option({.name = "--k-gamma-minimum", .value = "cell|sample|W",
               .help = "voronoi: W_min of the k-Gamma fit: the smallest possible cell, the sample's smallest, or a volume",
               .default_shown = "cell",
               .set = [&](const std::string& v) {
                 if (v == "cell") o.k_gamma_minimum = CellMinimum::smallest_possible;
                 else if (v == "sample") o.k_gamma_minimum = CellMinimum::sample;
                 else {
                   o.k_gamma_minimum = CellMinimum::given;
                   o.k_gamma_given_minimum = number_value(v, {0, unbounded});
                 }
               }});
  line.option({.name = "--free-volume-directions", .value = "M", .help = "voronoi: directions per particle of the orientational free volume",
               .default_shown = std::to_string(o.free_volume_directions),
               .set = [&](const std::string& v) { o.free_volume_directions = static_cast<int>(integer_value(v, 1, 100000)); }});
  line.option({.name = "--free-volume-seed", .value = "S", .help = "voronoi: seed of those directions",
               .default_shown = std::to_string(o.free_volume_seed),
               .set = [&](const std::string& v) { o.free_volume_seed = static_cast<std::uint64_t>(integer_value(v, 0, 1LL << 52)); }});
  line.option({.name = "--triclinic-corners", .value = choice_placeholder(choice_names(corners)),
               .help = "triclinic: which tetrahedron corners are cells",
               .default_shown = "contacts, or all when no corner's three edges are contacts",
               .set = [&](const std::string& v) { o.triclinic_corners = choice_value(v, corners); }});
  line.option({.name = "--triclinic-tolerance", .value = "RAD", .help = "triclinic: angle tolerance, radians",
               .default_shown = shown(o.triclinic_tolerance),
               .set = [&](const std::string& v) { o.triclinic_tolerance = number_value(v, {0, 1, false, true}); }});
  const Choices<RattlerRule> rattler_rules = {{rattler_rule_name(RattlerRule::once), RattlerRule::once},
                                              {rattler_rule_name(RattlerRule::iterative), RattlerRule::iterative}};
  line.option({.name = "--rattlers", .value = choice_placeholder(choice_names(rattler_rules)),
               .help = "contacts, fabric: rattlers counted once (fewer than d + 1 contacts, Goncu et al.) or removed iteratively",
               .default_shown = rattler_rule_name(o.rattlers),
               .set = [&](const std::string& v) { o.rattlers = choice_value(v, rattler_rules); }});
  line.option({.name = "--subsets", .value = "K",
               .help = "subsets: cut the box into K^d equal boxes; phi, Z_g, Z_m, Q6 per subset and their standard deviations",
               .default_shown = "no subsets",
               .set = [&](const std::string& v) { o.subsets = static_cast<int>(integer_value(v, 2, 100)); }});
  line.option({.name = "--table", .value = "SUMMARY.csv",
               .help = "one row of scalars per packing (phi, Z, C*, phi_r, Q6, w6 half-height, Z_g, Z_m, x_i, k); the JSON then "
                       "only with -o",
               .set = store(o.table_path)});
  line.option({.name = "--table-plot", .value = "SUMMARY.png", .help = "the table's scalars against phi (needs python3-matplotlib)",
               .set = store(o.table_plot_path)});
  line.option({.name = "--margin", .value = "M",
               .help = "order, voronoi, triclinic, walls (packings with walls): the inner region, at least M mean diameters from every wall",
               .default_shown = shown(o.margin),
               .set = [&](const std::string& v) { o.margin = number_value(v, {0, unbounded}); }});
  line.option({.name = "--profile-bin", .value = "W", .help = "walls: bin width of the profiles, in mean diameters",
               .default_shown = shown(o.profile_bin),
               .set = [&](const std::string& v) { o.profile_bin = number_value(v, {0, unbounded, true, false}); }});
  line.option({.name = "--quiet", .alias = "-q", .help = "no warnings or summary on stderr", .set = set_to(o.quiet, true)});
  line.parse(args);
  // An option of a section that --only leaves out would be silently ignored.
  const std::pair<const char*, const char*> section_options[] = {
      {"--nearest", "order"}, {"--degrees", "order"}, {"--fcc-q6", "order"}, {"--hcp-q6", "order"},
      {"--q6-window", "order"}, {"--q4-window", "order"}, {"--size-classes", "contacts"}, {"--rdf-range", "radial"},
      {"--rdf-bins", "radial"}, {"--zr-fit-range", "radial"}, {"--k-gamma-minimum", "voronoi"}, {"--free-volume-directions", "voronoi"},
      {"--free-volume-seed", "voronoi"}, {"--triclinic-corners", "triclinic"}, {"--triclinic-tolerance", "triclinic"},
      {"--subsets", "subsets"}, {"--profile-bin", "walls"}};
  if (o.input_paths.size() > 1) {
    if (o.table_path.empty()) throw ValidationError("several packings: give --table SUMMARY.csv (the JSON, CSV and plots are per packing)");
    for (const char* option : {"--output", "--csv", "--plots", "--per-particle"})
      if (line.given(option))
        throw ValidationError(std::string(option) + ": does not apply to several packings (" +
                              std::to_string(o.input_paths.size()) + " given): analyse one at a time, or use --table");
  }
  if (o.subsets == 0 && std::find(o.only.begin(), o.only.end(), "subsets") != o.only.end())
    throw ValidationError("--only subsets: needs --subsets K");
  if (line.given("--table-plot") && o.table_path.empty()) throw ValidationError("--table-plot: does not apply without --table");
  for (const auto& [option, section] : section_options)
    if (line.given(option) && !selected(o, section))
      throw ValidationError(std::string(option) + ": does not apply: --only leaves out " + section);
  if (line.given("--margin") && !selected(o, "order") && !selected(o, "walls") && !selected(o, "voronoi") &&
      !selected(o, "triclinic"))
    throw ValidationError("--margin: does not apply: --only leaves out order, walls, voronoi and triclinic");
  o.wall_options_given = line.given("--margin") || line.given("--profile-bin");
  for (const auto& [option, section] : section_options)
    if (line.given(option)) o.sphere_options_given.push_back(option);
  if (line.given("--rattlers")) o.sphere_options_given.push_back("--rattlers");
  return o;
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
  if (name == "subsets" && options.subsets == 0) return false;  // runs only when --subsets asks for it
  return options.only.empty() || std::find(options.only.begin(), options.only.end(), name) != options.only.end();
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

namespace {

// A packing file read and checked: the document, the packing and its contact tolerance.
struct PackingInput {
  json document;
  Packing packing;
  ChosenContactTolerance tolerance;
};

PackingInput read_packing_input(const AnalyzeOptions& options, const std::string& path) {
  PackingInput in{load_json(path), {}, {}};
  try {
    in.packing = packing_from_json(in.document);
  } catch (const ValidationError& e) {
    throw ValidationError(path + ": not a valid hardpack packing: " + e.what());
  }
  if (options.wall_options_given && in.packing.boundary.fully_periodic(in.packing.dimension))
    throw ValidationError(path + ": --margin, --profile-bin: do not apply: the packing has no walls or container");
  if (!in.packing.shape.is_sphere()) {
    const std::string shape = std::string("shape \"") + shape_kind_name(in.packing.shape.kind) + "\"";
    if (!in.packing.boundary.fully_periodic(in.packing.dimension))
      throw ValidationError(path + ": particles of " + shape + " with walls or a container: not supported (their wall contacts are for spheres only)");
    if (!options.sphere_options_given.empty()) {
      std::string given;
      for (const std::string& option : options.sphere_options_given) given += (given.empty() ? "" : ", ") + option;
      throw ValidationError(path + ": " + given + ": do not apply: the packing's particles have " + shape +
                            ", for which only the shapes section runs");
    }
  }
  in.tolerance = choose_contact_tolerance(
      in.document, options.gap_tolerance > 0 ? std::optional<double>(options.gap_tolerance) : std::nullopt, "--gap-tolerance");
  const double tolerance = in.tolerance.value;
  if (in.packing.dimension == 3 && selected(options, "triclinic") &&
      options.triclinic_tolerance < smallest_angle_tolerance(tolerance))
    throw ValidationError(path + ": --triclinic-tolerance: must be at least " + format_number("%.3g", smallest_angle_tolerance(tolerance)) +
                          " rad (4 x the contact tolerance " + format_number("%.3g", tolerance) +
                          "), the angle change that contact gaps alone can make; got " +
                          format_number("%.3g", options.triclinic_tolerance));
  return in;
}

// One packing's analysis document; its tables are appended to `tables`.
json analyze_packing(const AnalyzeOptions& options, const std::string& path, std::vector<Table>& tables) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  std::vector<std::string> warnings;
  const std::string prefix = options.input_paths.size() > 1 ? path + ": " : "";
  const auto warn = [&](const std::string& text) {
    warnings.push_back(text);
    if (!options.quiet) std::fprintf(stderr, "hardpack analyze: warning: %s%s\n", prefix.c_str(), text.c_str());
  };

  json timings;
  auto clock = std::chrono::steady_clock::now();
  const PackingInput read = read_packing_input(options, path);
  const json& document = read.document;
  const Packing& packing = read.packing;
  const auto& [tolerance, tolerance_source] = read.tolerance;
  timings["read"] = seconds_since(clock);

  clock = std::chrono::steady_clock::now();
  json overlaps;
  if (const auto text = overlap_warning(packing, tolerance, overlaps)) warn(*text);
  const ContactNetwork network = compute_contact_network(packing, {.gap_tolerance = tolerance});
  timings["contact_network"] = seconds_since(clock);
  // One tessellation for every section that reads it; its tetrahedra only for the triclinic cells.
  RadicalVoronoi tessellator({.tetrahedra = packing.dimension == 3 && selected(options, "triclinic")});
  const VoronoiResult* voronoi = nullptr;
  std::string tessellation_failure;
  const bool walled = !packing.boundary.fully_periodic(packing.dimension);
  // Every section but "shapes" assumes spheres: a packing of another shape skips them, and their
  // tessellation and certificate.
  const bool shaped = !packing.shape.is_sphere();
  if (tessellation_needed(options) && !shaped) {
    clock = std::chrono::steady_clock::now();
    try {
      voronoi = &tessellator.compute(packing);
    } catch (const std::exception& e) {
      tessellation_failure = std::string("the radical tessellation failed: ") + e.what();
    }
    timings["tessellation"] = seconds_since(clock);
  }
  // One certificate for the sections that read it; "forces" and "subsets" read a file's own
  // contact_forces, or its overlaps, instead (protocols/packing_forces.hpp).
  SharedCertificate certificate;
  if (!shaped && (selected(options, "certify") || ((selected(options, "forces") || selected(options, "subsets")) &&
                                                         force_source(packing, document, tolerance) == ForceSource::certificate))) {
    clock = std::chrono::steady_clock::now();
    certificate = shared_certificate(options, packing, network);
    timings["certificate"] = seconds_since(clock);
  }

  json analysis = {{"format", "hardpack-analysis"},
                   {"version", 1},
                   {"input", path},
                   {"dimension", packing.dimension},
                   {"particles", packing.size()},
                   {"box", packing.box},
                   {"packing_fraction", packing.packing_fraction()},
                   {"tolerances", {{"contact_gap", tolerance}, {"contact_gap_source", tolerance_source}}},
                   {"overlaps", overlaps}};
  json skipped = json::object();
  const AnalysisInput input{options, packing, network, voronoi, tessellation_failure, document, certificate};
  std::size_t sections_run = 0;
  const auto skip = [&](const std::string& name, const std::string& reason) {
    skipped[name] = reason;
    warn(name + ": skipped: " + reason);
  };
  // One warning for all the sections a packing of another shape than spheres skips.
  const std::string sphere_only_note = std::string("assumes spheres; the packing's particles have shape \"") +
                                       shape_kind_name(packing.shape.kind) + "\" (the shapes section describes them)";
  std::string sphere_sections_skipped;
  for (const Section& section : sections) {
    if (!selected(options, section.name)) continue;
    const std::string name = section.name;
    // Only a packing with walls has a walls section, unless --only asks for it.
    if (name == "walls" && !walled && options.only.empty()) continue;
    // Only a packing of non-spherical particles has a shapes section, unless --only asks for it.
    if (name == "shapes" && !shaped && options.only.empty()) continue;
    if (shaped && name != "shapes") {
      skipped[name] = sphere_only_note;
      sphere_sections_skipped += (sphere_sections_skipped.empty() ? "" : ", ") + name;
      continue;
    }
    if (walled && std::ranges::find(periodic_only_sections, name) != std::end(periodic_only_sections)) {
      skip(name, "assumes a periodic box; the packing has walls or a container (not yet supported)");
      continue;
    }
    clock = std::chrono::steady_clock::now();
    try {
      SectionReport report = section.analyze(input);
      for (const std::string& part : report.skipped) warn(std::string(section.name) + ": skipped " + part);
      for (const std::string& text : report.warnings) warn(std::string(section.name) + ": " + text);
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
  if (!sphere_sections_skipped.empty()) warn(sphere_sections_skipped + ": skipped: " + sphere_only_note);
  analysis["skipped"] = skipped;
  analysis["warnings"] = warnings;
  analysis["timings_seconds"] = timings;
  analysis["provenance"] = provenance("analyze", seconds_since(wall_start), cpu_seconds() - cpu_start);
  if (!options.quiet)
    std::fprintf(stderr, "%sN %zu  phi %.6f  %s  rattlers %zu  %zu sections run, %zu skipped  %.2f s\n", prefix.c_str(),
                 packing.size(), packing.packing_fraction(), backbone_coordination_text(network, "C*").c_str(), network.rattlers,
                 sections_run, skipped.size(), seconds_since(wall_start));
  return analysis;
}

}  // namespace

int analyze(const Arguments& args) {
  const AnalyzeOptions options = parse(args);
  const OutputClaim claim(options.input_paths, {options.output_path, options.table_path, options.table_plot_path},
                          {options.csv_dir, options.plots_dir});
  // Every file is read and checked before any is analysed: a bad one late in the list loses nothing.
  if (options.input_paths.size() > 1)
    for (const std::string& path : options.input_paths) read_packing_input(options, path);

  std::vector<json> analyses;
  std::vector<Table> tables;
  for (const std::string& path : options.input_paths) analyses.push_back(analyze_packing(options, path, tables));

  defer_interrupts();  // the outputs are written whole
  if (!options.table_path.empty()) {
    write_file_atomically(options.table_path, summary_csv(analyses));
    if (!options.table_plot_path.empty()) plot_summary(analyses, options.table_plot_path);
    if (options.output_path.empty()) return 0;  // with --table, the JSON only when -o asks for it
  }
  const json& analysis = analyses.front();
  if (options.output_path.empty()) std::cout << analysis.dump(2) << '\n';
  else save_json(options.output_path, analysis);
  if (!options.csv_dir.empty()) write_csv_tables(options.csv_dir, tables);
  if (!options.plots_dir.empty()) run_plot_script(analysis, options.plots_dir);
  return 0;
}

}  // namespace hardpack::cli
