#include "voronoi/radical_voronoi.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry.hpp"
#include "voronoi/periodic_sites.hpp"
#include "voronoi/power_cells.hpp"

namespace hardpack {

namespace {

using voronoi_detail::PowerCells;

void validate(const Packing& packing) {
  const int d = packing.dimension;
  if (d != 2 && d != 3) throw std::invalid_argument("RadicalVoronoi: dimension must be 2 or 3");
  if (packing.box.size() != static_cast<std::size_t>(d))
    throw std::invalid_argument("RadicalVoronoi: box must have one length per dimension");
  for (double l : packing.box)
    if (!(l > 0 && std::isfinite(l))) throw std::invalid_argument("RadicalVoronoi: box lengths must be > 0");
  if (packing.size() == 0) throw std::invalid_argument("RadicalVoronoi: no particles");
  if (packing.positions.size() != packing.size() * d)
    throw std::invalid_argument("RadicalVoronoi: positions must hold N * dimension values");
  for (double x : packing.positions)
    if (!std::isfinite(x)) throw std::invalid_argument("RadicalVoronoi: positions must be finite");
  for (double r : packing.radii)
    if (!(r >= 0 && std::isfinite(r))) throw std::invalid_argument("RadicalVoronoi: radii must be >= 0");
  if (packing.boundary.fully_periodic(d)) return;
  try {
    check_boundary(packing.boundary, packing.box);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("RadicalVoronoi: ") + e.what());
  }
  // A centre on a wall would coincide with its own mirror image.
  for (std::size_t i = 0; i < packing.size(); ++i)
    if (!(packing.boundary.clearance(packing.box, packing.position(i)) > 0))
      throw std::invalid_argument("RadicalVoronoi: the centre of particle " + std::to_string(i) +
                                  " is not strictly inside the walls");
}

// Regular triangulations of periodic sites, the skin widened until every particle's cell is certified.
PowerCells certified_power_cells(const Packing& packing, const VoronoiOptions& options) {
  const int d = packing.dimension;
  const double spacing = std::pow(packing.box_volume() / packing.size(), 1.0 / d);
  const double largest_radius = *std::max_element(packing.radii.begin(), packing.radii.end());
  const double largest_box = *std::max_element(packing.box.begin(), packing.box.end());
  // First guess: enough for random packings down to phi 0.33 (which need about 1.3 spacings plus a
  // radius), so that a retry is rare there.
  voronoi_detail::Skin skin{};
  for (int k = 0; k < d; ++k) skin[k] = 1.5 * spacing + largest_radius;
  // A periodic box keeps one skin for every axis; with walls each axis widens on its own (a tall
  // empty box above a deposited bed needs mirror images far along its height only).
  const bool same_skin = packing.boundary.fully_periodic(d);
  for (;;) {
    const auto sites = voronoi_detail::make_periodic_sites(packing, skin);
    PowerCells cells = d == 2 ? voronoi_detail::power_cells_2d(sites, options)
                              : voronoi_detail::power_cells_3d(sites, options);
    if (voronoi_detail::certified(cells.skin_needed, sites)) return cells;
    // A periodic diagram's cells are bounded by a few box lengths at most: far beyond that, something
    // is wrong with the input rather than the skin.
    if (*std::max_element(skin.begin(), skin.end()) > 16 * largest_box)
      throw std::runtime_error("RadicalVoronoi: cells could not be certified");
    if (same_skin) {
      const double needed = *std::max_element(cells.skin_needed.begin(), cells.skin_needed.begin() + d);
      const double next = std::isfinite(needed) ? std::max(1.5 * skin[0], 1.1 * needed) : 2 * skin[0];
      for (int k = 0; k < d; ++k) skin[k] = next;
    } else if (!std::isfinite(cells.skin_needed[0])) {
      // An unbounded cell: first every particle's mirror images across both planes of each walled
      // axis (a skin of L there), which bound every cell along it; then more periodic images.
      bool widened = false;
      for (int k = 0; k < d; ++k)
        if (!packing.boundary.periodic[k] && skin[k] < packing.box[k]) skin[k] = packing.box[k], widened = true;
      if (!widened)
        for (int k = 0; k < d; ++k) skin[k] *= 2;
    } else {
      for (int k = 0; k < d; ++k)
        if (cells.skin_needed[k] > skin[k]) skin[k] = std::max(1.5 * skin[k], 1.1 * cells.skin_needed[k]);
    }
  }
}

// Face f as a wall face: its plane is the radical plane of the particle and its mirror image across
// the wall, equal weights, so it bisects their separation s: normal s / |s|, distance |s| / 2.
VoronoiWallFace wall_face(const PowerCells& cells, std::uint32_t f, int d) {
  VoronoiWallFace face{cells.face_walls[f], cells.faces[f].area, {}, 0};
  const double* separation = cells.face_separations.data() + static_cast<std::size_t>(f) * d;
  double squared = 0;
  for (int k = 0; k < d; ++k) squared += separation[k] * separation[k];
  const double length = std::sqrt(squared);
  for (int k = 0; k < d; ++k) face.normal[k] = separation[k] / length;
  face.distance = length / 2;
  return face;
}

}  // namespace

