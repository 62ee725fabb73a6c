#include "render_shapes.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "interop/particle_orientation.hpp"

namespace hardpack::cli {
namespace {

using nlohmann::json;
using Offset = std::array<double, 2>;

constexpr int kSides = 48;  // polygon sides of a full turn: smooth at the sizes drawn

// The lab xy components of the body long axis (x in 2D, z in 3D) of particle i.
Offset projected_axis(const Packing& packing, std::size_t i) {
  const auto [w, x, y, z] = orientation_quaternion(packing, i);
  if (packing.dimension == 2) return {1 - 2 * (y * y + z * z), 2 * (x * y + w * z)};
  return {2 * (x * z + w * y), 2 * (y * z - w * x)};
}

// The capsule of radius r around the segment from -h u to +h u (u in the plane, |u| <= 1): a half
// turn around each end. h = 0 gives a circle centred at `centre`.
json capsule(const Offset& centre, const Offset& u, double h, double r) {
  const double angle = std::atan2(u[1], u[0]);
  json polygon = json::array();
  for (int end : {1, -1})
    for (int k = 0; k <= kSides / 2; ++k) {
      const double t = angle - std::numbers::pi / 2 + (end > 0 ? 0 : std::numbers::pi) + std::numbers::pi * k / (kSides / 2);
      polygon.push_back({centre[0] + end * h * u[0] + r * std::cos(t), centre[1] + end * h * u[1] + r * std::sin(t)});
    }
  return polygon;
}

json ellipse(const Offset& u, double a, double b) {
  json polygon = json::array();
  for (int k = 0; k < kSides; ++k) {
    const double t = 2 * std::numbers::pi * k / kSides, along = a * std::cos(t), across = b * std::sin(t);
    polygon.push_back({along * u[0] - across * u[1], along * u[1] + across * u[0]});
  }
  return polygon;
}

}  // namespace

void add_shape_outlines(json& panel, const Packing& packing) {
  if (packing.shape.is_sphere()) return;
  json outlines = json::array(), reach = json::array();
  const double a = packing.shape.aspect;
  for (std::size_t i = 0; i < packing.size(); ++i) {
    const double r = packing.radii[i];
    const Offset u = projected_axis(packing, i);
    switch (packing.shape.kind) {
      case ShapeKind::ellipse:
        outlines.push_back({ellipse(u, a * r, r)});
        reach.push_back(a * r);
        break;
      case ShapeKind::spherocylinder:
        outlines.push_back({capsule({0, 0}, u, (a - 1) * r, r)});
        reach.push_back(a * r);
        break;
      case ShapeKind::dimer: {
        const double c = a * r;
        outlines.push_back({capsule({-c * u[0], -c * u[1]}, u, 0, r), capsule({c * u[0], c * u[1]}, u, 0, r)});
        reach.push_back((1 + a) * r);
        break;
      }
      case ShapeKind::sphere: break;
    }
  }
  panel["outlines"] = std::move(outlines);
  panel["reach"] = std::move(reach);
}

}  // namespace hardpack::cli
