#pragma once
// The parts of the extension module hardpack._hardpack, one bind_* per file, and what they share.
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "analysis/contact_network.hpp"
#include "core/packing.hpp"
#include "core/validation_error.hpp"

namespace hardpack::python {

void bind_scene(pybind11::module_& m);
void bind_packing(pybind11::module_& m);
void bind_analysis(pybind11::module_& analysis);
void bind_certify(pybind11::module_& m);
void bind_generate(pybind11::module_& m);

// A keyword's value among named choices; a ValidationError naming the keyword and the choices otherwise.
template <class T>
T choice_named(const std::string& keyword, const std::string& name, std::initializer_list<std::pair<const char*, T>> choices) {
  std::string names;
  for (const auto& [choice, value] : choices) {
    if (name == choice) return value;
    names += (names.empty() ? "" : ", ") + std::string(choice);
  }
  throw ValidationError(keyword + ": must be one of " + names + ", got '" + name + "'");
}

inline RattlerRule rattler_rule_named(const std::string& name) {
  return choice_named<RattlerRule>("rattlers", name, {{rattler_rule_name(RattlerRule::once), RattlerRule::once},
                                                      {rattler_rule_name(RattlerRule::iterative), RattlerRule::iterative}});
}

// The analyses that assume a periodic box (fabric and g(r) divide by the box volume) refuse a packing
// with walls or a container, as `hardpack analyze` skips their sections: a ValidationError naming the
// class. Triclinic refuses too: on a walled packing `analyze` takes the inner region's cells, which
// the Python class does not select yet.
inline void require_periodic(const Packing& packing, const std::string& analysis) {
  if (!packing.boundary.fully_periodic(packing.dimension))
    throw ValidationError(analysis + ": assumes a periodic box; the packing has walls or a container (not yet supported; "
                          "hardpack analyze skips this section too)");
}

// The pairs (M, 2) uint32 and relative gaps (M,) of contacts, read-only views kept alive by `owner`.
pybind11::array contact_pairs(const std::vector<Contact>& contacts, pybind11::handle owner);
pybind11::array contact_gaps(const std::vector<Contact>& contacts, pybind11::handle owner);

}  // namespace hardpack::python
