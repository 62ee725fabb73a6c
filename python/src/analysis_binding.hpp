#pragma once
// How the classes of hardpack.analysis are bound: a class deriving from _Analysis whose
// compute(packing) stores the results of `results(self, packing)` and returns self.
#include <pybind11/pybind11.h>

#include "analysis_results.hpp"
#include "bindings.hpp"
#include "python_packing.hpp"

namespace hardpack::python {

template <class Analysis>
pybind11::class_<Analysis, AnalysisResults> bind_computation(pybind11::module_& analysis, const char* name, const char* doc,
                                                             pybind11::dict (*results)(const Analysis&, const PythonPacking&)) {
  pybind11::class_<Analysis, AnalysisResults> c(analysis, name, doc);
  c.def("compute", [results](pybind11::object self, const PythonPacking& packing) {
    Analysis& analysis = self.cast<Analysis&>();
    analysis.set(results(analysis, packing));
    return self;
  }, pybind11::arg("packing"), "Analyses the packing; returns self, whose attributes are then the results.");
  return c;
}

// Voronoi and Triclinic (voronoi_binding.cpp).
void bind_voronoi(pybind11::module_& analysis);
// ForceNetwork (force_network_binding.cpp).
void bind_force_network(pybind11::module_& analysis);

}  // namespace hardpack::python
