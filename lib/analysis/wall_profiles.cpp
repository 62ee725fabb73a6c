#include "analysis/wall_profiles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/geometry.hpp"

namespace hardpack {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

void check_bin_width(double bin_width, const char* what) {
  if (!(bin_width > 0) || !std::isfinite(bin_width))
    throw std::invalid_argument(std::string(what) + ": the bin width must be positive and finite");
}

// Bins [k w, (k + 1) w) from 0 to `extent`, the last cut at extent.
Profile empty_profile(double extent, double bin_width) {
  Profile profile;
  const auto bins = static_cast<std::size_t>(std::max(1.0, std::ceil(extent / bin_width - 1e-12)));
  for (std::size_t k = 0; k < bins; ++k) {
    profile.lower.push_back(k * bin_width);
    profile.upper.push_back(std::min(extent, (k + 1) * bin_width));
  }
  profile.packing_fraction.assign(bins, 0);
  profile.particles.assign(bins, 0);
  profile.mean_coordination.assign(bins, 0);
  profile.wall_contacts.assign(bins, 0);
  return profile;
}

std::size_t bin_of(const Profile& profile, double x, double bin_width) {
  return std::min(profile.lower.size() - 1, static_cast<std::size_t>(std::max(0.0, x / bin_width)));
}

// Adds particle i's contacts to the bin of its centre; finishes the means.
void count_centre(Profile& profile, std::size_t bin, const ContactNetwork& network, std::size_t i) {
  ++profile.particles[bin];
  profile.mean_coordination[bin] += network.coordination[i];
  profile.wall_contacts[bin] += network.wall_coordination[i];
}

void finish_means(Profile& profile) {
  for (std::size_t k = 0; k < profile.particles.size(); ++k) {
    const double count = static_cast<double>(profile.particles[k]);
    profile.mean_coordination[k] = count > 0 ? profile.mean_coordination[k] / count : nan;
    profile.wall_contacts[k] = count > 0 ? profile.wall_contacts[k] / count : nan;
  }
}

// The distance from the container's axis or centre, over the axes it bounds.
double distance_from_centre(const Packing& packing, std::size_t i) {
  double squared = 0;
  for (int a = 0; a < packing.dimension; ++a)
    if (packing.boundary.container_bounds(a)) {
      const double offset = packing.position(i)[a] - packing.box[a] / 2;
      squared += offset * offset;
    }
  return std::sqrt(squared);
}

}  // namespace

std::vector<std::uint8_t> inner_region(const Packing& packing, double margin) {
  std::vector<std::uint8_t> inside(packing.size());
  for (std::size_t i = 0; i < packing.size(); ++i) inside[i] = packing.boundary.clearance(packing.box, packing.position(i)) >= margin;
  return inside;
}

double inner_region_volume(const Packing& packing, double margin) {
  const Boundary& boundary = packing.boundary;
  double volume = 1;
  for (int a = 0; a < packing.dimension; ++a) {
    if (boundary.container_bounds(a)) continue;
    volume *= std::max(0.0, boundary.has_planar_walls(a) ? packing.box[a] - 2 * margin : packing.box[a]);
  }
  if (boundary.container) {
    const double r = std::max(0.0, boundary.container->radius - margin);
    const bool disk = boundary.container->shape == Container::Shape::cylinder || packing.dimension == 2;
    volume *= disk ? std::numbers::pi * r * r : ball_volume(3, r);
  }
  return volume;
}

InnerRegion measure_inner_region(const Packing& packing, const ContactNetwork& network, double margin) {
  InnerRegion region;
  region.margin = margin;
  region.inside = inner_region(packing, margin);
  region.volume = inner_region_volume(packing, margin);
  double occupied = 0, contacts = 0;
  for (std::size_t i = 0; i < packing.size(); ++i) {
    if (!region.inside[i]) continue;
    ++region.particles;
    occupied += ball_volume(packing.dimension, packing.radii[i]);
    contacts += network.coordination[i];
  }
  region.packing_fraction = region.volume > 0 ? occupied / region.volume : nan;
  region.mean_coordination = region.particles > 0 ? contacts / static_cast<double>(region.particles) : nan;
  return region;
}

