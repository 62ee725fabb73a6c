#include "analysis/packing_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/backbone_count.hpp"

namespace hardpack {

namespace {

// The tolerance the document records, and which member gave it.
std::optional<ChosenContactTolerance> recorded(const nlohmann::json& document) {
  const auto metrics = document.find("metrics");
  if (metrics == document.end() || !metrics->is_object()) return std::nullopt;
  const auto tolerance = metrics->find("contact_tolerance");
  if (tolerance != metrics->end() && tolerance->is_number() && *tolerance > 0 && *tolerance < 1)
    return ChosenContactTolerance{tolerance->get<double>(), "packing file (metrics.contact_tolerance)"};
  if (const auto pressure = recorded_reduced_pressure(document))
    return ChosenContactTolerance{contact_tolerance_for_pressure(*pressure), "packing file (1e3 / metrics.reduced_pressure)"};
  return std::nullopt;
}

}  // namespace

std::optional<double> recorded_reduced_pressure(const nlohmann::json& document) {
  const auto metrics = document.find("metrics");
  if (metrics == document.end() || !metrics->is_object()) return std::nullopt;
  const auto pressure = metrics->find("reduced_pressure");
  if (pressure != metrics->end() && pressure->is_number() && *pressure > 0) return pressure->get<double>();
  return std::nullopt;
}

std::optional<double> recorded_contact_tolerance(const nlohmann::json& document) {
  if (const auto chosen = recorded(document)) return chosen->value;
  return std::nullopt;
}

ChosenContactTolerance choose_contact_tolerance(const nlohmann::json& document, std::optional<double> given,
                                                const std::string& given_by) {
  if (given) return {*given, given_by};
  if (const auto chosen = recorded(document)) return *chosen;
  return {default_contact_tolerance, "default (the packing file records none)"};
}

nlohmann::json isostaticity_to_json(const ContactNetwork& network, int dimension, bool walled) {
  const long excess =
      excess_contacts(network.backbone_contacts + network.backbone_wall_contacts, network.isostatic_contacts);
  nlohmann::json out = {{"backbone_particles", network.backbone_particles},
                        {"backbone_contacts", network.backbone_contacts},
                        {"required", network.isostatic_contacts},
                        {"excess_contacts", excess},
                        {"backbone", backbone_stability(network.backbone_particles, excess)},
                        {"frictional_required", frictional_isostatic_contacts(network.backbone_particles, dimension)}};
  if (walled) {
    out["backbone_wall_contacts"] = network.backbone_wall_contacts;
    out["wall_share_of_required"] =
        network.isostatic_contacts > 0
            ? nlohmann::json(static_cast<double>(network.backbone_wall_contacts) / static_cast<double>(network.isostatic_contacts))
            : nlohmann::json(nullptr);
  }
  return out;
}

PackingReport report_packing(const Packing& packing, double gap_tolerance) {
  PackingReport report;
  report.network = compute_contact_network(packing, ContactNetworkOptions{gap_tolerance});
  const ContactNetwork& net = report.network;
  const auto finite_or_null = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  const int d = packing.dimension;
  report.metrics = {
      {"packing_fraction", packing.packing_fraction()},
      {"contact_tolerance", gap_tolerance},
      {"contacts", net.contacts.size()},
      {"rattlers", net.rattlers},
      {"rattler_fraction", static_cast<double>(net.rattlers) / static_cast<double>(packing.size())},
      {"coordination",
       {{"mean", net.mean_coordination},
        {"backbone", finite_or_null(net.backbone_coordination)},
        {"isostatic_value", 2.0 * degrees_of_freedom(packing.shape, d)},  // 2 d_f: 2 d for spheres
        {"frictional_isostatic_value", d + 1.0}}},
      {"isostatic", isostaticity_to_json(net, d, !packing.boundary.fully_periodic(d))}};
  if (!packing.boundary.fully_periodic(d)) report.metrics["wall_contacts"] = net.wall_contacts.size();
  report.contacts = nlohmann::json::array();
  for (const Contact& c : net.contacts) report.contacts.push_back({c.i, c.j, c.gap});
  return report;
}

}  // namespace hardpack
