#pragma once
// Hard walls as effects of the event-driven engine (role `wall`, effects.hpp): fixed, smooth, of
// infinite mass. A wall closes the axes across it (closed_axes, a bitmask): the engine's neighbour
// lists then have no periodic images along them and positions are not wrapped there.
//   PlanarWalls<Dim, Axes>   walls at 0 and L_k on every axis k in Axes (2 Dim faces, 2k at 0, 2k+1 at L_k)
//   CylinderWall<Axis>       3D: |x - c| <= R across Axis, periodic along it (or closed by PlanarWalls too)
//   SphereWall<Dim>          |x - c| <= R (a circle in 2D)
// A wall provides, for a particle at now (x, v, the acceleration g of the motion policy, its radius
// r and rate a):
//   double contact_time(x, v, g, r, a) const;     the time from now of its next contact, never if none
//   WallHit<Dim> contact(x, v, g, r, a) const; at that event: the unit normal towards the wall, the face
//   void record(int face, double impulse);        the impulse per unit mass the face gave (the engine applies it)
//   bool contains(x, r) const;   void check(box, g) const;   (throws std::invalid_argument)
// Bookkeeping per face: contacts and the impulse sum. The pressure on a face over a time T is
// impulse / (area(face) T) per unit mass. The engine adds r J for each contact to the collision
// virial, so that reduced_pressure() stays the exact mechanical pressure P V / (N kT) of the walled
// system, V the volume inside the walls (the virial theorem with the wall force at the contact point:
// P d V T = 2 integral KE dt + sum sigma_ij J_ij + sum r_i J_wall, at uniform P, i.e. without gravity).
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/vector.hpp"
#include "edmd/effects.hpp"
#include "edmd/wall_prediction.hpp"

namespace hardpack {

template <int Dim>
struct WallHit {
  Vec<Dim> normal;  // unit, from the particle's centre towards the wall
  int face = 0;
};

template <std::size_t Faces>
struct WallBookkeeping {
  std::array<double, Faces> impulse{};       // sum of J per unit mass, per face
  std::array<std::uint64_t, Faces> contacts{};
  void record(int face, double j) {
    impulse[face] += j;
    ++contacts[face];
  }
};

template <int Dim, unsigned Axes>
struct PlanarWalls : WallBookkeeping<2 * Dim> {
  static constexpr EffectRole role = EffectRole::wall;
  static constexpr unsigned closed_axes = Axes;
  static constexpr bool closes(int k) { return (Axes >> k) & 1u; }
  Vec<Dim> box = Vec<Dim>::Ones();

  explicit PlanarWalls(const Vec<Dim>& lengths) : box(lengths) {}

  // Face f's gap closing time: f = 2k the wall at 0 (gap x_k - r), 2k + 1 the wall at L_k.
  double face_time(int f, const Vec<Dim>& x, const Vec<Dim>& v, const Vec<Dim>& g, double r, double a) const {
    const int k = f / 2;
    if (f % 2 == 0) return predict_gap_closing(x[k] - r, v[k] - a, g[k]);
    return predict_gap_closing(box[k] - x[k] - r, -v[k] - a, -g[k]);
  }
  double contact_time(const Vec<Dim>& x, const Vec<Dim>& v, const Vec<Dim>& g, double r, double a) const {
    double first = never;
    for (int f = 0; f < 2 * Dim; ++f)
      if (closes(f / 2)) first = std::min(first, face_time(f, x, v, g, r, a));
    return first;
  }
  // The face whose contact comes first now (the one touched; at a corner the one still approached).
  WallHit<Dim> contact(const Vec<Dim>& x, const Vec<Dim>& v, const Vec<Dim>& g, double r, double a) const {
    WallHit<Dim> hit{Vec<Dim>::Zero(), 0};
    if constexpr (Axes != 0) {  // walls on no axis have no contact
      double first = never;
      hit.face = -1;
      for (int f = 0; f < 2 * Dim; ++f) {
        if (!closes(f / 2)) continue;
        const double t = face_time(f, x, v, g, r, a);
        if (t < first || hit.face < 0) {
          first = t;
          hit.face = f;
        }
      }
      hit.normal[hit.face / 2] = hit.face % 2 == 0 ? -1.0 : 1.0;
    }
    return hit;
  }
  bool contains(const Vec<Dim>& x, double r) const {
    for (int k = 0; k < Dim; ++k)
      if (closes(k) && (x[k] - r < -1e-9 * r || box[k] - x[k] - r < -1e-9 * r)) return false;
    return true;
  }
  void check(const Vec<Dim>& engine_box, const Vec<Dim>& /*g*/) const {
    for (int k = 0; k < Dim; ++k)
      if (closes(k) && box[k] != engine_box[k])
        throw std::invalid_argument("planar walls: their box differs from the engine's along axis " + std::to_string(k));
  }
  double area(int face) const {
    double a = 1;
    for (int k = 0; k < Dim; ++k)
      if (k != face / 2) a *= box[k];
    return a;
  }
};

template <int Axis>
struct CylinderWall : WallBookkeeping<1> {
  static constexpr EffectRole role = EffectRole::wall;
  static constexpr unsigned closed_axes = every_axis(3) & ~(1u << Axis);
  Vec<3> centre = Vec<3>::Zero();  // its component along Axis is ignored
  double radius = 0;
  double length = 0;  // along Axis, the box's: for the area

