#include "soft/soft_system.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "analysis/pair_search.hpp"
#include "core/geometry.hpp"

namespace hardpack::soft {

SoftSystem::SoftSystem(const Packing& packing, const SoftPotential& potential, double skin)
    : packing_(packing), potential_(potential), skin_(skin) {
  check_periodic_packing(packing, "soft-sphere system");
  check_soft_potential(potential);
  if (!(skin > 0) || !std::isfinite(skin))
    throw std::invalid_argument("soft-sphere system: the Verlet skin must be finite and > 0, got " + std::to_string(skin));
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
    packing_.positions[k] = wrap_into_box(positions[k], packing_.box[k % d]);
  }
  built_at_ = positions;
  pairs_.clear();
  for_each_pair_below_surface_gap(packing_, {skin_, 0}, [&](std::uint32_t i, std::uint32_t j, const double* s) {
    ListedPair pair{i, j, packing_.radii[i] + packing_.radii[j], {0, 0, 0}};
    // The search's separation through its image, as a whole number of box lengths on the unwrapped
    // positions: exact, so the pair's separation is formed from the positions alone afterwards.
    for (int a = 0; a < d; ++a) {
      const double length = packing_.box[a];
      pair.shift[a] = length * std::nearbyint((s[a] - (positions[j * d + a] - positions[i * d + a])) / length);
    }
    pairs_.push_back(pair);
  });
  ++builds_;
}

// Calls visit(pair, s, r) for every listed pair closer than its contact distance.
template <int Dim, class PairVisitor>
void SoftSystem::for_each_overlap(const std::vector<double>& positions, PairVisitor&& visit) const {
  for (const ListedPair& pair : pairs_) {
    double s[Dim];
    double r2 = 0;
    for (int a = 0; a < Dim; ++a) {
      s[a] = positions[pair.j * Dim + a] - positions[pair.i * Dim + a] + pair.shift[a];
      r2 += s[a] * s[a];
    }
    if (r2 < pair.sigma * pair.sigma) visit(pair, s, std::sqrt(r2));
  }
}

template <int Dim>
SoftEvaluation SoftSystem::evaluate_in(const std::vector<double>& positions, std::vector<double>& forces) const {
  SoftEvaluation result;
  forces.assign(positions.size(), 0.0);
  for_each_overlap<Dim>(positions, [&](const ListedPair& pair, const double* s, double r) {
    const PairInteraction interaction = pair_interaction(potential_, 1 - r / pair.sigma, pair.sigma);
    result.energy += interaction.energy;
    result.virial += r * interaction.force;
    ++result.overlapping_pairs;
    // A pair at r = 0 (coincident centres) has no direction: it is pushed apart by the other pairs.
    if (r == 0) return;
    const double scale = interaction.force / r;
    for (int a = 0; a < Dim; ++a) {
      forces[pair.i * Dim + a] -= scale * s[a];
      forces[pair.j * Dim + a] += scale * s[a];
    }
  });
  return result;
}

double SoftSystem::stiffness_bound(const std::vector<double>& positions) {
  if (list_is_stale(positions)) build_list(positions);
  std::vector<double> row(packing_.size(), 0.0);
  const auto add = [&](const ListedPair& pair, const double*, double r) {
    const double overlap = 1 - r / pair.sigma;
    const double radial = pair_radial_stiffness(potential_, overlap, pair.sigma);
    const double tangential = r > 0 ? pair_interaction(potential_, overlap, pair.sigma).force / r : 0;
    row[pair.i] += 2 * (radial + tangential);
    row[pair.j] += 2 * (radial + tangential);
  };
  if (packing_.dimension == 2)
    for_each_overlap<2>(positions, add);
  else
    for_each_overlap<3>(positions, add);
  return row.empty() ? 0 : *std::max_element(row.begin(), row.end());
}

std::vector<OverlappingPair> SoftSystem::overlapping_pairs(const std::vector<double>& positions) {
  if (list_is_stale(positions)) build_list(positions);
  std::vector<OverlappingPair> found;
  const auto keep = [&](const ListedPair& pair, const double* s, double r) {
    OverlappingPair overlapping{pair.i, pair.j, pair.sigma, r, {0, 0, 0}};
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
  return evaluation.virial / (packing_.dimension * packing_.box_volume());
}

}  // namespace hardpack::soft
