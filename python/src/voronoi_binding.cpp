// hardpack.analysis.Voronoi (radical cells, the k-Gamma fit, the orientational free volume) and
// Triclinic (the triclinic cells of the regular triangulation).
#include <optional>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "analysis_binding.hpp"
#include "array_views.hpp"
#include "voronoi/k_gamma_fit.hpp"
#include "voronoi/orientational_free_volume.hpp"
#include "voronoi/radical_voronoi.hpp"
#include "voronoi/triclinic_cells.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace hardpack::python {
namespace {

struct Voronoi : AnalysisResults {
  VoronoiOptions options;
  // What k_gamma() and orientational_free_volume() read: the last computed packing and its cells.
  std::optional<Packing> packing;
  std::optional<SharedResult<VoronoiResult>> cells;

  const VoronoiResult& computed_cells() const {
    if (!cells) throw py::attribute_error("Voronoi: call compute(packing) first");
    return **cells;
  }
};

py::dict voronoi_results(Voronoi& self, const PythonPacking& packing) {
  VoronoiResult computed;
  {
    py::gil_scoped_release release;
    RadicalVoronoi tessellation(self.options);
    computed = tessellation.compute(packing.packing);
  }
  self.packing = packing.packing;
  self.cells.emplace(std::move(computed));
  const SharedResult<VoronoiResult>& r = *self.cells;
  const py::ssize_t faces = static_cast<py::ssize_t>(r->faces.size());
  constexpr auto stride = static_cast<py::ssize_t>(sizeof(VoronoiFace));
  const VoronoiFace* first = r->faces.empty() ? nullptr : &r->faces.front();
  std::vector<std::uint32_t> face_count(packing.packing.size());
  for (std::size_t i = 0; i < face_count.size(); ++i) face_count[i] = r->face_count(i);
  return py::dict("volume"_a = r.view(r->volume), "local_packing_fraction"_a = r.view(r->local_packing_fraction),
                  "omega"_a = r.view(r->reduced_free_volume), "face_count"_a = readonly_copy(face_count.data(), {static_cast<py::ssize_t>(face_count.size())}),
                  "face_offsets"_a = r.view(r->face_offsets),
                  "face_neighbours"_a = readonly_array(first ? &first->neighbour : nullptr, {faces}, r.owner(), {stride}),
                  "face_areas"_a = readonly_array(first ? &first->area : nullptr, {faces}, r.owner(), {stride}),
                  "total_volume"_a = r->total_volume, "mean_reduced_free_volume"_a = r->mean_reduced_free_volume);
}

KGammaOptions k_gamma_minimum(const py::object& minimum) {
  if (py::isinstance<py::str>(minimum))
    return {.minimum = choice_named<KGammaOptions::Minimum>("minimum", minimum.cast<std::string>(),
                                                            {{"cell", KGammaOptions::Minimum::smallest_possible_cell},
                                                             {"sample", KGammaOptions::Minimum::sample_minimum}})};
  return {.minimum = KGammaOptions::Minimum::given, .given_minimum = minimum.cast<double>()};
}

struct Triclinic : AnalysisResults {
  TriclinicCellOptions options;
  std::optional<double> tolerance;
};

py::dict triclinic_results(const Triclinic& self, const PythonPacking& packing) {
  if (packing.packing.dimension != 3) throw ValidationError("Triclinic: triclinic cells are built from tetrahedra of a 3D packing");
  require_periodic(packing.packing, "Triclinic");
  const ChosenContactTolerance tolerance = packing.contact_tolerance(self.tolerance);
  // Below this the contact gaps alone open angles by more than the tolerance (voronoi/triclinic_cells.hpp).
  if (self.options.angle_tolerance < smallest_angle_tolerance(tolerance.value))
    throw ValidationError("angle_tolerance: must be at least " + std::to_string(smallest_angle_tolerance(tolerance.value)) +
                          " rad, 4 x the contact tolerance " + std::to_string(tolerance.value) + "; got " +
                          std::to_string(self.options.angle_tolerance));
  TriclinicCellOptions options = self.options;
  options.contact_tolerance = tolerance.value;
  TriclinicCellResult computed;
  {
    py::gil_scoped_release release;
    RadicalVoronoi tessellation({.tetrahedra = true});
    TriclinicCells cells(options);
    computed = cells.compute(packing.packing, tessellation.compute(packing.packing));
  }
  const SharedResult<TriclinicCellResult> r(std::move(computed));
  return py::dict("tolerance"_a = tolerance.value, "angle_tolerance"_a = options.angle_tolerance,
                  "corners"_a = options.corners == TriclinicCellOptions::Corners::all ? "all" : "contacts",
                  "tetrahedra"_a = r->tetrahedra, "cells"_a = r->fractions.cells,
                  "obtuse"_a = r->fractions.obtuse, "degrees_of_freedom"_a = r.view(r->degrees_of_freedom),
                  "count"_a = readonly_copy(r->fractions.count.data(), {4}),
                  "x"_a = readonly_copy(r->fractions.probability.data(), {4}),
                  "x_error"_a = readonly_copy(r->fractions.probability_error.data(), {4}),
                  "line"_a = readonly_copy(equipartition_line.data(), {4}));
}

}  // namespace

