// analyze, section "certify": the jamming certificate (certify/jamming_certificate.hpp) at the
// analysis' contact tolerance, as `hardpack certify` gives it.
#include <algorithm>
#include <string>

#include "analysis_report.hpp"
#include "certify/jamming_certificate.hpp"

namespace hardpack::cli {

SectionReport analyze_certify(const AnalysisInput& input) {
  const std::vector<std::string>& only = input.options.only;
  const bool asked = std::find(only.begin(), only.end(), "certify") != only.end();
  if (!asked && input.packing.size() > certify_by_linear_algebra_up_to)
    throw SectionSkipped("N > " + std::to_string(certify_by_linear_algebra_up_to) +
                         ": the certificate takes minutes at this size; ask for it with --only certify");
  JammingCertificateOptions options;
  options.contact_tolerance = input.network.gap_tolerance;
  // Between the two sizes, the linear algebra alone: what it cannot decide is "undecided".
  options.linear_programs = asked || input.packing.size() <= certify_by_default_up_to;
  SectionReport report;
  report.summary = certificate_to_json(certify_jamming(input.packing, options));
  return report;
}

}  // namespace hardpack::cli
