// hardpack generate: a scene in, a jammed packing out.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>
#include <variant>

#include "backbone_text.hpp"
#include "certify/jamming_certificate.hpp"
#include "command_line.hpp"
#include "commands.hpp"
#include "core/interrupt.hpp"
#include "core/memory_limit.hpp"
#include "io/output_claim.hpp"
#include "io/packing_json.hpp"
#include "progress_line.hpp"
#include "protocols/checkpoint_file.hpp"
#include "protocols/make_packing.hpp"
#include "protocols/packing_document.hpp"
#include "provenance.hpp"
#include "protocols/soft_series_run.hpp"
#include "scene/scene.hpp"
#include "soft_series_output.hpp"

namespace hardpack::cli {

namespace {

// Peak resident memory of a run, per particle: N = 1e6 (3D, LS) peaked at 1.17 GB while writing its
// packing file, the running engine took 290-390 MB.
constexpr double peak_bytes_per_particle = 1200;

struct GenerateOptions {
  std::string scene_path, output_path, resume_path, series_path, plots_path;
  bool quiet = false;
  enum class Certify { by_size, always, never } certify = Certify::by_size;
};

GenerateOptions parse(const Arguments& args) {
  GenerateOptions o;
  using Certify = GenerateOptions::Certify;
  CommandLine line("generate");
  line.describe("Ctrl-C or SIGTERM stops an LS run with the packing so far and a checkpoint, PACKING.json.checkpoint.json, "
                "that --resume continues. Progress and a one-line summary go to stderr.");
  line.argument({.name = "SCENE.json", .help = "the scene (optional with --resume, whose checkpoint holds it; given, it must be "
                                               "that scene)",
                 .count = Positional::Count::optional, .set = store(o.scene_path)});
  line.option({.name = "--output", .alias = "-o", .value = "PACKING.json", .help = "the packing file", .required = true,
               .set = store(o.output_path)});
  line.option({.name = "--resume", .value = "CHECKPOINT.json", .help = "continue the interrupted LS run of this checkpoint",
               .set = store(o.resume_path)});
  line.option({.name = "--series", .value = "SERIES.json",
               .help = "a soft scene's protocol.series: its document, with SERIES.csv and the packings SERIES.step-K.json "
                       "beside it (docs/soft.md)",
               .set = store(o.series_path)});
  line.option({.name = "--plots", .value = "DIR",
               .help = "with --series: C_star.png, phi_r.png, pressure.png and trace_F_V.png against nu, with the fits "
                       "(needs python3-matplotlib)",
               .set = store(o.plots_path)});
  line.option({.name = "--quiet", .alias = "-q", .help = "no progress line or summary", .set = set_to(o.quiet, true)});
  line.option({.name = "--certify",
               .help = "the jamming certificate with its linear programs at any N (by default: up to N = " +
                       std::to_string(certify_by_default_up_to) + ", by linear algebra alone up to N = " +
                       std::to_string(certify_by_linear_algebra_up_to) + ", for jammed runs only)",
               .excludes = {"--no-certify"}, .set = set_to(o.certify, Certify::always)});
  line.option({.name = "--no-certify", .help = "no jamming certificate", .excludes = {"--certify"},
               .set = set_to(o.certify, Certify::never)});
  line.parse(args);
  if (o.scene_path.empty() && o.resume_path.empty()) throw ValidationError("a SCENE.json (or --resume CHECKPOINT.json) is required");
  if (!o.plots_path.empty() && o.series_path.empty()) throw ValidationError("--plots: applies to a soft series (--series SERIES.json)");
  return o;
}

struct RunClock {
  std::chrono::steady_clock::time_point wall_start = std::chrono::steady_clock::now();
  double cpu_start = cpu_seconds();
  double wall() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(); }
};

Certification certification(GenerateOptions::Certify certify) {
  switch (certify) {
    case GenerateOptions::Certify::always: return Certification::always;
    case GenerateOptions::Certify::never: return Certification::never;
    case GenerateOptions::Certify::by_size: break;
  }
  return Certification::by_size;
}

// The progress line of each protocol. The LS finish reports before its first program and after each;
// the first and the converged one are shown whenever they come.
class RunProgressLine {
 public:
  RunProgressLine(const Scene& scene, bool quiet, std::uint64_t collisions_before)
      : scene_(scene), line_(quiet), last_collisions_(collisions_before) {}

  void operator()(const ProtocolProgress& progress) {
    if (const auto* mc = std::get_if<McProgress>(&progress)) return show(*mc);
    if (const auto* soft = std::get_if<soft::OnsetStep>(&progress)) return show(*soft);
    if (const auto* deposition = std::get_if<DepositionProgress>(&progress)) return show(*deposition);
    show(std::get<LsProgress>(progress));
  }
  void done() { line_.done(); }

