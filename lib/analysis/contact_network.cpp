#include "analysis/contact_network.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>

#include "analysis/pair_search.hpp"
#include "analysis/shape_contacts.hpp"

namespace hardpack {
namespace {

// Every pair (and periodic image) with relative gap below max_gap, sorted by (i, j, gap); along the
// true surfaces for shapes other than spheres. A particle touching its own image, possible only in a
// box narrower than about a diameter, appears as i == j.
std::vector<Contact> close_pairs(const Packing& packing, double max_gap) {
  std::vector<Contact> found;
  if (!packing.shape.is_sphere())
    found = shape_contacts(packing, max_gap);
  else
    for_each_pair_below_gap(packing, max_gap, [&](std::uint32_t i, std::uint32_t j, const double* separation) {
      found.push_back({i, j, relative_gap(packing, i, j, separation)});
    });
  std::sort(found.begin(), found.end(),
            [](const Contact& a, const Contact& b) { return std::tie(a.i, a.j, a.gap) < std::tie(b.i, b.j, b.gap); });
  return found;
}

// Fewer contacts than this make a particle a rattler: d_f + 1, d_f its degrees of freedom (d for spheres).
int rattler_threshold(const Packing& packing) { return degrees_of_freedom(packing.shape, packing.dimension) + 1; }

// Removes, until none is left, particles with fewer than d_f + 1 contacts to the particles still
// present. Each particle enters the queue once and each contact is crossed twice: O(N + M).
std::vector<std::uint8_t> find_rattlers(const Packing& packing, const std::vector<Contact>& contacts,
                                        const std::vector<int>& coordination, const std::vector<int>& wall_coordination) {
  const std::size_t n = packing.size();
  std::vector<std::size_t> first(n + 1, 0);
  for (const Contact& c : contacts) {
    ++first[c.i + 1];
    ++first[c.j + 1];
  }
  for (std::size_t i = 0; i < n; ++i) first[i + 1] += first[i];
  std::vector<std::uint32_t> neighbours(first[n]);
  std::vector<std::size_t> filled(first.begin(), first.end() - 1);
  for (const Contact& c : contacts) {
    neighbours[filled[c.i]++] = c.j;
    neighbours[filled[c.j]++] = c.i;
  }

  const int required = rattler_threshold(packing);
  std::vector<int> remaining = coordination;
  for (std::size_t i = 0; i < n; ++i) remaining[i] += wall_coordination[i];
  std::vector<std::uint8_t> rattler(n, 0);
  std::vector<std::uint32_t> queue;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (remaining[i] < required) {
      rattler[i] = 1;
      queue.push_back(i);
    }
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::uint32_t removed = queue[head];
    for (std::size_t k = first[removed]; k < first[removed + 1]; ++k) {
      const std::uint32_t other = neighbours[k];
      if (rattler[other]) continue;  // includes the removed particle's contacts with its own images
      if (--remaining[other] < required) {
        rattler[other] = 1;
        queue.push_back(other);
      }
    }
  }
  return rattler;
}

}  // namespace

ContactNetwork compute_contact_network(const Packing& packing, const ContactNetworkOptions& options) {
  if (!(options.gap_tolerance > -1) || !std::isfinite(options.gap_tolerance))
    throw std::invalid_argument("contact network: gap_tolerance must be finite and > -1, got " +
                                std::to_string(options.gap_tolerance));
  ContactNetwork network;
  network.gap_tolerance = options.gap_tolerance;
  network.contacts = close_pairs(packing, options.gap_tolerance);

  const std::size_t n = packing.size();
  network.coordination.assign(n, 0);
  for (const Contact& c : network.contacts) {
    ++network.coordination[c.i];
    ++network.coordination[c.j];
  }
  network.wall_coordination.assign(n, 0);
  if (!packing.boundary.fully_periodic(packing.dimension)) {
    for (std::uint32_t i = 0; i < n; ++i)
      for (const WallContact& wall :
           packing.boundary.wall_contacts(packing.box, packing.position(i), packing.radii[i], options.gap_tolerance)) {
        network.wall_contacts.push_back({i, wall.wall, wall.relative_gap});
        ++network.wall_coordination[i];
      }
  }
  network.rattler = find_rattlers(packing, network.contacts, network.coordination, network.wall_coordination);
  network.rattlers = static_cast<std::size_t>(std::count(network.rattler.begin(), network.rattler.end(), 1));
  network.backbone_particles = n - network.rattlers;
  network.backbone_contacts = static_cast<std::size_t>(
      std::count_if(network.contacts.begin(), network.contacts.end(),
                    [&](const Contact& c) { return !network.rattler[c.i] && !network.rattler[c.j]; }));
  network.backbone_wall_contacts = static_cast<std::size_t>(
      std::count_if(network.wall_contacts.begin(), network.wall_contacts.end(),
                    [&](const ParticleWallContact& c) { return !network.rattler[c.particle]; }));
  const long required = static_cast<long>(degrees_of_freedom(packing.shape, packing.dimension) * network.backbone_particles) -
                        packing.boundary.free_rigid_motions(packing.dimension) + 1;
  network.isostatic_contacts = network.backbone_particles > 0 ? static_cast<std::size_t>(std::max(required, 0L)) : 0;

  const double nan = std::numeric_limits<double>::quiet_NaN();
  network.mean_coordination = n > 0 ? 2.0 * network.contacts.size() / n : nan;
  network.backbone_coordination =
      network.backbone_particles > 0 ? 2.0 * network.backbone_contacts / network.backbone_particles : nan;
  return network;
}

const char* rattler_rule_name(RattlerRule rule) { return rule == RattlerRule::once ? "once" : "iterative"; }

RattlerClassification classify_rattlers(const Packing& packing, const ContactNetwork& network, RattlerRule rule) {
  if (network.coordination.size() != packing.size() || network.rattler.size() != packing.size() ||
      network.wall_coordination.size() != packing.size())
    throw std::invalid_argument("rattlers: the contact network must belong to the packing");
  RattlerClassification result{rule, network.rattler, network.rattlers};
  if (rule == RattlerRule::once) {
    for (std::size_t p = 0; p < packing.size(); ++p)
      result.rattler[p] = network.coordination[p] + network.wall_coordination[p] < rattler_threshold(packing);
    result.rattlers = static_cast<std::size_t>(std::count(result.rattler.begin(), result.rattler.end(), 1));
  }
  return result;
}

std::vector<Overlap> find_overlaps(const Packing& packing, double tolerance) {
  if (!(tolerance >= 0) || !(tolerance < 1))
    throw std::invalid_argument("find_overlaps: tolerance must lie in [0, 1), got " + std::to_string(tolerance));
  std::vector<Overlap> overlaps;
  for (const Contact& c : close_pairs(packing, -tolerance)) overlaps.push_back({c.i, c.j, c.gap});
  return overlaps;
}

}  // namespace hardpack
