// Random sequential insertion inside walls and containers (insert_at_random, scene/initial_conditions.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <vector>

#include <boost/container/static_vector.hpp>
#include <boost/random/uniform_real_distribution.hpp>

#include "core/random.hpp"
#include "scene/initial_conditions.hpp"

namespace hardpack {
namespace {

// The key that set the initial packing fraction, for the error when insertion cannot reach it.
std::string packing_fraction_key(const Scene& scene) {
  if (!scene.lengths.empty()) return "box.lengths";
  if (packing_fraction_follows_from_box(scene)) return "container.radius";
  return scene.protocol == Scene::ProtocolKind::nve ? "protocol.packing_fraction" : "protocol.initial_packing_fraction";
}

// Cells at least one largest diameter wide: a particle overlaps only particles of its own and the
// adjacent cells.
class InsertionGrid {
 public:
  InsertionGrid(const Boundary& boundary, const std::vector<double>& box, double largest_diameter)
      : boundary_(boundary), box_(box), points_(!(largest_diameter > 0)) {
    std::size_t total = 1;
    for (std::size_t a = 0; a < box.size(); ++a) {
      // Points (radius 0, the LS start) overlap nothing: one cell, never searched.
      cells_[a] = points_ ? 1 : std::max(1, static_cast<int>(std::min(box[a] / largest_diameter, 1e3)));
      total *= cells_[a];
    }
    members_.resize(total);
  }

  bool overlaps(const double* x, double r, const std::vector<double>& positions, const std::vector<double>& radii) const {
    if (points_) return false;  // a distance below r_i + r_j = 0 cannot occur: the search would be O(N^2) for nothing
    const int d = static_cast<int>(box_.size());
    // The distinct cells adjacent along each axis (its own included): wrapped along a periodic axis,
    // cut at a walled one's ends.
    std::array<boost::container::static_vector<int, 3>, 3> along;
    for (int a = 0; a < d; ++a) {
      const int home = cell_along(a, x[a]);
      for (int step = -1; step <= 1; ++step) {
        int c = home + step;
        if (boundary_.periodic[a]) c = (c + cells_[a]) % cells_[a];
        if (c < 0 || c >= cells_[a] || std::ranges::find(along[a], c) != along[a].end()) continue;
        along[a].push_back(c);
      }
    }
    if (d == 2) along[2] = {0};
    for (const int cz : along[2])
      for (const int cy : along[1])
        for (const int cx : along[0]) {
          const int cell[3] = {cx, cy, cz};
          for (const std::uint32_t j : members_[linear(cell)]) {
            double s[3] = {0, 0, 0};
            for (int a = 0; a < d; ++a) s[a] = positions[j * d + a] - x[a];
            boundary_.minimum_image(box_, s);
            double squared = 0;
            for (int a = 0; a < d; ++a) squared += s[a] * s[a];
            const double contact = r + radii[j];
            if (squared < contact * contact) return true;
          }
        }
    return false;
  }

  void add(std::uint32_t i, const double* x) {
    int cell[3] = {0, 0, 0};
    for (std::size_t a = 0; a < box_.size(); ++a) cell[a] = cell_along(static_cast<int>(a), x[a]);
    members_[linear(cell)].push_back(i);
  }

 private:
  int cell_along(int a, double x) const {
    return std::clamp(static_cast<int>(x / box_[a] * cells_[a]), 0, cells_[a] - 1);
  }
  std::size_t linear(const int* cell) const {
    std::size_t index = 0;
    for (int a = static_cast<int>(box_.size()) - 1; a >= 0; --a) index = index * cells_[a] + cell[a];
    return index;
  }

  const Boundary& boundary_;
  const std::vector<double>& box_;
  const bool points_;  // every radius 0
  int cells_[3] = {1, 1, 1};
  std::vector<std::vector<std::uint32_t>> members_;
};

}  // namespace

double max_insertion_packing_fraction(int dimension) { return dimension == 2 ? 0.5 : 0.3; }

std::vector<double> insert_at_random(const Scene& scene, const std::vector<double>& radii, const std::vector<double>& box) {
  const int d = scene.dimension;
  const Boundary& boundary = scene.boundary;
  std::vector<std::uint32_t> order(radii.size());
  std::iota(order.begin(), order.end(), 0u);
  std::ranges::stable_sort(order, [&](std::uint32_t i, std::uint32_t j) { return radii[i] > radii[j]; });
  InsertionGrid grid(boundary, box, 2 * radii[order.front()]);
  RandomEngine engine = make_engine(scene.seed, RandomStream::insertion);
  boost::random::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> positions(radii.size() * d);
  const double budget = insertion_attempts_per_particle * static_cast<double>(radii.size());
  double attempts = 0;
  for (std::size_t placed = 0; placed < order.size(); ++placed) {
    const std::uint32_t i = order[placed];
    const double r = radii[i];
    double* x = positions.data() + static_cast<std::size_t>(i) * d;
    while (true) {
      if (++attempts > budget) {
        std::ostringstream text;
        text.precision(4);
        text << packing_fraction_key(scene) << ": random insertion placed only " << placed << " of " << radii.size()
             << " particles in " << budget << " attempts at the initial packing fraction " << box_packing_fraction(scene)
             << "; start from a lower one";
        throw ValidationError(text.str());
      }
      for (int a = 0; a < d; ++a) {
        double low = 0, high = box[a];
        if (boundary.container_bounds(a)) {
          low = box[a] / 2 - (boundary.container->radius - r);
          high = box[a] / 2 + (boundary.container->radius - r);
        } else if (!boundary.periodic[a]) {
          low = r;
          high = box[a] - r;
        }
        x[a] = low + (high - low) * unit(engine);
      }
      if (boundary.penetrates(box, x, r, 0) || grid.overlaps(x, r, positions, radii)) continue;
      grid.add(i, x);
      break;
    }
  }
  return positions;
}

}  // namespace hardpack