 private:
  void show(const soft::OnsetStep& s) {
    if (!line_.due()) return;
    char text[256];
    std::snprintf(text, sizeof text, "soft onset phi %.10f  %s  E/N %.3e  %zu FIRE iterations  %.2f s", s.packing_fraction,
                  s.jammed ? "jammed  " : "unjammed", s.minimisation.energy_per_particle, s.minimisation.iterations,
                  s.minimisation.seconds);
    line_.show(text);
  }

  void show(const DepositionProgress& p) {
    if (!line_.due()) return;
    char text[256], batch[64] = "";
    if (p.batches > 1)
      std::snprintf(batch, sizeof batch, "batch %llu/%llu  ", static_cast<unsigned long long>(p.batch),
                    static_cast<unsigned long long>(p.batches));
    std::snprintf(text, sizeof text, "deposition %st %.4g  KE/N %.3e (settled below %.1e)  highest %.3g  collisions %.4g  wall %.4g",
                  batch, p.time, p.kinetic_energy_per_particle, scene_.deposition.settled_kinetic_energy, p.highest,
                  static_cast<double>(p.collisions), static_cast<double>(p.wall_contacts));
    line_.show(text);
  }

  void show(const McProgress& p) {
    if (!line_.due()) return;
    char text[256];
    std::snprintf(text, sizeof text, "mc iteration %llu/%llu  phi %.6f  growth %.2e  acceptance %.3f",
                  static_cast<unsigned long long>(p.iteration), static_cast<unsigned long long>(scene_.mc.iterations),
                  p.packing_fraction, p.relative_growth, p.acceptance);
    line_.show(text);
  }

  void show(const LsProgress& p) {
    const bool finish = p.stage == LsStage::linear_programming;
    if (!line_.due() && !(finish && (p.finish_programs == 0 || p.finish_converged))) return;
    char text[256];
    if (finish) {
      std::snprintf(text, sizeof text, "linear_programming phi %.6f  programs %d  growth eps %.2e",
                    p.packing_fraction, p.finish_programs, p.finish_growth);
      line_.show(text);
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - last_time_).count();
    const double rate = seconds > 0 ? static_cast<double>(p.collisions - last_collisions_) / seconds : 0;
    last_collisions_ = p.collisions;
    last_time_ = now;
    if (scene_.protocol == Scene::ProtocolKind::nve)
      std::snprintf(text, sizeof text, "%-11s phi %.6f  p %.4f  t %.4g/%.4g  collisions %.4g  %.3g coll/s",
                    ls_stage_name(p.stage).c_str(), p.packing_fraction, p.reduced_pressure, p.time,
                    scene_.nve.equilibration_time + scene_.nve.time, static_cast<double>(p.collisions), rate);
    else
      std::snprintf(text, sizeof text, "%-11s phi %.6f  p %.3e (stop %.1e)  collisions %.4g  %.3g coll/s",
                    ls_stage_name(p.stage).c_str(), p.packing_fraction, p.reduced_pressure, scene_.ls.stop.reduced_pressure,
                    static_cast<double>(p.collisions), rate);
    line_.show(text);
  }

