#include "protocols/deposition_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/cpu_time.hpp"
#include "core/geometry.hpp"
#include "core/interrupt.hpp"
#include "edmd/boundary_walls.hpp"
#include "edmd/calendar_queue.hpp"
#include "edmd/event_driven_md.hpp"
#include "edmd/motion.hpp"
#include "edmd/restitution.hpp"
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

template <int Dim, class... Walls>
DepositionResult deposit(const Scene& scene, const Packing& start, const Progress& progress, const Walls&... walls) {
  using Vector = Vec<Dim>;
  const DepositionProtocol& protocol = scene.deposition;
  const std::size_t n = start.size();
  Vector box, g = Vector::Zero();
  for (int a = 0; a < Dim; ++a) box[a] = start.box[a];
  g[Dim - 1] = -protocol.gravity;
  std::vector<Vector> x(n), v(n, Vector::Zero());
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < Dim; ++a) x[i][a] = start.position(i)[a];

  EventDrivenMD<Dim, FixedSize, CalendarQueue, Walls..., Gravity<Dim>, Restitution> md(
      box, start.radii, scene.engine.shell, walls..., Gravity<Dim>{g},
      Restitution(protocol.restitution, protocol.elastic_within, n));
  md.restart(x, v, FixedSize{1.0});
  const std::uint64_t budget = protocol.collisions > 0 ? protocol.collisions : static_cast<std::uint64_t>(1e5) * n;
  DepositionResult result;
  result.packing = start;
  // Checked every N pair collisions or every unit of time (sqrt(<d>/g)), whichever comes first: a lone
  // bouncing particle has wall contacts only.
  const double window = 1 / std::sqrt(protocol.gravity);
  for (;;) {
    md.run(n, md.now() + window);
    const std::uint64_t events = md.collisions() + md.wall_contacts();
    double kinetic = 0;
    for (const Vector& u : md.velocities()) kinetic += 0.5 * u.squaredNorm();
    result.kinetic_energy_per_particle = kinetic / (static_cast<double>(n) * protocol.gravity);
    if (progress) {
      double highest = 0;
      for (const Vector& p : md.positions()) highest = std::max(highest, p[Dim - 1]);
      progress({md.now(), md.collisions(), md.wall_contacts(), result.kinetic_energy_per_particle, highest});
    }
    if (result.kinetic_energy_per_particle < protocol.settled_kinetic_energy) {
      result.settled = true;
      break;
    }
    if (events >= budget) break;
    if (interrupt_requested()) {
      result.interrupted = true;
      break;
    }
  }
  const std::vector<Vector> final_positions = md.positions();
  double height = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < Dim; ++a) result.packing.positions[i * Dim + a] = final_positions[i][a];
    height += final_positions[i][Dim - 1];
  }
  result.potential_energy_per_particle = height / static_cast<double>(n);  // m g z per particle, in m g <d>
  result.time = md.now();
  result.collisions = md.collisions();
  result.wall_contacts = md.wall_contacts();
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

}  // namespace

DepositionResult run_deposition(const Scene& scene, const Progress& progress) {
  const double started = thread_cpu_seconds();
  Packing start;
  start.dimension = scene.dimension;
  start.boundary = scene.boundary;
  start.radii = make_relative_radii(scene);
  start.box = box_lengths(scene, start.radii, box_packing_fraction(scene));
  start.positions = insert_at_random(scene, start.radii, start.box);
  DepositionResult result = deposit_in_walls(scene, start, progress);
  result.contact_tolerance = settled_contact_tolerance(scene.deposition);
  measure_bulk(result);
  result.seconds = thread_cpu_seconds() - started;
  return result;
}

}  // namespace hardpack
