// hardpack.Packing: arrays as read-only numpy views, the document's members as dicts, and every file
// format of `hardpack convert` (interop/format_dispatch.hpp) to load and save.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "array_views.hpp"
#include "bindings.hpp"
#include "core/boundary_json.hpp"
#include "core/validation_error.hpp"
#include "interop/format_dispatch.hpp"
#include "io/packing_json.hpp"
#include "json_conversion.hpp"
#include "python_packing.hpp"

namespace py = pybind11;

namespace hardpack::python {
namespace {

using PackingPointer = std::shared_ptr<PythonPacking>;

PackingFormat format_for(const std::string& path, const std::optional<std::string>& format) {
  return format ? packing_format_named(*format) : packing_format_of_path(path);
}

XyzdDiameters xyzd_diameters_named(const std::string& name) {
  return choice_named<XyzdDiameters>("xyzd_diameters", name,
                                     {{"automatic", XyzdDiameters::automatic}, {"porosity", XyzdDiameters::porosity},
                                      {"contact", XyzdDiameters::contact}, {"stored", XyzdDiameters::stored}});
}

// A packing from arrays, validated by the packing file's own reader (io/packing_json.hpp): the
// boundary as box.periodic and container, so that errors name those keys.
PackingPointer packing_from_arrays(const py::array_t<double, py::array::c_style | py::array::forcecast>& positions,
                                   const py::array_t<double, py::array::c_style | py::array::forcecast>& radii,
                                   const std::vector<double>& box, const std::optional<std::vector<bool>>& periodic,
                                   const py::object& container) {
  const int d = static_cast<int>(box.size());
  if (d != 2 && d != 3) throw ValidationError("box: must hold 2 or 3 lengths, got " + std::to_string(d));
  if (radii.ndim() != 1) throw ValidationError("radii: must be a 1-D array, got " + std::to_string(radii.ndim()) + " dimensions");
  const auto n = radii.shape(0);
  if (positions.ndim() != 2 || positions.shape(0) != n || positions.shape(1) != d)
    throw ValidationError("positions: must have shape (" + std::to_string(n) + ", " + std::to_string(d) +
                          ") for " + std::to_string(n) + " radii in a " + std::to_string(d) + "D box");
  Packing packing{.dimension = d, .box = box, .positions = {positions.data(), positions.data() + positions.size()},
                  .radii = {radii.data(), radii.data() + n}};
  nlohmann::json document = packing_to_json(packing);
  if (periodic) {
    if (static_cast<int>(periodic->size()) != d)
      throw ValidationError("periodic: must hold " + std::to_string(d) + " flags, one per axis, got " + std::to_string(periodic->size()));
    document["box"]["periodic"] = *periodic;
  }
  if (!container.is_none()) document["container"] = json_from_python(container, "container");
  auto result = std::make_shared<PythonPacking>();
  result->packing = packing_from_json(document);
  return result;
}

PackingPointer load(const std::string& path, const std::optional<std::string>& format, bool wrap,
                    const std::optional<std::vector<double>>& box, const std::string& xyzd_diameters, double scale,
                    const std::optional<double>& overlap_tolerance, const py::object& container) {
  ConversionRequest request;
  if (overlap_tolerance) request.read.wall_overlap_tolerance = *overlap_tolerance;
  if (!container.is_none()) {
    // The container as a packing file writes it, read by the same rule (core/boundary_json.hpp).
    const nlohmann::json given = json_from_python(container, "container");
    request.read.container = read_container(json_fields::ObjectReader(given, "container"), 3);
  }
  request.read.wrap = wrap;
  if (box) request.read.box = *box;
  request.read.xyzd_diameters = xyzd_diameters_named(xyzd_diameters);
  if (!(scale > 0)) throw ValidationError("scale: must be > 0, got " + std::to_string(scale));
  request.read.scale = scale;
  const PackingFormat from = format_for(path, format);
  check_options_apply(from, PackingFormat::json, request);
  auto result = std::make_shared<PythonPacking>();
  ImportedPacking imported;
  if (from == PackingFormat::json) {  // as import_packing reads it, keeping the document's other members
    PackingDocument document = load_packing_document(path);
    imported.packing = std::move(document.packing);
    if (scale != 1) scale_lengths(imported.packing, scale);
    result->document = members_besides_packing(std::move(document.document));
  } else {
    imported = import_packing(path, from, request.read);
  }
  if (overlap_tolerance) check_no_overlaps(imported, path, *overlap_tolerance);
  for (const std::string& warning : imported.warnings)
    PyErr_WarnEx(PyExc_UserWarning, (path + ": " + warning).c_str(), 1);
  result->packing = std::move(imported.packing);
  return result;
}

void save(const PythonPacking& self, const std::string& path, const std::optional<std::string>& format,
          const std::optional<double>& lammps_density) {
  const PackingFormat to = format_for(path, format);
  ConversionRequest request;
  request.density = lammps_density.has_value();
  check_options_apply(PackingFormat::json, to, request);
  WriteOptions options;
  if (lammps_density) options.lammps_density = *lammps_density;
  options.json_members = self.document;
  export_packing(path, to, self.packing, options);
}

py::tuple box_tuple(const Packing& packing) { return py::cast(packing.box); }

}  // namespace

void bind_packing(py::module_& m) {
  py::class_<PythonPacking, PackingPointer>(m, "Packing", R"(A packing of disks (2D) or spheres (3D), periodic or walled.

Packing(positions, radii, box, periodic=None, container=None): positions (N, d) in [0, L) per axis
([0, L] along a walled one), radii (N,) > 0, box the d lengths, periodic d booleans (default all
True; False: hard walls at 0 and L), container a dict as the packing file's ({"type": "cylinder",
"axis": "z", "radius": R} or {"type": "sphere", "radius": R}); validated as a packing file is.
Packing.load(path) reads any format of `hardpack convert`.)")
      .def(py::init(&packing_from_arrays), py::arg("positions"), py::arg("radii"), py::arg("box"),
           py::arg("periodic") = py::none(), py::arg("container") = py::none())
      .def_static("load", &load, py::arg("path"), py::arg("format") = py::none(), py::arg("wrap") = false,
                  py::arg("box") = py::none(), py::arg("xyzd_diameters") = "automatic", py::arg("scale") = 1.0,
                  py::arg("overlap_tolerance") = 1e-6, py::arg("container") = py::none(),
                  "Reads a packing file; format by name (json, lammps-data, lammps-dump, extxyz, csv, text, xyzd) or by extension. "
                  "Pairs, and particles and walls (files other than json), overlapping by more than overlap_tolerance (relative "
                  "gap) are an error; None skips the pairs' check and keeps the walls' at 1e-9. container: the container of a "
                  "lammps-dump or lammps-data file (a dict as Packing's), in the file's units.")
      .def("save", &save, py::arg("path"), py::arg("format") = py::none(), py::arg("lammps_density") = py::none(),
           "Writes the packing atomically in any format of `hardpack convert`; json keeps metrics, scene and provenance.")
      .def_property_readonly("dimension", [](const PythonPacking& p) { return p.packing.dimension; })
      .def("__len__", [](const PythonPacking& p) { return p.packing.size(); })
      .def_property_readonly("box", [](const PythonPacking& p) { return box_tuple(p.packing); }, "box lengths (tuple of d floats)")
      .def_property_readonly("positions", [](py::object self) {
        const Packing& p = self.cast<const PythonPacking&>().packing;
        return readonly_array(p.positions.data(), {static_cast<py::ssize_t>(p.size()), p.dimension}, self);
      }, "(N, d) float64, read-only view")
      .def_property_readonly("radii", [](py::object self) {
        const Packing& p = self.cast<const PythonPacking&>().packing;
        return readonly_array(p.radii.data(), {static_cast<py::ssize_t>(p.size())}, self);
      }, "(N,) float64, read-only view")
      .def_property_readonly("periodic", [](const PythonPacking& p) {
        const auto& periodic = p.packing.boundary.periodic;
        return py::tuple(py::cast(std::vector<bool>(periodic.begin(), periodic.begin() + p.packing.dimension)));
      }, "per axis: periodic (True) or hard walls at 0 and L (False); a tuple of d booleans")
      .def_property_readonly("container", [](const PythonPacking& p) -> py::object {
        if (!p.packing.boundary.container) return py::none();
        return python_from_json(container_to_json(*p.packing.boundary.container));
      }, "None, or the container centred on the box as the packing file writes it (a new dict each time)")
      .def_property_readonly("container_volume", [](const PythonPacking& p) { return p.packing.boundary.container_volume(p.packing.box); },
                             "the volume available to the particles: the box's, or the container's (pi R^2 L_axis, 4/3 pi R^3, pi R^2)")
      .def_property_readonly("packing_fraction", [](const PythonPacking& p) { return p.packing.packing_fraction(); },
                             "particle volume / container_volume")
      .def_property_readonly("metrics", [](const PythonPacking& p) {
        return p.document.contains("metrics") ? python_from_json(p.document["metrics"]) : py::dict();
      }, "the file's metrics (a new dict each time; empty for other formats)")
      .def_property_readonly("document", [](const PythonPacking& p) { return python_from_json(p.document); },
                             "the file's members besides the packing: scene, metrics, contacts, units, provenance")
      .def_property_readonly("contact_tolerance", [](const PythonPacking& p) { return p.contact_tolerance().value; },
                             "metrics.contact_tolerance, else 1e3/p from metrics.reduced_pressure, else 1e-9")
      .def_property_readonly("contact_tolerance_source", [](const PythonPacking& p) { return p.contact_tolerance().source; })
      .def_property_readonly("contacts", [](py::object self) {
        return contact_pairs(self.cast<const PythonPacking&>().network().contacts, self);
      }, "(M, 2) uint32 pairs i < j at contact_tolerance, sorted; read-only view")
      .def_property_readonly("gaps", [](py::object self) {
        return contact_gaps(self.cast<const PythonPacking&>().network().contacts, self);
      }, "(M,) float64 relative gaps of the contacts; read-only view")
      .def("box_for_freud", [](const PythonPacking& p) {
        return py::make_tuple(p.packing.box[0], p.packing.box[1], p.packing.dimension == 3 ? p.packing.box[2] : 0.0);
      }, "(Lx, Ly, Lz) for freud.box.Box.from_box, Lz = 0 in 2D (freud centres its box: positions - L/2)")
      .def("__repr__", [](const PythonPacking& p) {
        return "<hardpack.Packing " + std::to_string(p.packing.dimension) + "D, N = " + std::to_string(p.packing.size()) +
               ", phi = " + std::to_string(p.packing.packing_fraction()) + ">";
      });
}

py::array contact_pairs(const std::vector<Contact>& contacts, py::handle owner) {
  constexpr auto stride = static_cast<py::ssize_t>(sizeof(Contact));
  return readonly_array(contacts.empty() ? nullptr : &contacts.front().i, {static_cast<py::ssize_t>(contacts.size()), 2}, owner,
                        {stride, static_cast<py::ssize_t>(offsetof(Contact, j) - offsetof(Contact, i))});
}

py::array contact_gaps(const std::vector<Contact>& contacts, py::handle owner) {
  return readonly_array(contacts.empty() ? nullptr : &contacts.front().gap, {static_cast<py::ssize_t>(contacts.size())}, owner,
                        {static_cast<py::ssize_t>(sizeof(Contact))});
}

}  // namespace hardpack::python