  const Scene& scene_;
  ProgressLine line_;
  std::uint64_t last_collisions_;
  std::chrono::steady_clock::time_point last_time_ = std::chrono::steady_clock::now();
};

// The soft series: its progress line, then its files (soft_series_output.hpp) and a summary line.
void run_series(const GenerateOptions& options, const Scene& scene, const PackingRun& run) {
  exit_at_once_on_interrupt("hardpack generate: interrupted during the soft series; " + options.output_path +
                            " holds the onset, no series written");
  const RunClock clock;
  ProgressLine line(options.quiet);
  const std::size_t count = soft_series_values(*scene.soft.series).size();
  const SoftSeriesRun series = run_soft_series(scene, std::get<SoftResult>(run.result), 0,
                                               [&](const soft::CompressionStep& s, std::size_t index) {
    if (!line.due()) return;
    char text[256];
    std::snprintf(text, sizeof text, "soft series step %zu/%zu  phi %.6f  dphi %.3e  p %.3e  C* %.3f  %zu FIRE iterations  %.2f s",
                  index + 1, count, s.packing_fraction, s.excess_packing_fraction, s.pressure, s.backbone_coordination,
                  s.iterations, s.seconds);
    line.show(text);
  });
  line.done();
  write_soft_series(options.series_path, options.plots_path, scene, run, series,
                    provenance("generate", clock.wall(), cpu_seconds() - clock.cpu_start));
  defer_interrupts();
  if (options.quiet) return;
  std::fprintf(stderr, "series: %zu steps (%zu fitted) in %.2f s; wrote %s", series.steps.size(), series.fits.steps.size(),
               clock.wall(), options.series_path.c_str());
  if (const auto& fit = series.fits.isostatic_coordination)
    std::fprintf(stderr, "; C* = %g + %.3g (nu/%.5f - 1)^%.3g", fit->critical_coordination.value, fit->prefactor.value,
                 fit->critical_packing_fraction.value, fit->exponent.value);
  if (const auto& fit = series.fits.pressure) std::fprintf(stderr, "; p ~ dphi^%.3f", fit->exponent.value);
  std::fputc('\n', stderr);
}

void print_summary(const Scene& scene, const PackingRun& run, const ContactNetwork& network, double wall) {
  const std::string backbone = backbone_coordination_text(network, "Z_backbone");
  if (const auto* mc = std::get_if<McResult>(&run.result)) {
    std::fprintf(stderr, "phi %.6f  iterations %llu  %s  rattlers %zu  %.2f s\n", mc->packing.packing_fraction(),
                 static_cast<unsigned long long>(mc->iterations), backbone.c_str(), network.rattlers, wall);
    return;
  }
  if (const auto* soft = std::get_if<SoftResult>(&run.result); soft && soft->settled_under_gravity) {
    std::fprintf(stderr, "settled under gravity at phi %.6f  E/N %.3e  gravitational E/N %.6g  %s  rattlers %zu  %.2f s\n",
                 soft->jammed_packing_fraction, soft->energy_per_particle, soft->gravitational_energy_per_particle,
                 backbone.c_str(), network.rattlers, wall);
    return;
  }
  if (const auto* soft = std::get_if<SoftResult>(&run.result)) {
    std::fprintf(stderr, "phi_J in [%.10f, %.10f]  E/N %.3e  %s  rattlers %zu  contacts %zu/%zu required  %zu minimisations  %.2f s\n",
                 soft->unjammed_packing_fraction, soft->jammed_packing_fraction, soft->energy_per_particle,
                 backbone.c_str(), network.rattlers, network.backbone_contacts, network.isostatic_contacts,
                 soft->minimisations, wall);
    if (!soft->within_energy_window)
      std::fprintf(stderr, "warning: the bracket closed with E/N %.3e, above twice the threshold: the state unjams "
                           "discontinuously, so this packing is jammed but not at its onset\n", soft->energy_per_particle);
    return;
  }
  if (const auto* deposition = std::get_if<DepositionResult>(&run.result)) {
    std::fprintf(stderr, "%s at t %.4g  KE/N %.3e  %s  bulk phi %.4f (%zu particles)  %.4g collisions  %.2f s\n",
                 deposition->settled ? "settled" : "NOT settled (collision budget spent)", deposition->time,
                 deposition->kinetic_energy_per_particle, backbone.c_str(), deposition->bulk_packing_fraction,
                 deposition->bulk_particles, static_cast<double>(deposition->collisions + deposition->wall_contacts), wall);
    if (const auto& compaction = deposition->compaction)
      std::fprintf(stderr, "final compaction: %s in %d programs, potential energy lowered by %.3e m g <d> per particle, bulk phi %.4f before\n",
                   compaction->converged ? "converged" : "NOT converged", compaction->programs,
                   compaction->energy_decrease_per_particle, compaction->bulk_packing_fraction_before);
    return;
  }
  const LsResult& ls = std::get<LsResult>(run.result);
  if (scene.protocol == Scene::ProtocolKind::nve) {
    std::fprintf(stderr, "phi %.6f  p %.6f over t = %.4g  %.4g collisions per particle and unit time  %.2f s\n",
                 ls.packing_fraction, ls.reduced_pressure, ls.measured_time, ls.collision_rate, wall);
    return;
  }
  std::fprintf(stderr, "phi %.6f  p %.3e  %s  rattlers %zu  contacts %zu/%zu required  %.2f s\n", ls.packing_fraction,
               ls.reduced_pressure, backbone.c_str(), network.rattlers, network.backbone_contacts,
               network.isostatic_contacts, wall);
}

}  // namespace

