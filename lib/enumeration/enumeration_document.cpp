#include "enumeration/enumeration_document.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "analysis/backbone_count.hpp"
#include "analysis/packing_metrics.hpp"
#include "enumeration/classify_packings.hpp"
#include "io/output_units.hpp"
#include "io/packing_json.hpp"

namespace hardpack {

namespace {

nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json class_to_json(std::size_t index, const std::vector<std::size_t>& members, const std::vector<TrialRecord>& records) {
  const TrialRecord& representative = records[members.front()];
  if (representative.packing.is_null())
    throw std::runtime_error("the packing of trial " + std::to_string(representative.index) +
                             ", representative of a class, is missing: the shards were classified differently "
                             "(tolerance too close to the separations?)");
  const PackingInvariants& inv = representative.invariants;
  const long missing = -excess_contacts(inv.backbone_contacts, inv.isostatic_contacts);
  return {{"index", index},
          {"count", members.size()},
          {"frequency", static_cast<double>(members.size()) / static_cast<double>(records.size())},
          {"packing_fraction", inv.packing_fraction},
          {"q2", inv.q2},
          {"backbone_particles", inv.backbone_particles},
          {"rattlers", inv.rattlers},
          {"contacts", inv.backbone_contacts},
          {"isostatic_contacts", inv.isostatic_contacts},
          {"missing_contacts", missing},
          {"stability", backbone_stability(inv.backbone_particles, -missing)},
          {"representative_trial", representative.index},
          {"representative", representative.packing}};
}

}  // namespace

double default_enumeration_tolerance(const Scene& scene) { return scene.protocol == Scene::ProtocolKind::mc ? 1e-3 : 1e-6; }

nlohmann::json trial_packing_document(const EnumerationTrial& trial, LengthUnit unit) {
  const PackingReport report = report_packing(trial.packing, trial.contact_tolerance);
  nlohmann::json document = packing_to_json_in_unit(trial.packing, unit);
  document["metrics"] = report.metrics;
  document["contacts"] = report.contacts;
  return document;
}

nlohmann::json invariants_to_json(std::uint64_t trial, const PackingInvariants& inv) {
  return {{"trial", trial},
          {"packing_fraction", inv.packing_fraction},
          {"q2", inv.q2},
          {"composition", inv.composition},
          {"distances", inv.distances},
          {"rattlers", inv.rattlers},
          {"backbone_particles", inv.backbone_particles},
          {"backbone_contacts", inv.backbone_contacts},
          {"isostatic_contacts", inv.isostatic_contacts}};
}

PackingInvariants invariants_from_json(const nlohmann::json& j) {
  PackingInvariants inv;
  inv.packing_fraction = j.at("packing_fraction").get<double>();
  inv.q2 = j.at("q2").get<double>();
  inv.composition = j.at("composition").get<std::vector<std::size_t>>();
  inv.distances = j.at("distances").get<std::vector<double>>();
  inv.rattlers = j.at("rattlers").get<std::size_t>();
  inv.backbone_particles = j.at("backbone_particles").get<std::size_t>();
  inv.backbone_contacts = j.at("backbone_contacts").get<std::size_t>();
  inv.isostatic_contacts = j.at("isostatic_contacts").get<std::size_t>();
  return inv;
}

nlohmann::json enumeration_document(const EnumerationRun& run) {
  std::vector<TrialRecord> records = run.records;
  std::sort(records.begin(), records.end(), [](const TrialRecord& a, const TrialRecord& b) { return a.index < b.index; });
  std::vector<PackingInvariants> invariants;
  std::vector<std::uint64_t> indices;
  for (const TrialRecord& r : records) {
    invariants.push_back(r.invariants);
    indices.push_back(r.index);
  }
  const PackingClassification classes = classify_packings(invariants, indices, run.tolerance);

  nlohmann::json class_list = nlohmann::json::array();
  for (std::size_t c = 0; c < classes.members.size(); ++c) class_list.push_back(class_to_json(c, classes.members[c], records));
  nlohmann::json assignments = nlohmann::json::array(), trial_list = nlohmann::json::array();
  for (std::size_t k = 0; k < records.size(); ++k) {
    assignments.push_back({records[k].index, classes.class_of[k]});
    trial_list.push_back(invariants_to_json(records[k].index, records[k].invariants));
  }
  return {{"format", "hardpack-enumeration"},
          {"version", 1},
          {"scene", scene_to_json(run.scene)},
          {"trials", run.trials},
          {"trials_run", records.size()},
          {"distinct_packings", classes.members.size()},
          {"separation",
           {{"tolerance", run.tolerance},
            {"within_class", classes.within_class},
            {"between_classes", finite_or_null(classes.between_classes)},
            {"definition",
             "invariant distance = max(|delta phi| / phi, max |delta r|) over the sorted backbone pair distances r "
             "per species pair (minimum image, in smallest diameters); within_class: largest distance of a trial "
             "from its class's first member; between_classes: smallest distance between two classes' first "
             "members (null when all differ in backbone composition)"}}},
          {"classes", class_list},
          {"assignments", assignments},
          {"trial_invariants", trial_list}};
}

EnumerationRun enumeration_from_json(const nlohmann::json& document) {
  if (document.value("format", "") != "hardpack-enumeration" || document.value("version", 0) != 1)
    throw ValidationError("format: must be \"hardpack-enumeration\" version 1");
  EnumerationRun run;
  run.scene = parse_scene(document.at("scene"));
  run.trials = document.at("trials").get<std::uint64_t>();
  run.tolerance = document.at("separation").at("tolerance").get<double>();
  std::map<std::uint64_t, nlohmann::json> packings;
  for (const nlohmann::json& c : document.at("classes"))
    packings[c.at("representative_trial").get<std::uint64_t>()] = c.at("representative");
  for (const nlohmann::json& t : document.at("trial_invariants")) {
    TrialRecord record;
    record.index = t.at("trial").get<std::uint64_t>();
    record.invariants = invariants_from_json(t);
    if (const auto found = packings.find(record.index); found != packings.end()) record.packing = found->second;
    run.records.push_back(std::move(record));
  }
  return run;
}

nlohmann::json merge_enumerations(const std::vector<nlohmann::json>& documents, const std::vector<std::string>& names) {
  if (documents.empty()) throw ValidationError("nothing to merge");
  EnumerationRun merged;
  std::map<std::uint64_t, std::string> owner;  // trial -> file holding it
  for (std::size_t f = 0; f < documents.size(); ++f) {
    EnumerationRun part;
    try {
      part = enumeration_from_json(documents[f]);
    } catch (const nlohmann::json::exception& e) {
      throw ValidationError(names[f] + ": " + e.what());
    } catch (const ValidationError& e) {
      throw ValidationError(names[f] + ": " + e.what());
    }
    if (f == 0) {
      merged.scene = part.scene;
      merged.trials = part.trials;
      merged.tolerance = part.tolerance;
    } else if (documents[f].at("scene") != documents[0].at("scene")) {
      throw ValidationError(names[f] + ": its scene differs from that of " + names[0] + ": only shards of one scene merge");
    } else if (part.trials != merged.trials || part.tolerance != merged.tolerance) {
      throw ValidationError(names[f] + ": its trial count or tolerance differs from that of " + names[0]);
    }
    for (TrialRecord& r : part.records) {
      if (const auto [at, inserted] = owner.emplace(r.index, names[f]); !inserted)
        throw ValidationError(names[f] + " and " + at->second + " both hold trial " + std::to_string(r.index) +
                              ": shards must not overlap");
      merged.records.push_back(std::move(r));
    }
  }
  return enumeration_document(merged);
}

std::string enumeration_csv(const nlohmann::json& document) {
  std::ostringstream out;
  out.precision(17);
  out << "class,count,frequency,packing_fraction,q2,backbone_particles,rattlers,contacts,isostatic_contacts,"
         "missing_contacts,stability,representative_trial\n";
  for (const nlohmann::json& c : document.at("classes"))
    out << c.at("index") << ',' << c.at("count") << ',' << c.at("frequency").get<double>() << ','
        << c.at("packing_fraction").get<double>() << ',' << c.at("q2").get<double>() << ',' << c.at("backbone_particles")
        << ',' << c.at("rattlers") << ',' << c.at("contacts") << ',' << c.at("isostatic_contacts") << ','
        << c.at("missing_contacts") << ',' << c.at("stability").get<std::string>() << ',' << c.at("representative_trial")
        << '\n';
  return out.str();
}

}  // namespace hardpack