void bind_voronoi(py::module_& a) {
  py::class_<KGammaResult>(a, "KGammaFit", "The k-Gamma fit of the cell volumes (Aste and Di Matteo 2008), voronoi/k_gamma_fit.hpp.")
      .def_readonly("k", &KGammaResult::k)
      .def_readonly("k_error", &KGammaResult::k_error)
      .def_readonly("scale", &KGammaResult::scale)
      .def_readonly("minimum_volume", &KGammaResult::minimum_volume)
      .def_readonly("mean_volume", &KGammaResult::mean_volume)
      .def_readonly("volume_variance", &KGammaResult::volume_variance)
      .def_readonly("cells", &KGammaResult::cells)
      .def("density", [](const KGammaResult& fit, const py::array_t<double, py::array::forcecast>& volumes) {
        py::array_t<double> out(volumes.request().shape);
        const double* w = volumes.data();
        double* f = out.mutable_data();
        for (py::ssize_t k = 0; k < volumes.size(); ++k) f[k] = k_gamma_density(fit, w[k]);
        return out;
      }, "volumes"_a, "f(W) at the given volumes (0 below W_min)");

  const VoronoiOptions voronoi;
  py::class_<Voronoi, AnalysisResults>(a, "Voronoi", "Radical (power) Voronoi cells: per-particle W, local phi, omega; faces.")
      .def(py::init([](const std::string& kernel, double face_area_tolerance) {
             Voronoi v;
             v.options.kernel = choice_named<VoronoiOptions::Kernel>(
                 "kernel", kernel, {{"inexact", VoronoiOptions::Kernel::inexact}, {"exact", VoronoiOptions::Kernel::exact}});
             v.options.face_area_tolerance = face_area_tolerance;
             return v;
           }),
           "kernel"_a = "inexact", "face_area_tolerance"_a = voronoi.face_area_tolerance)
      .def("compute", [](py::object self, const PythonPacking& packing) {
        Voronoi& v = self.cast<Voronoi&>();
        v.set(voronoi_results(v, packing));
        return self;
      }, "packing"_a, "Tessellates the packing; returns self.")
      .def("k_gamma", [](const Voronoi& v, const py::object& minimum) {
        const VoronoiResult& cells = v.computed_cells();
        KGammaFit fit(k_gamma_minimum(minimum));
        return fit.compute(*v.packing, cells);
      }, "minimum"_a = "cell",
           "The k-Gamma fit of the cells: W_min the smallest possible cell ('cell', equal radii only), the sample's "
           "smallest ('sample'), or a given volume.")
      .def("orientational_free_volume", [](const Voronoi& v, int directions, std::uint64_t seed) {
        const VoronoiResult& cells = v.computed_cells();
        OrientationalFreeVolume free_volume({.directions = directions, .seed = seed});
        const SharedResult<OrientationalFreeVolumeResult> r(OrientationalFreeVolumeResult(free_volume.compute(*v.packing, cells)));
        return py::dict("samples"_a = r.view(r->samples, {static_cast<py::ssize_t>(v.packing->size()), directions}),
                        "omega"_a = r.view(r->omega), "P_greater"_a = r.view(r->survival), "mean"_a = r->mean);
      }, "directions"_a = OrientationalFreeVolumeOptions{}.directions, "seed"_a = OrientationalFreeVolumeOptions{}.seed,
           "Song, Wang and Makse's omega^s along random directions: samples (N, directions), P_>(omega^s), mean.");

  const TriclinicCellOptions triclinic;
  bind_computation<Triclinic>(a, "Triclinic", "Triclinic cells of the regular triangulation by degrees of freedom (3D).",
                              &triclinic_results)
      .def(py::init([](const std::string& corners, double angle_tolerance, std::optional<double> tolerance) {
             Triclinic t;
             t.options.corners = choice_named<TriclinicCellOptions::Corners>(
                 "corners", corners, {{"contacts", TriclinicCellOptions::Corners::contacts}, {"all", TriclinicCellOptions::Corners::all}});
             t.options.angle_tolerance = angle_tolerance;
             t.tolerance = tolerance;
             return t;
           }),
           "corners"_a = "contacts", "angle_tolerance"_a = triclinic.angle_tolerance, "tolerance"_a = py::none());
}

}  // namespace hardpack::python
