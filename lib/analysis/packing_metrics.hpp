#pragma once
// The "metrics" and "contacts" members of a packing file: what a generator reports about its packing.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/contact_network.hpp"
#include "core/packing.hpp"

namespace hardpack {

// The reduced pressure p = PV/(NkT) a packing document records (metrics.reduced_pressure, > 0);
// empty when it has none.
std::optional<double> recorded_reduced_pressure(const nlohmann::json& document);

// The contact tolerance a packing document records: its metrics.contact_tolerance (in (0, 1)), else
// contact_tolerance_for_pressure (core/contact_tolerances.hpp) of its metrics.reduced_pressure; empty
// when it has neither.
std::optional<double> recorded_contact_tolerance(const nlohmann::json& document);

// The contact tolerance to analyse a packing document with, and where it came from: the one the
// user gave (`given`, named by `given_by`), else the recorded one, else default_contact_tolerance.
// Every command that reads a packing file (analyze, certify, render) takes its tolerance from here.
struct ChosenContactTolerance {
  double value;
  std::string source;
};
ChosenContactTolerance choose_contact_tolerance(const nlohmann::json& document, std::optional<double> given,
                                                const std::string& given_by);

struct PackingReport {
  nlohmann::json metrics;   // packing_fraction, contacts, rattlers, coordination, isostatic, ...
  nlohmann::json contacts;  // [[i, j, gap], ...]
  ContactNetwork network;
};

// The "isostatic" object of packing metrics and analyze's contacts section (analysis/backbone_count.hpp):
// backbone_particles N', backbone_contacts, required (ContactNetwork::isostatic_contacts: d (N' - 1)
// + 1 in a periodic box), excess_contacts (backbone contacts, and wall contacts, - required),
// backbone ("hyperstatic", "isostatic", "hypostatic", "unjammed") and frictional_required (N' (d + 1)
// / 2, the Z = d + 1 reference). With walls also backbone_wall_contacts and wall_share_of_required
// (their share of the required count).
nlohmann::json isostaticity_to_json(const ContactNetwork& network, int dimension, bool walled);

PackingReport report_packing(const Packing& packing, double gap_tolerance);

}  // namespace hardpack
