// hardpack enumerate: many independent trials of a small scene, grouped into its distinct
// mechanically stable packings, with their frequencies.
#include <chrono>
#include <cstdio>
#include <optional>
#include <set>

#include "command_line.hpp"
#include "commands.hpp"
#include "enumeration/enumeration_document.hpp"
#include "enumeration_plots.hpp"
#include "io/atomic_file.hpp"
#include "io/output_claim.hpp"
#include "io/packing_json.hpp"
#include "mpi_world.hpp"
#include "progress_line.hpp"
#include "provenance.hpp"
#include "scene/scene.hpp"

namespace hardpack::cli {

namespace {

struct EnumerateOptions {
  std::string scene_path, output_path, csv_path, plots_path, resume_path;
  std::uint64_t trials = 0;
  unsigned threads = 1;
  std::uint64_t shard_index = 0, shard_count = 1;
  std::optional<double> tolerance;
  bool quiet = false;
};

EnumerateOptions parse(const Arguments& args) {
  EnumerateOptions o;
  Scene ls_scene, mc_scene;
  ls_scene.protocol = Scene::ProtocolKind::ls;
  mc_scene.protocol = Scene::ProtocolKind::mc;
  CommandLine line("enumerate");
  line.describe("Under mpirun -np P the ranks share the trials and rank 0 writes the result. Without -o and --csv the CSV "
                "table goes to stdout.");
  line.argument({.name = "SCENE.json", .help = "the scene (3 to 64 particles)", .set = store(o.scene_path)});
  line.option({.name = "--trials", .value = "K", .help = "independent trials, each from its own random start",
               .required = true,
               .set = [&](const std::string& v) { o.trials = static_cast<std::uint64_t>(integer_value(v, 1)); }});
  line.option({.name = "--output", .alias = "-o", .value = "RESULT.json", .help = "the enumeration result",
               .set = store(o.output_path)});
  line.option({.name = "--csv", .value = "FILE", .help = "the table of distinct packings", .set = store(o.csv_path)});
  line.option({.name = "--plots", .value = "DIR",
               .help = "frequency against rank, q2 against phi (PNG, needs python3-matplotlib)",
               .set = store(o.plots_path)});
  line.option({.name = "--threads", .value = "T", .help = "worker threads", .default_shown = std::to_string(o.threads),
               .set = [&](const std::string& v) { o.threads = static_cast<unsigned>(integer_value(v, 1, 1024)); }});
  line.option({.name = "--shard", .value = "i/n", .help = "run trials i, i + n, i + 2n, ... of K (merge combines the shards)",
               .default_shown = std::to_string(o.shard_index) + "/" + std::to_string(o.shard_count),
               .set = [&](const std::string& spec) {
                 const std::size_t slash = spec.find('/');
                 if (slash == std::string::npos) throw ValidationError("must be i/n, got '" + spec + "'");
                 o.shard_index = static_cast<std::uint64_t>(integer_value(spec.substr(0, slash), 0));
                 o.shard_count = static_cast<std::uint64_t>(integer_value(spec.substr(slash + 1), 0));
                 if (o.shard_index >= o.shard_count) throw ValidationError("must be i/n with 0 <= i < n, got '" + spec + "'");
               }});
  line.option({.name = "--tolerance", .value = "X", .help = "invariant distance below which two packings are one class",
               .default_shown = shown(default_enumeration_tolerance(ls_scene)) + " for LS, " +
                                shown(default_enumeration_tolerance(mc_scene)) + " for MC",
               .set = [&](const std::string& v) { o.tolerance = number_value(v, {0, 1, true, true}); }});
  line.option({.name = "--resume", .value = "RESULT.json",
               .help = "run only the trials that RESULT.json (an interrupted run's, or a shard's) lacks: same scene, K and tolerance",
               .set = store(o.resume_path)});
  line.option({.name = "--quiet", .alias = "-q", .help = "no progress line or summary", .set = set_to(o.quiet, true)});
  line.parse(args);
  return o;
}

double tolerance_of(const EnumerateOptions& options, const Scene& scene) {
  return options.tolerance.value_or(default_enumeration_tolerance(scene));
}

// The result that --resume continues, checked against this run up front (scene, K and tolerance, as
// merge checks them), and the trials it holds.
std::pair<nlohmann::json, std::set<std::uint64_t>> resumed_result(const EnumerateOptions& options, const Scene& scene) {
  nlohmann::json previous = load_json(options.resume_path);
  merge_enumerations({previous, enumeration_document({scene, options.trials, tolerance_of(options, scene), {}})},
                     {options.resume_path, "this run (" + options.scene_path + ")"});
  std::set<std::uint64_t> done;
  for (const nlohmann::json& t : previous.at("trial_invariants")) done.insert(t.at("trial").get<std::uint64_t>());
  return {std::move(previous), std::move(done)};
}

// Runs this process's share of the trials (its shard, or its rank's under mpirun) but those in
// `done`, and returns its enumeration document; under mpirun rank 0 returns the documents of all
// ranks merged.
nlohmann::json run_trials(const EnumerateOptions& options, const Scene& scene, const MpiWorld& world,
                          const std::set<std::uint64_t>& done) {
  const bool ranks = world.size() > 1;
  const std::uint64_t shard_index = ranks ? static_cast<std::uint64_t>(world.rank()) : options.shard_index;
  const std::uint64_t shard_count = ranks ? static_cast<std::uint64_t>(world.size()) : options.shard_count;
  std::vector<std::uint64_t> indices;
  for (std::uint64_t k = shard_index; k < options.trials; k += shard_count)
    if (!done.contains(k)) indices.push_back(k);
  ProgressLine line(options.quiet || world.rank() != 0);
  const std::vector<EnumerationTrial> trials =
      run_enumeration_trials(scene, indices, options.threads, [&](std::size_t done) {
        if (line.due()) line.show("trial " + std::to_string(done) + "/" + std::to_string(indices.size()));
      });
  line.done();

  EnumerationRun run{scene, options.trials, tolerance_of(options, scene), {}};
  for (const EnumerationTrial& t : trials) run.records.push_back({t.index, t.invariants, trial_packing_document(t, scene.output.length_unit)});
  nlohmann::json document = enumeration_document(run);
  if (shard_count > 1) document["shard"] = {{"index", shard_index}, {"count", shard_count}};
  // Interrupted: the finished trials only, listed by index in trial_invariants.
  document["interrupted"] = trials.size() < indices.size();
  if (!ranks) return document;
  const std::vector<std::uint8_t> bytes = nlohmann::json::to_cbor(document);
  const std::vector<std::string> parts = world.gather(std::string(bytes.begin(), bytes.end()));
  if (world.rank() != 0) return nullptr;
  std::vector<nlohmann::json> documents;
  std::vector<std::string> names;
  bool interrupted = false;
  for (const std::string& part : parts) {
    documents.push_back(nlohmann::json::from_cbor(part));
    interrupted = interrupted || documents.back().value("interrupted", false);
    names.push_back("rank " + std::to_string(names.size()));
  }
  nlohmann::json merged = merge_enumerations(documents, names);
  merged["interrupted"] = interrupted;
  return merged;
}

}  // namespace

int enumerate(const Arguments& args) {
  const EnumerateOptions options = parse(args);
  const Scene scene = load_scene(options.scene_path);
  validate_enumeration_scene(scene);
  const MpiWorld world;
  std::optional<OutputClaim> claim;  // rank 0 writes; a refusal there must end every rank
  try {
    if (world.rank() == 0) claim.emplace(Arguments{options.scene_path}, Arguments{options.output_path, options.csv_path},
                                         Arguments{options.plots_path});
  } catch (const ValidationError& e) {
    if (world.size() == 1) throw;
    std::fprintf(stderr, "hardpack enumerate: %s\n", e.what());
    world.abort(2);
  }
  if (world.size() > 1 && options.shard_count > 1)
    throw ValidationError("--shard: not under mpirun, whose ranks are the shards");
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  std::pair<nlohmann::json, std::set<std::uint64_t>> previous;
  if (!options.resume_path.empty()) previous = resumed_result(options, scene);

  nlohmann::json document;
  try {
    document = run_trials(options, scene, world, previous.second);
  } catch (const std::exception& e) {
    if (world.size() == 1) throw;
    std::fprintf(stderr, "hardpack enumerate (rank %d): %s\n", world.rank(), e.what());
    world.abort(1);
  }
  if (world.rank() != 0) return 0;  // rank 0 writes the merged result
  if (!options.resume_path.empty()) {
    const nlohmann::json shard = document.value("shard", nlohmann::json());
    const bool interrupted = document["interrupted"].get<bool>();
    document = merge_enumerations({previous.first, document}, {options.resume_path, "this run"});
    if (!shard.is_null()) document["shard"] = shard;
    document["interrupted"] = interrupted;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  document["provenance"] = provenance("enumerate", wall, cpu_seconds() - cpu_start);
  document["provenance"]["threads"] = options.threads;
  document["provenance"]["mpi_ranks"] = world.size();

  if (!options.output_path.empty()) save_json(options.output_path, document);
  if (!options.csv_path.empty()) write_file_atomically(options.csv_path, enumeration_csv(document));
  if (!options.plots_path.empty()) write_enumeration_plots(document, options.plots_path);
  if (options.output_path.empty() && options.csv_path.empty()) std::fputs(enumeration_csv(document).c_str(), stdout);
  if (document["interrupted"].get<bool>()) {
    std::fprintf(stderr, "hardpack enumerate: interrupted; wrote the %zu finished trials of %llu%s%s\n",
                 document["assignments"].size(), static_cast<unsigned long long>(options.trials),
                 options.output_path.empty() ? "" : " to ", options.output_path.c_str());
    return 130;
  }
  const nlohmann::json& separation = document["separation"];
  const double spread = separation["within_class"].get<double>(), tolerance = separation["tolerance"].get<double>();
  const nlohmann::json& gap = separation["between_classes"];
  if (!options.quiet)
    std::fprintf(stderr, "%zu trials, %zu distinct packings; within-class spread %.3g, tolerance %.3g, between-class gap %s; %.2f s\n",
                 document["assignments"].size(), document["classes"].size(), spread, tolerance, gap.dump().c_str(), wall);
  // A factor 10 on both sides is the least that makes the classes trustworthy.
  if (spread > 0.1 * tolerance || (gap.is_number() && gap.get<double>() < 10 * tolerance))
    std::fprintf(stderr, "hardpack enumerate: warning: the classes are not well separated (spread %.3g, gap %s, tolerance %.3g): "
                         "jam further (higher pressure, more MC iterations) or change --tolerance\n",
                 spread, gap.dump().c_str(), tolerance);
  return 0;
}

}  // namespace hardpack::cli
