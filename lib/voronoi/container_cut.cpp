#include "voronoi/container_cut.hpp"

#include <array>
#include <cmath>

#include <boost/container/static_vector.hpp>

namespace hardpack::voronoi_detail {

namespace {

using Point3 = std::array<double, 3>;

}  // namespace

ContainerCut container_cut(const Packing& packing, std::size_t i) {
  ContainerCut cut;
  const auto nearest = packing.boundary.nearest_container_point(packing.box, packing.position(i));
  if (!nearest) return cut;
  for (int k = 0; k < 3; ++k) cut.normal[k] = -nearest->inward_normal[k];
  cut.distance = nearest->distance;
  return cut;
}

double clipped_length(const ContainerCut& cut, const double* a, const double* b) {
  const double ea = excess(cut, a, 2), eb = excess(cut, b, 2);
  const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
  if (ea <= 0 && eb <= 0) return length;
  if (ea > 0 && eb > 0) return 0;
  // One end beyond: the part on the particle's side is the fraction -e_in / (e_out - e_in).
  const double inside = ea <= 0 ? -ea / (eb - ea) : -eb / (ea - eb);
  return length * inside;
}

double clipped_twice_area(const ContainerCut& cut, const double* a, const double* b, const double* c, const double* n) {
  // Sutherland-Hodgman against the one plane: at most four corners remain.
  const std::array<const double*, 3> corners{a, b, c};
  boost::container::static_vector<Point3, 4> kept;
  for (int m = 0; m < 3; ++m) {
    const double* p = corners[m];
    const double* q = corners[(m + 1) % 3];
    const double ep = excess(cut, p, 3), eq = excess(cut, q, 3);
    if (ep <= 0) kept.push_back({p[0], p[1], p[2]});
    if ((ep <= 0) != (eq <= 0)) {
      const double t = ep / (ep - eq);
      kept.push_back({p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2])});
    }
  }
  if (kept.size() < 3) return 0;
  // Twice the area: sum of (v_k - v_0) x (v_{k+1} - v_0) over the fan from the first corner.
  double twice_area = 0;
  for (std::size_t m = 1; m + 1 < kept.size(); ++m) {
    const Point3 u{kept[m][0] - kept[0][0], kept[m][1] - kept[0][1], kept[m][2] - kept[0][2]};
    const Point3 v{kept[m + 1][0] - kept[0][0], kept[m + 1][1] - kept[0][1], kept[m + 1][2] - kept[0][2]};
    twice_area += (u[1] * v[2] - u[2] * v[1]) * n[0] + (u[2] * v[0] - u[0] * v[2]) * n[1] + (u[0] * v[1] - u[1] * v[0]) * n[2];
  }
  return twice_area;
}

}  // namespace hardpack::voronoi_detail
