#include "soft/soft_system.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "analysis/pair_search.hpp"
#include "core/geometry.hpp"

namespace hardpack::soft {

SoftSystem::SoftSystem(const Packing& packing, const SoftPotential& potential, double skin, double gravity)
    : packing_(packing), potential_(potential), skin_(skin), gravity_(gravity) {
  check_packing_arrays(packing, "soft-sphere system");
  check_boundary(packing.boundary, packing.box);
  check_soft_potential(potential);
  if (!(skin > 0) || !std::isfinite(skin))
    throw std::invalid_argument("soft-sphere system: the Verlet skin must be finite and > 0, got " + std::to_string(skin));
  if (!(gravity >= 0) || !std::isfinite(gravity))
    throw std::invalid_argument("soft-sphere system: gravity must be finite and >= 0, got " + std::to_string(gravity));
  const int down = packing.dimension - 1;
  if (gravity > 0 && packing.boundary.periodic[down])
    throw std::invalid_argument(std::string("soft-sphere system: gravity acts along -") + "xyz"[down] +
                                ", which must be walled (a periodic column under gravity has no floor)");
  for (std::size_t i = 0; i < packing.size(); ++i)
    if (!(packing.boundary.clearance(packing.box, packing.position(i)) > 0))
      throw std::invalid_argument("soft-sphere system: particle " + std::to_string(i) +
                                  "'s centre is not inside the walls or the container (positions[" + std::to_string(i) + "])");
}

bool SoftSystem::list_is_stale(const std::vector<double>& positions) const {
  if (built_at_.size() != positions.size()) return true;
  const int d = packing_.dimension;
  const double limit = skin_ * skin_ / 4;
  for (std::size_t i = 0; i < packing_.size(); ++i) {
    double moved = 0;
    for (int a = 0; a < d; ++a) {
      const double step = positions[i * d + a] - built_at_[i * d + a];
      moved += step * step;
    }
    if (moved > limit) return true;
  }
  return false;
}

void SoftSystem::build_list(const std::vector<double>& positions) {
  const int d = packing_.dimension;
  if (positions.size() != packing_.size() * d)
    throw std::invalid_argument("soft-sphere system: " + std::to_string(positions.size()) + " coordinates for " +
                                std::to_string(packing_.size()) + " particles in " + std::to_string(d) + "D");
  for (std::size_t k = 0; k < positions.size(); ++k) {
    if (!std::isfinite(positions[k]))
      throw std::runtime_error("soft-sphere system: a coordinate is not finite (the minimisation diverged)");
    packing_.positions[k] = positions[k];
  }
  for (std::size_t i = 0; i < packing_.size(); ++i) packing_.boundary.wrap(packing_.box, &packing_.positions[i * d]);
  built_at_ = positions;
  near_walls_.clear();
  if (!packing_.boundary.fully_periodic(d))
    for (std::uint32_t i = 0; i < packing_.size(); ++i)
      if (packing_.boundary.clearance(packing_.box, packing_.position(i)) < packing_.radii[i] + skin_) near_walls_.push_back(i);
  pairs_.clear();
  for_each_pair_below_surface_gap(packing_, {skin_, 0}, [&](std::uint32_t i, std::uint32_t j, const double* s) {
    ListedPair pair{i, j, {0, 0, 0}};
    // The search's separation through its image, as a whole number of box lengths on the unwrapped
    // positions: exact, so the pair's separation is formed from the positions alone afterwards.
    for (int a = 0; a < std::min(d, 3); ++a) {
      const double image = std::nearbyint((s[a] - (positions[j * d + a] - positions[i * d + a])) / packing_.box[a]);
      if (std::abs(image) > 127)
        throw std::invalid_argument("soft-sphere system: a pair meets through its image " + std::to_string(image) +
                                    " box lengths away (box.lengths too short for the particles)");
      pair.image[a] = static_cast<std::int8_t>(image);
    }
    pairs_.push_back(pair);
  });
  ++builds_;
}

// Calls visit(pair, s, r, sigma) for every listed pair closer than its contact distance sigma.
template <int Dim, class PairVisitor>
void SoftSystem::for_each_overlap(const std::vector<double>& positions, PairVisitor&& visit) const {
  const double* x = positions.data();
  const double* radii = packing_.radii.data();
  double box[Dim];
  for (int a = 0; a < Dim; ++a) box[a] = packing_.box[a];
  for (const ListedPair& pair : pairs_) {
    double s[Dim];
    double r2 = 0;
    for (int a = 0; a < Dim; ++a) {
      s[a] = x[pair.j * Dim + a] - x[pair.i * Dim + a] + pair.image[a] * box[a];
      r2 += s[a] * s[a];
    }
    const double sigma = radii[pair.i] + radii[pair.j];
    if (r2 < sigma * sigma) visit(pair, s, std::sqrt(r2), sigma);
  }
}

// Calls visit(i, contact) for every wall contact of a listed particle closer than its radius.
template <int Dim, class WallVisitor>
void SoftSystem::for_each_wall_overlap(const std::vector<double>& positions, WallVisitor&& visit) const {
  for (const std::uint32_t i : near_walls_)
    for (const WallContact& contact : packing_.boundary.wall_contacts(packing_.box, &positions[i * Dim], packing_.radii[i], 0))
      visit(i, contact);
}

template <int Dim>
SoftEvaluation SoftSystem::evaluate_in(const std::vector<double>& positions, std::vector<double>& forces) const {
  SoftEvaluation result;
  forces.assign(positions.size(), 0.0);
  double* force = forces.data();
  double energy = 0, virial = 0;
  std::size_t overlapping = 0;
  for_each_overlap<Dim>(positions, [&](const ListedPair& pair, const double* s, double r, double sigma) {
    ++overlapping;
    // A pair at r = 0 (coincident centres) has no direction: it is pushed apart by the other pairs.
    if (r == 0) {
      energy += pair_interaction(potential_, 1, 1 / sigma).energy;
      return;
    }
    // One division gives 1 / sigma and 1 / r.
    const double inverse_product = 1 / (sigma * r);
    const PairInteraction interaction = pair_interaction(potential_, 1 - r * r * inverse_product, r * inverse_product);
    energy += interaction.energy;
    virial += r * interaction.force;
    const double scale = interaction.force * sigma * inverse_product;  // f / r
    for (int a = 0; a < Dim; ++a) {
      force[pair.i * Dim + a] -= scale * s[a];
      force[pair.j * Dim + a] += scale * s[a];
    }
  });
  result.energy = energy;
  result.virial = virial;
  result.overlapping_pairs = overlapping;
  for_each_wall_overlap<Dim>(positions, [&](std::uint32_t i, const WallContact& contact) {
    const double r = packing_.radii[i];
    const PairInteraction interaction = pair_interaction(potential_, -contact.relative_gap, 1 / r);
    result.energy += interaction.energy;
    result.virial += r * (1 + contact.relative_gap) * interaction.force;
    result.wall_forces[contact.wall] += interaction.force;
    ++result.wall_contacts;
    for (int a = 0; a < Dim; ++a) forces[i * Dim + a] += interaction.force * contact.normal[a];
  });
  if (gravity_ > 0)
    for (std::size_t i = 0; i < packing_.size(); ++i) {
      result.gravitational_energy += gravity_ * positions[i * Dim + Dim - 1];
      forces[i * Dim + Dim - 1] -= gravity_;
    }
  return result;
}

double SoftSystem::stiffness_bound(const std::vector<double>& positions) {
  if (list_is_stale(positions)) build_list(positions);
  std::vector<double> row(packing_.size(), 0.0);
  const auto add = [&](const ListedPair& pair, const double*, double r, double sigma) {
    const double radial = pair_radial_stiffness(potential_, 1 - r / sigma, sigma);
    row[pair.i] += 2 * radial;
    row[pair.j] += 2 * radial;
  };
  const auto add_wall = [&](std::uint32_t i, const WallContact& contact) {
    const double r = packing_.radii[i], overlap = -contact.relative_gap;
    double bound = pair_radial_stiffness(potential_, overlap, r);
    if (contact.wall == container_wall)
      bound += pair_interaction(potential_, overlap, 1 / r).force / (packing_.boundary.container->radius - r * (1 + contact.relative_gap));
    row[i] += bound;
  };
  if (packing_.dimension == 2) {
    for_each_overlap<2>(positions, add);
    for_each_wall_overlap<2>(positions, add_wall);
  } else {
    for_each_overlap<3>(positions, add);
    for_each_wall_overlap<3>(positions, add_wall);
  }
  return row.empty() ? 0 : *std::max_element(row.begin(), row.end());
}

std::vector<OverlappingPair> SoftSystem::overlapping_pairs(const std::vector<double>& positions) {
  if (list_is_stale(positions)) build_list(positions);
  std::vector<OverlappingPair> found;
  const auto keep = [&](const ListedPair& pair, const double* s, double r, double sigma) {
    OverlappingPair overlapping{pair.i, pair.j, sigma, r, {0, 0, 0}};
    for (int a = 0; a < packing_.dimension; ++a) overlapping.separation[a] = s[a];
    found.push_back(overlapping);
  };
  if (packing_.dimension == 2)
    for_each_overlap<2>(positions, keep);
  else
    for_each_overlap<3>(positions, keep);
  return found;
}

SoftEvaluation SoftSystem::evaluate(const std::vector<double>& positions, std::vector<double>& forces) {
  if (list_is_stale(positions)) build_list(positions);
  return packing_.dimension == 2 ? evaluate_in<2>(positions, forces) : evaluate_in<3>(positions, forces);
}

double SoftSystem::pressure(const SoftEvaluation& evaluation) const {
  return evaluation.virial / (packing_.dimension * packing_.boundary.container_volume(packing_.box));
}

std::array<double, container_wall + 1> SoftSystem::wall_pressures(const SoftEvaluation& evaluation) const {
  std::array<double, container_wall + 1> pressures{};
  for (int wall = 0; wall <= container_wall; ++wall)
    if (evaluation.wall_forces[wall] > 0) pressures[wall] = evaluation.wall_forces[wall] / packing_.boundary.wall_area(packing_.box, wall);
  return pressures;
}

}  // namespace hardpack::soft
