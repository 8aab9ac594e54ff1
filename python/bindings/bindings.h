#pragma once
// The pybind11 module rotorbeam._core: thin bindings of the library,
// one registration function per part. No analysis logic here: every result comes from the
// library's functions, every JSON from report/result_json.h and report/time_series.h.

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <pybind11/pybind11.h>
#include <string>

#include "rotorbeam/mbs/case.h"
#include "rotorbeam/mbs/model.h"

namespace rotorbeam::python {

namespace py = pybind11;

/// A failed computation (no converged equilibrium, failed eigen-analysis or time step):
/// raised in Python as rotorbeam.SolverError (a RuntimeError) with `message`; `result`, when
/// set, is what was computed up to the failure (a partial simulation).
struct SolverFailure {
  std::string message;
  py::object result = py::none();
};

/// A built model shared by the results that need it (mode-shape tables, DOF maps).
using ModelPtr = std::shared_ptr<const Model>;

/// A bad argument of a binding: rotorbeam.InputError (a ValueError) with the argument's name
/// as its key path, as the CLI's option errors name the option.
[[noreturn]] void BadArgument(const std::string& name, const std::string& what_expected);

/// The case with the command-line overrides of `--omega` and `--shape-functions` applied, as
/// the CLI's LoadCase does (app/commands.cc). Bad values raise InputError.
Case WithOverrides(const Case& c, std::optional<double> omega,
                   const std::optional<std::string>& shape_functions);

/// nlohmann::json -> Python objects, exactly as json.loads reads the CLI's --json output.
py::object ToPython(const nlohmann::json& j);

void RegisterErrors(py::module_& m);
void RegisterCase(py::module_& m);
// The analyses, one translation unit each (*_bindings.cc, sharing analysis_common.h), so that
// they compile side by side.
void RegisterEquilibrium(py::module_& m);  // Equilibrium, Linearization, equilibrium(), linearize()
void RegisterModes(py::module_& m);        // Mode, Modes, modes()
void RegisterCampbell(py::module_& m);     // CampbellBranch, Campbell, campbell()
void RegisterSimulation(py::module_& m);   // Simulation, simulate()
void RegisterSweep(py::module_& m);        // Sweep, sweep()
void RegisterStability(py::module_& m);    // StabilityBranch, Stability, stability()


}  // namespace rotorbeam::python
