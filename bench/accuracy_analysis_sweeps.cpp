// The sweeps that analyse given packings: Voronoi kernel and contact tolerance.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "accuracy_runs.hpp"
#include "accuracy_sweeps.hpp"
#include "core/parallel_jobs.hpp"
#include "voronoi/radical_voronoi.hpp"

namespace hardpack::bench {

namespace {

using nlohmann::json;

std::string tolerance_key(int exponent) {
  char text[16];
  std::snprintf(text, sizeof text, "1e%d", exponent);
  return text;
}

}  // namespace

SweepTable sweep_voronoi_kernel(const SeededPackings& seeded, unsigned threads) {
  struct KernelComparison {
    RunTime inexact, exact;
    double largest_relative_difference = 0;
  };
  const std::vector<KernelComparison> comparisons =
      parallel_results<KernelComparison>(seeded.packings.size(), threads, [&](std::size_t k) {
        const Packing& packing = seeded.packings[k];
        RadicalVoronoi inexact({.kernel = VoronoiOptions::Kernel::inexact});
        RadicalVoronoi exact({.kernel = VoronoiOptions::Kernel::exact});
        KernelComparison c;
        c.inexact = time_of([&] { inexact.compute(packing); });
        c.exact = time_of([&] { exact.compute(packing); });
        for (std::size_t i = 0; i < packing.size(); ++i) {
          const double w = exact.result().volume[i];
          c.largest_relative_difference =
              std::max(c.largest_relative_difference, std::abs(inexact.result().volume[i] - w) / w);
        }
        return c;
      });
  SweepTable t;
  t.name = "voronoi_kernel";
  t.title = "Radical Voronoi kernel (" + seeded.label + " packings)";
  t.note = std::to_string(comparisons.size()) +
           " packings; largest relative difference: max over particles of |W_Epick - W_Epeck| / W_Epeck, "
           "mean over packings (largest: in the row).";
  t.columns = {{"kernel", "kernel", ""},
               {"cpu_seconds", "CPU s", "%.3g"},
               {"largest_relative_difference", "largest rel. volume difference", "%.1e"},
               {"largest", "largest over packings", "%.1e"}};
  double largest = 0;
  for (const KernelComparison& c : comparisons) largest = std::max(largest, c.largest_relative_difference);
  t.rows.push_back({{"kernel", "CGAL Epick"}, {"cpu_seconds", statistic_over(comparisons, [](const KernelComparison& c) { return c.inexact.cpu_seconds; })}});
  t.rows.push_back({{"kernel", "CGAL Epeck"},
                    {"cpu_seconds", statistic_over(comparisons, [](const KernelComparison& c) { return c.exact.cpu_seconds; })},
                    {"largest_relative_difference",
                     statistic_over(comparisons, [](const KernelComparison& c) { return c.largest_relative_difference; })},
                    {"largest", largest}});
  return t;
}

std::vector<SweepTable> sweep_contact_tolerance(const std::vector<SeededPackings>& settings) {
  constexpr int first_exponent = -12, last_exponent = -2;
  SweepTable coordination, rattlers;
  coordination.name = "contact_tolerance_coordination";
  coordination.title = "Backbone coordination Z' against the contact gap tolerance";
  rattlers.name = "contact_tolerance_rattlers";
  rattlers.title = "Rattler fraction against the contact gap tolerance";
  const std::string note = "Rows: the stop-pressure sweep's packings; columns: relative gap tolerance; "
                           "generate's tolerance for a run is 1e3/p in [1e-12, 1e-3].";
  coordination.note = rattlers.note = note;
  coordination.columns = rattlers.columns = {{"setting", "packings", ""}};
  coordination.plot = {{"kind", "tolerance"}, {"ylabel", "backbone coordination Z'"}, {"reference", 6}, {"reference_label", "isostatic, 2d"}};
  rattlers.plot = {{"kind", "tolerance"}, {"ylabel", "rattler fraction"}};
  for (int e = first_exponent; e <= last_exponent; ++e) {
    coordination.columns.push_back({tolerance_key(e), tolerance_key(e), "%.3f"});
    rattlers.columns.push_back({tolerance_key(e), tolerance_key(e), "%.4f"});
  }
  for (const SeededPackings& s : settings) {
    json z_row = {{"setting", s.label}}, rattler_row = {{"setting", s.label}};
    for (int e = first_exponent; e <= last_exponent; ++e) {
      std::vector<ContactNetwork> networks;
      for (const Packing& p : s.packings) networks.push_back(compute_contact_network(p, {std::pow(10.0, e)}));
      z_row[tolerance_key(e)] = statistic_over(networks, [](const ContactNetwork& n) { return n.backbone_coordination; });
      rattler_row[tolerance_key(e)] = statistic_over(networks, [&](const ContactNetwork& n) {
        return static_cast<double>(n.rattlers) / static_cast<double>(n.rattler.size());
      });
    }
    coordination.rows.push_back(z_row);
    rattlers.rows.push_back(rattler_row);
  }
  return {coordination, rattlers};
}

}  // namespace hardpack::bench