int generate(const Arguments& args) {
  const GenerateOptions options = parse(args);
  const OutputClaim claim({options.scene_path, options.resume_path}, {options.output_path});
  Scene scene;
  std::optional<LsCheckpoint> resume;
  if (!options.resume_path.empty()) {
    ResumePoint point = read_checkpoint_document(load_json(options.resume_path), options.resume_path);
    scene = std::move(point.scene);
    resume = std::move(point.state);
    if (!options.scene_path.empty() && scene_to_json(load_scene(options.scene_path)) != scene_to_json(scene))
      throw ValidationError(options.scene_path + ": differs from the scene of checkpoint " + options.resume_path);
  } else {
    scene = load_scene(options.scene_path);
  }
  const std::string& scene_source = options.scene_path.empty() ? options.resume_path : options.scene_path;
  if (options.certify == GenerateOptions::Certify::always && !scene.shape.is_sphere())
    throw ValidationError("--certify: the jamming certificate is for spheres; " + scene_source + " has particles.shape \"" +
                          shape_kind_name(scene.shape.kind) + "\"");
  const bool series = scene.protocol == Scene::ProtocolKind::soft && scene.soft.series;
  if (!options.series_path.empty() && !series)
    throw ValidationError("--series: applies to a soft scene with protocol.series; " + scene_source + " has none");
  if (series && options.series_path.empty())
    throw ValidationError(scene_source + ": protocol.series needs --series SERIES.json (the series document)");
  std::optional<OutputClaim> series_claim;
  if (series) {
    try {
      check_soft_series(*scene.soft.series);
    } catch (const ValidationError& error) {
      throw ValidationError(scene_source + ": " + error.what());
    }
    std::vector<std::string> files = soft_series_files(scene, options.series_path);
    files.insert(files.begin(), options.series_path);
    series_claim.emplace(std::vector<std::string>{scene_source, options.output_path}, files,
                         std::vector<std::string>{options.plots_path});
  }
  require_memory_for(scene_source + ": particles.count", scene.count, peak_bytes_per_particle);
  if (!options.quiet && scene.protocol == Scene::ProtocolKind::ls)
    std::fprintf(stderr, "growth rate %.3g: about %.2g collisions expected to the stop\n", scene.ls.growth_rate,
                 expected_ls_collisions(scene.count, scene.ls));

  const RunClock clock;
  RunProgressLine line(scene, options.quiet, resume ? resume->collisions : 0);
  ProtocolHooks hooks;
  if (resume) hooks.resume = &*resume;
  if (!options.quiet) hooks.progress = [&](const ProtocolProgress& p) { line(p); };
  // The soft onset has no valid packing before its bracket closes: an interrupt ends the process.
  if (scene.protocol == Scene::ProtocolKind::soft)
    exit_at_once_on_interrupt("hardpack generate: interrupted during the soft jamming onset; nothing written");
  const PackingRun run = make_packing(scene, hooks);
  if (scene.protocol == Scene::ProtocolKind::soft) defer_interrupts();
  line.done();

  PackingDocumentOptions document;
  document.certification = certification(options.certify);
  document.provenance = [&] { return provenance("generate", clock.wall(), cpu_seconds() - clock.cpu_start); };
  document.certificate_starts = [&](bool packing_written) {
    exit_at_once_on_interrupt("hardpack generate: interrupted during the jamming certificate; " +
                              (packing_written ? options.output_path + " holds the finished packing without one (hardpack certify " +
                                                     options.output_path + " gives it)"
                                               : std::string("the packing could not be written before it (above)")));
    if (!options.quiet) std::fprintf(stderr, "jamming certificate of %zu particles\n", run.packing().size());
  };
  document.certificate_ends = defer_interrupts;  // the document is written whole
  const ContactNetwork network = write_packing_document(options.output_path, scene, run, document);
  if (!run.interrupted_during.empty()) {
    if (const LsCheckpoint* state = run.checkpoint()) {
      const std::string checkpoint = checkpoint_path_for(options.output_path);
      save_json(checkpoint, checkpoint_document(scene, *state));
      std::fprintf(stderr, "hardpack generate: interrupted during %s; wrote %s and checkpoint %s (continue with --resume%s)\n",
                   run.interrupted_during.c_str(), options.output_path.c_str(), checkpoint.c_str(),
                   run.interrupted_during == "linear_programming" ? ", which repeats the finish's programs" : "");
    } else {
      std::fprintf(stderr, "hardpack generate: interrupted during %s; wrote the packing so far to %s\n",
                   run.interrupted_during.c_str(), options.output_path.c_str());
    }
    return 130;
  }
  if (const auto* deposition = std::get_if<DepositionResult>(&run.result); deposition && !deposition->settled) {
    if (!options.quiet) print_summary(scene, run, network, clock.wall());
    std::fprintf(stderr, "hardpack generate: the deposition did not settle within protocol.collisions (%.4g events); "
                 "%s holds the deposit as it stood\n", static_cast<double>(deposition->collisions + deposition->wall_contacts),
                 options.output_path.c_str());
    return 1;
  }
  if (const auto* ls = std::get_if<LsResult>(&run.result); ls && ls->finish_programs > 0 && !ls->finish_converged)
    std::fprintf(stderr, "hardpack generate: the linear-programming finish did not converge in %d programs; contacts "
                 "are counted at the pressure rule's tolerance %.1e, and the packing is not jammed exactly\n",
                 ls->finish_programs, ls->contact_tolerance);
  if (!options.quiet) print_summary(scene, run, network, clock.wall());
  if (series) run_series(options, scene, run);
  return 0;
}

}  // namespace hardpack::cli
