#include "ls/ls_protocol.hpp"

#include <boost/random/normal_distribution.hpp>
#include <boost/random/uniform_01.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <tuple>

#include "core/geometry.hpp"
#include "core/interrupt.hpp"
#include "core/random.hpp"
#include "edmd/boundary_walls.hpp"
#include "edmd/calendar_queue.hpp"
#include "edmd/event_driven_md.hpp"
#include "edmd/heap_queue.hpp"
#include "edmd/reduced_pressure.hpp"
#include "analysis/packing_metrics.hpp"
#include "jamming/sequential_lp_jamming.hpp"
#include "ls/jamming_finish.hpp"
#include "scene/initial_conditions.hpp"

namespace hardpack {

namespace {

// Windows during the start phase: one collision per particle between rescalings.
constexpr double start_window_collisions = 1.0;

// NVE windows (growth off): re-base time every this many collisions per particle.
constexpr double nve_window_collisions = 20.0;

// An NVE start that reaches this pressure on its way to the packing fraction has jammed (the
// default LS stop).
constexpr double nve_jammed_start_pressure = StopCriteria{}.reduced_pressure;

// The neighbour-list shell for the next checkpoint window: the scene's, until the pressure says the
// cages are narrower. A particle at reduced pressure p rattles over ~d/p of a diameter, so a shell of
// 5/p (at least 0.02) still leaves it many collisions per rebuild, and lists that hold only the
// first neighbours: jam N = 1e4 at the fast setting -27 % CPU, as 2/3 of its collisions come after
// p = 5e4. Fluids below p ~ 25 (3D, phi < 0.55) keep the scene's shell.
double neighbour_shell(double scene_shell, double reduced_pressure) {
  return reduced_pressure > 0 ? std::min(scene_shell, std::max(0.02, 5.0 / reduced_pressure)) : scene_shell;
}

// Walls...: the engine's wall policies for the scene's boundary (edmd/boundary_walls.hpp), none
// for a periodic box.
template <int Dim, class Queue, class... Walls>
class LsRun {
 public:
  using Vector = Vec<Dim>;
  static constexpr bool walled = sizeof...(Walls) > 0;

  LsRun(const Scene& scene, const LsControl& control, const std::vector<double>& lengths, const Walls&... walls)
      : scene_(scene), control_(control), radii_(make_relative_radii(scene)), n_(radii_.size()), protocol_(scene.ls),
        nve_(scene.protocol == Scene::ProtocolKind::nve), initial_packing_fraction_(box_packing_fraction(scene)),
        lengths_(lengths), walls_(walls...) {
    for (int k = 0; k < Dim; ++k) box_[k] = lengths[k];
    if (control.resume) {
      state_ = *control.resume;
    } else {
      initial_state();
    }
  }

  LsResult run() {
    LsResult result;
    while (state_.stage != LsStage::done) {
      if (state_.stage == LsStage::linear_programming) {
        stop_reason_ = "reduced_pressure";  // the only stop that leads to the finish
        jam_exactly();
      } else {
        if (state_.stage == LsStage::start) {
          start_window();
        } else if (state_.stage == LsStage::compress) {
          compress_window();
        } else {
          nve_window();  // equilibrate or measure
        }
        ++state_.windows;
      }
      if (state_.stage == LsStage::linear_programming) {  // the finish was interrupted
        result.interrupted = true;
        stop_reason_ = "interrupted";
        break;
      }
      if (control_.progress) control_.progress(progress());
      const bool at_checkpoint = state_.windows % ls_windows_per_checkpoint == 0;
      if (state_.stage != LsStage::done && at_checkpoint && interrupt_requested()) {
        result.interrupted = true;
        stop_reason_ = "interrupted";
        break;
      }
    }
    return finish_result(std::move(result));
  }

