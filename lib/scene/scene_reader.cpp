// Reading a scene file: the schema of every key, its default and its range (parse_scene).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/json_file.hpp"
#include "core/json_fields.hpp"
#include "scene/initial_conditions.hpp"
#include "scene/scene.hpp"
#include "scene/scene_box_reader.hpp"
#include "scene/scene_names.hpp"

namespace hardpack {
namespace {

using nlohmann::json;
using namespace json_fields;

// Initial packing fractions stay in the fluid, below freezing in 3D (0.494) and below the
// liquid-hexatic coexistence in 2D (0.700), so that the start is a disordered equilibrium state.
double max_initial_packing_fraction(int dimension) { return dimension == 2 ? 0.7 : 0.45; }
constexpr double default_ls_initial_packing_fraction_2d = 0.5;  // 3D: LsProtocol's default

std::vector<double> read_positive_array(const json& value, const std::string& path) {
  if (!value.is_array()) fail(path, "must be an array of numbers > 0", value);
  std::vector<double> numbers;
  for (std::size_t i = 0; i < value.size(); ++i)
    numbers.push_back(read_number(value[i], path + "[" + std::to_string(i) + "]", above(0)));
  return numbers;
}

SizeDistribution read_distribution(const ObjectReader& reader, std::size_t count) {
  SizeDistribution distribution;
  distribution.kind = read_name(reader.required("type"), reader.path_of("type"), scene_names::distributions);
  switch (distribution.kind) {
    case SizeDistribution::Kind::monodisperse:
      reader.allow_only({"type"});
      break;
    case SizeDistribution::Kind::bidisperse: {
      reader.allow_only({"type", "ratio", "fraction_small"});
      if (const auto ratio = reader.number("ratio", above(0))) {
        if (*ratio < 1)
          fail(reader.path_of("ratio"), "must be >= 1 (large / small diameter)", reader.required("ratio"));
        distribution.ratio = *ratio;
      }
      distribution.fraction_small =
          reader.number("fraction_small", open_interval(0, 1)).value_or(distribution.fraction_small);
      break;
    }
    case SizeDistribution::Kind::uniform:
      reader.allow_only({"type", "width"});
      distribution.width = reader.number("width", at_least(1)).value_or(distribution.width);
      break;
    case SizeDistribution::Kind::list: {
      reader.allow_only({"type", "radii"});
      const std::string path = reader.path_of("radii");
      distribution.radii = read_positive_array(reader.required("radii"), path);
      if (distribution.radii.size() != count)
        throw ValidationError(path + ": must hold one radius per particle (particles.count = " + std::to_string(count) +
                              "), got " + std::to_string(distribution.radii.size()) + " radii");
      break;
    }
  }
  return distribution;
}

StopCriteria read_stop(const ObjectReader& reader) {
  if (reader.find("time"))
    throw ValidationError(reader.path_of("time") +
                          ": the compression stops by pressure, packing fraction or collisions; a run of fixed time at "
                          "fixed size is the nve protocol (\"type\": \"nve\", \"time\": ...)");
  reader.allow_only({"reduced_pressure", "packing_fraction", "collisions"});
  StopCriteria stop;
  stop.reduced_pressure = reader.number("reduced_pressure", above(1)).value_or(stop.reduced_pressure);
  if (stop.reduced_pressure > max_stop_reduced_pressure)
    fail(reader.path_of("reduced_pressure"),
         "must be <= " + format_bound(max_stop_reduced_pressure) +
             ": in double precision the pressure saturates near 1e14, where relative gaps reach the round-off of "
             "the collision arithmetic, so a higher stop is never reached",
         reader.required("reduced_pressure"));
  stop.packing_fraction = reader.number("packing_fraction", open_interval(0, 1));
  stop.collisions = reader.integer("collisions", 1);
  return stop;
}

}  // namespace

JammingFinish default_jamming_finish(std::size_t count) {
  return count <= linear_programming_finish_up_to ? JammingFinish::linear_programming : JammingFinish::slow_compression;
}

bool compresses_slowly(JammingFinish finish, bool has_container) {
  return finish == JammingFinish::slow_compression || (finish == JammingFinish::linear_programming && has_container);
}

double max_nve_packing_fraction(int dimension) { return dimension == 2 ? 0.7 : 0.54; }

double expected_ls_collisions(std::size_t count, const LsProtocol& ls) {
  const double decades = std::max(std::log10(ls.stop.reduced_pressure), 1.0);
  const double estimate = static_cast<double>(count) * (45 / ls.growth_rate + 200) * decades / 12;
  return ls.stop.collisions ? std::min(estimate, static_cast<double>(*ls.stop.collisions)) : estimate;
}

namespace {

double default_initial_packing_fraction(int dimension) {
  return dimension == 2 ? default_ls_initial_packing_fraction_2d : LsProtocol{}.initial_packing_fraction;
}

LsProtocol read_ls(const ObjectReader& reader, int dimension, std::size_t count) {
  // equilibration_time 0: scene files written before NVE was its own protocol carry it in every LS scene.
  reader.allow_only(
      {"type", "initial_packing_fraction", "growth_rate", "rescale_period", "equilibration_time", "stop", "finish"});
  if (const json* equilibration = reader.find("equilibration_time"); equilibration && *equilibration != 0)
    fail(reader.path_of("equilibration_time"),
         "must be 0 for the ls protocol (it equilibrates the NVE measurement, \"type\": \"nve\")", *equilibration);
  LsProtocol ls;
  ls.initial_packing_fraction =
      reader
          .number("initial_packing_fraction",
                  {.low = 0, .low_open = true, .high = max_initial_packing_fraction(dimension)})
          .value_or(default_initial_packing_fraction(dimension));
  ls.growth_rate = reader.number("growth_rate", above(0)).value_or(ls.growth_rate);
  ls.rescale_period = reader.number("rescale_period", above(0)).value_or(ls.rescale_period);
  ls.stop = read_stop(reader.object_or_empty("stop"));
  ls.finish = reader.name("finish", scene_names::finishes).value_or(default_jamming_finish(count));
  if (expected_ls_collisions(count, ls) > max_expected_ls_collisions)
    fail(reader.path_of("growth_rate"),
         "too slow: the compression would take about " + format_bound(expected_ls_collisions(count, ls)) +
             " collisions, more than " + format_bound(max_expected_ls_collisions) +
             " (about 45 N / growth_rate; raise growth_rate or set stop.collisions)",
         ls.growth_rate);
  return ls;
}

// Keys of the nve protocol, shared by its own form and the LS form with growth_rate 0.
void read_nve_keys(const ObjectReader& reader, const std::string& time_path, const json& time,
                   const ObjectReader& collisions_owner, NveProtocol& nve) {
  nve.equilibration_time = reader.number("equilibration_time", at_least(0)).value_or(nve.equilibration_time);
  nve.time = read_number(time, time_path, above(0));
  nve.collisions = collisions_owner.integer("collisions", 1);
}

double read_nve_packing_fraction(const ObjectReader& reader, std::string_view key, int dimension) {
  return reader.number(key, {.low = 0, .low_open = true, .high = max_nve_packing_fraction(dimension)})
      .value_or(default_initial_packing_fraction(dimension));
}

NveProtocol read_nve(const ObjectReader& reader, int dimension) {
  reader.allow_only({"type", "packing_fraction", "equilibration_time", "time", "collisions"});
  NveProtocol nve;
  nve.packing_fraction = read_nve_packing_fraction(reader, "packing_fraction", dimension);
  read_nve_keys(reader, reader.path_of("time"), reader.required("time"), reader, nve);
  return nve;
}

// The form an NVE measurement had before it was its own protocol (an LS scene with growth_rate 0),
// still read as one: {"type": "ls", "initial_packing_fraction": phi, "growth_rate": 0,
// "equilibration_time": t_eq, "stop": {"time": t, "collisions": n}, "finish": "none"}.
NveProtocol read_nve_as_ls(const ObjectReader& reader, int dimension) {
  const std::string instead =
      " (growth_rate 0 is the NVE measurement: write {\"type\": \"nve\", \"packing_fraction\": ..., "
      "\"equilibration_time\": ..., \"time\": ...})";
  for (const std::string_view key : {"rescale_period", "finish"})
    if (const json* value = reader.find(key); value && !(key == "finish" && *value == "none"))
      throw ValidationError(reader.path_of(key) + ": does not apply to an equilibrium run" + instead);
  reader.allow_only({"type", "initial_packing_fraction", "growth_rate", "equilibration_time", "stop", "finish"});
  const ObjectReader stop = reader.object_or_empty("stop");
  for (const std::string_view key : {"reduced_pressure", "packing_fraction"})
    if (stop.find(key)) throw ValidationError(stop.path_of(key) + ": does not apply to an equilibrium run" + instead);
  stop.allow_only({"time", "collisions"});
  if (!stop.find("time")) throw ValidationError(stop.path_of("time") + ": required when growth_rate is 0" + instead);
  NveProtocol nve;
  nve.packing_fraction = read_nve_packing_fraction(reader, "initial_packing_fraction", dimension);
  read_nve_keys(reader, stop.path_of("time"), stop.required("time"), stop, nve);
  return nve;
}

McProtocol read_mc(const ObjectReader& reader, int dimension, const ParticleShape& shape) {
  reader.allow_only({"type", "initial_packing_fraction", "iterations", "tolerance", "acceptance_target", "finish"});
  McProtocol mc;
  mc.initial_packing_fraction =
      reader.number("initial_packing_fraction", {.low = 0, .high = max_initial_packing_fraction(dimension)})
          .value_or(mc.initial_packing_fraction);
  mc.iterations = reader.integer("iterations", 1).value_or(mc.iterations);
  mc.tolerance = reader.number("tolerance", at_least(0)).value_or(mc.tolerance);
  mc.acceptance_target = reader.number("acceptance_target", open_interval(0, 1)).value_or(mc.acceptance_target);
  mc.finish = reader.name("finish", scene_names::finishes).value_or(mc.finish);
  if (mc.finish == JammingFinish::slow_compression)
    fail(reader.path_of("finish"), "must be \"none\" or \"linear_programming\" for the mc protocol", reader.required("finish"));
  if (mc.finish == JammingFinish::linear_programming && !shape.is_sphere())
    fail(reader.path_of("finish"), "must be \"none\" for particles.shape \"" + std::string(shape_kind_name(shape.kind)) +
                                       "\" (the linear-programming finish jams spheres only)", reader.required("finish"));
  return mc;
}

// At most this many steps in a series (each a minimisation; its document holds one row per step).
constexpr double max_series_steps = 100000;

SoftSeries read_series(const ObjectReader& reader) {
  reader.allow_only({"dphi", "packing_fractions", "packings_at"});
  SoftSeries series;
  const bool grid = reader.find("dphi") != nullptr, schedule = reader.find("packing_fractions") != nullptr;
  if (grid == schedule)
    throw ValidationError(reader.path_of("dphi") + ": give exactly one of dphi (a logarithmic grid above the onset) and " +
                          reader.path_of("packing_fractions") + " (a linear schedule from the random centres)");
  double steps = 0;
  if (grid) {
    const ObjectReader dphi = reader.object("dphi");
    dphi.allow_only({"first", "last", "per_decade"});
    series.first = dphi.number("first", open_interval(0, 1)).value_or(series.first);
    series.last = dphi.number("last", open_interval(0, 1)).value_or(series.last);
    series.per_decade = dphi.integer("per_decade", 1).value_or(series.per_decade);
    if (series.last < series.first) fail(dphi.path_of("last"), "must be >= first (" + format_bound(series.first) + ")", series.last);
    steps = std::log10(series.last / series.first) * static_cast<double>(series.per_decade) + 1;
  } else {
    series.kind = SoftSeries::Kind::packing_fractions;
    const ObjectReader nu = reader.object("packing_fractions");
    nu.allow_only({"first", "turn", "last", "step"});
    series.first = nu.number("first", open_interval(0, 1)).value_or(0.5);
    series.turn = nu.number("turn", open_interval(0, 1)).value_or(series.turn);
    series.last = nu.number("last", open_interval(0, 1)).value_or(series.first);
    series.step = nu.number("step", above(0)).value_or(series.step);
    if (series.turn < series.first) fail(nu.path_of("turn"), "must be >= first (" + format_bound(series.first) + ")", series.turn);
    if (series.last > series.turn) fail(nu.path_of("last"), "must be <= turn (" + format_bound(series.turn) + ")", series.last);
    steps = (2 * series.turn - series.first - series.last) / series.step + 1;
  }
  if (steps > max_series_steps)
    throw ValidationError(reader.path_of(grid ? "dphi" : "packing_fractions") + ": " + format_bound(std::ceil(steps)) +
                          " steps, more than " + format_bound(max_series_steps));
  if (const json* at = reader.find("packings_at")) {
    const std::string path = reader.path_of("packings_at");
    if (!at->is_array()) fail(path, "must be an array of step indices", *at);
    for (std::size_t i = 0; i < at->size(); ++i)
      series.packings_at.push_back(read_integer((*at)[i], path + "[" + std::to_string(i) + "]", 0));
  }
  return series;
}

SoftProtocol read_soft(const ObjectReader& reader) {
  reader.allow_only({"type", "initial_packing_fraction", "potential", "energy_threshold", "initial_step",
                     "force_tolerance", "max_iterations", "gravity", "series"});
  SoftProtocol soft;
  soft.initial_packing_fraction =
      reader.number("initial_packing_fraction", {.low = 0, .high = 1, .high_open = true}).value_or(soft.initial_packing_fraction);
  const ObjectReader potential = reader.object_or_empty("potential");
  potential.allow_only({"alpha", "epsilon"});
  soft.alpha = potential.number("alpha", above(1)).value_or(soft.alpha);
  soft.epsilon = potential.number("epsilon", above(0)).value_or(soft.epsilon);
  soft.energy_threshold = reader.number("energy_threshold", above(0)).value_or(soft.energy_threshold);
  soft.initial_step = reader.number("initial_step", open_interval(0, 1)).value_or(soft.initial_step);
  soft.force_tolerance = reader.number("force_tolerance", above(0)).value_or(soft.force_tolerance);
  soft.max_iterations = reader.integer("max_iterations", 1).value_or(soft.max_iterations);
  soft.gravity = reader.number("gravity", above(0)).value_or(soft.gravity);
  if (reader.find("series")) {
    if (soft.gravity > 0)
      throw ValidationError(reader.path_of("series") + ": a series compresses above the jamming onset, which is not "
                                                       "defined under gravity (protocol.gravity)");
    soft.series = read_series(reader.object("series"));
  }
  return soft;
}

DepositionProtocol read_deposition(const ObjectReader& reader) {
  reader.allow_only({"type", "gravity", "restitution", "elastic_within", "settled_kinetic_energy", "collisions", "batches",
                     "final_compaction"});
  DepositionProtocol deposition;
  deposition.gravity = reader.number("gravity", above(0)).value_or(deposition.gravity);
  deposition.restitution = reader.number("restitution", open_interval(0, 1)).value_or(deposition.restitution);
  deposition.elastic_within = reader.number("elastic_within", at_least(0)).value_or(deposition.elastic_within);
  deposition.settled_kinetic_energy =
      reader.number("settled_kinetic_energy", above(0)).value_or(deposition.settled_kinetic_energy);
  deposition.collisions = reader.integer("collisions", 0).value_or(deposition.collisions);
  deposition.batches = reader.integer("batches", 1).value_or(deposition.batches);
  if (const json* compaction = reader.find("final_compaction")) {
    if (!compaction->is_boolean()) fail(reader.path_of("final_compaction"), "must be true or false", *compaction);
    deposition.final_compaction = compaction->get<bool>();
  }
  return deposition;
}

void read_protocol(const ObjectReader& reader, Scene& scene) {
  scene.protocol = reader.name("type", scene_names::protocols).value_or(scene.protocol);
  const json* growth_rate = reader.find("growth_rate");
  if (scene.protocol == Scene::ProtocolKind::ls && growth_rate && *growth_rate == 0) scene.protocol = Scene::ProtocolKind::nve;
  else if (scene.protocol == Scene::ProtocolKind::nve) growth_rate = nullptr;
  switch (scene.protocol) {
    case Scene::ProtocolKind::ls:
      scene.ls = read_ls(reader, scene.dimension, scene.count);
      break;
    case Scene::ProtocolKind::nve:
      scene.nve = growth_rate ? read_nve_as_ls(reader, scene.dimension) : read_nve(reader, scene.dimension);
      break;
    case Scene::ProtocolKind::mc:
      scene.mc = read_mc(reader, scene.dimension, scene.shape);
      break;
    case Scene::ProtocolKind::soft:
      scene.soft = read_soft(reader);
      break;
    case Scene::ProtocolKind::deposition:
      scene.deposition = read_deposition(reader);
      break;
  }
}

EngineOptions read_engine(const ObjectReader& reader) {
  reader.allow_only({"queue", "shell"});
  EngineOptions engine;
  engine.queue = reader.name("queue", scene_names::queues).value_or(engine.queue);
  // Thinner shells only rebuild lists on nearly every event, and the single-precision ball centres
  // (edmd/neighbour_list.hpp) need a shell well above their rounding.
  engine.shell = reader.number("shell", at_least(0.01)).value_or(engine.shell);
  return engine;
}

OutputOptions read_output(const ObjectReader& reader) {
  reader.allow_only({"length_unit"});
  OutputOptions output;
  output.length_unit = reader.name("length_unit", scene_names::length_units).value_or(output.length_unit);
  return output;
}

// The protocol key that gives the initial packing fraction, when the scene file gives it.
const char* given_packing_fraction_key(const ObjectReader& root) {
  const json* protocol = root.find("protocol");
  if (!protocol || !protocol->is_object()) return nullptr;
  for (const char* key : {"initial_packing_fraction", "packing_fraction"})
    if (protocol->contains(key)) return key;
  return nullptr;
}

// The highest initial packing fraction the scene's protocol starts from (its key's range).
double max_start_packing_fraction(const Scene& scene) {
  switch (scene.protocol) {
    case Scene::ProtocolKind::nve:
      return max_nve_packing_fraction(scene.dimension);
    case Scene::ProtocolKind::soft:
      return 1;
    case Scene::ProtocolKind::deposition:
      return max_insertion_packing_fraction(scene.dimension);
    default:
      return max_initial_packing_fraction(scene.dimension);
  }
}

// What the box and the container imply for the start: the packing fraction set once (by the
// protocol, or by box.lengths or a sphere container), within the protocol's range and, with walls,
// what random insertion reaches; walls for the event-driven and soft protocols; a container or a
// walled axis wider than the largest particle.
// A deposition falls along minus the last axis onto its floor: that axis walled, the box given by
// box.lengths, and a container only a cylinder along that axis (a falling periodic column never settles).
void check_deposition_box(const Scene& scene) {
  const int down = scene.dimension - 1;
  const char axis = "xyz"[down];
  if (scene.boundary.periodic[down])
    throw ValidationError(std::string("box.periodic: a deposition falls along -") + axis + ", which must be walled " +
                          "(its wall at 0 is the floor; a periodic column under gravity never settles)");
  if (scene.lengths.empty())
    throw ValidationError("box.lengths: a deposition needs the box's lengths (initial mean diameters), e.g. [10, 10, 40] "
                          "in 3D: the particles are inserted at random in it and fall to its floor");
  if (const auto& container = scene.boundary.container;
      container && (container->shape != Container::Shape::cylinder || container->axis != down))
    throw ValidationError(std::string("container: a deposition's container must be a cylinder along ") + axis +
                          " (the direction of gravity)");
  if (scene.deposition.batches > scene.count)
    fail("protocol.batches", "must be at most particles.count, " + std::to_string(scene.count) + " (batches of at least one particle)",
         scene.deposition.batches);
}

void check_initial_packing_fraction(const ObjectReader& root, const Scene& scene) {
  if (scene.protocol == Scene::ProtocolKind::deposition) check_deposition_box(scene);
  const bool walled = !scene.boundary.fully_periodic(scene.dimension);
  const std::string box_key = scene.lengths.empty() ? "container.radius" : "box.lengths";
  if (walled && scene.protocol == Scene::ProtocolKind::mc)
    throw ValidationError(std::string(scene.boundary.container ? "container" : "box.periodic") + ": the " +
                          std::string(scene_names::name_of(scene.protocol, scene_names::protocols)) +
                          " protocol runs in periodic boxes only; walls and containers are for the event-driven "
                          "protocols (ls, nve, deposition)");
  const char* given = given_packing_fraction_key(root);
  if (packing_fraction_follows_from_box(scene) && given)
    throw ValidationError(box_key + " and protocol." + given + ": both set the initial packing fraction (" + box_key +
                          " with the particle count fixes it); give one");
  const std::vector<double> radii = make_relative_radii(scene);
  const double largest_radius = *std::ranges::max_element(radii);
  if (const auto& container = scene.boundary.container; container && !(container->radius > largest_radius))
    fail("container.radius", "must exceed the largest particle's initial radius, " + format_bound(largest_radius),
         container->radius);
  const double phi = box_packing_fraction(scene);
  const std::string phi_key =
      packing_fraction_follows_from_box(scene) ? box_key : std::string("protocol.") + (given ? given : "initial_packing_fraction");
  if (scene.protocol == Scene::ProtocolKind::soft && scene.soft.gravity > 0 && scene.boundary.periodic[scene.dimension - 1])
    throw ValidationError(std::string("protocol.gravity: acts along -") + "xyz"[scene.dimension - 1] +
                          ", which must be walled (box.periodic; a periodic column under gravity has no floor)");
  // Soft spheres start from random centres, overlaps allowed: no insertion limit.
  const double highest = walled && scene.protocol != Scene::ProtocolKind::soft ? std::min(max_start_packing_fraction(scene), max_insertion_packing_fraction(scene.dimension))
                                : max_start_packing_fraction(scene);
  if (!(phi <= highest))
    throw ValidationError(phi_key + ": the initial packing fraction would be " + format_bound(phi) + ", above " +
                          format_bound(highest) +
                          (walled ? " (with walls the start is random insertion, which saturates near 0.38 in 3D and "
                                    "0.55 in 2D)"
                                  : " (the protocol's highest start)"));
  const std::vector<double> lengths = box_lengths(scene, radii, phi);
  for (int a = 0; a < scene.dimension; ++a)
    if (scene.boundary.has_planar_walls(a) && !(lengths[a] > 2 * largest_radius))
      throw ValidationError((scene.lengths.empty() ? phi_key : "box.lengths") + ": the box between the walls along " +
                            "xyz"[a] + " would be " + format_bound(lengths[a]) +
                            ", not wider than the largest particle's initial diameter " + format_bound(2 * largest_radius));
}

}  // namespace

Scene parse_scene(const json& document) {
  const ObjectReader root(document, "");
  root.allow_only({"dimension", "particles", "box", "container", "protocol", "seed", "engine", "output"});
  Scene scene;
  const json& dimension = root.required("dimension");
  if (!dimension.is_number() || (dimension != 2 && dimension != 3)) fail("dimension", "must be 2 or 3", dimension);
  scene.dimension = dimension.get<double>() == 2 ? 2 : 3;

  const ObjectReader particles = root.object("particles");
  particles.allow_only({"count", "distribution", "shape"});
  scene.count = read_integer(particles.required("count"), particles.path_of("count"), 2);
  if (scene.count > max_particle_count)
    fail(particles.path_of("count"), "must be at most " + std::to_string(max_particle_count) +
                                         " (the event engine indexes particles with 32-bit integers)", particles.required("count"));
  if (particles.find("distribution"))
    scene.distribution = read_distribution(particles.object("distribution"), scene.count);
  if (const json* shape = particles.find("shape")) scene.shape = shape_from_json(*shape, particles.path_of("shape"), scene.dimension);

  read_box_and_container(root, scene);
  read_protocol(root.object_or_empty("protocol"), scene);
  if (!scene.shape.is_sphere() && scene.protocol != Scene::ProtocolKind::mc)
    throw ValidationError("particles.shape: \"" + std::string(shape_kind_name(scene.shape.kind)) + "\" particles are grown by the mc " +
                          "protocol only; the " + std::string(scene_names::name_of(scene.protocol, scene_names::protocols)) +
                          " protocol takes spheres");
  check_initial_packing_fraction(root, scene);
  scene.seed = root.integer("seed", 0).value_or(scene.seed);
  scene.engine = read_engine(root.object_or_empty("engine"));
  scene.output = read_output(root.object_or_empty("output"));
  check_box_holds_growth(scene);
  return scene;
}

ParticleShape shape_from_json(const json& value, const std::string& path, int dimension) {
  const ObjectReader reader(value, path);
  reader.allow_only({"type", "aspect"});
  ParticleShape shape;
  const json& type = reader.required("type");
  if (!type.is_string()) fail(reader.path_of("type"), "must be a string", type);
  try {
    shape.kind = shape_kind_from_name(type.get<std::string>());
  } catch (const std::invalid_argument& error) {
    throw ValidationError(reader.path_of("type") + ": " + error.what());
  }
  // The type against the dimension first (aspect 1 suits every type), then the aspect.
  const auto check = [&](const ParticleShape& candidate, std::string_view key) {
    try {
      validate_shape(candidate, dimension);
    } catch (const std::invalid_argument& error) {
      throw ValidationError(reader.path_of(key) + ": " + error.what());
    }
  };
  check(shape, "type");
  shape.aspect = reader.number("aspect", above(0)).value_or(shape.aspect);
  check(shape, "aspect");
  return shape;
}

Scene load_scene(const std::string& path) {
  const json document = load_json(path);
  try {
    return parse_scene(document);
  } catch (const ValidationError& error) {
    throw ValidationError(path + ": " + error.what());
  }
}

}  // namespace hardpack
