// stability() in Python, run from a Case as the CLI runs `stability` (app/stability.cc); the
// result as NumPy arrays, and to_dict() = --json.

#include <optional>
#include <pybind11/stl.h>

#include "analysis_common.h"
#include "rotorbeam/analysis/stability.h"
#include "rotorbeam/io/provenance.h"
#include "rotorbeam/report/result_json.h"

namespace rotorbeam::python {
namespace {

/// A stability sweep held for Python, with the case's files for to_dict()'s provenance.
struct StabilityOut : StabilityResult {
  std::vector<CaseInput> inputs;
};

Eigen::VectorXd Vector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// branches x speeds of one of a branch's series
Eigen::MatrixXd Table(const StabilityOut& s, std::vector<double> StabilityBranch::*series) {
  Eigen::MatrixXd t(s.branches.size(), s.omega.size());
  for (size_t i = 0; i < s.branches.size(); ++i) t.row(i) = Vector(s.branches[i].*series).transpose();
  return t;
}

StabilityOut RunStability(const Case& in, const std::optional<std::vector<double>>& range,
                          std::optional<double> omega, const std::string& method, int modes,
                          int max_iterations, std::optional<int> threads) {
  const Case c = WithOverrides(in, omega, std::nullopt);
  const std::optional<StabilityMethod> chosen = ParseName<StabilityMethod>(method);
  if (!chosen) BadArgument("method", "expected auto, mbc or floquet, got '" + method + "'");
  const std::vector<double> w = range ? OmegaRange(*range) : SpeedRange(0, c.rotor.omega, 11);
  if (!(w.front() < w.back())) BadArgument("omega_range", "expected increasing speeds, start < stop");
  CheckCount("modes", modes, 1, 500);
  if (threads) CheckCount("threads", *threads, 1, 256);
  StabilityOptions options;
  options.method = *chosen;
  options.modes = modes;
  options.threads = threads.value_or(0);
  options.equilibrium = NewtonOptions(max_iterations);
  const Model m = BuildModel(c);
  CheckStabilityRequest(c, m, options);
  StabilityResult result;
  bool interrupted_by_python = false;
  {
    py::gil_scoped_release release;
    result = SolveStability(m, w, options, nullptr, [&] {  // Ctrl-C in Python stops the sweep
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) interrupted_by_python = true;
      return !interrupted_by_python;
    });
  }
  if (interrupted_by_python) throw py::error_already_set();
  return {std::move(result), c.inputs};
}

}  // namespace

void RegisterStability(py::module_& m) {
  py::class_<StabilityBranch>(m, "StabilityBranch", "One mode of the rotor over the speeds.")
      .def_readonly("label", &StabilityBranch::label,
                    "the blade mode and its multiblade form (L1 regressing), or support x ...")
      .def_property_readonly("frequency_hz", [](const StabilityBranch& b) { return Vector(b.frequency_hz); },
                             "[Hz] in the non-rotating frame per speed; NaN where absent")
      .def_property_readonly("damping_ratio", [](const StabilityBranch& b) { return Vector(b.damping_ratio); },
                             "per speed; NaN where absent")
      .def_property_readonly("real_part", [](const StabilityBranch& b) { return Vector(b.real_part); },
                             "Re lambda [1/s] per speed (> 0: growing); NaN where absent")
      .def("__repr__", [](const StabilityBranch& b) { return "<rotorbeam.StabilityBranch " + b.label + ">"; });

  py::class_<StabilityOut>(
      m, "Stability",
      "The rotor's modes in the non-rotating frame over rotor speed (the CLI's `stability`).\n"
      "Matrices have one row per mode (labels), one column per speed.")
      .def_property_readonly("omega", [](const StabilityOut& s) { return Vector(s.omega); },
                             "rotor speeds [rad/s]")
      .def_property_readonly("method", [](const StabilityOut& s) { return std::string(NameOf(s.method)); },
                             "mbc or floquet: the method used")
      .def_readonly("modes_per_blade", &StabilityResult::modes)
      .def_readonly("branches", &StabilityResult::branches, "list of StabilityBranch")
      .def_property_readonly("labels",
                             [](const StabilityOut& s) {
                               std::vector<std::string> l;
                               for (const StabilityBranch& b : s.branches) l.push_back(b.label);
                               return l;
                             },
                             "the modes' labels")
      .def_property_readonly("frequency_hz", [](const StabilityOut& s) { return Table(s, &StabilityBranch::frequency_hz); },
                             "[Hz], modes x speeds, NaN where absent")
      .def_property_readonly("damping_ratio", [](const StabilityOut& s) { return Table(s, &StabilityBranch::damping_ratio); },
                             "modes x speeds")
      .def_property_readonly("real_part", [](const StabilityOut& s) { return Table(s, &StabilityBranch::real_part); },
                             "[1/s], modes x speeds")
      .def_property_readonly("unstable",
                             [](const StabilityOut& s) {
                               std::vector<std::tuple<double, double, double>> u;
                               for (const UnstableRange& r : s.unstable) u.emplace_back(r.from, r.to, r.max_real_part);
                               return u;
                             },
                             "the unstable ranges: (from, to [rad/s], largest real part [1/s])")
      .def_property_readonly("stable",
                             [](const StabilityOut& s) {
                               std::vector<std::optional<bool>> v;
                               for (size_t k = 0; k < s.omega.size(); ++k)
                                 v.push_back(s.failure[k].empty() ? std::optional<bool>(!s.unstable_at[k]) : std::nullopt);
                               return v;
                             },
                             "per speed: True, False, or None where it failed")
      .def_readonly("failure", &StabilityResult::failure,
                    "per speed: why it failed ('' where solved)")
      .def("branch",
           [](const StabilityOut& s, const std::string& label) {
             for (const StabilityBranch& b : s.branches)
               if (b.label == label) return b;
             throw py::key_error("no mode labelled '" + label + "'");
           },
           py::arg("label"), "the mode with this label")
      .def("to_dict", [](const StabilityOut& s) { return ToPython(WithProvenance(ToJson(s), s.inputs)); },
           "What `rotorbeam stability --json` writes, as Python objects (also what\n"
           "rotorbeam.plotting.stability draws).")
      .def("__repr__", [](const StabilityOut& s) {
        return "<rotorbeam.Stability (" + std::string(NameOf(s.method)) + "): " +
               std::to_string(s.branches.size()) + " modes over " + std::to_string(s.omega.size()) +
               " speeds, " + std::to_string(s.unstable.size()) + " unstable ranges>";
      });

  m.def("stability", &RunStability, py::arg("case"), py::arg("omega_range") = py::none(),
        py::arg("omega") = py::none(), py::arg("method") = "auto", py::arg("modes") = 10,
        py::arg("max_iterations") = 40, py::arg("threads") = py::none(),
        "The rotor's stability (`rotorbeam stability`): its modes in the non-rotating frame\n"
        "over omega_range = (start, stop, count) [rad/s] (default (0, omega, 11)), by method\n"
        "'mbc' (multiblade coordinates), 'floquet' or 'auto', each blade reduced to `modes`\n"
        "modes; Floquet's speeds on `threads` threads (default: every available core; the\n"
        "results do not depend on it). A speed without a steady state is marked in `failure`\n"
        "(its values NaN), the others kept; bad requests raise InputError.");
}

}  // namespace rotorbeam::python
