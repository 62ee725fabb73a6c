// analyze, section "walls" (packings with walls or a container): the wall contacts and their share of
// the isostatic count, the inner region --margin from every wall, and the packing fraction and
// coordination against height (along each walled axis and a cylinder's axis) and against the
// distance from a container's axis or centre.
#include <string>

#include "analysis/wall_profiles.hpp"
#include "analysis_report.hpp"
#include "core/boundary_json.hpp"

namespace hardpack::cli {
namespace {

nlohmann::json profile_json(const Profile& profile) {
  return {{"lower", profile.lower},
          {"upper", profile.upper},
          {"packing_fraction", profile.packing_fraction},
          {"particles", profile.particles},
          {"mean_coordination", profile.mean_coordination},
          {"wall_contacts_per_particle", profile.wall_contacts}};
}

Table profile_table(const std::string& name, const Profile& profile) {
  Table table(name);
  table.add("lower", profile.lower);
  table.add("upper", profile.upper);
  table.add("packing_fraction", profile.packing_fraction);
  table.add("particles", as_doubles(profile.particles));
  table.add("mean_coordination", profile.mean_coordination);
  table.add("wall_contacts_per_particle", profile.wall_contacts);
  return table;
}

}  // namespace

double margin_length(const AnalysisInput& input) { return input.options.margin * input.packing.mean_diameter(); }

std::vector<std::uint8_t> described_region(const AnalysisInput& input) {
  if (input.packing.boundary.fully_periodic(input.packing.dimension)) return {};
  return inner_region(input.packing, margin_length(input));
}

SectionReport analyze_walls(const AnalysisInput& input) {
  const Packing& packing = input.packing;
  const ContactNetwork& network = input.network;
  const Boundary& boundary = packing.boundary;
  const int d = packing.dimension;
  if (boundary.fully_periodic(d)) throw SectionSkipped("the packing has no walls or container");
  const double mean_diameter = packing.mean_diameter();
  const double bin_width = input.options.profile_bin * mean_diameter;

  SectionReport report;
  nlohmann::json periodic = nlohmann::json::array();
  for (int a = 0; a < d; ++a) periodic.push_back(static_cast<bool>(boundary.periodic[a]));
  report.summary["periodic"] = periodic;
  if (boundary.container) report.summary["container"] = container_to_json(*boundary.container);
  report.summary["container_volume"] = boundary.container_volume(packing.box);

  nlohmann::json by_wall = nlohmann::json::object();
  Table contacts("wall_contacts");
  std::vector<double> particle, wall, gap;
  for (const ParticleWallContact& c : network.wall_contacts) {
    by_wall[wall_name(c.wall)] = by_wall.value(wall_name(c.wall), 0) + 1;
    particle.push_back(c.particle);
    wall.push_back(c.wall);
    gap.push_back(c.gap);
  }
  contacts.add("particle", particle);
  contacts.add("wall", wall);
  contacts.add("relative_gap", gap);
  const double required = static_cast<double>(network.isostatic_contacts);
  report.summary["wall_contacts"] = {
      {"total", network.wall_contacts.size()},
      {"backbone", network.backbone_wall_contacts},
      {"by_wall", by_wall},
      {"isostatic_required", network.isostatic_contacts},
      {"share_of_isostatic",
       required > 0 ? nlohmann::json(static_cast<double>(network.backbone_wall_contacts) / required) : nlohmann::json(nullptr)},
      {"free_rigid_motions", boundary.free_rigid_motions(d)}};

  const InnerRegion inner = measure_inner_region(packing, network, margin_length(input));
  report.summary["inner_region"] = {{"margin_mean_diameters", input.options.margin},
                                    {"margin", inner.margin},
                                    {"particles", inner.particles},
                                    {"volume", inner.volume},
                                    {"packing_fraction", inner.packing_fraction},
                                    {"mean_coordination", inner.mean_coordination}};
  if (inner.particles == 0) report.warnings.push_back("the inner region holds no particle: lower --margin");

  report.summary["profile_bin_mean_diameters"] = input.options.profile_bin;
  nlohmann::json heights = nlohmann::json::object();
  for (int a = 0; a < d; ++a) {
    const bool cylinder_axis = boundary.container && boundary.container->shape == Container::Shape::cylinder &&
                               boundary.container->axis == a;
    const bool sphere_axis = boundary.container && boundary.container->shape == Container::Shape::sphere && a == d - 1;
    if (!boundary.has_planar_walls(a) && !cylinder_axis && !sphere_axis) continue;
    const std::string axis(1, "xyz"[a]);
    const Profile profile = height_profile(packing, network, a, bin_width);
    heights[axis] = profile_json(profile);
    report.tables.push_back(profile_table("wall_profile_" + axis, profile));
  }
  report.summary["height_profiles"] = heights;
  if (boundary.container) {
    const Profile profile = radial_profile(packing, network, bin_width);
    report.summary["radial_profile"] = profile_json(profile);
    report.tables.push_back(profile_table("wall_profile_radial", profile));
  }
  report.tables.push_back(std::move(contacts));
  return report;
}

}  // namespace hardpack::cli
