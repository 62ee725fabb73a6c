#include "certify/jamming_certificate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "analysis/pair_search.hpp"
#include "certify/rigid_motion_gauge.hpp"
#include "certify/sparse_lp.hpp"
#include "core/cpu_time.hpp"
#include "core/interrupt.hpp"

namespace hardpack {
namespace {

nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

// Sets the verdict and, for any verdict but "jammed", the numbers behind it.
void decide(JammingCertificate& c) {
  const std::size_t backbone = c.network.backbone_particles;
  const std::size_t unjammed = c.collective.unjammed_particles;
  const double residual = c.force_balance.residual_per_contact;
  const bool by_algebra = c.collective_method == "rigidity" || c.collective_method == "floppy_motion";
  const bool all_solved = by_algebra || c.collective.objectives_solved == c.collective.objectives;
  c.collectively_jammed = backbone > 0 && all_solved && unjammed == 0;
  c.verdict = JammingVerdict::not_jammed;
  std::ostringstream reason;
  if (backbone == 0) {
    reason << "no backbone: every particle is a rattler at contact tolerance " << c.options.contact_tolerance;
  } else if (c.collective_method == "floppy_motion") {
    reason << "floppy motions of the contact network (linear algebra: " << c.collective.objectives_solved << " of "
           << c.collective.objectives << " random motions close no pair) move " << unjammed << " of " << backbone
           << " backbone particles by more than " << c.options.floppy.moved_fraction << " of the bound "
           << c.options.collective.displacement_bound
           << " mean diameters; the force balance is not solved for a packing that is not jammed";
  } else if (c.collective_method == "none") {
    c.verdict = JammingVerdict::undecided;
    if (!c.options.linear_algebra_first) {
      reason << "neither the linear algebra nor the linear programs were run";
    } else {
      reason << "the linear algebra could not prove it jammed (";
      if (!c.rigidity.rigid && c.rigidity_of_loaded_contacts)
        reason << "the contacts its forces load leave a floppy mode";
      else if (!c.rigidity.rigid && !c.floppy.factorised)
        reason << "the contact network has a floppy mode, and the floppy-motion factorisation failed";
      else if (!c.rigidity.rigid && c.floppy.found.objectives_solved == 0)
        reason << "the contact network has a floppy mode, but every motion found closes a pair (none kept)";
      else if (!c.rigidity.rigid)
        reason << "the contact network has a floppy mode, but its floppy motions move only "
               << c.floppy.found.unjammed_particles << " particles, too few for \"not jammed\"";
      else if (std::isnan(c.gap_motion)) reason << "no balancing stress loads every contact";
      else if (!(c.stress_margin < 1)) reason << "the forces' residual is too large: stress margin " << c.stress_margin;
      else reason << "the contact gaps are too wide: gap motion " << c.gap_motion;
      reason << ") and the linear programs were not run: hardpack certify runs them";
    }
  } else if (!all_solved) {
    reason << "the collective-jamming program was solved for " << c.collective.objectives_solved << " of "
           << c.collective.objectives << " objectives";
  } else if (!c.forces_balanced) {
    reason << "no non-negative contact forces balance the backbone: residual per contact " << residual
           << " mean forces (tolerance " << c.options.force_tolerance << ")";
  } else if (unjammed > 0) {
    reason << unjammed << " of " << backbone << " backbone particles can move by "
           << c.options.collective.displacement_bound << " mean diameters (at most "
           << c.options.max_unjammed_fraction * static_cast<double>(backbone) << " for \"jammed except\")";
    if (unjammed <= c.options.max_unjammed_fraction * static_cast<double>(backbone))
      c.verdict = JammingVerdict::jammed_except;
  } else {
    c.verdict = JammingVerdict::jammed;
  }
  c.reason = reason.str();
  c.verdict_text = c.verdict == JammingVerdict::jammed          ? "jammed"
                   : c.verdict == JammingVerdict::jammed_except ? "jammed except " + std::to_string(unjammed) + " particles"
                   : c.verdict == JammingVerdict::undecided     ? "undecided"
                                                                : "not jammed";
}

// The particles moved by the floppy motions kept (too few to decide alone) count as unjammed in the
// program's result too: its random objectives may miss the motions.
void add_floppy_particles(CollectiveJamming& program, const CollectiveJamming& floppy) {
  if (floppy.objectives_solved == 0) return;
  for (std::size_t i = 0; i < program.unjammed.size(); ++i) {
    if (!floppy.unjammed[i]) continue;
    program.unjammed[i] = 1;
    double& kept = program.largest_displacement[i];
    kept = std::isnan(kept) ? floppy.largest_displacement[i] : std::max(kept, floppy.largest_displacement[i]);
  }
  program.unjammed_particles = static_cast<std::size_t>(std::count(program.unjammed.begin(), program.unjammed.end(), 1));
}

}  // namespace

namespace {

double wall_area(const Packing& packing, int wall) {
  const Boundary& boundary = packing.boundary;
  const int d = packing.dimension;
  if (wall == container_wall) {
    const double r = boundary.container->radius;
    if (d == 2) return 2 * std::numbers::pi * r;
    if (boundary.container->shape == Container::Shape::sphere) return 4 * std::numbers::pi * r * r;
    return 2 * std::numbers::pi * r * packing.box[boundary.container->axis];
  }
  if (boundary.container) return std::numbers::pi * boundary.container->radius * boundary.container->radius;
  double area = 1;
  for (int a = 0; a < d; ++a)
    if (a != wall / 2) area *= packing.box[a];
  return area;
}

std::vector<WallLoad> wall_loads(const Packing& packing, const ForceBalance& balance) {
  std::map<int, WallLoad> loads;
  for (std::size_t c = 0; c < balance.forces.size(); ++c) {
    const BackbonePair& contact = balance.contacts[c];
    if (!contact.is_wall()) continue;
    WallLoad& load = loads[contact.wall];
    load.wall = contact.wall;
    ++load.contacts;
    load.total_force += balance.forces[c];
  }
  std::vector<WallLoad> result;
  for (auto& [wall, load] : loads) {
    load.area = wall_area(packing, wall);
    load.pressure = load.total_force / load.area;
    result.push_back(load);
  }
  return result;
}

// Hard particles do not overlap: a pair deeper than the contact tolerance makes the packing soft (or
// broken), and the certificate, which takes contacts as closed constraints, does not apply.
void require_no_deep_overlaps(const ContactNetwork& network) {
  const double depth = std::abs(network.gap_tolerance);
  std::size_t overlapping = 0;
  const Contact* deepest = nullptr;
  for (const Contact& contact : network.contacts) {
    if (!(contact.gap < -depth)) continue;
    ++overlapping;
    if (!deepest || contact.gap < deepest->gap) deepest = &contact;
  }
  if (!deepest) return;
  std::ostringstream text;
  text.precision(3);
  text << "the hard-particle jamming certificate does not apply: " << overlapping
       << " pair image(s) overlap by more than the contact tolerance " << depth << "; the deepest, particles "
       << deepest->i << " and " << deepest->j << ", by " << -deepest->gap
       << " of r_i + r_j (a contact tolerance above that takes the overlapping pairs as contacts)";
  throw std::invalid_argument(text.str());
}

}  // namespace

JammingCertificate certify_jamming(const Packing& packing, const JammingCertificateOptions& options) {
  check_packing_arrays(packing, "jamming certificate");
  check_boundary(packing.boundary, packing.box);
  // The proof reads these too, so they are checked here, not only by the program that uses them.
  if (!(options.collective.displacement_bound > 0) ||
      !(options.collective.unjammed_fraction > 0 && options.collective.unjammed_fraction < 1) ||
      !(options.positive_force >= 0) || !(options.force_tolerance > 0))
    throw std::invalid_argument(
        "jamming certificate: displacement_bound and force_tolerance must be > 0, unjammed_fraction in (0, 1), "
        "positive_force >= 0");
  const auto start = std::chrono::steady_clock::now();
  JammingCertificate c;
  c.options = options;
  c.network = compute_contact_network(packing, {options.contact_tolerance});
  require_no_deep_overlaps(c.network);
  c.network_seconds = seconds_since(start);
  // An interrupt stops the programs (sparse_lp.hpp), whose status must then not become a verdict:
  // Interrupted is thrown after each solve, each floppy-motion iteration and between the pieces. A
  // factorisation runs to its end (22 s at N = 1e4 on a shared machine).
  const auto poll = [] { throw_if_interrupted("the jamming certificate"); };
  poll();
  std::vector<std::uint8_t> backbone(packing.size());
  for (std::size_t i = 0; i < packing.size(); ++i) backbone[i] = !c.network.rattler[i];
  const bool any_backbone = c.network.backbone_particles > 0;
  const RigidMotionGauge gauge = rigid_motion_gauge(packing, backbone, c.network.coordination);
  // Linear algebra first: the rigidity of the backbone's contact network and its self-stress.
  std::vector<BackbonePair> contacts = backbone_pairs(packing, backbone, options.contact_tolerance);
  if (options.linear_algebra_first && any_backbone)
    c.rigidity = compute_contact_rigidity(packing, contacts, backbone, gauge, options.rigidity);
  poll();
  // A floppy network: floppy motions may show it not jammed without a program.
  if (options.linear_algebra_first && any_backbone && !c.rigidity.rigid)
    c.floppy = find_floppy_motions(packing, backbone, c.network.coordination, options.collective, options.floppy);
  const bool floppy_decides = static_cast<double>(c.floppy.found.unjammed_particles) >
                              options.max_unjammed_fraction * static_cast<double>(c.network.backbone_particles);
  ForceBalanceOptions force_options = options.force;
  force_options.solve_program = force_options.solve_program && options.linear_programs && !floppy_decides;
  poll();
  c.force_balance = compute_force_balance(packing, backbone, std::move(contacts), force_options, c.rigidity.self_stress);
  poll();
  const ForceBalance& f = c.force_balance;
  c.forces_balanced = f.solved && f.residual_per_contact <= options.force_tolerance;
  // The proof needs a network loaded everywhere by a balancing stress, and rigid. When the stress
  // found leaves contacts unloaded (the program's vertex forces of a hyperstatic network), the
  // loaded ones alone must be rigid: the unloaded ones only add constraints. (A subset of a floppy
  // network is floppy: no second factorisation then.)
  std::vector<BackbonePair> loaded;
  double least_load = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < f.forces.size(); ++k)  // no forces when the program was not run
    if (f.forces[k] > options.positive_force) {
      loaded.push_back(f.contacts[k]);
      least_load = std::min(least_load, f.forces[k]);
    }
  if (c.rigidity.rigid && c.forces_balanced && !loaded.empty() && loaded.size() < f.contacts.size()) {
    c.rigidity = compute_contact_rigidity(packing, loaded, backbone, gauge, options.rigidity);
    c.rigidity_of_loaded_contacts = true;
    poll();
  }
  if (c.forces_balanced && c.rigidity.rigid && c.rigidity.contacts == loaded.size()) {
    // The stress margin makes the proof rigorous despite the forces' residual r = R^T f: a motion
    // with R dx >= 0 has f . R dx = r . dx, so every (R dx)_c <= |r| |dx| / f_min, while
    // |R dx| >= sqrt(lambda_min) |dx|; both hold for dx != 0 only if sqrt(m) |r| / f_min >=
    // sqrt(lambda_min). |r|_2 <= m x residual per contact (its 1-norm per contact).
    const double m = static_cast<double>(loaded.size());
    const double root_lambda = std::sqrt(c.rigidity.smallest_eigenvalue);
    c.stress_margin = std::sqrt(m) * m * f.residual_per_contact / (least_load * root_lambda);
    double widest_gap = 0;
    for (const BackbonePair& pair : loaded) widest_gap = std::max(widest_gap, pair.surface_gap);
    c.gap_motion = widest_gap / (options.collective.displacement_bound * packing.mean_diameter()) / root_lambda;
  }
  if (floppy_decides) {
    c.collective_method = "floppy_motion";
    c.collective = c.floppy.found;
  } else if (c.forces_balanced && c.stress_margin < 1 && c.gap_motion < options.collective.unjammed_fraction) {
    c.collective_method = "rigidity";
    c.collective.unjammed.assign(packing.size(), 0);
    c.collective.largest_displacement.assign(packing.size(), std::numeric_limits<double>::quiet_NaN());
    c.collective.pinned = gauge.pinned;
    c.collective.displacement_bound = options.collective.displacement_bound * packing.mean_diameter();
  } else if (options.linear_programs || !any_backbone) {
    c.collective_method = "linear_program";
    c.collective = compute_collective_jamming(packing, backbone, c.network.coordination, options.collective);
    add_floppy_particles(c.collective, c.floppy.found);
  } else {
    c.collective_method = "none";
  }
  if (c.forces_balanced) c.wall_loads = wall_loads(packing, c.force_balance);
  decide(c);
  c.total_seconds = seconds_since(start);
  return c;
}