 private:
  void initial_state() {
    state_.stage = LsStage::start;
    state_.scale = 0;  // points
    state_.velocities.resize(n_ * Dim);
    if constexpr (walled) {
      // Points inside the walls and the container: random insertion of particles of radius 0.
      state_.positions = insert_at_random(scene_, std::vector<double>(n_, 0.0), lengths_);
      state_.wall_impulse = 0;
      state_.wall_pressure = 0;
    } else {
      state_.positions.resize(n_ * Dim);
      RandomEngine position_engine = make_engine(scene_.seed, RandomStream::positions);
      boost::random::uniform_01<double> uniform;
      for (std::size_t i = 0; i < n_; ++i)
        for (int k = 0; k < Dim; ++k) state_.positions[i * Dim + k] = uniform(position_engine) * box_[k];
    }
    draw_velocities(0);
  }

  // Maxwell–Boltzmann velocities from the stream of window `window`, zero momentum, kT = 1.
  void draw_velocities(std::uint64_t window) {
    RandomEngine velocity_engine = make_engine(scene_.seed, RandomStream::velocities, window);
    boost::random::normal_distribution<double> normal;
    for (double& v : state_.velocities) v = normal(velocity_engine);
    // Zero total momentum, then kT = 1 exactly.
    for (int k = 0; k < Dim; ++k) {
      double mean = 0;
      for (std::size_t i = 0; i < n_; ++i) mean += state_.velocities[i * Dim + k];
      mean /= static_cast<double>(n_);
      for (std::size_t i = 0; i < n_; ++i) state_.velocities[i * Dim + k] -= mean;
    }
    rescale_to_unit_temperature();
  }

  double kinetic_temperature() const {
    double twice_kinetic = 0;
    for (double v : state_.velocities) twice_kinetic += v * v;
    return twice_kinetic / static_cast<double>(Dim * n_);
  }

  void rescale_to_unit_temperature() {
    const double temperature = kinetic_temperature();
    if (!(temperature > 0)) return;
    const double factor = 1.0 / std::sqrt(temperature);
    for (double& v : state_.velocities) v *= factor;
  }

  double packing_fraction(double scale) const {
    return initial_packing_fraction_ * std::pow(scale, Dim);
  }

  // The engine for the next window. Lists and events are rebuilt from the state alone on checkpoint
  // windows (and when the engine changes), so a run resumed there repeats the arithmetic of an
  // uninterrupted one; in between, the engine keeps its neighbour lists and only re-predicts.
  template <class Growth>
  using Engine = EventDrivenMD<Dim, Growth, Queue, Walls...>;

  template <class Growth>
  Engine<Growth>& engine(std::optional<Engine<Growth>>& slot, const Growth& growth) {
    const bool fresh = !slot || last_engine_ != &*slot || state_.windows % ls_windows_per_checkpoint == 0;
    if (!slot) std::apply([&](const Walls&... walls) { slot.emplace(box_, radii_, scene_.engine.shell, walls...); }, walls_);
    last_engine_ = &*slot;
    std::vector<Vector> x(n_), v(n_);
    for (std::size_t i = 0; i < n_; ++i)
      for (int k = 0; k < Dim; ++k) {
        x[i][k] = state_.positions[i * Dim + k];
        v[i][k] = state_.velocities[i * Dim + k];
      }
    if (fresh) {
      slot->set_shell(neighbour_shell(scene_.engine.shell, state_.reduced_pressure));
      slot->restart(x, v, growth);
    }
    else slot->continue_with(v, growth);
    return *slot;
  }

  // Runs one window on the given engine and stores its final state; returns the window's pressure.
  template <class AnyEngine>
  double window(AnyEngine& md, double collisions_per_particle, double time_limit) {
    md.reset_measurements();
    md.run(static_cast<std::uint64_t>(std::ceil(collisions_per_particle * static_cast<double>(n_))), time_limit);
    md.synchronise_all();
    const std::vector<Vector> x = md.positions();
    for (std::size_t i = 0; i < n_; ++i)
      for (int k = 0; k < Dim; ++k) {
        state_.positions[i * Dim + k] = x[i][k];
        state_.velocities[i * Dim + k] = md.velocity(static_cast<std::uint32_t>(i))[k];
      }
    state_.scale = md.scale();
    state_.time += md.now();
    state_.stage_time += md.now();
    const std::uint64_t done = md.collisions() - collisions_before_;
    state_.collisions += done;
    state_.stage_collisions += done;
    collisions_before_ = md.collisions();
    state_.events += md.events() - events_before_;
    events_before_ = md.events();
    last_virial_ = md.virial_sum();
    last_kinetic_integral_ = md.kinetic_energy_integral();
    if constexpr (walled) {
      last_wall_impulse_ = md.wall_impulse();
      state_.wall_pressure = wall_pressure(last_wall_impulse_, last_kinetic_integral_);
    }
    engine_bytes_ = static_cast<double>(md.bytes());
    return md.reduced_pressure();
  }

