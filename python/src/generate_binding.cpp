// hardpack._generate (LS or MC, as `hardpack generate` runs a scene) and hardpack._enumerate (as
// `hardpack enumerate`); the package's generate() and enumerate() wrap them (python/hardpack).
// Both run through the library's entry point (protocols/make_packing.hpp), as the CLI does.
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <utility>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "core/interrupt.hpp"
#include "core/json_file.hpp"
#include "enumeration/enumeration_document.hpp"
#include "enumeration/enumeration_trials.hpp"
#include "interrupt_scope.hpp"
#include "io/packing_json.hpp"
#include "json_conversion.hpp"
#include "protocols/checkpoint_file.hpp"
#include "protocols/make_packing.hpp"
#include "protocols/packing_document.hpp"
#include "python_packing.hpp"
#include "scene/scene.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace hardpack::python {
namespace {

// Calls the Python progress callback from the run, which holds no GIL: with the GIL taken for the
// call. An exception the callback raises stops the run (the interrupt flag) and is raised afterwards.
class ProgressBridge {
 public:
  explicit ProgressBridge(py::object callback) : callback_(std::move(callback)) {}

  template <class MakeReport>
  void report(MakeReport&& make_report) {
    if (callback_.is_none() || failure_) return;
    py::gil_scoped_acquire acquire;
    try {
      callback_(make_report());
    } catch (py::error_already_set& error) {
      failure_ = std::move(error);
      request_interrupt();
    }
  }
  bool failed() const { return failure_.has_value(); }
  // Raises the callback's exception, if it raised one.
  void raise_failure() {
    if (failure_) throw std::move(*failure_);
  }

