// simulate() in Python, run from a Case exactly as the CLI runs `simulate`
// (app/simulate.cc); the time series as NumPy arrays, and to_dict() = --json.

#include <optional>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "analysis_common.h"
#include "rotorbeam/analysis/modal_model.h"
#include "rotorbeam/analysis/simulation.h"
#include "rotorbeam/io/provenance.h"
#include "rotorbeam/report/time_series.h"
#include "rotorbeam/mbs/input_error.h"

namespace rotorbeam::python {
namespace {

struct SimulationOut {
  std::vector<std::string> hinge_names;
  std::vector<SupportDirection> support;  ///< the hub support's directions
  std::vector<SimulationSample> samples;
  SimulationResult result;
  nlohmann::json json;
};

SimulationOut RunSimulate(const Case& in, double t_end, double dt, const std::string& from,
                          double rho_inf, int substeps, std::optional<double> omega,
                          const std::optional<std::string>& sf, int max_iterations,
                          const std::string& model, int modal_modes) {
  const Case c = WithOverrides(in, omega, sf);
  CheckNumber("t_end", t_end, 1e-9, 1e9);
  CheckNumber("dt", dt, 1e-9, 1e6);
  CheckNumber("rho_inf", rho_inf, 0.0, 1.0);
  CheckCount("substeps", substeps, 1, 100000);
  if (from != "equilibrium" && from != "undeformed") {
    BadArgument("from_state", "expected 'equilibrium' or 'undeformed', got '" + from + "'");
  }
  if (model != "full" && model != "modal") {
    BadArgument("model", "expected 'full' or 'modal', got '" + model + "'");
  }
  CheckCount("modal_modes", modal_modes, 1, 1000000);
  if (t_end / dt > 1e8) BadArgument("t_end / dt", "at most 1e8 output intervals");
  SimulationOptions so;  // as app/simulate.cc fills it
  so.t_end = t_end;
  so.dt = dt;
  so.substeps = substeps;
  so.rho_inf = rho_inf;
  so.from_equilibrium = from == "equilibrium";
  so.equilibrium = NewtonOptions(max_iterations);
  const Model m = BuildModel(c);

  // model="modal": the reduced model about the equilibrium (modal_model.h), refused where the
  // CLI refuses it, with the same messages (CheckModalRequest).
  std::optional<ModalModel> modal;
  if (model == "modal") {
    CheckModalRequest(c, m, so.from_equilibrium, modal_modes);
    ModalOptions mo;
    mo.modes = modal_modes;
    mo.equilibrium = so.equilibrium;
    {
      py::gil_scoped_release release;
      modal = BuildModalModel(m, mo);
    }
    if (!modal->ok) throw SolverFailure{modal->message};
  }

  SimulationOut out;
  for (const ChainHinge& h : m.chain.hinges) out.hinge_names.push_back(h.name);
  out.support = m.chain.support;
  SimulationJson json(m);
  bool interrupted_by_python = false;
  {
    py::gil_scoped_release release;
    const auto sink = [&](const SimulationSample& s) {
      json.Add(s);
      out.samples.push_back(s);
    };
    const auto keep_going = [&] {  // Ctrl-C in Python stops the run
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) interrupted_by_python = true;
      return !interrupted_by_python;
    };
    out.result = modal ? SimulateModal(m, *modal, so, sink, keep_going)
                       : Simulate(m, so, sink, keep_going);
  }
  if (interrupted_by_python) throw py::error_already_set();
  out.json = json.Finish(out.result, c.inputs);
  if (!out.result.ok) {  // as the CLI (exit 1), with what was computed up to there
    const std::string message = out.result.message;
    throw SolverFailure{message, py::cast(std::move(out))};
  }
  return out;
}

// ---- time series as arrays

template <typename F>
Eigen::VectorXd Series(const SimulationOut& s, F value) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(s.samples.size()));
  for (size_t k = 0; k < s.samples.size(); ++k) v(static_cast<Eigen::Index>(k)) = value(s.samples[k]);
  return v;
}

template <typename F>
Eigen::MatrixXd Series3(const SimulationOut& s, F value) {
  Eigen::MatrixXd v(static_cast<Eigen::Index>(s.samples.size()), 3);
  for (size_t k = 0; k < s.samples.size(); ++k) {
    v.row(static_cast<Eigen::Index>(k)) = value(s.samples[k]).transpose();
  }
  return v;
}

