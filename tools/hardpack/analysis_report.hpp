#pragma once
// What the sections of `hardpack analyze` share: the input they read and the report each returns (a
// JSON object of scalars and small arrays, plus tables for the CSV files).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/bond_order.hpp"
#include "analysis/contact_network.hpp"
#include "analysis/force_network.hpp"
#include "certify/jamming_certificate.hpp"
#include "core/packing.hpp"
#include "voronoi/radical_voronoi.hpp"

namespace hardpack::cli {

struct AnalyzeOptions {
  std::vector<std::string> input_paths;  // one, or several with --table
  std::string output_path, csv_dir, plots_dir;
  std::string table_path, table_plot_path;  // --table, --table-plot
  std::vector<std::string> only;  // sections to run; empty: all
  bool per_particle = false;      // per-particle arrays in the JSON too (they are always in the CSV files)
  bool quiet = false;
  double gap_tolerance = 0;       // 0: the packing file's contact tolerance, else the default
  int nearest = 0;                // k of the k-nearest-neighbour bond order; 0: 12 in 3D, 6 in 2D
  std::vector<int> degrees{4, 6};
  CrystalWindows crystal_windows;  // fcc-like and hcp-like classification of the local q4, q6
  std::size_t size_classes = 10;
  double rdf_range = 5;           // g(r) up to this many contact distances (capped at half the box)
  std::size_t rdf_bins = 500;
  double zr_fit_upper = 1.3;      // Z(r) power-law fit on [d, this d] (Hanifpour et al. Eq. 6: 1.3)
  std::size_t histogram_bins = 50;
  // k-Gamma fit's W_min: the smallest possible cell (equal radii), the sample's smallest cell, or a given value.
  enum class CellMinimum { smallest_possible, sample, given };
  CellMinimum k_gamma_minimum = CellMinimum::smallest_possible;
  double k_gamma_given_minimum = 0;
  int free_volume_directions = 64;  // orientational free volume: directions per particle
  std::uint64_t free_volume_seed = 1;
  // Triclinic cells: which tetrahedron corners are cells; automatic: contact corners, or all corners
  // when the packing has no corner whose three edges are contacts.
  enum class TriclinicCorners { automatic, all, contacts };
  TriclinicCorners triclinic_corners = TriclinicCorners::automatic;
  double triclinic_tolerance = 0.01;  // radians
  int subsets = 0;                    // --subsets K: K^d cubic subsets (section "subsets"); 0: that section does not run
  // Rattlers of the contacts and fabric sections (C, C*, phi_r, nu*, C(r), F): Göncü et al.'s single
  // pass by default. The isostatic count and the other sections use the iterative backbone.
  RattlerRule rattlers = RattlerRule::once;
  // Packings with walls: the inner region's distance from every wall (order, walls) and the
  // profiles' bin width (walls), both in mean diameters of the packing.
  double margin = 4;
  double profile_bin = 0.1;
  bool wall_options_given = false;  // --margin or --profile-bin: refused for a periodic packing
  // Options of the sections that assume spheres, as given: refused for a packing of another shape.
  std::vector<std::string> sphere_options_given;
};

// The jamming certificate, computed once for the sections that read it (certify, forces); empty,
// failure saying why, when the size rule leaves it out or it does not apply (overlaps).
struct SharedCertificate {
  std::optional<JammingCertificate> certificate;
  std::string failure;
};
SharedCertificate shared_certificate(const AnalyzeOptions& options, const Packing& packing, const ContactNetwork& network);

struct AnalysisInput {
  const AnalyzeOptions& options;
  const Packing& packing;
  const ContactNetwork& network;  // at the tolerance in network.gap_tolerance
  // The radical tessellation, computed once for the sections that use it (with its tetrahedra when
  // "triclinic" runs); null when none of them runs or it failed, failure saying why.
  const VoronoiResult* voronoi;
  const std::string& voronoi_failure;
  const nlohmann::json& document;        // the packing file (its metrics, its contact_forces)
  const SharedCertificate& certificate;  // run when "certify" runs, or "forces" without contact_forces
};

// The contacts with their forces for the sections that read them (forces, subsets), by the rule of
// protocols/packing_forces.hpp, from the shared certificate; source its force_source_name. Throws
// SectionSkipped saying why when there are none.
struct AnalysisForces {
  std::vector<ContactForceVector> contacts;
  std::string source;
};
AnalysisForces analysis_forces(const AnalysisInput& input);

// A CSV table, column by column. Per-particle tables also go into the JSON with --per-particle.
struct Table {
  explicit Table(std::string file_name, bool one_row_per_particle = false)
      : name(std::move(file_name)), per_particle(one_row_per_particle) {}

  std::string name;  // file name without ".csv"
  bool per_particle;
  std::vector<std::string> headers;
  std::vector<std::vector<double>> columns;

  void add(std::string header, std::vector<double> column) {
    headers.push_back(std::move(header));
    columns.push_back(std::move(column));
  }
};

struct SectionReport {
  nlohmann::json summary = nlohmann::json::object();
  std::vector<Table> tables;
  std::vector<std::string> skipped;   // "what: why" for each part left out
  std::vector<std::string> warnings;  // results to read with care, and why
};

// Thrown by a section that cannot run at all on this packing (too few particles, wrong dimension).
class SectionSkipped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The shared tessellation; throws SectionSkipped with the reason when it is not there.
const VoronoiResult& tessellation(const AnalysisInput& input);

// One function per section (analysis_<name>.cpp).
SectionReport analyze_contacts(const AnalysisInput& input);
SectionReport analyze_fabric(const AnalysisInput& input);
SectionReport analyze_radial(const AnalysisInput& input);
SectionReport analyze_order(const AnalysisInput& input);
SectionReport analyze_voronoi(const AnalysisInput& input);
SectionReport analyze_triclinic(const AnalysisInput& input);
SectionReport analyze_equation_of_state(const AnalysisInput& input);
SectionReport analyze_certify(const AnalysisInput& input);
SectionReport analyze_forces(const AnalysisInput& input);
SectionReport analyze_subsets(const AnalysisInput& input);
SectionReport analyze_walls(const AnalysisInput& input);
SectionReport analyze_shapes(const AnalysisInput& input);

// The sections that assume a periodic box (their normalisations, images or programs): skipped,
// saying so, for a packing with walls or a container.
inline constexpr const char* periodic_only_sections[] = {"fabric", "radial", "eos", "subsets"};

// --margin as a length: options.margin mean diameters of the packing.
double margin_length(const AnalysisInput& input);
// The particles a section describes: a packing with walls on its inner region (--margin from every
// wall, analysis/wall_profiles.hpp's inner_region), 1 per particle inside; a periodic one whole (empty).
std::vector<std::uint8_t> described_region(const AnalysisInput& input);

// Density histogram of the finite values on [lower, upper] in `bins` bins: {"edges", "density"}.
nlohmann::json histogram_json(const std::vector<double>& values, double lower, double upper, std::size_t bins);

template <class T>
std::vector<double> as_doubles(const std::vector<T>& values) {
  return std::vector<double>(values.begin(), values.end());
}

}  // namespace hardpack::cli
