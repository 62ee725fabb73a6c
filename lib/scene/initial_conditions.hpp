#pragma once
// What a scene's run starts from: the particles' relative radii and the box that holds them.
#include <vector>

#include "scene/scene.hpp"

namespace hardpack {

// Relative radii of the scene's particles (number-mean diameter 1). Drawn from the scene's seed for
// the random distributions; bidisperse assigns the small ones first: round(fraction * N), and for the
// default 50/50 with odd N, (N + 1) / 2 small.
std::vector<double> make_relative_radii(const Scene& scene);

// The scene's box aspect ratios, one per axis: a scene built in code may leave them empty, meaning a
// cube (square).
std::vector<double> box_aspect(const Scene& scene);

// Whether the scene's initial packing fraction follows from its box instead of setting it: box.lengths
// given, or a sphere container (whose box is then its bounding cube, 2 radius along every axis).
bool packing_fraction_follows_from_box(const Scene& scene);

// The scene's box lengths (initial mean diameters): box.lengths when given; else with a container
// its bounding box, 2 radius along the axes it bounds, and along a cylinder's axis the length L
// that holds the particles at the packing fraction, V / (phi pi radius^2); else the scene's aspect
// ratios scaled to hold the particles at the packing fraction.
std::vector<double> box_lengths(const Scene& scene, const std::vector<double>& radii, double packing_fraction);

// The scene's initial packing fraction, over the container's volume when there is one: the
// particles' volume over scene.boundary.container_volume(box) when it follows from the box; else
// LS's initial one, NVE's packing fraction; MC's initial_packing_fraction when > 0, else 0.5 in 2D
// and 0.3 in 3D.
double box_packing_fraction(const Scene& scene);

// The highest initial packing fraction of a scene with walls or a container, whose start is
// insert_at_random's: random sequential addition saturates at 0.3841 in 3D (Torquato, Uche and
// Stillinger, PRE 74, 061308 (2006)) and 0.5472 in 2D (Hinrichsen, Feder and Jossang, J. Stat.
// Phys. 44, 793 (1986)) and slows down as t^(-1/d) near them. The bounds are the LS protocol's
// default starts, 0.3 in 3D (0.78 of saturation) and 0.5 in 2D (0.91).
double max_insertion_packing_fraction(int dimension);

// Random sequential insertion inside the walls and the container: particles by decreasing radius
// (ties in index order), each at uniformly random positions (along a periodic axis in [0, L), along
// a walled one in [r, L - r], inside the container's bounding box shrunk by r) until one penetrates
// no wall (Boundary::penetrates, tolerance 0) and overlaps no particle placed before it (|s| < r_i +
// r_j through the minimum image along periodic axes). Positions particle-major, from the scene's
// seed (RandomStream::insertion). Throws ValidationError, naming what set the packing fraction,
// when a particle finds no place within insertion_attempts_per_particle * N attempts in all.
inline constexpr double insertion_attempts_per_particle = 1e4;
std::vector<double> insert_at_random(const Scene& scene, const std::vector<double>& radii,
                                     const std::vector<double>& box);

// The box must hold every particle off its own periodic images for the whole run: its shortest
// periodic length at least largest_reachable_diameter (core/box_fit.hpp) of the largest relative diameter at
// box_packing_fraction. Throws ValidationError naming box.aspect and the length needed otherwise.
// parse_scene calls it; so do the LS and MC runs, for scenes built in code.
void check_box_holds_growth(const Scene& scene);

}  // namespace hardpack