  template <class AnyEngine>
  void forget_counts(AnyEngine& md) {
    collisions_before_ = md.collisions();
    events_before_ = md.events();
  }

  void enter(LsStage stage) {
    state_.stage = stage;
    state_.stage_time = 0;
    state_.stage_collisions = 0;
  }

  void start_window() {
    auto& md = engine(growing_, LinearGrowth{state_.scale, start_growth_rate});
    forget_counts(md);
    const double pressure = window(md, start_window_collisions, (1.0 - state_.scale) / start_growth_rate);
    if (state_.scale >= 1.0 - 1e-12) {
      state_.scale = 1.0;
      enter(nve_ ? LsStage::equilibrate : LsStage::compress);
    } else if (pressure >= (nve_ ? nve_jammed_start_pressure : protocol_.stop.reduced_pressure)) {
      // A few particles in a small box can jam on their fast way to the initial packing fraction
      // (6 disks: 1 start in ~1000). Such a start is jammed already: the compression takes over.
      if (nve_)
        throw std::runtime_error("the start jammed at packing fraction " + std::to_string(packing_fraction(state_.scale)) +
                                 ", below protocol.packing_fraction: lower it for this equilibrium run");
      enter(LsStage::compress);
    }
    rescale_to_unit_temperature();
  }

  // Stop criteria of the compression, in the order they are checked.
  bool compression_should_stop() {
    const StopCriteria& stop = protocol_.stop;
    if (state_.reduced_pressure >= stop.reduced_pressure) return stop_with("reduced_pressure");
    if (stop.packing_fraction && packing_fraction(state_.scale) >= *stop.packing_fraction * (1 - 1e-15))
      return stop_with("packing_fraction");
    if (stop.collisions && state_.collisions >= *stop.collisions) return stop_with("collisions");
    return false;
  }

  bool stop_with(const char* reason) {
    stop_reason_ = reason;
    return true;
  }

  double time_to_target_fraction(double rate) const {
    if (!protocol_.stop.packing_fraction) return never;
    const double target_scale = std::pow(*protocol_.stop.packing_fraction / initial_packing_fraction_, 1.0 / Dim);
    return std::max(0.0, (target_scale - state_.scale) / rate);
  }

  void compress_window() {
    const double rate = compresses_slowly(protocol_.finish, scene_.boundary.container.has_value())
                            ? finish_.growth_rate(protocol_.growth_rate, state_.reduced_pressure)
                            : protocol_.growth_rate;
    auto& md = engine(growing_, LinearGrowth{state_.scale, rate});
    forget_counts(md);
    state_.reduced_pressure = window(md, protocol_.rescale_period, time_to_target_fraction(rate));
    // The start left the packing at or beyond stop.packing_fraction: the window ran for no time.
    pressure_measured_ = last_kinetic_integral_ > 0;
    rescale_to_unit_temperature();
    if (compression_should_stop()) {
      if (!pressure_measured_) stop_reason_ += "_at_start";
      if (protocol_.finish == JammingFinish::linear_programming && stop_reason_ == "reduced_pressure") jam_exactly();
      else enter(LsStage::done);
    }
  }

