// campbell() in Python, run from a Case exactly as the CLI runs `campbell`
// (app/commands.cc); the result as NumPy arrays, and to_dict() = --json.

#include <optional>
#include <pybind11/stl.h>

#include "rotorbeam/analysis/rotor_system.h"
#include "analysis_common.h"
#include "rotorbeam/analysis/campbell.h"
#include "rotorbeam/io/provenance.h"
#include "rotorbeam/report/result_json.h"

namespace rotorbeam::python {
namespace {

/// A Campbell diagram held for Python, with the case's files for to_dict()'s provenance.
struct CampbellOut : CampbellResult {
  std::vector<CaseInput> inputs;
};

CampbellOut RunCampbell(const Case& in, const std::optional<std::vector<double>>& range,
                           const std::optional<std::vector<double>>& speeds,
                           std::optional<double> omega, const std::optional<std::string>& sf,
                           int count, int max_iterations) {
  const Case c = WithOverrides(in, omega, sf);
  RequireFixedHub(c, "campbell");
  CheckCount("count", count, 1, 200);
  const EquilibriumOptions newton = NewtonOptions(max_iterations);
  std::vector<double> w;
  if (speeds && range) BadArgument("omega_range / speeds", "expected one of them, not both");
  if (speeds) {
    w = *speeds;
    if (w.size() < 2) BadArgument("speeds", "expected at least 2 rotor speeds");
    for (size_t i = 0; i < w.size(); ++i) {
      if (!std::isfinite(w[i]) || w[i] < 0 || (i > 0 && w[i] < w[i - 1])) {
        BadArgument("speeds", "expected non-negative, non-decreasing rotor speeds");
      }
    }
  } else if (range) {
    w = OmegaRange(*range);
  } else {
    w = SpeedRange(0, c.rotor.omega, 11);  // the CLI's default 0:omega:11
  }
  const Model m = BuildModel(c);
  CampbellResult result;
  bool interrupted_by_python = false;
  {
    py::gil_scoped_release release;
    result = SolveCampbell(
        m, w, count, nullptr,
        [&] {  // Ctrl-C in Python stops the sweep
          py::gil_scoped_acquire acquire;
          if (PyErr_CheckSignals() != 0) interrupted_by_python = true;
          return !interrupted_by_python;
        },
        newton);
  }
  if (interrupted_by_python) throw py::error_already_set();
  if (!result.ok) throw SolverFailure{"campbell failed " + result.message};
  return {std::move(result), c.inputs};
}

}  // namespace

void RegisterCampbell(py::module_& m) {
  py::class_<CampbellBranch>(m, "CampbellBranch", "One mode tracked over the rotor speeds.")
      .def_readonly("label", &CampbellBranch::label, "F1, L1, T1, ...; coupled e.g. T1/F3")
      .def_property_readonly("type", [](const CampbellBranch& b) { return std::string(ToString(b.type)); },
                             "dominant type at the labelling speed: flap | lag | torsion | axial")
      .def_readonly("rigid", &CampbellBranch::rigid, "rigid at the labelling speed")
      .def_property_readonly("real_part", [](const CampbellBranch& b) { return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(b.real_part.data(), b.real_part.size())); }, "Re lambda [1/s] per speed")
      .def_property_readonly("frequency_hz", [](const CampbellBranch& b) { return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(b.frequency_hz.data(), b.frequency_hz.size())); }, "[Hz] per speed")
      .def_property_readonly("frequency_per_rev", [](const CampbellBranch& b) { return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(b.frequency_per_rev.data(), b.frequency_per_rev.size())); }, "frequency over the rotor speed in rev/s, per speed; NaN at rest")
      .def_property_readonly("damping_ratio", [](const CampbellBranch& b) { return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(b.damping_ratio.data(), b.damping_ratio.size())); }, "per speed")
      .def_property_readonly("energy_fractions",
                             [](const CampbellBranch& b) {
                               Eigen::MatrixXd e(b.energy.size(), 4);
                               for (size_t k = 0; k < b.energy.size(); ++k) e.row(k) = FractionsRow(b.energy[k]);
                               return e;
                             },
                             "one row per speed: columns flap, lag, torsion, axial")
      .def("__repr__", [](const CampbellBranch& b) { return "<rotorbeam.CampbellBranch " + b.label + ">"; });

  py::class_<CampbellOut>(
      m, "Campbell",
      "A Campbell diagram (the CLI's `campbell`): modes over rotor speed, tracked by MAC and\n"
      "labelled at the last speed. Matrices have one row per branch, one column per speed.")
      .def_property_readonly("omega", [](const CampbellOut& c) { return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(c.omega.data(), c.omega.size())); },
                             "rotor speeds [rad/s]")
      .def_readonly("branches", &CampbellResult::branches, "list of CampbellBranch")
      .def_property_readonly("labels",
                             [](const CampbellOut& c) {
                               std::vector<std::string> l;
                               for (const CampbellBranch& b : c.branches) l.push_back(b.label);
                               return l;
                             },
                             "branch labels")
      .def_property_readonly("frequency_hz",
                             [](const CampbellOut& c) {
                               Eigen::MatrixXd f(c.branches.size(), c.omega.size());
                               for (size_t i = 0; i < c.branches.size(); ++i)
                                 for (size_t k = 0; k < c.omega.size(); ++k) f(i, k) = c.branches[i].frequency_hz[k];
                               return f;
                             },
                             "[Hz], branches x speeds")
      .def_property_readonly("frequency_per_rev",
                             [](const CampbellOut& c) {
                               Eigen::MatrixXd f(c.branches.size(), c.omega.size());
                               for (size_t i = 0; i < c.branches.size(); ++i)
                                 for (size_t k = 0; k < c.omega.size(); ++k)
                                   f(i, k) = c.branches[i].frequency_per_rev[k];
                               return f;
                             },
                             "NaN at rest (null in the JSON)")
      .def_property_readonly("damping_ratio",
                             [](const CampbellOut& c) {
                               Eigen::MatrixXd d(c.branches.size(), c.omega.size());
                               for (size_t i = 0; i < c.branches.size(); ++i)
                                 for (size_t k = 0; k < c.omega.size(); ++k) d(i, k) = c.branches[i].damping_ratio[k];
                               return d;
                             },
                             "damping ratios, branches x speeds")
      .def("branch",
           [](const CampbellOut& c, const std::string& label) {
             for (const CampbellBranch& b : c.branches)
               if (b.label == label) return b;
             throw py::key_error("no branch labelled '" + label + "'");
           },
           py::arg("label"), "the branch with this label")
      .def("to_dict", [](const CampbellOut& c) { return ToPython(WithProvenance(ToJson(c), c.inputs)); },
           "What `rotorbeam campbell --json` writes, as Python objects (also what\n"
           "rotorbeam.plotting.campbell draws).")
      .def("__repr__", [](const CampbellOut& c) {
        return "<rotorbeam.Campbell: " + std::to_string(c.branches.size()) + " branches over " +
               std::to_string(c.omega.size()) + " speeds>";
      });

  m.def("campbell", &RunCampbell, py::arg("case"), py::arg("omega_range") = py::none(),
        py::arg("speeds") = py::none(), py::arg("omega") = py::none(),
        py::arg("shape_functions") = py::none(), py::arg("count") = 10,
        py::arg("max_iterations") = 40,
        "Campbell diagram (`rotorbeam campbell`): `count` branches over the rotor speeds\n"
        "omega_range = (start, stop, count) [rad/s] (as --omega-range START:STOP:COUNT; default\n"
        "(0, omega, 11)) or an explicit list `speeds`, each equilibrium started from the\n"
        "previous one, max_iterations Newton iterations per continuation step of each. Raises\n"
        "SolverError when a speed fails.");
}

}  // namespace rotorbeam::python
