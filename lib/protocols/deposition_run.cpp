#include "protocols/deposition_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/cpu_time.hpp"
#include "core/geometry.hpp"
#include "core/interrupt.hpp"
#include "edmd/boundary_walls.hpp"
#include "edmd/calendar_queue.hpp"
#include "edmd/event_driven_md.hpp"
#include "edmd/motion.hpp"
#include "edmd/restitution.hpp"
#include "core/random.hpp"
#include "core/validation_error.hpp"
#include "jamming/gravity_settling.hpp"
#include "scene/initial_conditions.hpp"

namespace hardpack {

double settled_contact_tolerance(const DepositionProtocol& protocol) {
  return 10 * (protocol.settled_kinetic_energy + protocol.gravity * protocol.elastic_within * protocol.elastic_within / 2);
}

namespace {

// The bulk of a deposit (DepositionResult::bulk_packing_fraction): the side walls' clearance from the
// boundary without the floor and ceiling, and heights within [margin, top - margin].
void measure_bulk(DepositionResult& result) {
  const Packing& p = result.packing;
  const int down = p.dimension - 1;
  Boundary sides = p.boundary;
  sides.periodic[down] = true;  // the floor and the ceiling are not side walls
  double top = 0;
  for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, p.position(i)[down]);
  const double low = deposition_bulk_margin, high = top - deposition_bulk_margin;
  // The cross-section at least margin from every side wall.
  double section = 1;
  if (const auto& c = sides.container)
    section = std::numbers::pi * std::pow(std::max(0.0, c->radius - deposition_bulk_margin), 2);
  else
    for (int a = 0; a < down; ++a)
      section *= sides.periodic[a] ? p.box[a] : std::max(0.0, p.box[a] - 2 * deposition_bulk_margin);
  const double volume = section * std::max(0.0, high - low);
  double occupied = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double* x = p.position(i);
    if (x[down] < low || x[down] > high || sides.clearance(p.box, x) < deposition_bulk_margin) continue;
    occupied += ball_volume(p.dimension, p.radii[i]);
    ++result.bulk_particles;
  }
  result.bulk_packing_fraction = volume > 0 ? occupied / volume : std::numeric_limits<double>::quiet_NaN();
}

using Progress = std::function<void(const DepositionProgress&)>;

// The particles of a deposition, all N by index, and those poured into the box so far, in pouring order.
template <int Dim>
struct Pour {
  std::vector<Vec<Dim>> x, v;
  std::vector<std::uint32_t> poured;
  double time = 0;
  std::uint64_t collisions = 0, wall_contacts = 0;
};

enum class SettleOutcome { settled, budget_spent, interrupted };

// Batch k of protocol.batches K at rest in the region between the deposit's top and the ceiling
// (deposition_run.hpp).
// Returns the batch's free-fall time across the region, sqrt(2 (L - top) / g).
template <int Dim>
double insert_batch(const Scene& scene, const Packing& start, std::uint64_t k, Pour<Dim>& pour) {
  const std::uint64_t batches = scene.deposition.batches;
  const int down = Dim - 1;
  double top = 0;
  for (const std::uint32_t j : pour.poured) top = std::max(top, pour.x[j][down] + start.radii[j]);
  std::vector<std::uint32_t> members;
  std::vector<double> radii;
  double volume = 0, largest = 0;
  for (std::size_t i = k; i < start.size(); i += batches) {
    members.push_back(static_cast<std::uint32_t>(i));
    radii.push_back(start.radii[i]);
    volume += ball_volume(Dim, start.radii[i]);
    largest = std::max(largest, start.radii[i]);
  }
  std::vector<double> region = start.box;
  region[down] = start.box[down] - top;
  const double fraction = region[down] > 2 * largest ? volume / scene.boundary.container_volume(region) : 1;
  if (!(fraction <= max_insertion_packing_fraction(Dim)))
    throw ValidationError("box.lengths, protocol.batches: batch " + std::to_string(k + 1) + " of " + std::to_string(batches) +
                          " (" + std::to_string(members.size()) + " particles) would fill the " + std::to_string(region[down]) +
                          " <d> between the deposit's top and the ceiling to a packing fraction of " + std::to_string(fraction) +
                          ", above the insertion's " + std::to_string(max_insertion_packing_fraction(Dim)) +
                          "; give a taller box or more batches");
  Scene batch_scene = scene;
  batch_scene.seed = stream_seed(scene.seed, RandomStream::insertion, k + 1);
  const std::vector<double> positions = insert_at_random(batch_scene, radii, region);
  for (std::size_t m = 0; m < members.size(); ++m) {
    const std::uint32_t i = members[m];
    for (int a = 0; a < Dim; ++a) pour.x[i][a] = positions[m * Dim + a];
    pour.x[i][down] += top;
    pour.v[i] = Vec<Dim>::Zero();
    pour.poured.push_back(i);
  }
  return std::sqrt(2 * region[down] / scene.deposition.gravity);
}