  // The linear-programming finish: the packing at the stop pressure, jammed exactly. Every radius
  // grows by the same factor, so the state stays (positions, scale). An interrupt leaves the state
  // as the compression left it, in stage linear_programming: the programs depend on the packing
  // alone, so a run resumed there repeats them and gives the uninterrupted result. The packing they
  // had reached is kept for this run's result.
  void jam_exactly() {
    enter(LsStage::linear_programming);
    if (control_.progress) control_.progress({LsStage::linear_programming, packing_fraction(state_.scale), state_.reduced_pressure,
                                              state_.collisions, state_.time});
    SequentialLpJammingOptions options;
    if (control_.progress)
      options.after_program = [&](const SequentialLpJamming& so_far) {
        control_.progress({LsStage::linear_programming, packing_fraction(state_.scale * (1 + so_far.total_growth)),
                           state_.reduced_pressure, state_.collisions, state_.time, so_far.programs, so_far.last_growth, so_far.converged});
      };
    SequentialLpJamming jammed = jam_by_sequential_lp(current_packing(), options);
    finish_programs_ = jammed.programs;
    finish_growth_ = jammed.total_growth;
    finish_converged_ = jammed.converged;
    finish_seconds_ = jammed.seconds;
    if (jammed.interrupted) {
      interrupted_finish_ = std::move(jammed.packing);
      return;
    }
    state_.positions = jammed.packing.positions;
    state_.scale *= 1 + jammed.total_growth;
    enter(LsStage::done);
  }

  Packing current_packing() const {
    Packing packing;
    packing.dimension = Dim;
    packing.box = lengths_;
    packing.boundary = scene_.boundary;
    packing.positions = state_.positions;
    packing.radii.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) packing.radii[i] = radii_[i] * state_.scale;
    return packing;
  }

  void nve_window() {
    auto& md = engine(fixed_, FixedSize{state_.scale});
    forget_counts(md);
    const bool measuring = state_.stage == LsStage::measure;
    const NveProtocol& nve = scene_.nve;
    const double stage_length = measuring ? nve.time : nve.equilibration_time;
    const double pressure = window(md, nve_window_collisions, stage_length - state_.stage_time);
    if (measuring) {
      state_.virial_sum += last_virial_;
      state_.kinetic_energy_integral += last_kinetic_integral_;
      state_.reduced_pressure = reduced_pressure(state_.virial_sum, state_.kinetic_energy_integral);
      if constexpr (walled) {
        *state_.wall_impulse += last_wall_impulse_;
        state_.wall_pressure = wall_pressure(*state_.wall_impulse, state_.kinetic_energy_integral);
      }
    } else {
      state_.reduced_pressure = pressure;
    }
    const bool collisions_exhausted = nve.collisions && state_.collisions >= *nve.collisions;
    if (state_.stage_time >= stage_length || collisions_exhausted) {
      if (measuring) {
        measured_time_ = state_.stage_time;
        measured_collisions_ = state_.stage_collisions;
      }
      if (measuring || collisions_exhausted) {
        stop_reason_ = collisions_exhausted ? "collisions" : "time";
        enter(LsStage::done);
      } else {
        enter(LsStage::measure);
      }
    }
  }

  double wall_pressure(double impulse, double kinetic_energy_integral) const {
    return reduced_wall_pressure(impulse, kinetic_energy_integral, Dim, scene_.boundary.container_volume(lengths_),
                                 scene_.boundary.wall_area(lengths_));
  }

  LsProgress progress() const {
    return {state_.stage, packing_fraction(state_.scale), state_.reduced_pressure, state_.collisions, state_.time};
  }

  LsResult finish_result(LsResult result) {
    result.packing = interrupted_finish_ ? *interrupted_finish_ : current_packing();
    result.reduced_pressure = pressure_measured_ ? state_.reduced_pressure : std::numeric_limits<double>::quiet_NaN();
    result.packing_fraction = packing_fraction(interrupted_finish_ ? state_.scale * (1 + finish_growth_) : state_.scale);
    result.collisions = state_.collisions;
    result.events = state_.events;
    result.time = state_.time;
    result.kinetic_temperature = kinetic_temperature();
    result.stop_reason = stop_reason_;
    result.finish = jamming_finish_name(nve_ ? JammingFinish::none : protocol_.finish);
    const bool jammed_exactly = finish_programs_ > 0 && !interrupted_finish_ && finish_converged_;
    result.contact_tolerance = jammed_exactly ? sequential_lp_contact_tolerance
                                              : contact_tolerance_for_pressure(state_.reduced_pressure);
    result.finish_programs = finish_programs_;
    result.finish_growth = finish_growth_;
    result.finish_converged = finish_converged_;
    result.finish_seconds = finish_seconds_;
    if (nve_ && measured_time_ > 0) {
      result.measured_time = measured_time_;
      result.collision_rate = 2.0 * static_cast<double>(measured_collisions_) / (static_cast<double>(n_) * measured_time_);
    }
    if constexpr (walled) result.wall_pressure = state_.wall_pressure;
    result.checkpoint = state_;
    result.engine_bytes = engine_bytes_;
    return result;
  }

