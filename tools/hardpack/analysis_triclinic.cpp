// analyze, section "triclinic" (3D): the triclinic cells of the regular triangulation, classified by
// their relaxed angles (degrees of freedom; Martin & Bordia Sec. VI), x_0 ... x_3 against the line
// x_i = i/6, the distribution of the cells' angles, and x_i over a grid of angle tolerances for both
// corner choices (the paper fixes neither). With walls, the cells whose corner A lies in the inner
// region (--margin from every wall).
#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "analysis_report.hpp"
#include "voronoi/triclinic_cells.hpp"

namespace hardpack::cli {
namespace {

using Corners = TriclinicCellOptions::Corners;
using nlohmann::json;

constexpr const char* rule =
    "Every tetrahedron of the regular (weighted Delaunay) triangulation, each periodic one once. A corner A with the "
    "other three corners B, C, D is a cell: every corner (corners = all), or only a corner whose three edges are "
    "contacts, |AB| <= (1 + contact_tolerance) (r_A + r_B) (corners = contacts). An angle BAC, CAD or DAB is relaxed "
    "when it exceeds by more than angle_tolerance the angle at which B and C, both touching A, touch each other "
    "(pi/3 for equal spheres). A cell's type (degrees of freedom) is its number of relaxed angles, except that a cell "
    "with an angle above pi/2 + angle_tolerance (above its reference + angle_tolerance when that reference exceeds "
    "pi/2, possible for unequal spheres) is type 3 (Martin & Bordia Sec. VI: relaxed angles are bounded by pi/2, "
    "wider cells go into the fourth type). x_i is the fraction of cells of type i, against the line x_i = i/6; "
    "x_error = sqrt(x_i (1 - x_i) / cells), cells taken as independent.";

// The scan's angle tolerances, radians: 1e-3 to 0.1 in steps of 1, 2, 5 per decade.
constexpr std::array<double, 7> scan_tolerances{1e-3, 2e-3, 5e-3, 1e-2, 2e-2, 5e-2, 0.1};

// Angle histogram: 1-degree bins centred on whole degrees from 0 to 180, so that the lattice angles
// pi/3 and pi/2 are bin centres, not edges.
constexpr std::size_t angle_bins = 181;
constexpr double degree = std::numbers::pi / 180;

TriclinicCellResult triclinic_cells(const AnalysisInput& input, const VoronoiResult& voronoi, Corners corners,
                                    const std::vector<std::uint8_t>& region) {
  TriclinicCells cells({.corners = corners,
                        .angle_tolerance = input.options.triclinic_tolerance,
                        .contact_tolerance = input.network.gap_tolerance});
  return cells.compute(input.packing, voronoi, region);
}

// Total variation distance to the line, (1/2) sum |x_i - i/6|: the fraction of cells that would have
// to change type for the x_i to lie on it. NaN without cells.
double distance_to_line(const TriclinicFractions& fractions) {
  double sum = 0;
  for (int i = 0; i < 4; ++i) sum += std::abs(fractions.probability[i] - equipartition_line[i]);
  return sum / 2;
}

const char* corners_name(Corners corners) { return corners == Corners::all ? "all" : "contacts"; }

std::vector<double> all_angles(const TriclinicCellResult& result) {
  std::vector<double> angles;
  angles.reserve(3 * result.cell_angles.size());
  for (const TriclinicCellAngles& cell : result.cell_angles) angles.insert(angles.end(), cell.angle.begin(), cell.angle.end());
  return angles;
}

struct CornerChoice {
  Corners corners;
  const TriclinicCellResult& result;
};

// x_i of both corner choices at each tolerance of the grid that contact gaps cannot reach on their own.
json tolerance_scan(const AnalysisInput& input, const std::array<CornerChoice, 2>& choices, std::vector<Table>& tables) {
  const double smallest = smallest_angle_tolerance(input.network.gap_tolerance);
  std::vector<double> tolerances;
  for (double tolerance : scan_tolerances)
    if (tolerance >= smallest) tolerances.push_back(tolerance);
  json out = {{"angle_tolerances", tolerances},
              {"line", equipartition_line},
              {"distance_to_line", "(1/2) sum_i |x_i - i/6|, the fraction of cells that would have to change type"}};
  if (tolerances.size() < scan_tolerances.size())
    out["note"] = "tolerances below 4 x the contact tolerance are left out: contact gaps alone reach them";
  json closest = nullptr;
  for (const auto& [corner_choice, result] : choices) {
    const std::string corners = corners_name(corner_choice);
    json rows = {{"cells", result.cell_angles.size()}, {"x", json::array()}, {"obtuse", json::array()},
                 {"distance_to_line", json::array()}};
    Table table("triclinic_scan_" + corners);
    std::array<std::vector<double>, 4> x;
    std::vector<double> obtuse, distance;
    for (double tolerance : tolerances) {
      const TriclinicFractions fractions = triclinic_fractions(result.cell_angles, tolerance);
      for (int i = 0; i < 4; ++i) x[i].push_back(fractions.probability[i]);
      obtuse.push_back(static_cast<double>(fractions.obtuse));
      distance.push_back(distance_to_line(fractions));
      rows["x"].push_back(fractions.probability);
      rows["obtuse"].push_back(fractions.obtuse);
      rows["distance_to_line"].push_back(distance.back());
      if (fractions.cells > 0 && (closest.is_null() || distance.back() < closest["distance_to_line"].get<double>()))
        closest = {{"corners", corners}, {"angle_tolerance", tolerance}, {"distance_to_line", distance.back()},
                   {"x", fractions.probability}};
    }
    table.add("angle_tolerance", tolerances);
    for (int i = 0; i < 4; ++i) table.add("x_" + std::to_string(i), x[i]);
    table.add("obtuse", obtuse);
    table.add("distance_to_line", distance);
    tables.push_back(std::move(table));
    out[corners] = std::move(rows);
  }
  out["closest"] = closest;
  return out;
}

}  // namespace

SectionReport analyze_triclinic(const AnalysisInput& input) {
  if (input.packing.dimension != 3)
    throw SectionSkipped("triclinic cells are built from tetrahedra of a 3D packing; this one is 2D");
  const VoronoiResult& voronoi = tessellation(input);

  // Default: the contact corners, the model's cells proper; a packing without any (a gas; bcc, whose
  // tetrahedra have no corner touching all three others) falls back to all corners.
  using Choice = AnalyzeOptions::TriclinicCorners;
  const Choice choice = input.options.triclinic_corners;
  const std::vector<std::uint8_t> region = described_region(input);
  const TriclinicCellResult contacts = triclinic_cells(input, voronoi, Corners::contacts, region);
  const TriclinicCellResult all = triclinic_cells(input, voronoi, Corners::all, region);
  Corners corners = choice == Choice::all ? Corners::all : Corners::contacts;
  std::string reason = choice == Choice::automatic ? "default: contact corners" : "--triclinic-corners";
  if (choice == Choice::automatic && contacts.fractions.cells == 0) {
    corners = Corners::all;
    reason = "default: all corners, since no corner has three contacts at the contact tolerance";
  }
  const TriclinicCellResult& result = corners == Corners::all ? all : contacts;
  const TriclinicFractions& fractions = result.fractions;

  const std::vector<int> degrees{0, 1, 2, 3};
  SectionReport report;
  const double lowest_angle = -0.5 * degree, highest_angle = (angle_bins - 0.5) * degree;
  const json angles_contacts = histogram_json(all_angles(contacts), lowest_angle, highest_angle, angle_bins);
  const json angles_all = histogram_json(all_angles(all), lowest_angle, highest_angle, angle_bins);
  report.summary = {
      {"rule", rule},
      {"corners", corners_name(corners)},
      {"corners_choice", reason},
      {"angle_tolerance", input.options.triclinic_tolerance},
      {"contact_tolerance", input.network.gap_tolerance},
      {"tetrahedra", result.tetrahedra},
      {"cells", fractions.cells},
      {"degrees_of_freedom", degrees},
      {"count", fractions.count},
      {"obtuse_cells", fractions.obtuse},
      {"x", fractions.probability},
      {"x_error", fractions.probability_error},
      {"line", equipartition_line},
      {"line_form", "x_i = i/6"},
      {"distance_to_line", distance_to_line(fractions)},
      {"angle_histogram",
       {{"angles", "BAC, CAD and DAB of every cell, pooled, radians; 1-degree bins centred on whole degrees"},
        {"contacts", angles_contacts},
        {"all", angles_all}}},
  };
  if (!region.empty())
    report.summary["cells_used"] = {
        {"rule", "the corners A in the inner region: particles whose centre is at least --margin from every wall (the "
                 "walls section's inner region); tetrahedra are those of the particles and their periodic images, "
                 "none with a mirror image across a wall"},
        {"margin_mean_diameters", input.options.margin},
        {"particles", std::count(region.begin(), region.end(), 1)}};
  Table table("triclinic");
  table.add("degrees_of_freedom", as_doubles(degrees));
  table.add("count", as_doubles(std::vector<std::size_t>(fractions.count.begin(), fractions.count.end())));
  table.add("x", {fractions.probability.begin(), fractions.probability.end()});
  table.add("x_error", {fractions.probability_error.begin(), fractions.probability_error.end()});
  table.add("line_i_over_6", {equipartition_line.begin(), equipartition_line.end()});
  report.tables.push_back(std::move(table));

  Table angle_table("triclinic_angles");
  std::vector<double> centres;
  for (std::size_t k = 0; k < angle_bins; ++k) centres.push_back(k * degree);
  angle_table.add("angle", centres);
  angle_table.add("density_contacts", angles_contacts["density"].get<std::vector<double>>());
  angle_table.add("density_all", angles_all["density"].get<std::vector<double>>());
  report.tables.push_back(std::move(angle_table));

  report.summary["tolerance_scan"] = tolerance_scan(input, {{{Corners::contacts, contacts}, {Corners::all, all}}}, report.tables);
  return report;
}

}  // namespace hardpack::cli
