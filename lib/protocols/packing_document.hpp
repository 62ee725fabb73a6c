#pragma once
// The packing file of a run: the packing in the scene's output.length_unit, the scene as run, the
// metrics (io/packing_json.hpp's schema, data/schema/packing.schema.json), the contacts, the jamming
// certificate when it applies, and the provenance.
#include <cstddef>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/contact_network.hpp"
#include "protocols/make_packing.hpp"

namespace hardpack {

// When a run's packing gets the jamming certificate (certify/jamming_certificate.hpp): by_size, for
// finished runs of protocols that jam (PackingRun::jams) with N <= certify_by_linear_algebra_up_to,
// its linear programs up to certify_by_default_up_to; always, with the programs at any N; never.
enum class Certification { by_size, always, never };

struct PackingDocumentOptions {
  Certification certification = Certification::by_size;
  // The document's "provenance" member, asked for at each write (it holds the run's time so far).
  std::function<nlohmann::json()> provenance = [] { return nlohmann::json::object(); };
  // Called around the certificate, whose factorisations cannot poll an interrupt: the CLI lets a
  // signal during it end the process, the file on disk saying what it holds. packing_written is false
  // when the write before the certificate failed.
  std::function<void(bool packing_written)> certificate_starts;
  std::function<void()> certificate_ends;
};

// The document of a run, in memory, and the packing's contact network (for a summary line). With a
// certificate, the document of the finished packing, marked "interrupted_during":
// "jamming_certificate", goes to `before_certificate` first, which says whether it kept it (the
// packing_written of certificate_starts); the document returned is the whole one, after the
// certificate. The run's timings and the certificate's seconds go to the provenance: the metrics are
// a function of the packing, so a resumed run repeats them bit for bit.
struct RunDocument {
  nlohmann::json document;
  ContactNetwork network;
};
RunDocument packing_document(const Scene& scene, const PackingRun& run, const PackingDocumentOptions& options = {},
                             const std::function<bool(const nlohmann::json&)>& before_certificate = {});

// packing_document written atomically to `path`, the document before the certificate too; if that
// first write fails, the run goes on to the final one. Returns the contact network.
ContactNetwork write_packing_document(const std::string& path, const Scene& scene, const PackingRun& run,
                                      const PackingDocumentOptions& options = {});

// Whether write_packing_document certifies this run's packing (never one of non-spherical particles).
bool certifies(const PackingRun& run, Certification certification);

}  // namespace hardpack
