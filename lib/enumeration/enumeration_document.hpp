#pragma once
// The enumeration result file (format "hardpack-enumeration", version 1): the scene, every trial's
// invariants and class, the distinct packings with a representative each, and the two separations
// that show whether the tolerance is safe (within-class spread << tolerance << between-class gap).
// Each trial's invariants are kept so that shard files merge into exactly the unsharded result.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "enumeration/enumeration_trials.hpp"
#include "enumeration/packing_invariants.hpp"
#include "scene/scene.hpp"

namespace hardpack {

// Default tolerance on invariant_distance: 1e-6 for LS (6 disks at p = 1e12: spread within a class
// 2e-10, gap between classes 0.2) and soft (onsets shrunk to contact: gaps ~1e-8), 1e-3 for MC, whose packings after 1e4-1e5 iterations are not yet
// jammed (spread ~1e-3): the reported separations say whether a run resolves its classes.
double default_enumeration_tolerance(const Scene& scene);

struct TrialRecord {
  std::uint64_t index = 0;
  PackingInvariants invariants;
  nlohmann::json packing;  // packing document with metrics and contacts; may be null except for representatives
};

// The packing document of a trial: its packing in the scene's output.length_unit (io/output_units.hpp),
// "metrics" and "contacts" (report_packing; dimensionless). The invariants keep their own unit.
nlohmann::json trial_packing_document(const EnumerationTrial& trial, LengthUnit unit);

struct EnumerationRun {
  Scene scene;
  std::uint64_t trials = 0;  // K requested (a shard holds a subset)
  double tolerance = 0;
  std::vector<TrialRecord> records;  // any order
};

// Classifies and builds the document (no "shard" or "provenance": callers add them). A class's
// representative is its lowest-numbered trial; throws std::runtime_error when its packing is absent.
nlohmann::json enumeration_document(const EnumerationRun& run);

// Reads the trial records of an enumeration document (packings of the representatives only).
EnumerationRun enumeration_from_json(const nlohmann::json& document);

// Merges shard results: same scene, K and tolerance, disjoint trials; else ValidationError naming the
// problem. The result equals the document of one run over all the shards' trials.
nlohmann::json merge_enumerations(const std::vector<nlohmann::json>& documents, const std::vector<std::string>& names);

// One row per class: index, count, frequency, phi, q2, N', rattlers, contacts, required, missing,
// stability (isostatic, hypostatic, hyperstatic, or unjammed when all are rattlers), representative.
std::string enumeration_csv(const nlohmann::json& document);

nlohmann::json invariants_to_json(std::uint64_t trial, const PackingInvariants& invariants);
PackingInvariants invariants_from_json(const nlohmann::json& document);

}  // namespace hardpack
