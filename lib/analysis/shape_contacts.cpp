#include "analysis/shape_contacts.hpp"

#include <stdexcept>
#include <string>

#include "analysis/pair_search.hpp"
#include "shapes/with_shape.hpp"

namespace hardpack {
namespace {

template <int Dim>
void collect_contacts(const Packing& packing, double max_gap, std::vector<Contact>& found) {
  shapes::with_shape<Dim>(packing.shape, [&](const auto& shape) {
    // A surface gap below max_gap (r_i + r_j) needs a centre distance below the bounding spheres'
    // contact, bounding_radius(1) (r_i + r_j), plus that gap.
    const double reach = shape.bounding_radius(1.0);
    for_each_pair_below_gap(packing, reach + max_gap - 1, [&](std::uint32_t i, std::uint32_t j, const double* s) {
      const double r_i = packing.radii[i], r_j = packing.radii[j];
      const double gap = shape.surface_gap(Eigen::Map<const Vec<Dim>>(s), r_i, shapes::orientation_of<Dim>(packing, i), r_j,
                                           shapes::orientation_of<Dim>(packing, j)) /
                         (r_i + r_j);
      if (gap < max_gap) found.push_back({i, j, gap});
    });
  });
}

}  // namespace

std::vector<Contact> shape_contacts(const Packing& packing, double max_gap) {
  check_packing_arrays(packing, "shape contacts");
  shapes::check_orientations(packing, "shape contacts");
  if (!packing.boundary.fully_periodic(packing.dimension))
    throw std::invalid_argument(std::string("shape contacts: particles of shape \"") + shape_kind_name(packing.shape.kind) +
                                "\" with walls or a container are not supported (contacts with walls are for spheres only)");
  std::vector<Contact> found;
  if (packing.dimension == 2) collect_contacts<2>(packing, max_gap, found);
  else collect_contacts<3>(packing, max_gap, found);
  return found;
}

}  // namespace hardpack