  CylinderWall(const Vec<3>& c, double r, double l) : centre(c), radius(r), length(l) { centre[Axis] = 0; }

  Vec<3> across(const Vec<3>& u) const {
    Vec<3> w = u;
    w[Axis] = 0;
    return w;
  }
  double contact_time(const Vec<3>& x, const Vec<3>& v, const Vec<3>& /*g along Axis*/, double r, double a) const {
    return predict_inner_contact<3>(across(x) - centre, across(v), radius - r, a);
  }
  WallHit<3> contact(const Vec<3>& x, const Vec<3>&, const Vec<3>&, double, double) const {
    return {(across(x) - centre).normalized(), 0};
  }
  bool contains(const Vec<3>& x, double r) const { return (across(x) - centre).norm() <= radius - r + 1e-9 * r; }
  void check(const Vec<3>& box, const Vec<3>& g) const {
    if (across(g) != Vec<3>::Zero()) throw std::invalid_argument("cylinder wall: gravity must be along its axis");
    if (!(radius > 0) || length != box[Axis]) throw std::invalid_argument("cylinder wall: radius <= 0 or length differs from the box's");
    for (int k = 0; k < 3; ++k)
      if (k != Axis && (centre[k] - radius < 0 || centre[k] + radius > box[k]))
        throw std::invalid_argument("cylinder wall: it does not fit in the box across axis " + std::to_string(k));
  }
  double area(int /*face*/) const { return 2 * std::numbers::pi * radius * length; }
  double volume() const { return std::numbers::pi * radius * radius * length; }
};

template <int Dim>
struct SphereWall : WallBookkeeping<1> {
  static constexpr EffectRole role = EffectRole::wall;
  static constexpr unsigned closed_axes = every_axis(Dim);
  Vec<Dim> centre = Vec<Dim>::Zero();
  double radius = 0;

  SphereWall(const Vec<Dim>& c, double r) : centre(c), radius(r) {}

  double contact_time(const Vec<Dim>& x, const Vec<Dim>& v, const Vec<Dim>& /*g = 0*/, double r, double a) const {
    return predict_inner_contact<Dim>(x - centre, v, radius - r, a);
  }
  WallHit<Dim> contact(const Vec<Dim>& x, const Vec<Dim>&, const Vec<Dim>&, double, double) const {
    return {(x - centre).normalized(), 0};
  }
  bool contains(const Vec<Dim>& x, double r) const { return (x - centre).norm() <= radius - r + 1e-9 * r; }
  void check(const Vec<Dim>& box, const Vec<Dim>& g) const {
    if (g != Vec<Dim>::Zero()) throw std::invalid_argument("sphere wall: gravity is not supported (its contact would be a quartic)");
    for (int k = 0; k < Dim; ++k)
      if (!(radius > 0) || centre[k] - radius < 0 || centre[k] + radius > box[k])
        throw std::invalid_argument("sphere wall: it does not fit in the box along axis " + std::to_string(k));
  }
  double area(int /*face*/) const { return Dim == 2 ? 2 * std::numbers::pi * radius : 4 * std::numbers::pi * radius * radius; }
  double volume() const { return Dim == 2 ? std::numbers::pi * radius * radius : 4.0 / 3 * std::numbers::pi * radius * radius * radius; }
};

}  // namespace hardpack
