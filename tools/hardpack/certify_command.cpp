// hardpack certify: is this packing jammed? Force balance, collective jamming (by linear algebra where
// it decides, else the linear program) and a verdict, as JSON (stdout, or -o FILE) with a one-line
// summary on stderr.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>

#include "analysis/packing_metrics.hpp"
#include "certify/jamming_certificate.hpp"
#include "command_line.hpp"
#include "commands.hpp"
#include "core/interrupt.hpp"
#include "io/atomic_file.hpp"
#include "io/output_claim.hpp"
#include "io/packing_json.hpp"
#include "provenance.hpp"
#include "scene/scene.hpp"

namespace hardpack::cli {

namespace {

struct CertifyOptions {
  std::string packing_path, output_path, forces_path;
  std::optional<double> contact_tolerance;
  JammingCertificateOptions certificate;
  bool quiet = false;
};

CertifyOptions parse(const Arguments& args) {
  CertifyOptions o;
  JammingCertificateOptions& c = o.certificate;
  CommandLine line("certify");
  line.describe("Collective jamming by a rigidity proof or floppy motions where the linear algebra decides, else the "
                "linear program of Donev et al. The certificate goes to stdout as JSON without -o, a one-line summary "
                "to stderr.");
  line.argument({.name = "PACKING.json", .help = "the packing", .set = store(o.packing_path)});
  line.option({.name = "--output", .alias = "-o", .value = "CERTIFICATE.json", .help = "the certificate",
               .default_shown = "stdout", .set = store(o.output_path)});
  line.option({.name = "--forces", .value = "FILE.csv", .help = "the contact forces, one row per contact",
               .set = store(o.forces_path)});
  line.option({.name = "--contact-tolerance", .value = "X", .help = "relative gap of a contact",
               .default_shown = "the packing file's metrics.contact_tolerance, else the rule from its metrics.reduced_pressure, else " +
                                shown(default_contact_tolerance),
               .set = [&](const std::string& v) { o.contact_tolerance = number_value(v, positive); }});
  line.option({.name = "--displacement-bound", .value = "X", .help = "the linear program's bound D on each displacement, in mean diameters",
               .default_shown = shown(c.collective.displacement_bound),
               .set = [&](const std::string& v) { c.collective.displacement_bound = number_value(v, positive); }});
  line.option({.name = "--force-tolerance", .value = "X", .help = "largest residual per contact, in mean forces, of balanced forces",
               .default_shown = shown(c.force_tolerance),
               .set = [&](const std::string& v) { c.force_tolerance = number_value(v, positive); }});
  line.option({.name = "--objectives", .value = "K", .help = "random objectives of the linear program",
               .default_shown = std::to_string(c.collective.objectives),
               .set = [&](const std::string& v) { c.collective.objectives = static_cast<int>(integer_value(v, 1, 1000000)); }});
  line.option({.name = "--linear-programs", .help = "skip the linear algebra and solve the programs",
               .set = set_to(c.linear_algebra_first, false)});
  line.option({.name = "--quiet", .alias = "-q", .help = "no summary on stderr", .set = set_to(o.quiet, true)});
  line.parse(args);
  return o;
}


}  // namespace

int certify(const Arguments& args) {
  CertifyOptions options = parse(args);
  const OutputClaim claim({options.packing_path}, {options.output_path, options.forces_path});
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  const auto [document, packing] = load_packing_document(options.packing_path);
  const ChosenContactTolerance tolerance = choose_contact_tolerance(document, options.contact_tolerance, "--contact-tolerance");
  options.certificate.contact_tolerance = tolerance.value;

  const JammingCertificate certificate = [&] {
    try {
      return certify_jamming(packing, options.certificate);
    } catch (const std::invalid_argument& e) {  // what the certificate cannot take, e.g. deep overlaps
      throw ValidationError(options.packing_path + ": " + e.what());
    }
  }();
  nlohmann::json output = {{"format", "hardpack-jamming-certificate"}, {"version", 1},
                           {"packing", options.packing_path}, {"contact_tolerance_source", tolerance.source}};
  output.update(certificate_to_json(certificate));
  output["provenance"] = provenance(
      "certify", std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(),
      cpu_seconds() - cpu_start);
  defer_interrupts();  // the outputs are written whole
  if (options.output_path.empty()) {
    std::printf("%s\n", output.dump(1).c_str());
  } else {
    save_json(options.output_path, output);
  }
  if (!options.forces_path.empty()) write_file_atomically(options.forces_path, forces_csv(certificate));
  if (!options.quiet)
    std::fprintf(stderr, "%s: %s  (N %zu, rattlers %zu, backbone contacts %zu/%zu isostatic, unjammed %zu, "
                 "force residual/contact %.3g, %.2f s)%s%s\n",
                 options.packing_path.c_str(), certificate.verdict_text.c_str(), packing.size(),
                 certificate.network.rattlers, certificate.network.backbone_contacts,
                 certificate.network.isostatic_contacts, certificate.collective.unjammed_particles,
                 certificate.force_balance.residual_per_contact, certificate.total_seconds,
                 certificate.reason.empty() ? "" : "\n  ", certificate.reason.c_str());
  return 0;
}

}  // namespace hardpack::cli
