// The scene as run, every field with its default filled in (scene_to_json).
#include <algorithm>

#include "core/boundary_json.hpp"
#include "scene/initial_conditions.hpp"
#include "scene/scene.hpp"
#include "scene/scene_names.hpp"

namespace hardpack {
namespace {

using nlohmann::json;
using scene_names::name_of;

json distribution_to_json(const SizeDistribution& distribution) {
  json out = {{"type", name_of(distribution.kind, scene_names::distributions)}};
  switch (distribution.kind) {
    case SizeDistribution::Kind::monodisperse:
      break;
    case SizeDistribution::Kind::bidisperse:
      out["ratio"] = distribution.ratio;
      out["fraction_small"] = distribution.fraction_small;
      break;
    case SizeDistribution::Kind::uniform:
      out["width"] = distribution.width;
      break;
    case SizeDistribution::Kind::list:
      out["radii"] = distribution.radii;
      break;
  }
  return out;
}

json stop_to_json(const StopCriteria& stop) {
  json out = {{"reduced_pressure", stop.reduced_pressure}};
  if (stop.packing_fraction) out["packing_fraction"] = *stop.packing_fraction;
  if (stop.collisions) out["collisions"] = *stop.collisions;
  return out;
}

// box.periodic as true when every axis is periodic (as every scene before walls), else per axis.
json box_to_json(const Scene& scene) {
  json periodic = true;
  if (!std::ranges::all_of(scene.boundary.periodic.begin(), scene.boundary.periodic.begin() + scene.dimension,
                           [](bool p) { return p; }))
    periodic = std::vector<bool>(scene.boundary.periodic.begin(), scene.boundary.periodic.begin() + scene.dimension);
  json out = {{"periodic", periodic}};
  if (!scene.lengths.empty()) out["lengths"] = scene.lengths;
  else if (!scene.boundary.container) out["aspect"] = box_aspect(scene);
  return out;
}

json protocol_to_json(const Scene& scene) {
  json out = {{"type", name_of(scene.protocol, scene_names::protocols)}};
  switch (scene.protocol) {
    case Scene::ProtocolKind::ls: {
      const LsProtocol& ls = scene.ls;
      if (!packing_fraction_follows_from_box(scene)) out["initial_packing_fraction"] = ls.initial_packing_fraction;
      out["growth_rate"] = ls.growth_rate;
      out["rescale_period"] = ls.rescale_period;
      out["stop"] = stop_to_json(ls.stop);
      out["finish"] = name_of(ls.finish, scene_names::finishes);
      break;
    }
    case Scene::ProtocolKind::nve: {
      const NveProtocol& nve = scene.nve;
      if (!packing_fraction_follows_from_box(scene)) out["packing_fraction"] = nve.packing_fraction;
      out["equilibration_time"] = nve.equilibration_time;
      out["time"] = nve.time;
      if (nve.collisions) out["collisions"] = *nve.collisions;
      break;
    }
    case Scene::ProtocolKind::mc: {
      const McProtocol& mc = scene.mc;
      out["initial_packing_fraction"] = mc.initial_packing_fraction;
      out["iterations"] = mc.iterations;
      out["tolerance"] = mc.tolerance;
      out["acceptance_target"] = mc.acceptance_target;
      out["finish"] = name_of(mc.finish, scene_names::finishes);
      break;
    }
    case Scene::ProtocolKind::soft: {
      const SoftProtocol& soft = scene.soft;
      out["initial_packing_fraction"] = soft.initial_packing_fraction;
      out["potential"] = {{"alpha", soft.alpha}, {"epsilon", soft.epsilon}};
      out["energy_threshold"] = soft.energy_threshold;
      out["initial_step"] = soft.initial_step;
      out["force_tolerance"] = soft.force_tolerance;
      out["max_iterations"] = soft.max_iterations;
      if (soft.gravity > 0) out["gravity"] = soft.gravity;
      if (const auto& series = soft.series) {
        out["series"] = series->kind == SoftSeries::Kind::excess_packing_fractions
                            ? json{{"dphi", {{"first", series->first}, {"last", series->last}, {"per_decade", series->per_decade}}}}
                            : json{{"packing_fractions",
                                    {{"first", series->first}, {"turn", series->turn}, {"last", series->last}, {"step", series->step}}}};
        out["series"]["packings_at"] = series->packings_at;
      }
      break;
    }
    case Scene::ProtocolKind::deposition: {
      const DepositionProtocol& deposition = scene.deposition;
      out["gravity"] = deposition.gravity;
      out["restitution"] = deposition.restitution;
      out["elastic_within"] = deposition.elastic_within;
      out["settled_kinetic_energy"] = deposition.settled_kinetic_energy;
      out["collisions"] = deposition.collisions;
      out["batches"] = deposition.batches;
      out["final_compaction"] = deposition.final_compaction;
      break;
    }
  }
  return out;
}

}  // namespace

json scene_to_json(const Scene& scene) {
  json out = {{"dimension", scene.dimension},
              {"particles", {{"count", scene.count}, {"distribution", distribution_to_json(scene.distribution)}}},
              {"box", box_to_json(scene)},
              {"protocol", protocol_to_json(scene)},
              {"seed", scene.seed},
              {"engine", {{"queue", name_of(scene.engine.queue, scene_names::queues)}, {"shell", scene.engine.shell}}},
              {"output", {{"length_unit", length_unit_name(scene.output.length_unit)}}}};
  // Spheres stay unwritten, so that sphere scenes (and the packing files holding them) read as before.
  if (!scene.shape.is_sphere())
    out["particles"]["shape"] = shape_to_json(scene.shape);
  if (scene.boundary.container) out["container"] = container_to_json(*scene.boundary.container);
  return out;
}

json shape_to_json(const ParticleShape& shape) {
  return {{"type", shape_kind_name(shape.kind)}, {"aspect", shape.aspect}};
}

std::string jamming_finish_name(JammingFinish finish) { return std::string(name_of(finish, scene_names::finishes)); }

std::string length_unit_name(LengthUnit unit) { return std::string(name_of(unit, scene_names::length_units)); }

}  // namespace hardpack