// The poured particles fall and settle in an engine of their own (deposition_run.hpp's rule).
template <int Dim, class... Walls>
SettleOutcome settle(const Scene& scene, const Packing& start, std::uint64_t batch, double fall_time, Pour<Dim>& pour,
                     DepositionResult& result, const Progress& progress, const Walls&... walls) {
  using Vector = Vec<Dim>;
  const DepositionProtocol& protocol = scene.deposition;
  const std::size_t n = pour.poured.size();
  Vector box, g = Vector::Zero();
  for (int a = 0; a < Dim; ++a) box[a] = start.box[a];
  g[Dim - 1] = -protocol.gravity;
  std::vector<double> radii(n);
  std::vector<Vector> x(n), v(n);
  for (std::size_t m = 0; m < n; ++m) {
    const std::uint32_t i = pour.poured[m];
    radii[m] = start.radii[i], x[m] = pour.x[i], v[m] = pour.v[i];
  }
  EventDrivenMD<Dim, FixedSize, CalendarQueue, Walls..., Gravity<Dim>, Restitution> md(
      box, radii, scene.engine.shell, walls..., Gravity<Dim>{g},
      Restitution(protocol.restitution, protocol.elastic_within, n));
  md.restart(x, v, FixedSize{1.0});
  const std::uint64_t budget = protocol.collisions > 0 ? protocol.collisions : static_cast<std::uint64_t>(1e5) * start.size();
  // Checked every n pair collisions or every unit of time (sqrt(<d>/g)), whichever comes first: a lone
  // bouncing particle has wall contacts only.
  const double window = 1 / std::sqrt(protocol.gravity);
  SettleOutcome outcome;
  std::uint64_t events_before = 0;
  double time_before = -1;
  for (;;) {
    md.run(n, md.now() + window);
    const std::uint64_t events = pour.collisions + pour.wall_contacts + md.collisions() + md.wall_contacts();
    double kinetic = 0;
    for (const Vector& u : md.velocities()) kinetic += 0.5 * u.squaredNorm();
    // A window without an event or a time step, or a kinetic energy that is not a number, would
    // repeat for ever: report it instead of looping.
    if (!std::isfinite(kinetic) || (events == events_before && !(md.now() > time_before)))
      throw std::runtime_error("deposition: the engine stopped advancing at t = " + std::to_string(pour.time + md.now()) +
                               " (kinetic energy " + std::to_string(kinetic) + ")");
    events_before = events;
    time_before = md.now();
    result.kinetic_energy_per_particle = kinetic / (static_cast<double>(n) * protocol.gravity);
    if (progress) {
      double highest = 0;
      for (const Vector& p : md.positions()) highest = std::max(highest, p[Dim - 1]);
      progress({pour.time + md.now(), pour.collisions + md.collisions(), pour.wall_contacts + md.wall_contacts(),
                result.kinetic_energy_per_particle, highest, batch + 1, protocol.batches});
    }
    if (result.kinetic_energy_per_particle < protocol.settled_kinetic_energy && md.now() >= fall_time) {
      outcome = SettleOutcome::settled;
      break;
    }
    if (events >= budget) {
      outcome = SettleOutcome::budget_spent;
      break;
    }
    if (interrupt_requested()) {
      outcome = SettleOutcome::interrupted;
      break;
    }
  }
  for (std::size_t m = 0; m < n; ++m) pour.x[pour.poured[m]] = md.positions()[m], pour.v[pour.poured[m]] = md.velocities()[m];
  pour.time += md.now();
  pour.collisions += md.collisions();
  pour.wall_contacts += md.wall_contacts();
  return outcome;
}

