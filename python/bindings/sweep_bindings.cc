// sweep() in Python: the library's sweep (analysis/sweep.h) run from a Case as the CLI runs
// `rotorbeam sweep`; the result as NumPy arrays, and to_dict() = --json.

#include <limits>
#include <optional>
#include <pybind11/stl.h>

#include "rotorbeam/analysis/rotor_system.h"
#include "analysis_common.h"
#include "rotorbeam/analysis/sweep.h"
#include "rotorbeam/io/provenance.h"
#include "rotorbeam/report/result_json.h"

namespace rotorbeam::python {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr long kMaxPoints = 10000;  // as the CLI's

/// A sweep held for Python, with the case's files for to_dict()'s provenance.
struct SweepOut : SweepResult {
  std::vector<CaseInput> inputs;
};

std::vector<double> Values(const char* name, const std::vector<double>& v, double lo, double hi) {
  if (v.empty() || static_cast<long>(v.size()) > kMaxPoints) {
    BadArgument(name, "expected 1 to " + std::to_string(kMaxPoints) + " values, got " +
                          std::to_string(v.size()));
  }
  for (double x : v) CheckNumber(name, x, lo, hi);
  return v;
}

SweepOut RunSweep(const Case& in, const std::optional<std::vector<double>>& pitch,
                  const std::optional<std::vector<double>>& omega_range,
                  const std::optional<std::vector<double>>& speeds, int modes,
                  std::optional<double> omega, const std::optional<std::string>& sf,
                  int max_iterations) {
  if (omega && !pitch) {
    BadArgument("omega", "expected with pitch only (a speed sweep sets the rotor speed itself)");
  }
  const Case given = WithOverrides(in, omega, sf);
  RequireFixedHub(given, "sweep");
  const Case c = BladeCase(given, 0);  // blade 1's sweep
  SweepRequest request;
  request.equilibrium = NewtonOptions(max_iterations);
  CheckCount("modes", modes, 0, 200);  // as the CLI's --modes
  request.mode_count = modes;
  if (static_cast<int>(pitch.has_value()) + omega_range.has_value() + speeds.has_value() != 1) {
    BadArgument("pitch / omega_range / speeds", "expected exactly one of them (what to sweep)");
  }
  if (pitch) {
    request.parameter = SweepParameter::pitch;
    request.values = Values("pitch", *pitch, -90, 90);
  } else if (speeds) {
    request.values = Values("speeds", *speeds, 0, 1e6);
  } else {
    request.values = Values("omega_range", OmegaRange(*omega_range), 0, 1e6);
  }
  SweepResult result;
  bool interrupted_by_python = false;
  {
    py::gil_scoped_release release;
    result = SolveSweep(c, request, [&](const SweepPoint&) {  // Ctrl-C in Python stops it
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) interrupted_by_python = true;
      return !interrupted_by_python;
    });
  }
  if (interrupted_by_python) throw py::error_already_set();
  return {std::move(result), c.inputs};
}

// One value per point, NaN where the point failed.
template <typename F>
Eigen::VectorXd PerPoint(const SweepOut& s, F&& value) {
  Eigen::VectorXd v(s.points.size());
  for (size_t i = 0; i < s.points.size(); ++i)
    v(i) = s.points[i].summary ? value(*s.points[i].summary) : kNaN;
  return v;
}

// Three values per point (rows), NaN where the point failed.
template <typename F>
Eigen::MatrixXd PerPoint3(const SweepOut& s, F&& value) {
  Eigen::MatrixXd v(s.points.size(), 3);
  for (size_t i = 0; i < s.points.size(); ++i) {
    v.row(i) = s.points[i].summary ? Eigen::RowVector3d(value(*s.points[i].summary).transpose())
                                   : Eigen::RowVector3d::Constant(kNaN);
  }
  return v;
}

}  // namespace

