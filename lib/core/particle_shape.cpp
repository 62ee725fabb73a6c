#include "core/particle_shape.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/geometry.hpp"

namespace hardpack {

const char* shape_kind_name(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::sphere: return "sphere";
    case ShapeKind::ellipse: return "ellipse";
    case ShapeKind::spherocylinder: return "spherocylinder";
    case ShapeKind::dimer: return "dimer";
  }
  return "?";
}

ShapeKind shape_kind_from_name(const std::string& name) {
  for (ShapeKind kind : {ShapeKind::sphere, ShapeKind::ellipse, ShapeKind::spherocylinder, ShapeKind::dimer})
    if (name == shape_kind_name(kind)) return kind;
  throw std::invalid_argument("unknown shape type \"" + name +
                              "\" (expected \"sphere\", \"ellipse\", \"spherocylinder\" or \"dimer\")");
}

int orientation_width(const ParticleShape& shape, int dimension) {
  if (shape.is_sphere()) return 0;
  return dimension == 2 ? 1 : 4;
}

void validate_shape(const ParticleShape& shape, int dimension) {
  const std::string name = shape_kind_name(shape.kind);
  if (shape.kind == ShapeKind::ellipse && dimension != 2)
    throw std::invalid_argument("shape \"ellipse\" exists in 2D only (use \"spherocylinder\" or \"dimer\" in 3D)");
  if (shape.kind == ShapeKind::spherocylinder && dimension != 3)
    throw std::invalid_argument("shape \"spherocylinder\" exists in 3D only (use \"ellipse\" or \"dimer\" in 2D)");
  if (!std::isfinite(shape.aspect))
    throw std::invalid_argument("shape \"" + name + "\": aspect must be a finite number");
  const bool dimer = shape.kind == ShapeKind::dimer;
  if (dimer ? !(shape.aspect > 0) : !(shape.aspect >= 1))
    throw std::invalid_argument("shape \"" + name + "\": aspect must be " + (dimer ? "> 0" : ">= 1") + ", got " +
                                std::to_string(shape.aspect));
  if (shape.kind == ShapeKind::sphere && shape.aspect != 1)
    throw std::invalid_argument("shape \"sphere\" takes no aspect other than 1");
}

double particle_volume(const ParticleShape& shape, int dimension, double radius) {
  const double r = radius, a = shape.aspect;
  switch (shape.kind) {
    case ShapeKind::sphere: return ball_volume(dimension, r);
    case ShapeKind::ellipse: return std::numbers::pi * a * r * r;
    case ShapeKind::spherocylinder: return ball_volume(3, r) + std::numbers::pi * r * r * 2 * r * (a - 1);
    case ShapeKind::dimer: {
      const double c = 2 * a * r;  // centre distance
      double overlap = 0;
      if (c < 2 * r) {
        if (dimension == 2)
          overlap = 2 * r * r * std::acos(c / (2 * r)) - c / 2 * std::sqrt(4 * r * r - c * c);
        else
          overlap = std::numbers::pi * (4 * r + c) * (2 * r - c) * (2 * r - c) / 12;
      }
      return 2 * ball_volume(dimension, r) - overlap;
    }
  }
  return 0;
}

int degrees_of_freedom(const ParticleShape& shape, int dimension) {
  if (shape.is_sphere()) return dimension;
  return dimension == 2 ? 3 : 5;
}

}  // namespace hardpack
