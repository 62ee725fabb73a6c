#include "protocols/packing_document.hpp"

#include <cstdio>
#include <stdexcept>

#include "analysis/packing_metrics.hpp"
#include "certify/jamming_certificate.hpp"
#include "io/output_units.hpp"
#include "io/packing_json.hpp"

namespace hardpack {

bool certifies(const PackingRun& run, Certification certification) {
  // The certificate's programs are written for spheres.
  if (!run.interrupted_during.empty() || certification == Certification::never || !run.packing().shape.is_sphere())
    return false;
  return certification == Certification::always ||
         (run.jams && run.packing().size() <= certify_by_linear_algebra_up_to);
}

RunDocument packing_document(const Scene& scene, const PackingRun& run, const PackingDocumentOptions& options,
                             const std::function<bool(const nlohmann::json&)>& before_certificate) {
  const Packing& packing = run.packing();
  PackingReport report = report_packing(packing, run.contact_tolerance());
  report.metrics.update(run.metrics);
  nlohmann::json document = packing_to_json_in_unit(packing, scene.output.length_unit);
  document["scene"] = scene_to_json(scene);
  document.update(run.members);
  nlohmann::json certify_seconds;
  const auto stage = [&](const std::string& phase) {
    document["metrics"] = report.metrics;
    document["contacts"] = report.contacts;
    document["interrupted"] = !phase.empty();
    if (phase.empty()) document.erase("interrupted_during");
    else document["interrupted_during"] = phase;
    document["provenance"] = options.provenance();
    document["provenance"].update(run.timings);
    if (!certify_seconds.is_null()) document["provenance"]["certify_seconds"] = certify_seconds;
  };
  if (!certifies(run, options.certification)) {
    stage(run.interrupted_during);
    return {std::move(document), std::move(report.network)};
  }
  stage("jamming_certificate");
  const bool kept = before_certificate ? before_certificate(document) : false;
  if (options.certificate_starts) options.certificate_starts(kept);
  JammingCertificateOptions certificate_options;
  certificate_options.contact_tolerance = run.contact_tolerance();
  certificate_options.linear_programs =
      options.certification == Certification::always || packing.size() <= certify_by_default_up_to;
  nlohmann::json certificate = certificate_to_json(certify_jamming(packing, certificate_options));
  certify_seconds = certificate["seconds"];
  certificate.erase("seconds");
  if (options.certificate_ends) options.certificate_ends();
  report.metrics["jamming_certificate"] = certificate;
  stage("");
  return {std::move(document), std::move(report.network)};
}

ContactNetwork write_packing_document(const std::string& path, const Scene& scene, const PackingRun& run,
                                      const PackingDocumentOptions& options) {
  RunDocument written = packing_document(scene, run, options, [&](const nlohmann::json& before) {
    try {
      save_json(path, before);
      return true;
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "hardpack: %s\n", e.what());
      return false;
    }
  });
  save_json(path, written.document);
  return std::move(written.network);
}

}  // namespace hardpack