const VoronoiResult& RadicalVoronoi::compute(const Packing& packing) {
  validate(packing);
  const int d = packing.dimension;
  const std::size_t n = packing.size();
  PowerCells cells = certified_power_cells(packing, options_);

  VoronoiResult result;
  result.dimension = d;
  result.tetrahedra = std::move(cells.tetrahedra);
  result.volume = cells.volume;
  result.local_packing_fraction.resize(n);
  result.reduced_free_volume.resize(n);
  double particle_volume = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double own = ball_volume(d, packing.radii[i]);
    particle_volume += own;
    result.total_volume += cells.volume[i];
    const double nan = std::numeric_limits<double>::quiet_NaN();
    result.local_packing_fraction[i] = cells.hidden[i] ? nan : own / cells.volume[i];
    result.reduced_free_volume[i] = cells.hidden[i] ? nan : (cells.volume[i] - own) / own;
  }
  result.mean_reduced_free_volume = (result.total_volume - particle_volume) / particle_volume;

  const double smallest_area =
      options_.face_area_tolerance * std::pow(packing.box_volume() / n, (d - 1.0) / d);
  result.face_offsets.assign(n + 1, 0);
  result.wall_face_offsets.assign(n + 1, 0);
  result.faces.reserve(cells.faces.size());
  result.face_separations.reserve(cells.face_separations.size());
  std::vector<std::uint32_t> listed;  // indices into cells.faces of particle i's listed faces
  for (std::size_t i = 0; i < n; ++i) {
    listed.clear();
    for (std::uint32_t k = 0; k < cells.face_count[i]; ++k) {
      const std::uint32_t f = cells.first_face[i] + k;
      if (!(cells.faces[f].area > smallest_area)) continue;
      if (cells.face_walls[f] < 0) {
        listed.push_back(f);
      } else {
        result.wall_faces.push_back(wall_face(cells, f, d));
      }
    }
    std::sort(result.wall_faces.begin() + result.wall_face_offsets[i], result.wall_faces.end(),
              [](const VoronoiWallFace& a, const VoronoiWallFace& b) { return a.wall < b.wall; });
    result.wall_face_offsets[i + 1] = static_cast<std::uint32_t>(result.wall_faces.size());
    std::sort(listed.begin(), listed.end(), [&](std::uint32_t a, std::uint32_t b) {
      const VoronoiFace &fa = cells.faces[a], &fb = cells.faces[b];
      return fa.neighbour != fb.neighbour ? fa.neighbour < fb.neighbour : fa.area < fb.area;
    });
    for (std::uint32_t f : listed) {
      result.faces.push_back(cells.faces[f]);
      const auto separation = cells.face_separations.begin() + static_cast<std::ptrdiff_t>(f) * d;
      result.face_separations.insert(result.face_separations.end(), separation, separation + d);
    }
    result.face_offsets[i + 1] = static_cast<std::uint32_t>(result.faces.size());
  }
  result_ = std::move(result);
  return result_;
}

}  // namespace hardpack
