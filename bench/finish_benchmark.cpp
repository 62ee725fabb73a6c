// The finish benchmark (hardpack bench finish): per size, the CPU time of the LS compression to the
// default stop pressure, of the linear-programming finish from that packing (what generate runs after
// the compression), and of the jamming certificate of the result, all in one run, with the finish's
// simplex iterations and CPU time inside CLP (first program, later ones). A benchmark, not a test: the
// verdict and the contact count are printed beside the times.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "finish_benchmark.hpp"

#include "analysis/packing_metrics.hpp"
#include "certify/jamming_certificate.hpp"
#include "core/build_revision.hpp"
#include "core/cpu_time.hpp"
#include "core/number_format.hpp"
#include "jamming/sequential_lp_jamming.hpp"
#include "protocols/make_packing.hpp"
#include "markdown_rows.hpp"
#include "scene/scene.hpp"

namespace hardpack::bench {

namespace {

void print_finish_row(std::size_t count) {
  // The default scene's protocol at this size, stopped before the finish.
  const nlohmann::json scene = {{"dimension", 3}, {"particles", {{"count", count}}}, {"seed", 1},
                                {"protocol", {{"finish", "none"}}}};
  double start = thread_cpu_seconds();
  const LsResult compressed = std::get<LsResult>(make_packing(parse_scene(scene)).result);
  const double compression = thread_cpu_seconds() - start;

  start = thread_cpu_seconds();
  const SequentialLpJamming jammed = jam_by_sequential_lp(compressed.packing);
  const double finish = thread_cpu_seconds() - start;

  JammingCertificateOptions options;
  options.contact_tolerance = jammed.converged ? sequential_lp_contact_tolerance
                                               : contact_tolerance_for_pressure(compressed.reduced_pressure);
  start = thread_cpu_seconds();
  const JammingCertificate certificate = certify_jamming(jammed.packing, options);
  const double certify = thread_cpu_seconds() - start;

  print_row({std::to_string(count), format_number("%.2f", compression), format_number("%.2f", finish),
             format_number("%.2f", finish / compression), std::to_string(jammed.programs) + (jammed.converged ? "" : " (not converged)"),
             std::to_string(jammed.first_program_iterations) + ", " + format_number("%.2f", jammed.first_program_solver_seconds),
             std::to_string(jammed.warm_iterations) + ", " + format_number("%.2f", jammed.warm_solver_seconds),
             std::to_string(certificate.network.backbone_contacts) + " / " + std::to_string(certificate.network.isostatic_contacts),
             certificate.verdict_text, format_number("%.2f", certify),
             format_number("%.2f", compression + finish + certify)});
}

}  // namespace

void print_finish_benchmark(bool quick, bool large) {
  double load[3] = {0, 0, 0};
  getloadavg(load, 3);
  std::printf("hardpack %s (%s) bench finish%s%s: 3D monodisperse, the default LS protocol (growth rate 0.01 to "
              "p = 1e12), then the linear-programming finish and the certificate; one thread, CPU seconds; load "
              "average %.2f %.2f %.2f\n\n",
              HARDPACK_VERSION, build_git_revision(), quick ? " --quick" : "", large ? " --large" : "", load[0], load[1], load[2]);
  print_header({"N", "compression CPU s", "finish CPU s", "finish / compression", "programs",
                "first program: simplex iterations, CPU s", "later programs: simplex iterations, CPU s",
                "backbone contacts / isostatic", "verdict", "certificate CPU s", "total CPU s"});
  std::vector<std::size_t> counts = quick ? std::vector<std::size_t>{250, 500} : std::vector<std::size_t>{1000, 2000};
  if (large) counts.push_back(10000);
  for (const std::size_t count : counts) print_finish_row(count);
}

}  // namespace hardpack::bench
