#include "analysis/force_network.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "core/geometry.hpp"

namespace hardpack {
namespace {

// Union-find over the particles, counting the successful unions.
class Clusters {
 public:
  explicit Clusters(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::uint32_t{0}); }
  void join(std::uint32_t a, std::uint32_t b) {
    a = root(a), b = root(b);
    if (a == b) return;
    parent_[a] = b;
    ++unions_;
  }
  std::size_t unions() const { return unions_; }

 private:
  std::uint32_t root(std::uint32_t a) {
    while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
    return a;
  }
  std::vector<std::uint32_t> parent_;
  std::size_t unions_ = 0;
};

}  // namespace

ContactForceVector minimum_image_contact(const Packing& packing, std::uint32_t i, std::uint32_t j, double force) {
  ContactForceVector contact{i, j, {0, 0, 0}, force};
  for (int a = 0; a < packing.dimension; ++a)
    contact.branch[a] = minimum_image(packing.position(j)[a] - packing.position(i)[a], packing.box[a]);
  return contact;
}

std::vector<ContactForceVector> force_bearing(const std::vector<ContactForceVector>& contacts) {
  double sum = 0;
  for (const ContactForceVector& c : contacts) sum += c.force;
  const double zero = contacts.empty() ? 0 : zero_force_fraction * sum / static_cast<double>(contacts.size());
  std::vector<ContactForceVector> bearing;
  for (const ContactForceVector& c : contacts)
    if (c.force > 0 && c.force >= zero) bearing.push_back(c);
  return bearing;
}

const ForceNetwork& ForceNetworkAnalysis::compute(const Packing& packing, const std::vector<ContactForceVector>& contacts,
                                                  const std::vector<WallForceVector>& walls) {
  const std::size_t n = packing.size();
  const int d = packing.dimension;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const ContactForceVector& c : contacts) {
    const std::string which = "force network: contact (" + std::to_string(c.i) + ", " + std::to_string(c.j) + ")";
    if (c.i >= n || c.j >= n || c.i == c.j) throw std::invalid_argument(which + ": not two particles of the packing");
    if (!std::isfinite(c.force) || c.force < 0) throw std::invalid_argument(which + ": force must be finite and >= 0");
    if (std::hypot(c.branch[0], c.branch[1], c.branch[2]) == 0) throw std::invalid_argument(which + ": zero branch vector");
  }
  for (const WallForceVector& w : walls)
    if (w.particle >= n || !std::isfinite(w.force) || w.force < 0 || std::hypot(w.lever[0], w.lever[1], w.lever[2]) == 0)
      throw std::invalid_argument("force network: wall contact of particle " + std::to_string(w.particle) +
                                  ": not a particle of the packing, a force not finite and >= 0, or a zero lever");
  const std::vector<ContactForceVector> bearing_contacts = force_bearing(contacts);
  std::vector<const ContactForceVector*> bearing;
  for (const ContactForceVector& c : bearing_contacts) bearing.push_back(&c);

  ForceNetwork r;
  r.z_m.assign(n, 0);
  r.force_bearing_contacts = bearing.size();
  double sum = 0;
  for (const ContactForceVector* c : bearing) ++r.z_m[c->i], ++r.z_m[c->j], sum += c->force;
  r.loaded_particles = static_cast<std::size_t>(std::count_if(r.z_m.begin(), r.z_m.end(), [](int z) { return z > 0; }));
  r.z_m_mean = n > 0 ? 2.0 * static_cast<double>(bearing.size()) / static_cast<double>(n) : nan;
  r.z_m_loaded = r.loaded_particles > 0 ? 2.0 * static_cast<double>(bearing.size()) / static_cast<double>(r.loaded_particles) : nan;
  r.mean_force = bearing.empty() ? nan : sum / static_cast<double>(bearing.size());

  // beta_0 from the highest threshold down: edges only join clusters as the threshold falls.
  std::sort(bearing.begin(), bearing.end(), [](auto* a, auto* b) { return a->force > b->force; });
  r.thresholds.resize(options_.thresholds);
  r.beta_0.assign(options_.thresholds, bearing.empty() ? 0.0 : nan);
  r.components.assign(options_.thresholds, static_cast<double>(n));
  Clusters clusters(n);
  std::vector<std::uint8_t> touched(n, 0);
  std::size_t touched_count = 0, next = 0;
  for (std::size_t k = options_.thresholds; k-- > 0;) {
    r.thresholds[k] = static_cast<double>(k) * options_.threshold_step;
    if (bearing.empty()) continue;
    for (; next < bearing.size() && bearing[next]->force / r.mean_force >= r.thresholds[k]; ++next) {
      for (const std::uint32_t p : {bearing[next]->i, bearing[next]->j})
        if (!touched[p]) touched[p] = 1, ++touched_count;
      clusters.join(bearing[next]->i, bearing[next]->j);
    }
    r.beta_0[k] = static_cast<double>(touched_count - clusters.unions());
    r.components[k] = static_cast<double>(n - clusters.unions());
  }

  r.stress.assign(static_cast<std::size_t>(d * d), 0.0);
  std::vector<double> net(n * d, 0.0);
  const double volume = packing.boundary.container_volume(packing.box);  // the box's in a periodic box
  for (const ContactForceVector* c : bearing) {
    const double length = std::hypot(c->branch[0], c->branch[1], c->branch[2]);
    for (int a = 0; a < d; ++a) {
      for (int b = 0; b < d; ++b) r.stress[a * d + b] += c->branch[a] * c->branch[b] * (c->force / length) / volume;
      net[c->i * d + a] -= c->force * c->branch[a] / length;  // a repulsive force pushes i away from j
      net[c->j * d + a] += c->force * c->branch[a] / length;
    }
  }
  for (const WallForceVector& w : walls) {
    const double length = std::hypot(w.lever[0], w.lever[1], w.lever[2]);
    for (int a = 0; a < d; ++a) {
      for (int b = 0; b < d; ++b) r.stress[a * d + b] += w.lever[a] * w.lever[b] * (w.force / length) / volume;
      net[w.particle * d + a] -= w.force * w.lever[a] / length;  // the wall pushes its particle away
    }
  }
  for (std::size_t p = 0; p < n; ++p)
    r.largest_net_force = std::max(r.largest_net_force, std::hypot(net[p * d], net[p * d + 1], d == 3 ? net[p * d + 2] : 0.0));
  if (!bearing.empty()) r.largest_net_force /= r.mean_force;
  for (int a = 0; a < d; ++a) r.pressure += r.stress[a * d + a] / d;
  r.deviator = r.stress;
  for (int a = 0; a < d; ++a) r.deviator[a * d + a] -= r.pressure;
  for (double s : r.deviator) r.deviator_norm += s * s;
  r.deviator_norm = std::sqrt(r.deviator_norm);
  result_ = std::move(r);
  return result_;
}

}  // namespace hardpack
