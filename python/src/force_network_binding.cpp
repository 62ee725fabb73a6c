// hardpack.analysis.ForceNetwork: the force network of the forces protocols/packing_forces.hpp picks
// (the file's contact_forces, its overlaps, or the jamming certificate's), as `analyze --only forces`.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "analysis_binding.hpp"
#include "array_views.hpp"
#include "interrupt_scope.hpp"
#include "protocols/packing_forces.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace hardpack::python {
namespace {

struct ForceNetworkBinding : AnalysisResults {
  std::optional<double> tolerance;
  ForceNetworkOptions options;
  bool linear_programs = true;
};

struct ForceNetworkResult {
  PackingForceNetwork computed;
  std::vector<double> f_over_mean, beta_0_over_n, components_over_n;
  std::vector<std::int64_t> beta_0, components;
};

// A view of one member of every contact, `columns` consecutive values of type T from `offset`.
template <class T>
py::array contact_member(const SharedResult<ForceNetworkResult>& r, std::size_t offset, py::ssize_t columns) {
  const std::vector<ContactForceVector>& contacts = r->computed.forces.contacts;
  const auto* first = reinterpret_cast<const T*>(reinterpret_cast<const char*>(contacts.data()) + offset);
  const auto rows = static_cast<py::ssize_t>(contacts.size());
  constexpr auto stride = static_cast<py::ssize_t>(sizeof(ContactForceVector));
  if (columns == 0) return readonly_array(first, {rows}, r.owner(), {stride});
  return readonly_array(first, {rows, columns}, r.owner(), {stride, static_cast<py::ssize_t>(sizeof(T))});
}

py::dict force_network_results(const ForceNetworkBinding& self, const PythonPacking& packing) {
  const Packing& p = packing.packing;
  const ChosenContactTolerance tolerance = packing.contact_tolerance(self.tolerance);
  ForceNetworkResult result;
  {  // An interrupt of the certificate raises hardpack.Interrupted.
    const InterruptScope interrupts;
    py::gil_scoped_release release;
    std::optional<JammingCertificate> certificate;
    const CertificateRequest certify = [&] {
      JammingCertificateOptions options;
      options.contact_tolerance = tolerance.value;
      options.linear_programs = self.linear_programs;
      try {
        certificate = certify_jamming(p, options);
      } catch (const std::invalid_argument& e) {  // overlaps deeper than the contact tolerance
        return AvailableCertificate{nullptr, e.what()};
      }
      return AvailableCertificate{&*certificate, ""};
    };
    try {
      result.computed = packing_force_network(p, packing.document, tolerance.value, certify, self.options);
    } catch (const ForcesUnavailable& e) {
      throw ValidationError(std::string("ForceNetwork: ") + e.what());
    }
  }
  const ForceNetwork& network = result.computed.network;
  // As analyze reports them: per particle, and in mean forces.
  const double n = static_cast<double>(p.size());
  for (std::size_t k = 0; k < network.thresholds.size(); ++k) {
    result.beta_0_over_n.push_back(network.beta_0[k] / n);
    result.components_over_n.push_back(network.components[k] / n);
    result.beta_0.push_back(static_cast<std::int64_t>(network.beta_0[k]));
    result.components.push_back(static_cast<std::int64_t>(network.components[k]));
  }
  const ForceSource source = result.computed.forces.source;
  if (source != ForceSource::overlaps)
    for (const ContactForceVector& c : result.computed.forces.contacts) result.f_over_mean.push_back(c.force / network.mean_force);

  const SharedResult<ForceNetworkResult> r(std::move(result));
  const ForceNetwork& f = r->computed.network;
  const py::ssize_t d = p.dimension;
  py::dict out("source"_a = force_source_name(source), "tolerance"_a = tolerance.value,
               "contacts"_a = contact_member<std::uint32_t>(r, offsetof(ContactForceVector, i), 2),
               "branch"_a = contact_member<double>(r, offsetof(ContactForceVector, branch), d), "z_m"_a = r.view(f.z_m),
               "force_bearing_contacts"_a = f.force_bearing_contacts, "loaded_particles"_a = f.loaded_particles,
               "Z_m"_a = f.z_m_mean, "Z_m_loaded"_a = f.z_m_loaded);
  if (source == ForceSource::overlaps) return out;  // unknown forces: no beta_0, no stress
  out["forces"] = contact_member<double>(r, offsetof(ContactForceVector, force), 0);
  out["f_over_mean"] = r.view(r->f_over_mean);
  out["mean_force"] = f.mean_force;
  out["largest_net_force"] = f.largest_net_force;
  out["f_th"] = r.view(f.thresholds);
  out["beta_0"] = r.view(r->beta_0);
  out["components"] = r.view(r->components);
  out["beta_0_over_N"] = r.view(r->beta_0_over_n);
  out["components_over_N"] = r.view(r->components_over_n);
  out["stress_unit"] = r->computed.stress_unit;
  out["stress"] = r.view(f.stress, {d, d});
  out["pressure"] = f.pressure;
  out["deviator"] = r.view(f.deviator, {d, d});
  out["deviator_norm"] = f.deviator_norm;
  out["deviator_norm_over_pressure"] = f.deviator_norm / f.pressure;
  return out;
}

}  // namespace

void bind_force_network(py::module_& a) {
  const ForceNetworkOptions defaults;
  bind_computation<ForceNetworkBinding>(a, "ForceNetwork",
                                        "Force network (Hanifpour et al. 2015): Z_m, beta_0(f_th), the contact stress; docs/python.md.",
                                        &force_network_results)
      .def(py::init([](std::optional<double> tolerance, double threshold_step, std::size_t thresholds, bool linear_programs) {
             if (!(std::isfinite(threshold_step) && threshold_step > 0))
               throw ValidationError("threshold_step: must be finite and > 0, got " + std::to_string(threshold_step));
             if (thresholds < 1) throw ValidationError("thresholds: must be >= 1, got 0");
             ForceNetworkBinding f;
             f.tolerance = tolerance;
             f.options = {.threshold_step = threshold_step, .thresholds = thresholds};
             f.linear_programs = linear_programs;
             return f;
           }),
           "tolerance"_a = py::none(), "threshold_step"_a = defaults.threshold_step, "thresholds"_a = defaults.thresholds,
           "linear_programs"_a = true);
}

}  // namespace hardpack::python