  const Scene& scene_;
  const LsControl& control_;
  std::vector<double> radii_;
  std::size_t n_;
  LsProtocol protocol_;
  bool nve_;  // the NVE measurement: the start, then equilibrate and measure at fixed size
  double initial_packing_fraction_;
  std::vector<double> lengths_;
  [[no_unique_address]] std::tuple<Walls...> walls_;
  Vector box_;
  LsCheckpoint state_;
  JammingFinishSchedule finish_;
  std::optional<Engine<LinearGrowth>> growing_;
  std::optional<Engine<FixedSize>> fixed_;
  const void* last_engine_ = nullptr;
  std::uint64_t collisions_before_ = 0, events_before_ = 0;
  double last_virial_ = 0, last_kinetic_integral_ = 0;
  double last_wall_impulse_ = 0;  // with walls: of the last window
  double measured_time_ = 0;
  std::uint64_t measured_collisions_ = 0;
  double engine_bytes_ = 0;
  std::string stop_reason_;
  bool pressure_measured_ = true;
  int finish_programs_ = 0;
  double finish_growth_ = 0;
  bool finish_converged_ = false;
  double finish_seconds_ = 0;
  std::optional<Packing> interrupted_finish_;
};

template <int Dim>
LsResult run_in_dimension(const Scene& scene, const LsControl& control) {
  check_box_holds_growth(scene);
  const std::vector<double> lengths = box_lengths(scene, make_relative_radii(scene), box_packing_fraction(scene));
  Vec<Dim> box;
  for (int k = 0; k < Dim; ++k) box[k] = lengths[k];
  return with_boundary_walls<Dim>(scene.boundary, box, [&]<class... Walls>(const Walls&... walls) {
    if (scene.engine.queue == QueueKind::heap) return LsRun<Dim, HeapQueue, Walls...>(scene, control, lengths, walls...).run();
    return LsRun<Dim, CalendarQueue, Walls...>(scene, control, lengths, walls...).run();
  });
}

}  // namespace

LsResult run_event_driven(const Scene& scene, const LsControl& control) {
  if (scene.protocol != Scene::ProtocolKind::ls && scene.protocol != Scene::ProtocolKind::nve)
    throw std::invalid_argument("run_event_driven: the scene's protocol is neither ls nor nve");
  return scene.dimension == 2 ? run_in_dimension<2>(scene, control) : run_in_dimension<3>(scene, control);
}

std::string ls_stage_name(LsStage stage) {
  return std::string(std::ranges::find(ls_stage_names, stage, &std::pair<std::string_view, LsStage>::second)->first);
}

void to_json(nlohmann::json& out, LsStage stage) { out = ls_stage_name(stage); }

// Every member, by name: a checkpoint written by one build reads back exactly in another.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(LsCheckpoint, stage, positions, velocities, scale, time, stage_time, collisions,
                                   events, stage_collisions, windows, reduced_pressure, virial_sum,
                                   kinetic_energy_integral)

nlohmann::json checkpoint_to_json(const LsCheckpoint& checkpoint) {
  nlohmann::json out = checkpoint;
  if (checkpoint.wall_impulse) out["wall_impulse"] = *checkpoint.wall_impulse;  // walled scenes only
  if (checkpoint.wall_pressure) out["wall_pressure"] = *checkpoint.wall_pressure;
  return out;
}

}  // namespace hardpack