double ball_slab_volume(int dimension, double r, double c, double a, double b) {
  const double lo = std::max(a, c - r) - c, hi = std::min(b, c + r) - c;
  if (!(hi > lo)) return 0;
  if (dimension == 3) {
    const auto antiderivative = [r](double t) { return std::numbers::pi * (r * r * t - t * t * t / 3); };
    return antiderivative(hi) - antiderivative(lo);
  }
  const auto antiderivative = [r](double t) {
    return t * std::sqrt(std::max(0.0, r * r - t * t)) + r * r * std::asin(std::clamp(t / r, -1.0, 1.0));
  };
  return antiderivative(hi) - antiderivative(lo);
}

Profile height_profile(const Packing& packing, const ContactNetwork& network, int axis, double bin_width) {
  check_bin_width(bin_width, "height profile");
  const Boundary& boundary = packing.boundary;
  if (axis < 0 || axis >= packing.dimension) throw std::invalid_argument("height profile: no such axis");
  const auto& container = boundary.container;
  if (container && container->shape == Container::Shape::cylinder && axis != container->axis)
    throw std::invalid_argument("height profile: across a cylinder (only along its axis)");
  const double length = packing.box[axis];
  Profile profile = empty_profile(length, bin_width);
  // The volume the boundary leaves between the planes at a and b.
  double cross_section = 1;
  for (int a = 0; a < packing.dimension; ++a)
    if (a != axis && !boundary.container_bounds(a)) cross_section *= packing.box[a];
  if (container && container->shape == Container::Shape::cylinder)
    cross_section *= std::numbers::pi * container->radius * container->radius;
  const auto available = [&](double a, double b) {
    if (container && container->shape == Container::Shape::sphere)
      return ball_slab_volume(packing.dimension, container->radius, length / 2, a, b);
    return cross_section * (b - a);
  };
  const bool periodic = boundary.periodic[axis];
  std::vector<double> occupied(profile.lower.size(), 0);
  for (std::size_t i = 0; i < packing.size(); ++i) {
    const double c = packing.position(i)[axis], r = packing.radii[i];
    count_centre(profile, bin_of(profile, c, bin_width), network, i);
    const std::size_t first = bin_of(profile, c - r, bin_width), last = bin_of(profile, c + r, bin_width);
    for (std::size_t k = first; k <= last; ++k)
      occupied[k] += ball_slab_volume(packing.dimension, r, c, profile.lower[k], profile.upper[k]);
    if (!periodic) continue;
    // The parts beyond 0 or L, through the images at c + L and c - L.
    for (const double image : {c - length, c + length}) {
      if (image + r <= 0 || image - r >= length) continue;
      const std::size_t from = bin_of(profile, image - r, bin_width), to = bin_of(profile, image + r, bin_width);
      for (std::size_t k = from; k <= to; ++k)
        occupied[k] += ball_slab_volume(packing.dimension, r, image, profile.lower[k], profile.upper[k]);
    }
  }
  for (std::size_t k = 0; k < occupied.size(); ++k) {
    const double space = available(profile.lower[k], profile.upper[k]);
    profile.packing_fraction[k] = space > 0 ? occupied[k] / space : nan;
  }
  finish_means(profile);
  return profile;
}

Profile radial_profile(const Packing& packing, const ContactNetwork& network, double bin_width) {
  check_bin_width(bin_width, "radial profile");
  const auto& container = packing.boundary.container;
  if (!container) throw std::invalid_argument("radial profile: needs a container (a cylinder or a sphere)");
  Profile profile = empty_profile(container->radius, bin_width);
  std::vector<double> occupied(profile.lower.size(), 0);
  for (std::size_t i = 0; i < packing.size(); ++i) {
    const std::size_t bin = bin_of(profile, distance_from_centre(packing, i), bin_width);
    count_centre(profile, bin, network, i);
    occupied[bin] += ball_volume(packing.dimension, packing.radii[i]);
  }
  const bool cylinder = container->shape == Container::Shape::cylinder;
  for (std::size_t k = 0; k < occupied.size(); ++k) {
    const double inner = profile.lower[k], outer = profile.upper[k];
    const double shell = cylinder                  ? std::numbers::pi * (outer * outer - inner * inner) * packing.box[container->axis]
                         : packing.dimension == 3 ? ball_volume(3, outer) - ball_volume(3, inner)
                                                  : std::numbers::pi * (outer * outer - inner * inner);
    profile.packing_fraction[k] = occupied[k] / shell;
  }
  finish_means(profile);
  return profile;
}

}  // namespace hardpack
