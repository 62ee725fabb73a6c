#include "analysis/coordination_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "analysis/compacity.hpp"
#include "core/geometry.hpp"

namespace hardpack {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Distinct radii (within a relative 1e-9), ascending.
std::vector<double> distinct_radii(std::vector<double> radii) {
  std::sort(radii.begin(), radii.end());
  std::vector<double> distinct;
  for (double r : radii)
    if (distinct.empty() || r > distinct.back() * (1 + 1e-9)) distinct.push_back(r);
  return distinct;
}

// The class edges and, per particle, its class.
std::vector<std::size_t> assign_size_classes(const Packing& packing, std::size_t wanted, CoordinationStatistics& out) {
  const std::vector<double> distinct = distinct_radii(packing.radii);
  std::vector<std::size_t> of_particle(packing.size());
  if (distinct.size() <= wanted) {
    out.class_lower = out.class_upper = distinct;
    for (std::size_t p = 0; p < packing.size(); ++p) {
      const auto above = std::upper_bound(distinct.begin(), distinct.end(), packing.radii[p] * (1 + 1e-9));
      of_particle[p] = static_cast<std::size_t>(above - distinct.begin()) - 1;
    }
    return of_particle;
  }
  const double lowest = distinct.front(), width = (distinct.back() - lowest) / wanted;
  for (std::size_t k = 0; k < wanted; ++k) {
    out.class_lower.push_back(lowest + k * width);
    out.class_upper.push_back(k + 1 == wanted ? distinct.back() : lowest + (k + 1) * width);
  }
  for (std::size_t p = 0; p < packing.size(); ++p)
    of_particle[p] = std::min(wanted - 1, static_cast<std::size_t>((packing.radii[p] - lowest) / width));
  return of_particle;
}

std::vector<double> normalised_histogram(const std::vector<int>& values, const std::vector<std::uint8_t>& include,
                                         std::size_t bins) {
  std::vector<double> histogram(bins, 0.0);
  double total = 0;
  for (std::size_t p = 0; p < values.size(); ++p) {
    if (!include[p]) continue;
    histogram[values[p]] += 1;
    total += 1;
  }
  for (double& h : histogram) h = total > 0 ? h / total : nan;
  return histogram;
}

// The 3D compacity members, per class as class means (NaN for a class without particles to average).
void add_compacity(const Packing& packing, const std::vector<std::size_t>& size_class,
                   const std::vector<std::uint8_t>& backbone, CoordinationStatistics& s) {
  s.compacity = compacity(s.coordination, packing.radii);
  s.backbone_compacity = compacity(s.backbone_coordination, packing.radii);
  double mean = 0;
  for (double r : packing.radii) mean += r / packing.size();
  const std::size_t classes = s.class_count.size();
  std::vector<double> x_sum(classes, 0.0), predicted(classes, 0.0), predicted_backbone(classes, 0.0),
      measured(classes, 0.0), measured_backbone(classes, 0.0), backbone_count(classes, 0.0);
  for (std::size_t p = 0; p < packing.size(); ++p) {
    const std::size_t k = size_class[p];
    const double x = packing.radii[p] / mean, shielded = particle_compacity(s.backbone_contacts[p], x);
    x_sum[k] += x;
    predicted[k] += predicted_coordination(s.compacity, x);
    measured[k] += shielded;
    if (!backbone[p]) continue;
    backbone_count[k] += 1;
    predicted_backbone[k] += predicted_coordination(s.backbone_compacity, x);
    measured_backbone[k] += shielded;
  }
  const auto mean_of = [](double sum, double count) { return count > 0 ? sum / count : nan; };
  for (std::size_t k = 0; k < classes; ++k) {
    const double count = static_cast<double>(s.class_count[k]);
    s.class_mean_relative_radius.push_back(mean_of(x_sum[k], count));
    s.class_predicted_coordination.push_back(mean_of(predicted[k], count));
    s.class_compacity.push_back(mean_of(measured[k], count));
    s.class_predicted_backbone_coordination.push_back(mean_of(predicted_backbone[k], backbone_count[k]));
    s.class_backbone_compacity.push_back(mean_of(measured_backbone[k], backbone_count[k]));
  }
}

}  // namespace