// The 0-based index of blade `blade` (1-based, as in the JSON and the CLI).
int BladeIndex(const SimulationOut& s, int blade) {
  const int n = s.samples.empty() ? 0 : static_cast<int>(s.samples.front().blades.size());
  if (blade < 1 || blade > n)
    throw py::index_error("blade: expected 1 to " + std::to_string(n) + " (1-based), got " +
                          std::to_string(blade));
  return blade - 1;
}

}  // namespace

void RegisterSimulation(py::module_& m) {
  py::class_<SimulationOut>(
      m, "Simulation",
      "A time integration (the CLI's `simulate`): one sample at t = 0 and every dt. Arrays\n"
      "have one entry (row) per sample; the blade-wise ones are blade 1's, blade(b) gives\n"
      "those of blade b (1-based).")
      .def_property_readonly("completed", [](const SimulationOut& s) { return s.result.ok; }, "reached t_end")
      .def_property_readonly("message", [](const SimulationOut& s) { return s.result.message; }, "why it stopped early (else empty)")
      .def_property_readonly("t_reached", [](const SimulationOut& s) { return s.result.t_reached; }, "[s]")
      .def_property_readonly("steps", [](const SimulationOut& s) { return s.result.steps; }, "integration steps (halved ones counted)")
      .def_property_readonly("newton_iterations", [](const SimulationOut& s) { return s.result.iterations; }, "Newton iterations in all")
      .def_property_readonly("factorizations", [](const SimulationOut& s) { return s.result.factorizations; }, "LU factorizations of the iteration matrix")
      .def_property_readonly("t", [](const SimulationOut& s) { return Series(s, [](const SimulationSample& x) { return x.t; }); }, "[s]")
      .def_property_readonly("psi_deg", [](const SimulationOut& s) { return Series(s, [](const SimulationSample& x) { return x.psi * kDeg; }); }, "hub angle [deg]")
      .def_property_readonly("omega", [](const SimulationOut& s) { return Series(s, [](const SimulationSample& x) { return x.omega; }); }, "hub speed [rad/s]")
      .def_property_readonly("hinge_names", [](const SimulationOut& s) { return s.hinge_names; }, "hinge names (keys of hinges_deg_of, less _deg)")
      .def_property_readonly(
          "support",
          [](const SimulationOut& s) {
            py::dict d;
            for (size_t k = 0; k < s.support.size(); ++k) {
              const double factor = SupportCoordinateFactor(s.support[k]);
              d[py::str(SupportCoordinateName(s.support[k]))] =
                  Series(s, [k, factor](const SimulationSample& x) {
                    return x.support(static_cast<Eigen::Index>(k)) * factor;
                  });
            }
            return d;
          },
          "the hub support's coordinates by name (x_m ... roll_deg, pitch_deg); empty on a fixed hub")
      .def_property_readonly(
          "energy_less_drive_work",
          [](const SimulationOut& s) {
            return Series(s, [](const SimulationSample& x) { return x.EnergyLessDriveWork(); });
          },
          "[J] every blade's T + V less the drive's work, and the support's energies: constant\n"
          "without damping and external loads")
      .def(
          "tip_displacement_of",
          [](const SimulationOut& s, int blade) {
            const int b = BladeIndex(s, blade);
            return Series3(s, [b](const SimulationSample& x) { return x.blades[b].tip_displacement; });
          },
          py::arg("blade"), "tip displacement [m] of blade b (1-based), floating frame, n x 3")
      .def(
          "tip_elastic_twist_deg_of",
          [](const SimulationOut& s, int blade) {
            const int b = BladeIndex(s, blade);
            return Series(s, [b](const SimulationSample& x) { return x.blades[b].tip_elastic_twist * kDeg; });
          },
          py::arg("blade"), "tip elastic twist [deg] of blade b (1-based)")
      .def(
          "hinges_deg_of",
          [](const SimulationOut& s, int blade) {
            const int b = BladeIndex(s, blade);
            py::dict d;
            for (size_t h = 0; h < s.hinge_names.size(); ++h)
              d[py::str(s.hinge_names[h] + "_deg")] =
                  Series(s, [b, h](const SimulationSample& x) { return x.blades[b].hinges(h) * kDeg; });
            return d;
          },
          py::arg("blade"), "hinge angles [deg] of blade b (1-based), by name")
      .def(
          "energy_of",
          [](const SimulationOut& s, int blade) {
            const int b = BladeIndex(s, blade);
            const auto e = [&](auto f) {
              return Series(s, [b, f](const SimulationSample& x) { return f(x.blades[b].energy); });
            };
            py::dict d;
            d["kinetic"] = e([](const BladeEnergy& x) { return x.kinetic; });
            d["kinetic_relative"] = e([](const BladeEnergy& x) { return x.kinetic_relative; });
            d["transport"] = e([](const BladeEnergy& x) { return x.transport; });
            d["strain"] = e([](const BladeEnergy& x) { return x.strain; });
            d["potential"] = e([](const BladeEnergy& x) { return x.potential(); });
            d["jacobi"] = e([](const BladeEnergy& x) { return x.jacobi(); });
            d["drive_work"] = Series(s, [b](const SimulationSample& x) { return x.blades[b].drive_work; });
            return d;
          },
          py::arg("blade"),
          "energies [J] of blade b (1-based): kinetic, kinetic_relative (T2), transport (T0),\n"
          "strain, potential, jacobi (T2 + V - T0), drive_work (of the shaft on the blade)")
      .def(
          "drive_torque_of",
          [](const SimulationOut& s, int blade) {
            const int b = BladeIndex(s, blade);
            return Series(s, [b](const SimulationSample& x) { return x.blades[b].drive_torque; });
          },
          py::arg("blade"), "[N m] the shaft's torque on blade b (1-based) and its chain")
      .def(
          "root_loads_of",
          [](const SimulationOut& s, int blade) {
            const int b = BladeIndex(s, blade);
            py::dict d;
            d["force"] = Series3(s, [b](const SimulationSample& x) { return x.blades[b].root_loads.force; });
            d["moment"] = Series3(s, [b](const SimulationSample& x) { return x.blades[b].root_loads.moment; });
            return d;
          },
          py::arg("blade"), "root force [N] and moment [N m] of blade b (1-based), n x 3 each")
      .def("to_dict", [](const SimulationOut& s) { return ToPython(s.json); },
           "What `rotorbeam simulate --json` writes, as Python objects.")
      .def("__len__", [](const SimulationOut& s) { return s.samples.size(); })
      .def("__repr__", [](const SimulationOut& s) {
        return "<rotorbeam.Simulation: " + std::to_string(s.samples.size()) + " samples to t = " +
               std::to_string(s.result.t_reached) + " s" + (s.result.ok ? "" : ", incomplete") + ">";
      });

  m.def("simulate", &RunSimulate, py::arg("case"), py::arg("t_end"), py::arg("dt"),
        py::arg("from_state") = "equilibrium", py::arg("rho_inf") = 0.9, py::arg("substeps") = 1,
        py::arg("omega") = py::none(), py::arg("shape_functions") = py::none(),
        py::arg("max_iterations") = 40, py::arg("model") = "full", py::arg("modal_modes") = 10,
        "Time integration (`rotorbeam simulate`, generalized-alpha) from t = 0 to t_end [s],\n"
        "a sample every dt [s]; from_state 'equilibrium' (at the initial speed) or\n"
        "'undeformed'; rho_inf the spectral radius at infinite frequency (1: no numerical\n"
        "damping); substeps integration steps per output interval; the hub speed follows\n"
        "rotor.omega_profile. model 'full' (nonlinear) or 'modal' (`--model modal`: linear\n"
        "about the equilibrium at the constant rotor.omega, reduced to modal_modes modes per\n"
        "blade; a varying speed, from_state 'undeformed' and more modes than a blade's\n"
        "generalized coordinates raise InputError with the CLI's message). Returns a\n"
        "Simulation. Raises SolverError when a step (or the initial equilibrium, or the modal\n"
        "model) fails; its `result` is the Simulation up to there (completed False). Ctrl-C\n"
        "stops the run (KeyboardInterrupt).");
}

}  // namespace rotorbeam::python