void RegisterSweep(py::module_& m) {
  py::class_<SweepOut>(
      m, "Sweep",
      "The equilibrium (and the lowest modes) over collective pitch or rotor speed (the CLI's\n"
      "`sweep`), one row per point. A point whose equilibrium failed has converged False, its\n"
      "message in messages and NaN in its rows.")
      .def_property_readonly("parameter", [](const SweepOut& s) { return std::string(ToString(s.parameter)); },
                             "'pitch_deg' or 'omega_rad_s'")
      .def_property_readonly("values",
                             [](const SweepOut& s) {
                               Eigen::VectorXd v(s.points.size());
                               for (size_t i = 0; i < s.points.size(); ++i) v(i) = s.points[i].value;
                               return v;
                             },
                             "the swept values [deg or rad/s]")
      .def_property_readonly("input",
                             [](const SweepOut& s) {
                               return s.pitch_input ? py::object(py::str(s.pitch_input->Describe()))
                                                    : py::object(py::none());
                             },
                             "where a pitch sweep sets the pitch (e.g. 'root[5] pitch hinge\n"
                             "neutral_deg'); None for a speed sweep")
      .def_property_readonly("converged",
                             [](const SweepOut& s) {
                               std::vector<bool> c;
                               for (const SweepPoint& p : s.points) c.push_back(p.summary.has_value());
                               return c;
                             },
                             "whether each point's equilibrium converged")
      .def_property_readonly("messages",
                             [](const SweepOut& s) {
                               std::vector<std::string> out;
                               for (const SweepPoint& p : s.points) out.push_back(p.failure);
                               return out;
                             },
                             "why each point failed ('' where it did not)")
      .def_property_readonly("omega", [](const SweepOut& s) {
                               Eigen::VectorXd v(s.points.size());
                               for (size_t i = 0; i < s.points.size(); ++i) v(i) = s.points[i].eq.omega;
                               return v;
                             }, "rotor speed of each point [rad/s]")
      .def_property_readonly("tip_displacement",
                             [](const SweepOut& s) { return PerPoint3(s, [](const EquilibriumSummary& e) { return e.tip_displacement; }); },
                             "[ux, uy, uz] of the tip [m] per point, floating frame")
      .def_property_readonly("tip_elastic_twist_deg",
                             [](const SweepOut& s) { return PerPoint(s, [](const EquilibriumSummary& e) { return e.tip_elastic_twist_deg; }); },
                             "theta_flex of the tip [deg] per point")
      .def_property_readonly("hinges_deg",
                             [](const SweepOut& s) {
                               py::dict d;
                               for (const std::string& h : s.hinge_names)
                                 d[py::str(h)] = PerPoint(s, [&](const EquilibriumSummary& e) { return e.hinges_deg.at(h); });
                               return d;
                             },
                             "hinge angles by name, one value per point")
      .def_property_readonly("root_force",
                             [](const SweepOut& s) { return PerPoint3(s, [](const EquilibriumSummary& e) { return e.root_loads.force; }); },
                             "[N] per point, floating frame")
      .def_property_readonly("root_moment",
                             [](const SweepOut& s) { return PerPoint3(s, [](const EquilibriumSummary& e) { return e.root_loads.moment; }); },
                             "[N m] per point, floating frame")
      .def_property_readonly("frequency_hz",
                             [](const SweepOut& s) {
                               int count = 0;
                               for (const SweepPoint& p : s.points)
                                 if (p.modes && p.modes->ok) count = std::max(count, static_cast<int>(p.modes->modes.size()));
                               Eigen::MatrixXd f = Eigen::MatrixXd::Constant(s.points.size(), count, kNaN);
                               for (size_t i = 0; i < s.points.size(); ++i) {
                                 const std::optional<ModesResult>& r = s.points[i].modes;
                                 if (!r || !r->ok) continue;
                                 for (size_t k = 0; k < r->modes.size(); ++k) f(i, k) = r->modes[k].frequency_hz;
                               }
                               return f;
                             },
                             "the lowest modes' frequencies [Hz], points x modes (with modes > 0)")
      .def("to_dict", [](const SweepOut& s) { return ToPython(WithProvenance(ToJson(s), s.inputs)); },
           "What `rotorbeam sweep --json` writes, as Python objects.")
      .def("__repr__", [](const SweepOut& s) {
        return "<rotorbeam.Sweep over " + std::string(ToString(s.parameter)) + ": " +
               std::to_string(s.points.size()) + " points, " + std::to_string(s.failed) +
               " failed>";
      });

  m.def("sweep", &RunSweep, py::arg("case"), py::arg("pitch") = py::none(),
        py::arg("omega_range") = py::none(), py::arg("speeds") = py::none(), py::arg("modes") = 0,
        py::arg("omega") = py::none(), py::arg("shape_functions") = py::none(),
        py::arg("max_iterations") = 40,
        "The equilibrium over collective pitch or rotor speed (`rotorbeam sweep`), each point\n"
        "started from the previous converged one: exactly one of pitch (a list of collective\n"
        "pitch angles [deg], at omega), omega_range = (start, stop, count) [rad/s] or speeds (a\n"
        "list [rad/s]); modes: the lowest modes at each point. A failed point does not raise:\n"
        "see Sweep.converged and Sweep.messages. A case without a pitch input raises InputError.\n"
        "Ctrl-C stops the sweep after the current point and raises KeyboardInterrupt (the\n"
        "points done are not returned; the CLI keeps them).");
}

}  // namespace rotorbeam::python