nlohmann::json certificate_to_json(const JammingCertificate& c) {
  const ForceBalance& f = c.force_balance;
  const CollectiveJamming& m = c.collective;
  nlohmann::json unjammed = nlohmann::json::array();
  for (std::size_t i = 0; i < m.unjammed.size(); ++i)
    if (m.unjammed[i]) unjammed.push_back({{"particle", i}, {"displacement", m.largest_displacement[i]}});
  nlohmann::json walls = nlohmann::json::array();
  for (const WallLoad& load : c.wall_loads)
    walls.push_back({{"wall", wall_name(load.wall)}, {"contacts", load.contacts}, {"total_force", load.total_force},
                     {"area", load.area}, {"pressure", load.pressure}});
  return {
      {"verdict", c.verdict_text},
      {"reason", c.reason},
      {"jammed", c.verdict == JammingVerdict::jammed},
      {"counts",
       {{"particles", c.network.rattler.size()},
        {"rattlers", c.network.rattlers},
        {"backbone_particles", c.network.backbone_particles},
        {"backbone_contacts", c.network.backbone_contacts},
        {"backbone_wall_contacts", c.network.backbone_wall_contacts},
        {"isostatic_contacts", c.network.isostatic_contacts},
        {"unjammed_particles", m.unjammed_particles}}},
      {"force_balance",
       {{"balanced", c.forces_balanced},
        {"method", f.method},
        {"residual_per_contact", finite_or_null(f.residual_per_contact)},
        {"largest_particle_residual", finite_or_null(f.largest_particle_residual)},
        {"zero_force_contacts", f.zero_force_contacts},
        {"force_distribution", {{"bin_width", f.bin_width}, {"density", f.force_density}}},
        {"wall_loads", walls}}},
      {"rigidity",
       {{"tried", c.options.linear_algebra_first && c.network.backbone_particles > 0},
        {"rigid", c.rigidity.rigid},
        {"contacts", c.rigidity.contacts},
        {"degrees_of_freedom", c.rigidity.degrees_of_freedom},
        {"smallest_eigenvalue", c.rigidity.smallest_eigenvalue},
        {"of_loaded_contacts", c.rigidity_of_loaded_contacts},
        {"stress_margin", finite_or_null(c.stress_margin)},
        {"gap_motion", finite_or_null(c.gap_motion)}}},
      {"floppy_motion",
       {{"tried", c.floppy.found.objectives > 0},
        {"factorised", c.floppy.factorised},
        {"motions", c.floppy.found.objectives},
        {"motions_within_constraints", c.floppy.found.objectives_solved},
        {"moved_particles", c.floppy.found.unjammed_particles},
        {"constrained_pairs", c.floppy.found.constrained_pairs}}},
      {"collective_jamming",
       {{"collectively_jammed", c.collectively_jammed},
        {"method", c.collective_method},
        {"pinned_particle", m.pinned},
        {"constrained_pairs", m.constrained_pairs},
        {"objectives", m.objectives},
        {"objectives_solved", m.objectives_solved},
        {"unjammed", unjammed}}},
      {"tolerances",
       {{"contact_tolerance", c.options.contact_tolerance},
        {"force_tolerance", c.options.force_tolerance},
        {"positive_force", c.options.positive_force},
        {"rigidity_eigenvalue_tolerance", c.options.rigidity.eigenvalue_tolerance},
        {"floppy_motion_shift", c.options.floppy.shift},
        {"floppy_motion_moved_fraction_of_bound", c.options.floppy.moved_fraction},
        {"displacement_bound", c.options.collective.displacement_bound},
        {"displacement_bound_absolute", m.displacement_bound},
        {"unjammed_fraction_of_bound", c.options.collective.unjammed_fraction},
        {"max_unjammed_fraction", c.options.max_unjammed_fraction},
        {"lp_solver", "COIN-OR CLP"},
        {"lp_feasibility_tolerance", lp_tolerance}}},
      {"seconds",
       {{"contact_network", c.network_seconds},
        {"force_balance", f.seconds},
        {"rigidity", c.rigidity.seconds},
        {"floppy_motion", c.floppy.found.seconds},
        {"collective_jamming", m.seconds},
        {"total", c.total_seconds}}}};
}

std::string forces_csv(const JammingCertificate& c) {
  std::ostringstream out;
  out.precision(17);
  out << "i,j,relative_gap,force\n";
  const ForceBalance& f = c.force_balance;
  for (std::size_t k = 0; k < f.contacts.size(); ++k)  // NaN forces where the program was not run
    out << f.contacts[k].i << ','
        << (f.contacts[k].is_wall() ? wall_name(f.contacts[k].wall) : std::to_string(f.contacts[k].j)) << ','
        << f.contacts[k].relative_gap << ','
        << (k < f.forces.size() ? f.forces[k] : std::numeric_limits<double>::quiet_NaN()) << '\n';
  return out.str();
}

}  // namespace hardpack