CoordinationStatistics compute_coordination_statistics(const Packing& packing, const ContactNetwork& network,
                                                       const CoordinationStatisticsOptions& options) {
  const std::size_t n = packing.size();
  if (network.coordination.size() != n || network.rattler.size() != n)
    throw std::invalid_argument("coordination statistics: the contact network must belong to the packing");
  if (options.size_classes == 0) throw std::invalid_argument("coordination statistics: size_classes must be positive");

  const RattlerClassification rattlers = classify_rattlers(packing, network, options.rattlers);
  CoordinationStatistics s;
  s.particles = n;
  s.backbone_particles = n - rattlers.rattlers;
  s.rattler_rule = rattlers.rule;
  s.rattler = rattlers.rattler;
  s.backbone_contacts.assign(n, 0);
  for (const Contact& c : network.contacts) {
    s.backbone_contacts[c.i] += rattlers.counts(c.i, c.j);
    s.backbone_contacts[c.j] += rattlers.counts(c.j, c.i);
  }
  for (std::size_t p = 0; p < n; ++p) {
    s.contact_ends += network.coordination[p];
    s.backbone_contact_ends += s.backbone_contacts[p];
  }
  s.all_contacts_coordination = n > 0 ? static_cast<double>(s.contact_ends) / n : nan;
  s.coordination = n > 0 ? static_cast<double>(s.backbone_contact_ends) / n : nan;
  s.backbone_coordination = s.backbone_particles > 0 ? static_cast<double>(s.backbone_contact_ends) / s.backbone_particles : nan;
  s.rattler_fraction = n > 0 ? static_cast<double>(n - s.backbone_particles) / n : nan;

  double rattler_volume = 0;
  for (std::size_t p = 0; p < n; ++p)
    if (s.rattler[p]) rattler_volume += particle_volume(packing.shape, packing.dimension, packing.radii[p]);
  s.packing_fraction = packing.packing_fraction();
  s.rattler_packing_fraction = rattler_volume / packing.boundary.container_volume(packing.box);  // nu's denominator
  s.backbone_packing_fraction = s.packing_fraction - s.rattler_packing_fraction;

  const int most = n > 0 ? *std::max_element(network.coordination.begin(), network.coordination.end()) : 0;
  const std::vector<std::uint8_t> everyone(n, 1);
  std::vector<std::uint8_t> backbone(n);
  for (std::size_t p = 0; p < n; ++p) backbone[p] = !s.rattler[p];
  s.contact_distribution = normalised_histogram(network.coordination, everyone, most + 1);
  s.backbone_contact_distribution = normalised_histogram(s.backbone_contacts, backbone, most + 1);

  const std::vector<std::size_t> size_class = assign_size_classes(packing, options.size_classes, s);
  const std::size_t classes = s.class_lower.size();
  s.class_count.assign(classes, 0);
  std::vector<double> ends(classes, 0.0), backbone_count(classes, 0.0);
  for (std::size_t p = 0; p < n; ++p) {
    const std::size_t k = size_class[p];
    ++s.class_count[k];
    ends[k] += s.backbone_contacts[p];
    backbone_count[k] += backbone[p];
  }
  for (std::size_t k = 0; k < classes; ++k) {
    const double count = static_cast<double>(s.class_count[k]);
    s.class_coordination.push_back(count > 0 ? ends[k] / count : nan);
    s.class_backbone_coordination.push_back(backbone_count[k] > 0 ? ends[k] / backbone_count[k] : nan);
    s.class_rattler_fraction.push_back(count > 0 ? 1 - backbone_count[k] / count : nan);
  }
  s.compacity = s.backbone_compacity = nan;
  if (packing.dimension == 3 && n > 0) add_compacity(packing, size_class, backbone, s);
  return s;
}

}  // namespace hardpack