 private:
  py::object callback_;
  std::optional<py::error_already_set> failure_;
};

// The packing file's document of a run (protocols/packing_document.hpp: the document `hardpack
// generate` writes, certificate included, with the same rule) as a Packing. It goes through its text,
// as the file does, so that the Packing is the one `Packing.load` gives of that file (NaN becomes null).
std::shared_ptr<PythonPacking> packing_of_document(const nlohmann::json& run_document) {
  nlohmann::json document = nlohmann::json::parse(run_document.dump());
  auto packing = std::make_shared<PythonPacking>();
  packing->packing = packing_from_json(document);
  packing->document = members_besides_packing(std::move(document));
  packing->document.erase("provenance");  // empty: the run's timings alone, which vary from run to run
  return packing;
}

py::dict progress_report(const ProtocolProgress& progress) {
  if (const auto* p = std::get_if<McProgress>(&progress))
    return py::dict("stage"_a = "mc_growth", "iteration"_a = p->iteration, "packing_fraction"_a = p->packing_fraction,
                    "relative_growth"_a = p->relative_growth, "acceptance"_a = p->acceptance,
                    "displacement"_a = p->displacement);
  if (const auto* step = std::get_if<soft::OnsetStep>(&progress))
    return py::dict("stage"_a = "soft_onset", "packing_fraction"_a = step->packing_fraction, "jammed"_a = step->jammed,
                    "energy_per_particle"_a = step->minimisation.energy_per_particle,
                    "fire_iterations"_a = step->minimisation.iterations);
  const LsProgress& p = std::get<LsProgress>(progress);
  return py::dict("stage"_a = ls_stage_name(p.stage), "packing_fraction"_a = p.packing_fraction, "reduced_pressure"_a = p.reduced_pressure,
                  "collisions"_a = p.collisions, "time"_a = p.time, "finish_programs"_a = p.finish_programs,
                  "finish_growth"_a = p.finish_growth, "finish_converged"_a = p.finish_converged);
}

Certification certification_named(const py::object& certify) {
  if (py::isinstance<py::bool_>(certify)) return certify.cast<bool>() ? Certification::always : Certification::never;
  return choice_named<Certification>("certify", certify.cast<std::string>(), {{"by_size", Certification::by_size}});
}

// The scene and state a `resume` argument names: a checkpoint document (dict) or its file.
ResumePoint resume_point(const py::object& resume) {
  if (py::isinstance<py::dict>(resume)) return read_checkpoint_document(json_from_python(resume), "checkpoint");
  const std::string path = py::str(resume);
  return read_checkpoint_document(load_json(path), path);
}

std::shared_ptr<PythonPacking> generate(const py::object& scene_argument, const py::object& progress, const py::object& certify,
                                        const py::object& resume) {
  const Certification certification = certification_named(certify);
  std::optional<ResumePoint> point;
  Scene scene;
  if (!resume.is_none()) {
    point = resume_point(resume);
    if (!scene_argument.is_none() && scene_to_json(scene_argument.cast<const Scene&>()) != scene_to_json(point->scene))
      throw ValidationError("scene: differs from the scene of the checkpoint to resume");
    scene = point->scene;
  } else {
    if (scene_argument.is_none()) throw ValidationError("scene: required (or resume=CHECKPOINT)");
    scene = scene_argument.cast<const Scene&>();
  }
  ProgressBridge bridge(progress);
  ProtocolHooks hooks;
  hooks.progress = [&](const ProtocolProgress& p) { bridge.report([&] { return progress_report(p); }); };
  if (point) hooks.resume = &point->state;
  std::optional<PackingRun> run;
  // An interrupt during the certificate leaves the document made before it, marked
  // "interrupted_during": "jamming_certificate"; it is raised with.
  nlohmann::json document, before_certificate;
  bool interrupted_in_certificate = false;
  {
    const InterruptScope interrupts;
    py::gil_scoped_release release;
    run = make_packing(scene, hooks);
    PackingDocumentOptions options;
    options.certification = certification;
    try {
      if (!bridge.failed())
        document = packing_document(scene, *run, options, [&](const nlohmann::json& before) {
                     before_certificate = before;
                     return true;
                   }).document;
    } catch (const Interrupted&) {
      interrupted_in_certificate = true;
    }
  }
  bridge.raise_failure();
  std::shared_ptr<PythonPacking> packing = packing_of_document(interrupted_in_certificate ? before_certificate : document);
  if (interrupted_in_certificate)
    raise_interrupted("interrupted during the jamming certificate",
                      py::dict("packing"_a = packing, "stage"_a = "jamming_certificate", "checkpoint"_a = py::none()));
  if (!run->interrupted_during.empty()) {
    const LsCheckpoint* state = run->checkpoint();
    raise_interrupted("interrupted during " + run->interrupted_during,
                      py::dict("packing"_a = packing, "stage"_a = run->interrupted_during,
                               "checkpoint"_a = state ? python_from_json(checkpoint_document(scene, *state)) : py::none()));
  }
  return packing;
}

py::object enumerate(const Scene& scene, std::uint64_t trials, unsigned threads, std::optional<double> tolerance) {
  validate_enumeration_scene(scene);
  if (trials == 0) throw ValidationError("trials: must be >= 1, got 0");
  if (threads == 0) throw ValidationError("threads: must be >= 1, got 0");
  if (tolerance && !(*tolerance > 0 && *tolerance < 1))
    throw ValidationError("tolerance: must be in (0, 1), got " + std::to_string(*tolerance));
  std::vector<std::uint64_t> indices(trials);
  for (std::uint64_t k = 0; k < trials; ++k) indices[k] = k;
  std::vector<EnumerationTrial> finished;
  {
    const InterruptScope interrupts;
    py::gil_scoped_release release;
    finished = run_enumeration_trials(scene, indices, threads);
  }
  EnumerationRun run{scene, trials, tolerance.value_or(default_enumeration_tolerance(scene)), {}};
  for (const EnumerationTrial& t : finished)
    run.records.push_back({t.index, t.invariants, trial_packing_document(t, scene.output.length_unit)});
  nlohmann::json document = enumeration_document(run);
  document["interrupted"] = finished.size() < trials;  // then the finished trials only
  py::object result = python_from_json(document);
  if (finished.size() < trials)
    raise_interrupted("interrupted after " + std::to_string(finished.size()) + " of " + std::to_string(trials) + " trials",
                      py::dict("result"_a = result));
  return result;
}

}  // namespace

void bind_generate(py::module_& m) {
  m.def("_generate", &generate, "scene"_a, "progress"_a = py::none(), "certify"_a = "by_size", "resume"_a = py::none());
  m.def("_enumerate", &enumerate, "scene"_a, "trials"_a, "threads"_a = 1, "tolerance"_a = py::none());
}

}  // namespace hardpack::python
