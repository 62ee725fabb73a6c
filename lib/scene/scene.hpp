#pragma once
// A scene: what to simulate, read from a JSON file and validated up front.
// Units: lengths in the number-mean initial diameter of the size distribution (before growth); time in
// that diameter / sqrt(kT/m); every particle has mass m = 1 and the thermostat keeps kT = 1.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/boundary.hpp"
#include "core/particle_shape.hpp"
#include "core/validation_error.hpp"

namespace hardpack {

struct SizeDistribution {
  enum class Kind { monodisperse, bidisperse, uniform, list };
  Kind kind = Kind::monodisperse;
  double ratio = 1.4;           // bidisperse: large / small diameter
  double fraction_small = 0.5;  // bidisperse: number fraction of small particles
  double width = 3.0;           // uniform: r_max / r_min, radii uniform on [r_min, r_max]
  std::vector<double> radii;    // list: relative radii, one per particle
};

// The highest stop.reduced_pressure a scene may ask for. In double precision an LS compression stops
// gaining pressure near 1e14 (measured, growth rate 1e-2: 3D N = 30, 100, 1000 at 1.2-1.3e14, 2D
// N = 100 at 2.5e14): the relative gaps, ~d / p = 1e-14, reach the round-off of the collision
// arithmetic (contact distances and separations of order 1, positions of order L, each good to a few
// 1e-16), and collisions then keep the gaps there however long the run. A stop above the plateau is
// never reached; one at 1e13, an order below, is.
inline constexpr double max_stop_reduced_pressure = 1e13;

struct StopCriteria {
  double reduced_pressure = 1e12;                 // stop when p = PV/(NkT) exceeds this
  std::optional<double> packing_fraction;         // stop when phi reaches this
  std::optional<std::uint64_t> collisions;        // collision budget
};

// How the LS run ends once the pressure is high: none; slow_compression (ls/jamming_finish.hpp);
// linear_programming, exact jamming by sequential linear programming once the compression has
// stopped (jamming/sequential_lp_jamming.hpp).
enum class JammingFinish { none, slow_compression, linear_programming };

// Up to this many particles the LS finish is linear_programming by default, above it
// slow_compression: the programs grow faster than N (3D, CPU: N = 1000 6 s, N = 2000 104 s, N = 1e4
// more than 6 minutes for the first program alone).
inline constexpr std::size_t linear_programming_finish_up_to = 2000;
// The default finish of an ls scene of `count` particles, in any boundary (the programs take walls and
// containers as fixed constraints, jamming/sequential_lp_jamming.hpp).
JammingFinish default_jamming_finish(std::size_t count);
// Whether the compression slows down past its finish pressure (ls/jamming_finish.hpp): for
// slow_compression, and for linear_programming in a container (`has_container`). The programs take
// walls and containers as fixed constraints (jamming/sequential_lp_jamming.hpp); from a packing the
// fast compression left in a container they have far to go (3D N = 500 in a cylinder from p = 1e12:
// growth 7.3e-4 over 107 programs; N = 2000: 81 programs in 17 min, the growth still 3e-7), from the
// slow compression's packing they close the last contacts (N = 500: 37 programs, 11 s, growth 2.7e-7).
bool compresses_slowly(JammingFinish finish, bool has_container);
// The finish's name in scene files: "none", "slow_compression", "linear_programming".
std::string jamming_finish_name(JammingFinish finish);

struct LsProtocol {
  double initial_packing_fraction = 0.3;
  double growth_rate = 1e-2;        // gamma = d<sigma>/dt / sqrt(kT/m); Skoge et al.'s gamma for monodisperse
  double rescale_period = 2.0;      // velocity rescaling every this many collisions per particle
  StopCriteria stop;
  JammingFinish finish = JammingFinish::linear_programming;
};

// The collisions an LS compression is expected to take to its stop: N (45/gamma +
// 200) max(log10 p_stop, 1)/12, or stop.collisions if smaller. Measured (3D, N = 1000, p_stop =
// 1e12, finish none): 612, 1696, 4686 collisions per particle at gamma = 0.1, 0.03, 0.01, which
// 45/gamma + 200 fits within 6 %. Near jamming the collision rate grows as p while the time to
// double p falls as 1/p, so each decade of pressure costs about the same: p_stop = 1e6 at gamma =
// 0.03 took 755 per particle (estimate 848). 2D, N = 1000, gamma = 0.03: 1427 (estimate 1695).
double expected_ls_collisions(std::size_t count, const LsProtocol& ls);
// A scene whose expected_ls_collisions exceed this is refused (protocol.growth_rate): at ~1e7
// collisions per second it would run for months.
inline constexpr double max_expected_ls_collisions = 1e13;

// The equilibrium (NVE) measurement: points grow to the packing fraction as in the LS start, then the
// particles keep their size and kT = 1 (no more rescaling); after equilibration_time the pressure is
// measured over `time` (ls/ls_protocol.hpp). An LS scene with growth_rate 0 is read as this protocol.
struct NveProtocol {
  double packing_fraction = 0.3;    // 2D default 0.5
  double equilibration_time = 0.0;  // run before the measurement
  double time = 0.0;                // length of the measurement (required)
  std::optional<std::uint64_t> collisions;  // collision budget over the whole run
};

// The highest NVE packing fraction: below melting in 3D (0.545) and below the liquid-hexatic
// coexistence in 2D (0.700), so that the measured state is a fluid.
double max_nve_packing_fraction(int dimension);

struct McProtocol {
  double initial_packing_fraction = 0.0;  // > 0: only sets the box (the length unit); 0: 0.5 in 2D, 0.3 in 3D
  std::uint64_t iterations = 10000;       // N_I
  double tolerance = 0.0;                 // stop when the relative radius growth over the last 100 iterations falls below this
  double acceptance_target = 0.3;         // the displacement size adapts towards this acceptance ratio
  JammingFinish finish = JammingFinish::none;  // none or linear_programming (after the iterations)
};

// A soft protocol's optional series after the onset (protocols/soft_series_run.hpp, docs/soft.md): a
// logarithmic dphi grid above phi_J (from the onset's packing), or the linear schedule nu first -> turn
// -> last by step (from the onset's random centres), each step minimised from the last.
struct SoftSeries {
  enum class Kind { excess_packing_fractions, packing_fractions } kind = Kind::excess_packing_fractions;
  double first = 1e-6, last = 1e-1;  // dphi grid: first <= last in (0, 1); schedule: nu in (0, 1)
  std::uint64_t per_decade = 4;      // dphi grid
  double turn = 0.9, step = 0.01;    // schedule
  std::vector<std::uint64_t> packings_at;  // step indices (from 0) written as packing files
};

// Soft spheres (lib/soft, docs/soft.md): random centres at initial_packing_fraction, then the jamming
// onset by bisection; the packing is the minimised state just above phi_J.
struct SoftProtocol {
  double initial_packing_fraction = 0.0;  // 0: 0.86 in 2D, 0.66 in 3D (above jamming: the onset decompresses)
  double alpha = 2.0;                     // potential exponent, > 1: 2 harmonic, 2.5 Hertzian
  double epsilon = 1.0;                   // energy scale, > 0
  double energy_threshold = 1e-16;        // per particle: jammed above
  double initial_step = 1e-3;             // relative packing-fraction step of the bracket search
  double force_tolerance = 1e-14;         // FIRE stop, in epsilon / <sigma>
  std::uint64_t max_iterations = 10000000;  // FIRE iterations per minimisation
  // > 0: a force g on every particle along minus the last axis, which must be walled (equal masses, as
  // the deposition's gravity), in epsilon / initial mean diameter; the run is one minimisation at
  // initial_packing_fraction (no onset: the elastic energy never vanishes). 0: none.
  double gravity = 0.0;
  std::optional<SoftSeries> series;
};

// Deposition (protocols/deposition_run.hpp, docs/protocols.md): the particles, inserted at random in
// the box (insert_at_random), fall from rest under gravity of magnitude g along minus the last axis,
// which must be walled (its wall at 0 is the floor), with normal restitution e (particle-particle and
// particle-wall) and the TC model, until the kinetic energy per particle falls below
// settled_kinetic_energy. Units: lengths in mean diameters <d>, g = 1 sets the time unit sqrt(<d>/g);
// energies in m g <d>.
struct DepositionProtocol {
  double gravity = 1.0;                  // g, > 0
  double restitution = 0.5;              // e, in (0, 1)
  double elastic_within = 1e-3;          // TC model: t_c, in sqrt(<d>/g); >= 0
  double settled_kinetic_energy = 1e-4;  // per particle, in m g <d>; > 0
  std::uint64_t collisions = 0;          // budget over the run (pairs and walls); 0: 1e5 per particle
  // Insertion in batches (deposition_run.hpp): 1 inserts every particle at once in the whole box;
  // K > 1 (at most N) pours K batches, each into the region between the deposit's top and the
  // ceiling, settled before the next.
  std::uint64_t batches = 1;
  bool final_compaction = false;  // settle_under_gravity once settled (jamming/gravity_settling.hpp)
};

enum class QueueKind { calendar, heap };

struct EngineOptions {
  QueueKind queue = QueueKind::calendar;
  double shell = 0.2;  // neighbour-list shell thickness, in initial mean diameters
};

// The length unit of a generated packing file (io/output_units.hpp); the engine, the protocols and
// checkpoints always work in initial mean diameters. final_mean_diameter, the default, is the
// number-mean diameter of the written packing: a jammed monodisperse packing has d = 1.
enum class LengthUnit { final_mean_diameter, initial_mean_diameter };
// The unit's name in scene and packing files: "final_mean_diameter", "initial_mean_diameter".
std::string length_unit_name(LengthUnit unit);

struct OutputOptions {
  LengthUnit length_unit = LengthUnit::final_mean_diameter;
};

// The most particles a scene may have: the event engine's particle indices are 32-bit, with the
// largest value reserved for "none".
inline constexpr std::uint64_t max_particle_count = 4294967295;

struct Scene {
  int dimension = 3;
  std::size_t count = 0;
  SizeDistribution distribution;
  // particles.shape: every particle this shape scaled by its radius (core/particle_shape.hpp), with
  // random orientations; spheres unless given. Only the mc protocol grows other shapes.
  ParticleShape shape;
  std::vector<double> aspect;  // box aspect ratios, one per dimension (all 1 by default)
  // box.periodic and container (core/boundary.hpp; the container's radius in initial mean
  // diameters). Fully periodic by default.
  Boundary boundary;
  // box.lengths in initial mean diameters; empty: the box follows from the protocol's packing
  // fraction (scene/initial_conditions.hpp, box_lengths).
  std::vector<double> lengths;
  enum class ProtocolKind { ls, mc, nve, soft, deposition };
  ProtocolKind protocol = ProtocolKind::ls;
  LsProtocol ls;    // protocol ls
  McProtocol mc;    // protocol mc
  NveProtocol nve;  // protocol nve
  SoftProtocol soft;  // protocol soft
  DepositionProtocol deposition;  // protocol deposition
  std::uint64_t seed = 1;
  EngineOptions engine;
  OutputOptions output;
};

// Parses and validates a scene. Throws ValidationError naming the key path, the value and what was
// expected: unknown keys, wrong types and out-of-range values are all rejected.
Scene parse_scene(const nlohmann::json& document);
Scene load_scene(const std::string& path);

// A particle shape as scene and packing files write it, {"type": ..., "aspect": ...}, and read back:
// unknown keys, an unknown type or an aspect validate_shape refuses throw ValidationError naming the
// key under `path` (such as "particles.shape").
nlohmann::json shape_to_json(const ParticleShape& shape);
ParticleShape shape_from_json(const nlohmann::json& value, const std::string& path, int dimension);

// The scene as run: every field, defaults filled in, so that an output file reproduces its run.
nlohmann::json scene_to_json(const Scene& scene);

}  // namespace hardpack
