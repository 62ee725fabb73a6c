// hardpack.analysis: Contacts, Fabric, RadialDistribution, ModifiedRadialDistribution, BondOrder,
// Hexatic (this file), Voronoi, Triclinic (voronoi_binding.cpp) and ForceNetwork
// (force_network_binding.cpp), each on the library's compute().
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "analysis/bond_order.hpp"
#include "analysis/coordination_statistics.hpp"
#include "analysis/fabric.hpp"
#include "analysis/fabric_size_factor.hpp"
#include "analysis/modified_radial_distribution.hpp"
#include "analysis/packing_metrics.hpp"
#include "analysis/radial_distribution.hpp"
#include "analysis_binding.hpp"
#include "array_views.hpp"
#include "json_conversion.hpp"
#include "voronoi/radical_voronoi.hpp"
#include "voronoi/voronoi_neighbours.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace hardpack::python {
namespace {

struct Contacts : AnalysisResults {
  std::optional<double> tolerance;
  CoordinationStatisticsOptions options;
};

struct ContactsResult {
  ContactNetwork network;
  CoordinationStatistics statistics;
};

py::dict contacts_results(const Contacts& self, const PythonPacking& packing) {
  const ChosenContactTolerance tolerance = packing.contact_tolerance(self.tolerance);
  ContactsResult computed;
  {
    py::gil_scoped_release release;
    computed.network = compute_contact_network(packing.packing, {.gap_tolerance = tolerance.value});
    computed.statistics = compute_coordination_statistics(packing.packing, computed.network, self.options);
  }
  const SharedResult<ContactsResult> r(std::move(computed));
  const CoordinationStatistics& s = r->statistics;
  py::dict out("tolerance"_a = tolerance.value, "tolerance_source"_a = tolerance.source,
               "contacts"_a = contact_pairs(r->network.contacts, r.owner()),
               "gaps"_a = contact_gaps(r->network.contacts, r.owner()), "coordination"_a = r.view(r->network.coordination),
               "rattler_rule"_a = rattler_rule_name(s.rattler_rule), "rattler"_a = r.flags(s.rattler),
               "backbone_contacts"_a = r.view(s.backbone_contacts), "particles"_a = s.particles,
               "rattlers"_a = s.particles - s.backbone_particles, "contact_ends_M"_a = s.contact_ends,
               "backbone_contact_ends_M4"_a = s.backbone_contact_ends, "backbone_particles_N4"_a = s.backbone_particles,
               "C_r"_a = s.all_contacts_coordination, "C"_a = s.coordination, "C_star"_a = s.backbone_coordination,
               "rattler_fraction"_a = s.rattler_fraction, "nu"_a = s.packing_fraction,
               "nu_star"_a = s.backbone_packing_fraction, "nu_r"_a = s.rattler_packing_fraction,
               "isostatic"_a = python_from_json(isostaticity_to_json(r->network, packing.packing.dimension, !packing.packing.boundary.fully_periodic(packing.packing.dimension))),
               "P_z"_a = r.view(s.contact_distribution), "P_z_backbone"_a = r.view(s.backbone_contact_distribution),
               "class_radius_lower"_a = r.view(s.class_lower), "class_radius_upper"_a = r.view(s.class_upper),
               "class_count"_a = r.view(s.class_count), "class_C"_a = r.view(s.class_coordination),
               "class_C_star"_a = r.view(s.class_backbone_coordination),
               "class_rattler_fraction"_a = r.view(s.class_rattler_fraction));
  if (packing.packing.dimension == 3) {  // Göncü et al. Eqs. 5-6
    out["c_s_C"] = s.compacity;
    out["c_s_C_star"] = s.backbone_compacity;
    out["class_r_over_mean_r"] = r.view(s.class_mean_relative_radius);
    out["class_C_predicted"] = r.view(s.class_predicted_coordination);
    out["class_C_star_predicted"] = r.view(s.class_predicted_backbone_coordination);
    out["class_compacity"] = r.view(s.class_compacity);
    out["class_compacity_star"] = r.view(s.class_backbone_compacity);
  }
  return out;
}

struct FabricAnalysis : AnalysisResults {
  std::optional<double> tolerance;
  RattlerRule rattlers = RattlerRule::once;
};

py::dict fabric_results(const FabricAnalysis& self, const PythonPacking& packing) {
  const Packing& p = packing.packing;
  require_periodic(p, "Fabric");
  const ChosenContactTolerance tolerance = packing.contact_tolerance(self.tolerance);
  const ContactNetwork network = compute_contact_network(p, {.gap_tolerance = tolerance.value});
  const RattlerClassification rattlers = classify_rattlers(p, network, self.rattlers);
  const SharedResult<Fabric> f(compute_fabric(p, network, {.rattlers = &rattlers}));
  const SharedResult<std::vector<std::uint8_t>> rattler(std::vector<std::uint8_t>(rattlers.rattler));
  const py::ssize_t d = p.dimension;
  py::dict out("tolerance"_a = tolerance.value, "rattler_rule"_a = rattler_rule_name(rattlers.rule),
               "rattler"_a = rattler.flags(*rattler),
               "number_fabric"_a = f.view(f->number_tensor, {d, d}), "volume_fabric"_a = f.view(f->volume_tensor, {d, d}),
               "number_fabric_eigenvalues"_a = f.view(f->eigenvalues), "trace_F"_a = f->number_trace,
               "trace_F_V"_a = f->volume_trace, "contact_ends"_a = f->contact_ends,
               "mean_coordination"_a = f->mean_coordination, "packing_fraction"_a = f->packing_fraction,
               "size_factor"_a = f->size_factor);
  if (p.dimension == 3) {  // Göncü et al. Eqs. 8-9, over every particle's radius
    out["g3_definition"] = g3_definition(p.radii);
    out["g3_moments"] = g3_moments(p.radii);
  }
  return out;
}

struct Radial : AnalysisResults {
  RadialDistributionOptions options;
};

py::dict radial_results(const Radial& self, const PythonPacking& packing) {
  require_periodic(packing.packing, "RadialDistribution");
  RadialDistribution computed;
  {
    py::gil_scoped_release release;
    computed = compute_radial_distribution(packing.packing, self.options);
  }
  const SharedResult<RadialDistribution> r(std::move(computed));
  return py::dict("contact_distance"_a = r->contact_distance, "edges"_a = r.view(r->edges), "r"_a = r.view(r->centres),
                  "counts"_a = r.view(r->counts), "g"_a = r.view(r->g), "Z"_a = r.view(r->coordination),
                  "dZ_dr"_a = r.view(r->coordination_density),
                  "fit"_a = py::dict("Z_m"_a = r->fit.z_m, "gamma"_a = r->fit.gamma, "alpha"_a = r->fit.alpha,
                                     "rms_residual"_a = r->fit.rms_residual));
}

struct ModifiedRadial : AnalysisResults {
  ModifiedRadialDistributionOptions options;
};

py::dict modified_radial_results(const ModifiedRadial& self, const PythonPacking& packing) {
  require_periodic(packing.packing, "ModifiedRadialDistribution");
  const SharedResult<ModifiedRadialDistribution> r(compute_modified_radial_distribution(packing.packing, self.options));
  return py::dict("R"_a = r->radius, "Delta"_a = r.view(r->delta), "g_z"_a = r.view(r->g_z), "Z_g"_a = r->z_g,
                  "Delta_g"_a = r->delta_g);
}

// Bond neighbours: "contacts" at the tolerance, the k "nearest", or "voronoi" (weighted by facet area).
struct Neighbours {
  std::string kind;
  int k;
  std::optional<double> tolerance;
};

Neighbours neighbours_named(const std::string& kind, int k, std::optional<double> tolerance) {
  choice_named<int>("neighbours", kind, {{"contacts", 0}, {"nearest", 0}, {"voronoi", 0}});
  if (k < 1) throw ValidationError("k: must be >= 1, got " + std::to_string(k));
  return {kind, k, tolerance};
}

WeightedNeighbourList neighbour_list(const Neighbours& n, const PythonPacking& packing) {
  if (n.kind == "contacts")
    return contact_neighbours(compute_contact_network(packing.packing, {.gap_tolerance = packing.contact_tolerance(n.tolerance).value}));
  if (n.kind == "nearest") return nearest_neighbours(packing.packing, n.k);
  RadicalVoronoi tessellation;
  return voronoi_neighbours(packing.packing, tessellation.compute(packing.packing));
}

struct Steinhardt : AnalysisResults {
  Neighbours neighbours;
  BondOrderOptions options;
};

// (degrees, N) from the per-degree vectors: a copy, read-only like the views.
py::array stacked(const std::vector<std::vector<double>>& rows, std::size_t columns) {
  std::vector<double> values;
  for (const std::vector<double>& row : rows) values.insert(values.end(), row.begin(), row.end());
  return readonly_copy(values.data(), {static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(columns)});
}

py::dict bond_order_results(const Steinhardt& self, const PythonPacking& packing) {
  if (packing.packing.dimension != 3) throw ValidationError("BondOrder: Steinhardt order is for 3D packings; use Hexatic in 2D");
  BondOrder order;
  {
    py::gil_scoped_release release;
    order = compute_bond_order(packing.packing, neighbour_list(self.neighbours, packing), self.options);
  }
  const SharedResult<BondOrder> r(std::move(order));
  return py::dict("neighbours"_a = self.neighbours.kind, "degrees"_a = r->degrees, "q"_a = stacked(r->q, packing.packing.size()),
                  "w"_a = stacked(r->w, packing.packing.size()), "global_q"_a = r.view(r->global_q),
                  "global_w"_a = r.view(r->global_w), "fcc_fraction"_a = r->fcc_fraction, "hcp_fraction"_a = r->hcp_fraction,
                  "fcc_fraction_joint"_a = r->fcc_fraction_joint, "hcp_fraction_joint"_a = r->hcp_fraction_joint,
                  "w6_half_point"_a = r->w6_half_point);
}

struct Hexatic : AnalysisResults {
  Neighbours neighbours;
  HexaticOptions options;
};

py::dict hexatic_results(const Hexatic& self, const PythonPacking& packing) {
  if (packing.packing.dimension != 2) throw ValidationError("Hexatic: psi_n is for 2D packings; use BondOrder in 3D");
  const SharedResult<HexaticOrder> r(compute_hexatic_order(packing.packing, neighbour_list(self.neighbours, packing), self.options));
  return py::dict("neighbours"_a = self.neighbours.kind, "symmetry"_a = self.options.symmetry, "local"_a = r.view(r->local),
                  "global_psi"_a = r->global);
}

}  // namespace

