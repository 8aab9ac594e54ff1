// equilibrium() and linearize() in Python, run from a Case exactly as the CLI runs
// `equilibrium` (app/commands.cc); their results as NumPy arrays, and to_dict() = --json.

#include <optional>
#include <pybind11/stl.h>

#include "rotorbeam/analysis/rotor_system.h"
#include "analysis_common.h"
#include "rotorbeam/analysis/blade_system.h"
#include "rotorbeam/io/provenance.h"
#include "rotorbeam/report/result_json.h"

namespace rotorbeam::python {
namespace {

struct LinearizationOut {
  EquilibriumOut equilibrium;
  Linearization lin;
  double omega = 0;
  int blade = 0;
};

Eigen::MatrixXd Dense(const SparseMatrix& A) { return Eigen::MatrixXd(A); }

EquilibriumOut RunEquilibrium(const Case& in, std::optional<double> omega,
                              const std::optional<std::string>& sf, int max_iterations) {
  const Case c = WithOverrides(in, omega, sf);
  const EquilibriumOptions options = NewtonOptions(max_iterations);
  const Model m = BuildModel(c);
  EquilibriumResult eq;
  {
    py::gil_scoped_release release;
    eq = SolveReportedEquilibrium(m, c.rotor.omega, options);
  }
  if (!eq.converged) throw SolverFailure{eq.message};
  return {Summarize(m.BladeModel(0), eq), eq.q, c.inputs};
}

LinearizationOut RunLinearize(const Case& in, std::optional<double> omega,
                              const std::optional<std::string>& sf, int max_iterations, int blade) {
  const Case c = WithOverrides(in, omega, sf);
  RequireFixedHub(c, "linearize");
  EquilibriumOptions options = NewtonOptions(max_iterations);
  CheckCount("blade", blade, 0, c.rotor.blades - 1);
  options.blade = blade;
  const Model built = BuildModel(c);
  const Model& m = built.BladeModel(blade);
  EquilibriumResult eq;
  Linearization lin;
  {
    py::gil_scoped_release release;
    eq = SolveEquilibrium(m, c.rotor.omega, options);
    if (eq.converged) lin = Linearize(m, eq.q, SteadyDrive(m, c.rotor.omega, 1.0, blade));
  }
  if (!eq.converged) throw SolverFailure{eq.message};
  return {{Summarize(m, eq), eq.q, c.inputs}, std::move(lin), c.rotor.omega, blade};
}

}  // namespace

void RegisterEquilibrium(py::module_& m) {
  py::class_<EquilibriumOut>(
      m, "Equilibrium",
      "Static equilibrium in the rotating frame (the CLI's `equilibrium`). Tip results are\n"
      "relative to the floating frame and in it; root loads are what the blade applies to the\n"
      "root chain, in the floating frame.")
      .def_property_readonly("omega", [](const EquilibriumOut& e) { return e.summary.omega; },
                             "rotor speed [rad/s]")
      .def_property_readonly("converged", [](const EquilibriumOut& e) { return e.summary.converged; },
                             "always True (a failed equilibrium raises SolverError)")
      .def_property_readonly("iterations", [](const EquilibriumOut& e) { return e.summary.iterations; },
                             "Newton iterations in all")
      .def_property_readonly("residual", [](const EquilibriumOut& e) { return e.summary.residual; },
                             "|R| at the end [N, N m mixed]")
      .def_property_readonly("tip_displacement",
                             [](const EquilibriumOut& e) { return Eigen::Vector3d(e.summary.tip_displacement); },
                             "[ux, uy, uz] of the tip [m], floating frame")
      .def_property_readonly("tip_elastic_twist_deg",
                             [](const EquilibriumOut& e) { return e.summary.tip_elastic_twist_deg; },
                             "theta_flex of the tip [deg]")
      .def_property_readonly("hinges_deg", [](const EquilibriumOut& e) { return e.summary.hinges_deg; },
                             "hinge angles by name, e.g. {'flap_deg': ...}")
      .def_property_readonly(
          "force_elements",
          [](const EquilibriumOut& e) {
            py::dict out;
            for (const ForceElementReport& f : e.summary.force_elements) {
              py::dict d;
              d["type"] = NameOf(f.type);
              if (f.type == ForceElementSpec::Type::spring_damper) {
                d["elongation"] = f.deflection(0);
                d["force"] = f.load(0);
              } else {
                d["deflection"] = Eigen::VectorXd(f.deflection);
                d["load"] = Eigen::VectorXd(f.load);
              }
              out[py::str(f.name)] = d;
            }
            return out;
          },
          "force elements by name: a spring_damper's elongation [m] and force [N], a bushing's "
          "deflection [m, rad] and load [N, N m] in the frame of its `from` marker")
      .def_property_readonly("root_force",
                             [](const EquilibriumOut& e) { return Eigen::Vector3d(e.summary.root_loads.force); },
                             "[N], floating frame")
      .def_property_readonly("root_moment",
                             [](const EquilibriumOut& e) { return Eigen::Vector3d(e.summary.root_loads.moment); },
                             "[N m], floating frame")
      .def_readonly("q", &EquilibriumOut::q, "the free DOFs z of the equilibrium (blade 1)")
      .def("to_dict", [](const EquilibriumOut& e) { return ToPython(WithProvenance(ToJson(e.summary), e.inputs)); },
           "What `rotorbeam equilibrium --json` writes, as Python objects.")
      .def("__repr__", [](const EquilibriumOut& e) {
        return "<rotorbeam.Equilibrium at " + std::to_string(e.summary.omega) +
               " rad/s: tip elastic twist " + std::to_string(e.summary.tip_elastic_twist_deg) +
               " deg, " + std::to_string(e.summary.iterations) + " iterations>";
      });

  py::class_<LinearizationOut>(
      m, "Linearization",
      "The equations of motion linearized about the equilibrium, M z'' + D z' + K z = 0 over\n"
      "the free DOFs z (dense NumPy arrays): K structural + geometric + centrifugal +\n"
      "propeller-moment terms and hinge springs, D gyroscopic + structural damping + hinge\n"
      "dampers, M the mass matrix. The same matrices the eigen-analysis uses.")
      .def_property_readonly("M", [](const LinearizationOut& l) { return Dense(l.lin.M); }, "mass matrix")
      .def_property_readonly("D", [](const LinearizationOut& l) { return Dense(l.lin.D); }, "damping + gyroscopic")
      .def_property_readonly("K", [](const LinearizationOut& l) { return Dense(l.lin.K); }, "tangent stiffness")
      .def_property_readonly("K_elastic", [](const LinearizationOut& l) { return Dense(l.lin.K_elastic); },
                             "the strain-energy Hessian alone")
      .def_property_readonly("q", [](const LinearizationOut& l) { return l.equilibrium.q; },
                             "the equilibrium's free DOFs")
      .def_readonly("equilibrium", &LinearizationOut::equilibrium, "the equilibrium linearized about")
      .def_readonly("omega", &LinearizationOut::omega, "rotor speed [rad/s]")
      .def_readonly("blade", &LinearizationOut::blade, "which blade (0-based)")
      .def("__repr__", [](const LinearizationOut& l) {
        return "<rotorbeam.Linearization at " + std::to_string(l.omega) + " rad/s: " +
               std::to_string(l.lin.K.rows()) + " DOFs>";
      });

  m.def("equilibrium", &RunEquilibrium, py::arg("case"), py::arg("omega") = py::none(),
        py::arg("shape_functions") = py::none(), py::arg("max_iterations") = 40,
        "Static equilibrium in the rotating frame (`rotorbeam equilibrium`).\n\n"
        "omega: rotor speed [rad/s] (default rotor.omega); shape_functions: 'complemented' or\n"
        "'translational' (default model.shape_functions); max_iterations: Newton iterations per\n"
        "continuation step. Raises SolverError when it does not converge.");
  m.def("linearize", &RunLinearize, py::arg("case"), py::arg("omega") = py::none(),
        py::arg("shape_functions") = py::none(), py::arg("max_iterations") = 40,
        py::arg("blade") = 0,
        "Equilibrium of blade `blade` (0-based), then M, D and K of the equations of motion\n"
        "linearized about it (Linearization, dense NumPy arrays over the free DOFs).");
}

}  // namespace rotorbeam::python
