// modes() in Python, run from a Case exactly as the CLI runs `modes` (app/commands.cc);
// the result as NumPy arrays, and to_dict() = --json.

#include <memory>
#include <optional>
#include <pybind11/complex.h>
#include <pybind11/stl.h>

#include "rotorbeam/analysis/rotor_system.h"
#include "analysis_common.h"
#include "rotorbeam/io/provenance.h"
#include "rotorbeam/report/result_json.h"
#include "rotorbeam/report/result_tables.h"

namespace rotorbeam::python {
namespace {

struct ModesOut {
  ModelPtr model;
  EquilibriumOut equilibrium;
  ModesResult modes;
  double omega = 0;
};

ModesOut RunModes(const Case& in, std::optional<double> omega, const std::optional<std::string>& sf,
                  int max_iterations, int count) {
  const Case c = WithOverrides(in, omega, sf);
  RequireFixedHub(c, "modes");
  const EquilibriumOptions options = NewtonOptions(max_iterations);
  CheckCount("count", count, 1, 500);
  auto m = std::make_shared<const Model>(BuildModel(c));
  std::vector<EquilibriumResult> eqs;
  ModesResult modes;
  {
    py::gil_scoped_release release;
    eqs = SolveRotorEquilibrium(*m, c.rotor.omega, options);
    if (eqs.back().converged) {
      std::vector<Eigen::VectorXd> q;
      for (const EquilibriumResult& e : eqs) q.push_back(e.q);
      modes = SolveRotorModes(*m, q, c.rotor.omega, count);
    }
  }
  if (!eqs.back().converged) throw SolverFailure{eqs.back().message};
  if (!modes.ok) throw SolverFailure{modes.message};
  return {m, {Summarize(m->BladeModel(0), eqs.front()), eqs.front().q, c.inputs}, std::move(modes),
          c.rotor.omega};
}

}  // namespace

void RegisterModes(py::module_& m) {
  py::class_<Mode>(m, "Mode", "One mode of the linearized system about the equilibrium.")
      .def_readonly("eigenvalue", &Mode::lambda, "lambda [1/s] (complex)")
      .def_readonly("frequency_hz", &Mode::frequency_hz, "|Im lambda| / (2 pi) [Hz]")
      .def_readonly("damping_ratio", &Mode::damping_ratio, "-Re lambda / |lambda|")
      .def_property_readonly("type", [](const Mode& mo) { return std::string(ToString(mo.type)); },
                             "the direction with the largest energy: flap | lag | torsion | axial")
      .def_readonly("rigid", &Mode::rigid,
                    "the blade's strain energy under 1% of the potential energy (a hinge mode)")
      .def_property_readonly("real_part", &Mode::real_part, "Re lambda [1/s] (decay rate < 0)")
      .def_property_readonly("overdamped", &Mode::overdamped,
                             "a real root: decays at real_part without oscillating")
      .def_property_readonly("energy_fractions", [](const Mode& mo) { return Fractions(mo.energy); },
                             "kinetic energy split {flap, lag, torsion, axial}")
      .def_readonly("shape", &Mode::shape,
                    "complex shape over the free DOFs z, normalized to a largest node translation or\n"
                    "rotation of 1 in the hub frame (node_motion, the hinges' motion included)")
      .def_property_readonly(
          "node_motion", [](const Mode& mo) { return Eigen::MatrixXcd(mo.nodes); },
          "the blade's motion along the span, hinges included: one row per node (root first,\n"
          "at Modes.model.node_s), columns the translation (3) [m] and rotation (3) [rad] in\n"
          "the floating frame's axes, complex, for the shape as normalized")
      .def_readonly("generalized_mass", &Mode::generalized_mass, "shape^H M shape of the normalized shape")
      .def_readonly("multiplicity", &Mode::multiplicity,
                    "blades with this mode (on the first blade's; 0 on the others' copies)")
      .def_property_readonly("blade", [](const Mode& mo) { return mo.blade + 1; },
                             "which blade (1-based, as in the JSON)")
      .def("__repr__", [](const Mode& mo) {
        return "<rotorbeam.Mode " + std::string(ToString(mo.type)) + (mo.rigid ? " (rigid) " : " ") +
               std::to_string(mo.frequency_hz) + " Hz>";
      });

  py::class_<ModesOut>(
      m, "Modes",
      "Equilibrium and the lowest modes about it (the CLI's `modes`), sorted by frequency.\n"
      "A sequence of Mode; the array properties have one entry (row) per mode.")
      .def_readonly("omega", &ModesOut::omega, "rotor speed [rad/s]")
      .def_readonly("equilibrium", &ModesOut::equilibrium, "the equilibrium (blade 1) the modes are about")
      .def_property_readonly("modes", [](const ModesOut& o) { return o.modes.modes; }, "list of Mode")
      .def_property_readonly("frequency_hz",
                             [](const ModesOut& o) {
                               Eigen::VectorXd f(o.modes.modes.size());
                               for (size_t i = 0; i < o.modes.modes.size(); ++i) f(i) = o.modes.modes[i].frequency_hz;
                               return f;
                             },
                             "[Hz] per mode")
      .def_property_readonly("frequency_per_rev",
                             [](const ModesOut& o) {
                               Eigen::VectorXd f(o.modes.modes.size());
                               for (size_t i = 0; i < o.modes.modes.size(); ++i)
                                 f(i) = PerRev(o.modes.modes[i].frequency_hz, o.omega);
                               return f;
                             },
                             "frequency / rotor speed in rev/s; NaN at rest (null in the JSON)")
      .def_property_readonly("damping_ratio",
                             [](const ModesOut& o) {
                               Eigen::VectorXd d(o.modes.modes.size());
                               for (size_t i = 0; i < o.modes.modes.size(); ++i) d(i) = o.modes.modes[i].damping_ratio;
                               return d;
                             },
                             "per mode: -Re lambda / |lambda|")
      .def_property_readonly("eigenvalues",
                             [](const ModesOut& o) {
                               Eigen::VectorXcd l(o.modes.modes.size());
                               for (size_t i = 0; i < o.modes.modes.size(); ++i) l(i) = o.modes.modes[i].lambda;
                               return l;
                             },
                             "complex eigenvalues lambda [1/s]")
      .def_property_readonly("types",
                             [](const ModesOut& o) {
                               std::vector<std::string> t;
                               for (const Mode& mo : o.modes.modes) t.push_back(ToString(mo.type));
                               return t;
                             },
                             "mode types: flap | lag | torsion | axial")
      .def_property_readonly("energy_fractions",
                             [](const ModesOut& o) {
                               Eigen::MatrixXd e(o.modes.modes.size(), 4);
                               for (size_t i = 0; i < o.modes.modes.size(); ++i) e.row(i) = FractionsRow(o.modes.modes[i].energy);
                               return e;
                             },
                             "one row per mode: columns flap, lag, torsion, axial")
      .def_property_readonly("shapes",
                             [](const ModesOut& o) {
                               const Eigen::Index n = o.model->free_dofs();
                               Eigen::MatrixXcd s(o.modes.modes.size(), n);
                               for (size_t i = 0; i < o.modes.modes.size(); ++i) s.row(i) = o.modes.modes[i].shape.transpose();
                               return s;
                             },
                             "complex mode shapes, one row per mode, over the free DOFs z")
      .def_property_readonly("model", [](const ModesOut& o) { return std::const_pointer_cast<Model>(o.model); },
                             "the Model the modes belong to (DOF map, node arc lengths)")
      .def("frequencies_of_type",
           [](const ModesOut& o, const std::string& type) {
             const std::optional<ModeType> t = ParseName<ModeType>(type);
             if (!t) BadArgument("type", "expected flap, lag, torsion or axial, got '" + type + "'");
             return FrequenciesOfType(o.modes, *t);
           },
           py::arg("type"), "frequencies [Hz] of the modes of one type, lowest first")
      .def("mode_shapes_csv", [](const ModesOut& o) { return ModeShapesCsv(*o.model, o.modes); },
           "The table `rotorbeam modes --out` writes (mode_shapes.csv), as text.")
      .def("to_dict", [](const ModesOut& o) { return ToPython(WithProvenance(ToJson(o.equilibrium.summary, o.modes), o.equilibrium.inputs)); },
           "What `rotorbeam modes --json` writes, as Python objects.")
      .def("__len__", [](const ModesOut& o) { return o.modes.modes.size(); })
      .def("__getitem__",
           [](const ModesOut& o, long i) {
             const long n = static_cast<long>(o.modes.modes.size());
             if (i < 0) i += n;
             if (i < 0 || i >= n) throw py::index_error("mode index out of range");
             return o.modes.modes[i];
           })
      .def("__repr__", [](const ModesOut& o) {
        return "<rotorbeam.Modes at " + std::to_string(o.omega) + " rad/s: " +
               std::to_string(o.modes.modes.size()) + " modes>";
      });

  m.def("modes", &RunModes, py::arg("case"), py::arg("omega") = py::none(),
        py::arg("shape_functions") = py::none(), py::arg("max_iterations") = 40,
        py::arg("count") = 10,
        "Equilibrium, then the `count` lowest modes of the linearized system about it\n"
        "(`rotorbeam modes --modes count`); per blade for a rotor, merged by frequency.\n"
        "Options as equilibrium(). Raises SolverError when either step fails.");
}

}  // namespace rotorbeam::python