void bind_analysis(py::module_& a) {
  bind_analysis_results(a);
  const CoordinationStatisticsOptions coordination;
  bind_computation<Contacts>(a, "Contacts", R"(Contact network and coordination (Göncü, Durán and Luding 2010): docs/python.md.)",
                             &contacts_results)
      .def(py::init([](std::optional<double> tolerance, const std::string& rattlers, std::size_t size_classes) {
             Contacts c;
             c.tolerance = tolerance;
             c.options.rattlers = rattler_rule_named(rattlers);
             c.options.size_classes = size_classes;
             return c;
           }),
           "tolerance"_a = py::none(), "rattlers"_a = rattler_rule_name(coordination.rattlers),
           "size_classes"_a = coordination.size_classes);
  bind_computation<FabricAnalysis>(a, "Fabric", "Number and volume fabric tensors of the contact normals.", &fabric_results)
      .def(py::init([](std::optional<double> tolerance, const std::string& rattlers) {
             FabricAnalysis f;
             f.tolerance = tolerance;
             f.rattlers = rattler_rule_named(rattlers);
             return f;
           }),
           "tolerance"_a = py::none(), "rattlers"_a = rattler_rule_name(RattlerRule::once));
  const RadialDistributionOptions radial;
  bind_computation<Radial>(a, "RadialDistribution", "g(r), Z(r), dZ/dr and the power-law fit of Z above contact.", &radial_results)
      .def(py::init([](const std::string& distance, double r_max, std::size_t bins, double fit_upper, std::size_t fit_points) {
             Radial r;
             r.options = {.distance = choice_named<PairDistance>("distance", distance,
                                                                  {{"contact", PairDistance::contact}, {"absolute", PairDistance::absolute}}),
                          .range = r_max, .bins = bins, .fit_upper = fit_upper, .fit_points = fit_points};
             return r;
           }),
           "distance"_a = "contact", "r_max"_a = radial.range, "bins"_a = radial.bins, "fit_upper"_a = radial.fit_upper,
           "fit_points"_a = radial.fit_points);
  const ModifiedRadialDistributionOptions modified;
  bind_computation<ModifiedRadial>(a, "ModifiedRadialDistribution", "Hanifpour et al.'s g_z and Z_g (3D).", &modified_radial_results)
      .def(py::init([](double delta_max, std::size_t intervals) {
             ModifiedRadial m;
             m.options = {.delta_max = delta_max, .intervals = intervals};
             return m;
           }),
           "delta_max"_a = modified.delta_max, "intervals"_a = modified.intervals);
  const BondOrderOptions bond;
  bind_computation<Steinhardt>(a, "BondOrder", "Steinhardt q_l, w_l (3D), local and global; fcc-like and hcp-like fractions.",
                               &bond_order_results)
      .def(py::init([](const std::string& neighbours, int k, std::vector<int> degrees, std::optional<double> tolerance,
                       double fcc_q6, double hcp_q6, double q6_tolerance, double fcc_q4, double hcp_q4, double q4_tolerance) {
             Steinhardt s;
             s.neighbours = neighbours_named(neighbours, k, tolerance);
             s.options = {.degrees = std::move(degrees),
                          .windows = {fcc_q6, hcp_q6, q6_tolerance, fcc_q4, hcp_q4, q4_tolerance}};
             return s;
           }),
           "neighbours"_a = "nearest", "k"_a = 12, "degrees"_a = bond.degrees, "tolerance"_a = py::none(),
           "fcc_q6"_a = bond.windows.fcc_q6, "hcp_q6"_a = bond.windows.hcp_q6, "q6_tolerance"_a = bond.windows.q6_tolerance,
           "fcc_q4"_a = bond.windows.fcc_q4, "hcp_q4"_a = bond.windows.hcp_q4, "q4_tolerance"_a = bond.windows.q4_tolerance);
  bind_computation<Hexatic>(a, "Hexatic", "The hexatic order psi_n of disks (2D), local and global.", &hexatic_results)
      .def(py::init([](const std::string& neighbours, int k, int symmetry, std::optional<double> tolerance) {
             Hexatic h;
             h.neighbours = neighbours_named(neighbours, k, tolerance);
             h.options.symmetry = symmetry;
             return h;
           }),
           "neighbours"_a = "nearest", "k"_a = 6, "symmetry"_a = HexaticOptions{}.symmetry, "tolerance"_a = py::none());
  bind_voronoi(a);
  bind_force_network(a);
}

}  // namespace hardpack::python
