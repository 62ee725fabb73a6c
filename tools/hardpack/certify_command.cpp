// hardpack certify: is this packing jammed? Force balance, collective jamming (by linear algebra where
// it decides, else the linear program) and a verdict, as JSON (stdout, or -o FILE) with a one-line
// summary on stderr.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>

#include "analysis/packing_metrics.hpp"
#include "certify/jamming_certificate.hpp"
#include "commands.hpp"
#include "io/atomic_file.hpp"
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

double positive_number(const std::string& text, const char* option) {
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(text, &used);
  } catch (const std::exception&) {
  }
  if (used != text.size() || !(x > 0) || !std::isfinite(x))
    throw ValidationError(std::string(option) + ": must be a positive number, got " + text);
  return x;
}

CertifyOptions parse(const Arguments& args) {
  CertifyOptions o;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    auto number = [&](const char* name) { return positive_number(option_value(args, k, name), name); };
    if (a == "-o" || a == "--output") o.output_path = option_value(args, k, "-o");
    else if (a == "--forces") o.forces_path = option_value(args, k, "--forces");
    else if (a == "--contact-tolerance") o.contact_tolerance = number("--contact-tolerance");
    else if (a == "--displacement-bound") o.certificate.collective.displacement_bound = number("--displacement-bound");
    else if (a == "--force-tolerance") o.certificate.force_tolerance = number("--force-tolerance");
    else if (a == "--objectives") o.certificate.collective.objectives = static_cast<int>(number("--objectives"));
    else if (a == "--linear-programs") o.certificate.linear_algebra_first = false;
    else if (a == "--quiet" || a == "-q") o.quiet = true;
    else if (!a.empty() && a[0] == '-') throw ValidationError("unknown option " + a);
    else if (o.packing_path.empty()) o.packing_path = a;
    else throw ValidationError("unexpected argument " + a);
  }
  if (o.packing_path.empty()) throw ValidationError("a PACKING.json is required");
  return o;
}

// The contact tolerance: the option, else the one the packing file was analysed with, else the rule
// from its reduced pressure.
double contact_tolerance(const CertifyOptions& options, const nlohmann::json& document) {
  if (options.contact_tolerance) return *options.contact_tolerance;
  if (const std::optional<double> recorded = recorded_contact_tolerance(document)) return *recorded;
  throw ValidationError(options.packing_path +
                        ": no metrics.contact_tolerance or metrics.reduced_pressure: give --contact-tolerance");
}

}  // namespace

int certify(const Arguments& args) {
  CertifyOptions options = parse(args);
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  const nlohmann::json document = load_json(options.packing_path);
  const Packing packing = [&] {
    try {
      return packing_from_json(document);
    } catch (const ValidationError& e) {
      throw ValidationError(options.packing_path + ": " + e.what());
    }
  }();
  options.certificate.contact_tolerance = contact_tolerance(options, document);

  const JammingCertificate certificate = [&] {
    try {
      return certify_jamming(packing, options.certificate);
    } catch (const std::invalid_argument& e) {  // what the certificate cannot take, e.g. deep overlaps
      throw ValidationError(options.packing_path + ": " + e.what());
    }
  }();
  nlohmann::json output = {{"format", "hardpack-jamming-certificate"}, {"version", 1},
                           {"packing", options.packing_path}};
  output.update(certificate_to_json(certificate));
  output["provenance"] = provenance(
      "certify", std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(),
      cpu_seconds() - cpu_start);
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