template <int Dim, class... Walls>
DepositionResult deposit(const Scene& scene, const Packing& start, const Progress& progress, const Walls&... walls) {
  const std::size_t n = start.size();
  Pour<Dim> pour;
  pour.x.resize(n);
  pour.v.assign(n, Vec<Dim>::Zero());
  DepositionResult result;
  const std::uint64_t batches = scene.deposition.batches;
  for (std::uint64_t k = 0; k < batches; ++k) {
    double fall_time = 0;
    if (batches > 1) {
      fall_time = insert_batch(scene, start, k, pour);
    } else {
      for (std::uint32_t i = 0; i < n; ++i) {
        for (int a = 0; a < Dim; ++a) pour.x[i][a] = start.position(i)[a];
        pour.poured.push_back(i);
      }
    }
    const SettleOutcome outcome = settle(scene, start, k, fall_time, pour, result, progress, walls...);
    result.batches_poured = k + 1;
    result.settled = outcome == SettleOutcome::settled;
    result.interrupted = outcome == SettleOutcome::interrupted;
    if (!result.settled) break;
  }
  // The packing: the particles poured, in index order.
  std::vector<std::uint32_t> poured = pour.poured;
  std::ranges::sort(poured);
  result.packing = start;
  result.packing.radii.clear();
  result.packing.positions.clear();
  for (const std::uint32_t i : poured) {
    result.packing.radii.push_back(start.radii[i]);
    for (int a = 0; a < Dim; ++a) result.packing.positions.push_back(pour.x[i][a]);
  }
  result.time = pour.time;
  result.collisions = pour.collisions;
  result.wall_contacts = pour.wall_contacts;
  return result;
}

// The engine for the scene's walls (check_deposition_box refuses boundaries without a floor).
DepositionResult deposit_in_walls(const Scene& scene, const Packing& start, const Progress& progress) {
  const auto in_dimension = [&]<int Dim>() {
    Vec<Dim> box;
    for (int a = 0; a < Dim; ++a) box[a] = start.box[a];
    return with_boundary_walls<Dim>(scene.boundary, box, [&](const auto&... walls) {
      return deposit<Dim>(scene, start, progress, walls...);
    });
  };
  return scene.dimension == 2 ? in_dimension.template operator()<2>() : in_dimension.template operator()<3>();
}

// m g z per particle, in m g <d> (equal masses, heights of the centres from the floor).
double potential_energy_per_particle(const Packing& p) {
  double height = 0;
  for (std::size_t i = 0; i < p.size(); ++i) height += p.position(i)[p.dimension - 1];
  return height / static_cast<double>(p.size());
}

// protocol.final_compaction on a settled deposit; an interrupt keeps the deposit as it settled.
void compact(DepositionResult& result) {
  GravitySettlingOptions options;
  options.masses = SettlingMasses::equal;  // the engine's
  try {
    GravitySettling settled = settle_under_gravity(result.packing, options);
    FinalCompaction compaction{.programs = settled.programs,
                               .converged = settled.converged,
                               .energy_decrease_per_particle = settled.energy_decrease / static_cast<double>(result.packing.size()),
                               .bulk_packing_fraction_before = result.bulk_packing_fraction,
                               .contacts = std::move(settled.contacts),
                               .forces = std::move(settled.forces)};
    result.packing = std::move(settled.packing);
    result.compaction = std::move(compaction);
    result.contact_tolerance = compacted_contact_tolerance;
  } catch (const Interrupted&) {
    result.interrupted = true;
  }
}

}  // namespace

DepositionResult run_deposition(const Scene& scene, const Progress& progress) {
  const double started = thread_cpu_seconds();
  Packing start;
  start.dimension = scene.dimension;
  start.boundary = scene.boundary;
  start.radii = make_relative_radii(scene);
  start.box = box_lengths(scene, start.radii, box_packing_fraction(scene));
  // In one go the start is every particle at random in the box; batches insert their own (deposit()).
  start.positions = scene.deposition.batches > 1 ? std::vector<double>(start.radii.size() * scene.dimension)
                                                 : insert_at_random(scene, start.radii, start.box);
  DepositionResult result = deposit_in_walls(scene, start, progress);
  result.contact_tolerance = settled_contact_tolerance(scene.deposition);
  measure_bulk(result);
  if (scene.deposition.final_compaction && result.settled) {
    compact(result);
    if (result.compaction) {
      result.bulk_particles = 0;
      measure_bulk(result);
    }
  }
  result.potential_energy_per_particle = potential_energy_per_particle(result.packing);
  result.seconds = thread_cpu_seconds() - started;
  return result;
}

}  // namespace hardpack
