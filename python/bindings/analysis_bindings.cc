// The analyses in Python, each run from a Case exactly as the CLI runs it (app/commands.cc,
// app/simulate.cc), and their results: NumPy arrays, and to_dict() = the CLI's --json.

#include <cmath>
#include <numbers>
#include <sstream>
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "rotorbeam/analysis/blade_system.h"
#include "rotorbeam/analysis/campbell.h"
#include "rotorbeam/analysis/equilibrium.h"
#include "rotorbeam/analysis/equilibrium_summary.h"
#include "rotorbeam/analysis/modes.h"
#include "rotorbeam/analysis/simulation.h"
#include "rotorbeam/io/result_json.h"
#include "rotorbeam/io/result_tables.h"
#include "rotorbeam/io/time_series.h"

namespace rotorbeam::python {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// ---- results held for Python

struct EquilibriumOut {
  EquilibriumSummary summary;
  Eigen::VectorXd q;  ///< free DOFs of blade 1
};

struct ModesOut {
  ModelPtr model;
  EquilibriumOut equilibrium;
  ModesResult modes;
  double omega = 0;
};

struct LinearizationOut {
  EquilibriumOut equilibrium;
  Linearization lin;
  double omega = 0;
  int blade = 0;
};

struct SimulationOut {
  std::vector<std::string> hinge_names;
  std::vector<SimulationSample> samples;
  SimulationResult result;
  nlohmann::json json;
};

// ---- the CLI's option checks (main.cc ranges)

void CheckCount(const char* name, long value, long lo, long hi) {
  if (value < lo || value > hi) {
    throw py::value_error(std::string(name) + ": expected an integer from " + std::to_string(lo) +
                          " to " + std::to_string(hi) + ", got " + std::to_string(value));
  }
}

void CheckNumber(const char* name, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream text;
    text << name << ": expected a number from " << lo << " to " << hi << ", got " << value;
    throw py::value_error(text.str());
  }
}

EquilibriumOptions NewtonOptions(int max_iterations) {
  CheckCount("max_iterations", max_iterations, 1, 1000);
  EquilibriumOptions e;
  e.max_iterations = max_iterations;
  return e;
}

// Speeds START:STOP:COUNT as the CLI's ParseOmegaRange (app/commands.cc) makes them.
std::vector<double> SpeedRange(double start, double stop, long count) {
  if (!std::isfinite(start) || !std::isfinite(stop) || start < 0 || stop < start) {
    throw py::value_error("omega_range: expected (start, stop, count) with 0 <= start <= stop");
  }
  CheckCount("omega_range count", count, 2, 100000);
  std::vector<double> omega(count);
  for (long i = 0; i < count; ++i) omega[i] = start + (stop - start) * i / (count - 1);
  return omega;
}

Eigen::MatrixXd Dense(const SparseMatrix& A) { return Eigen::MatrixXd(A); }

py::dict Fractions(const EnergyFractions& e) {
  return py::dict(py::arg("flap") = e.flap, py::arg("lag") = e.lag,
                  py::arg("torsion") = e.torsion, py::arg("axial") = e.axial);
}

Eigen::RowVector4d FractionsRow(const EnergyFractions& e) {
  return {e.flap, e.lag, e.torsion, e.axial};
}

// Frequency per rev; NaN at rest (the JSON's null).
double PerRev(double frequency_hz, double omega) {
  const double rev_hz = std::abs(omega) / (2 * std::numbers::pi);
  return rev_hz > 0 ? frequency_hz / rev_hz : std::nan("");
}

// ---- the analyses, as app/commands.cc runs them

EquilibriumOut RunEquilibrium(const Case& in, std::optional<double> omega,
                              const std::optional<std::string>& sf, int max_iterations) {
  const Case c = WithOverrides(in, omega, sf);
  const EquilibriumOptions options = NewtonOptions(max_iterations);
  const Model m = BuildModel(c);
  EquilibriumResult eq;
  {
    py::gil_scoped_release release;
    eq = SolveEquilibrium(m, c.rotor.omega, options);
  }
  if (!eq.converged) throw SolverFailure{eq.message};
  return {Summarize(m, eq), eq.q};
}

ModesOut RunModes(const Case& in, std::optional<double> omega, const std::optional<std::string>& sf,
                  int max_iterations, int count) {
  const Case c = WithOverrides(in, omega, sf);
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
  return {m, {Summarize(*m, eqs.front()), eqs.front().q}, std::move(modes), c.rotor.omega};
}

CampbellResult RunCampbell(const Case& in, const std::optional<std::vector<double>>& range,
                           const std::optional<std::vector<double>>& speeds,
                           std::optional<double> omega, const std::optional<std::string>& sf,
                           int count) {
  const Case c = WithOverrides(in, omega, sf);
  CheckCount("count", count, 1, 200);
  std::vector<double> w;
  if (speeds && range) throw py::value_error("give omega_range or speeds, not both");
  if (speeds) {
    w = *speeds;
    if (w.size() < 2) throw py::value_error("speeds: expected at least 2 rotor speeds");
    for (size_t i = 0; i < w.size(); ++i) {
      if (!std::isfinite(w[i]) || w[i] < 0 || (i > 0 && w[i] < w[i - 1])) {
        throw py::value_error("speeds: expected non-negative, non-decreasing rotor speeds");
      }
    }
  } else if (range) {
    if (range->size() != 3 || (*range)[2] != std::floor((*range)[2])) {
      throw py::value_error("omega_range: expected (start, stop, count), count an integer");
    }
    w = SpeedRange((*range)[0], (*range)[1], static_cast<long>((*range)[2]));
  } else {
    w = SpeedRange(0, c.rotor.omega, 11);  // the CLI's default 0:omega:11
  }
  const Model m = BuildModel(c);
  CampbellResult result;
  {
    py::gil_scoped_release release;
    result = SolveCampbell(m, w, count);
  }
  if (!result.ok) throw SolverFailure{"campbell failed " + result.message};
  return result;
}

LinearizationOut RunLinearize(const Case& in, std::optional<double> omega,
                              const std::optional<std::string>& sf, int max_iterations, int blade) {
  const Case c = WithOverrides(in, omega, sf);
  EquilibriumOptions options = NewtonOptions(max_iterations);
  CheckCount("blade", blade, 0, c.rotor.blades - 1);
  options.blade = blade;
  const Model m = BuildModel(c);
  EquilibriumResult eq;
  Linearization lin;
  {
    py::gil_scoped_release release;
    eq = SolveEquilibrium(m, c.rotor.omega, options);
    if (eq.converged) lin = Linearize(m, eq.q, SteadyDrive(m, c.rotor.omega, 1.0, blade));
  }
  if (!eq.converged) throw SolverFailure{eq.message};
  return {{Summarize(m, eq), eq.q}, std::move(lin), c.rotor.omega, blade};
}

SimulationOut RunSimulate(const Case& in, double t_end, double dt, const std::string& from,
                          double rho_inf, int substeps, std::optional<double> omega,
                          const std::optional<std::string>& sf, int max_iterations) {
  const Case c = WithOverrides(in, omega, sf);
  CheckNumber("t_end", t_end, 1e-9, 1e9);
  CheckNumber("dt", dt, 1e-9, 1e6);
  CheckNumber("rho_inf", rho_inf, 0.0, 1.0);
  CheckCount("substeps", substeps, 1, 100000);
  if (from != "equilibrium" && from != "undeformed") {
    throw py::value_error("from_state: expected 'equilibrium' or 'undeformed', got '" + from + "'");
  }
  if (t_end / dt > 1e8) throw py::value_error("t_end / dt: at most 1e8 output intervals");
  SimulationOptions so;  // as app/simulate.cc fills it
  so.t_end = t_end;
  so.dt = dt;
  so.substeps = substeps;
  so.rho_inf = rho_inf;
  so.from_equilibrium = from == "equilibrium";
  so.equilibrium = NewtonOptions(max_iterations);
  const Model m = BuildModel(c);

  SimulationOut out;
  for (const ChainHinge& h : m.chain.hinges) out.hinge_names.push_back(h.name);
  SimulationJson json(m);
  bool interrupted_by_python = false;
  {
    py::gil_scoped_release release;
    out.result = Simulate(
        m, so,
        [&](const SimulationSample& s) {
          json.Add(s);
          out.samples.push_back(s);
        },
        [&] {  // Ctrl-C in Python stops the run
          py::gil_scoped_acquire acquire;
          if (PyErr_CheckSignals() != 0) interrupted_by_python = true;
          return !interrupted_by_python;
        });
  }
  if (interrupted_by_python) throw py::error_already_set();
  out.json = json.Finish(out.result);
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

void CheckBlade(const SimulationOut& s, int blade) {
  const int n = s.samples.empty() ? 0 : static_cast<int>(s.samples.front().blades.size());
  if (blade < 0 || blade >= n) throw py::index_error("blade index out of range");
}

}  // namespace

void RegisterAnalyses(py::module_& m) {
  // ---- results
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
      .def_property_readonly("root_force",
                             [](const EquilibriumOut& e) { return Eigen::Vector3d(e.summary.root_loads.force); },
                             "[N], floating frame")
      .def_property_readonly("root_moment",
                             [](const EquilibriumOut& e) { return Eigen::Vector3d(e.summary.root_loads.moment); },
                             "[N m], floating frame")
      .def_readonly("q", &EquilibriumOut::q, "the free DOFs z of the equilibrium (blade 1)")
      .def("to_dict", [](const EquilibriumOut& e) { return ToPython(ToJson(e.summary)); },
           "What `rotorbeam equilibrium --json` writes, as Python objects.")
      .def("__repr__", [](const EquilibriumOut& e) {
        return "<rotorbeam.Equilibrium at " + std::to_string(e.summary.omega) +
               " rad/s: tip elastic twist " + std::to_string(e.summary.tip_elastic_twist_deg) +
               " deg, " + std::to_string(e.summary.iterations) + " iterations>";
      });

  py::class_<Mode>(m, "Mode", "One mode of the linearized system about the equilibrium.")
      .def_readonly("eigenvalue", &Mode::lambda, "lambda [1/s] (complex)")
      .def_readonly("frequency_hz", &Mode::frequency_hz, "|Im lambda| / (2 pi) [Hz]")
      .def_readonly("damping_ratio", &Mode::damping_ratio, "-Re lambda / |lambda|")
      .def_readonly("type", &Mode::type, "flap | lag | torsion | axial | rigid")
      .def_property_readonly("energy_fractions", [](const Mode& mo) { return Fractions(mo.energy); },
                             "kinetic energy split {flap, lag, torsion, axial}")
      .def_readonly("shape", &Mode::shape,
                    "complex shape over the free DOFs z (largest nodal translation or rotation 1)")
      .def_property_readonly("blade", [](const Mode& mo) { return mo.blade + 1; },
                             "which blade (1-based, as in the JSON)")
      .def("__repr__", [](const Mode& mo) {
        return "<rotorbeam.Mode " + mo.type + " " + std::to_string(mo.frequency_hz) + " Hz>";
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
                               for (const Mode& mo : o.modes.modes) t.push_back(mo.type);
                               return t;
                             },
                             "mode types: flap | lag | torsion | axial | rigid")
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
           [](const ModesOut& o, const std::string& type) { return FrequenciesOfType(o.modes, type); },
           py::arg("type"), "frequencies [Hz] of the modes of one type, lowest first")
      .def("mode_shapes_csv", [](const ModesOut& o) { return ModeShapesCsv(*o.model, o.modes); },
           "The table `rotorbeam modes --out` writes (mode_shapes.csv), as text.")
      .def("to_dict", [](const ModesOut& o) { return ToPython(ToJson(o.equilibrium.summary, o.modes)); },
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

  py::class_<CampbellBranch>(m, "CampbellBranch", "One mode tracked over the rotor speeds.")
      .def_readonly("label", &CampbellBranch::label, "F1, L1, T1, ...; coupled e.g. T1/F3")
      .def_readonly("type", &CampbellBranch::type, "dominant type at the labelling speed")
      .def_property_readonly("frequency_hz", [](const CampbellBranch& b) { return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(b.frequency_hz.data(), b.frequency_hz.size())); }, "[Hz] per speed")
      .def_property_readonly("damping_ratio", [](const CampbellBranch& b) { return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(b.damping_ratio.data(), b.damping_ratio.size())); }, "per speed")
      .def_property_readonly("energy_fractions",
                             [](const CampbellBranch& b) {
                               Eigen::MatrixXd e(b.energy.size(), 4);
                               for (size_t k = 0; k < b.energy.size(); ++k) e.row(k) = FractionsRow(b.energy[k]);
                               return e;
                             },
                             "one row per speed: columns flap, lag, torsion, axial")
      .def("__repr__", [](const CampbellBranch& b) { return "<rotorbeam.CampbellBranch " + b.label + ">"; });

  py::class_<CampbellResult>(
      m, "Campbell",
      "A Campbell diagram (the CLI's `campbell`): modes over rotor speed, tracked by MAC and\n"
      "labelled at the last speed. Matrices have one row per branch, one column per speed.")
      .def_property_readonly("omega", [](const CampbellResult& c) { return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(c.omega.data(), c.omega.size())); },
                             "rotor speeds [rad/s]")
      .def_readonly("branches", &CampbellResult::branches, "list of CampbellBranch")
      .def_property_readonly("labels",
                             [](const CampbellResult& c) {
                               std::vector<std::string> l;
                               for (const CampbellBranch& b : c.branches) l.push_back(b.label);
                               return l;
                             },
                             "branch labels")
      .def_property_readonly("frequency_hz",
                             [](const CampbellResult& c) {
                               Eigen::MatrixXd f(c.branches.size(), c.omega.size());
                               for (size_t i = 0; i < c.branches.size(); ++i)
                                 for (size_t k = 0; k < c.omega.size(); ++k) f(i, k) = c.branches[i].frequency_hz[k];
                               return f;
                             },
                             "[Hz], branches x speeds")
      .def_property_readonly("frequency_per_rev",
                             [](const CampbellResult& c) {
                               Eigen::MatrixXd f(c.branches.size(), c.omega.size());
                               for (size_t i = 0; i < c.branches.size(); ++i)
                                 for (size_t k = 0; k < c.omega.size(); ++k)
                                   f(i, k) = PerRev(c.branches[i].frequency_hz[k], c.omega[k]);
                               return f;
                             },
                             "NaN at rest (null in the JSON)")
      .def_property_readonly("damping_ratio",
                             [](const CampbellResult& c) {
                               Eigen::MatrixXd d(c.branches.size(), c.omega.size());
                               for (size_t i = 0; i < c.branches.size(); ++i)
                                 for (size_t k = 0; k < c.omega.size(); ++k) d(i, k) = c.branches[i].damping_ratio[k];
                               return d;
                             },
                             "damping ratios, branches x speeds")
      .def("branch",
           [](const CampbellResult& c, const std::string& label) {
             for (const CampbellBranch& b : c.branches)
               if (b.label == label) return b;
             throw py::key_error("no branch labelled '" + label + "'");
           },
           py::arg("label"), "the branch with this label")
      .def("to_dict", [](const CampbellResult& c) { return ToPython(ToJson(c)); },
           "What `rotorbeam campbell --json` writes, as Python objects (also what\n"
           "rotorbeam.plotting.campbell draws).")
      .def("__repr__", [](const CampbellResult& c) {
        return "<rotorbeam.Campbell: " + std::to_string(c.branches.size()) + " branches over " +
               std::to_string(c.omega.size()) + " speeds>";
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

  py::class_<SimulationOut>(
      m, "Simulation",
      "A time integration (the CLI's `simulate`): one sample at t = 0 and every dt. Arrays\n"
      "have one entry (row) per sample; the blade-wise ones are blade 1's, blade(b) gives\n"
      "those of blade b (0-based).")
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
      .def(
          "tip_displacement_of",
          [](const SimulationOut& s, int b) {
            CheckBlade(s, b);
            return Series3(s, [b](const SimulationSample& x) { return x.blades[b].tip_displacement; });
          },
          py::arg("blade"), "tip displacement [m] of blade b (0-based), floating frame, n x 3")
      .def(
          "tip_elastic_twist_deg_of",
          [](const SimulationOut& s, int b) {
            CheckBlade(s, b);
            return Series(s, [b](const SimulationSample& x) { return x.blades[b].tip_elastic_twist * kDeg; });
          },
          py::arg("blade"), "tip elastic twist [deg] of blade b (0-based)")
      .def(
          "hinges_deg_of",
          [](const SimulationOut& s, int b) {
            CheckBlade(s, b);
            py::dict d;
            for (size_t h = 0; h < s.hinge_names.size(); ++h)
              d[py::str(s.hinge_names[h] + "_deg")] =
                  Series(s, [b, h](const SimulationSample& x) { return x.blades[b].hinges(h) * kDeg; });
            return d;
          },
          py::arg("blade"), "hinge angles [deg] of blade b (0-based), by name")
      .def(
          "energy_of",
          [](const SimulationOut& s, int b) {
            CheckBlade(s, b);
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
            return d;
          },
          py::arg("blade"),
          "energies [J] of blade b (0-based): kinetic, kinetic_relative (T2), transport (T0),\n"
          "strain, potential, jacobi (T2 + V - T0)")
      .def(
          "root_loads_of",
          [](const SimulationOut& s, int b) {
            CheckBlade(s, b);
            py::dict d;
            d["force"] = Series3(s, [b](const SimulationSample& x) { return x.blades[b].root_loads.force; });
            d["moment"] = Series3(s, [b](const SimulationSample& x) { return x.blades[b].root_loads.moment; });
            return d;
          },
          py::arg("blade"), "root force [N] and moment [N m] of blade b (0-based), n x 3 each")
      .def("to_dict", [](const SimulationOut& s) { return ToPython(s.json); },
           "What `rotorbeam simulate --json` writes, as Python objects.")
      .def("__len__", [](const SimulationOut& s) { return s.samples.size(); })
      .def("__repr__", [](const SimulationOut& s) {
        return "<rotorbeam.Simulation: " + std::to_string(s.samples.size()) + " samples to t = " +
               std::to_string(s.result.t_reached) + " s" + (s.result.ok ? "" : ", incomplete") + ">";
      });

  // ---- the analyses
  m.def("equilibrium", &RunEquilibrium, py::arg("case"), py::arg("omega") = py::none(),
        py::arg("shape_functions") = py::none(), py::arg("max_iterations") = 40,
        "Static equilibrium in the rotating frame (`rotorbeam equilibrium`).\n\n"
        "omega: rotor speed [rad/s] (default rotor.omega); shape_functions: 'complemented' or\n"
        "'translational' (default model.shape_functions); max_iterations: Newton iterations per\n"
        "continuation step. Raises SolverError when it does not converge.");
  m.def("modes", &RunModes, py::arg("case"), py::arg("omega") = py::none(),
        py::arg("shape_functions") = py::none(), py::arg("max_iterations") = 40,
        py::arg("count") = 10,
        "Equilibrium, then the `count` lowest modes of the linearized system about it\n"
        "(`rotorbeam modes --modes count`); per blade for a rotor, merged by frequency.\n"
        "Options as equilibrium(). Raises SolverError when either step fails.");
  m.def("campbell", &RunCampbell, py::arg("case"), py::arg("omega_range") = py::none(),
        py::arg("speeds") = py::none(), py::arg("omega") = py::none(),
        py::arg("shape_functions") = py::none(), py::arg("count") = 10,
        "Campbell diagram (`rotorbeam campbell`): `count` branches over the rotor speeds\n"
        "omega_range = (start, stop, count) [rad/s] (as --omega-range START:STOP:COUNT; default\n"
        "(0, omega, 11)) or an explicit list `speeds`, each equilibrium started from the\n"
        "previous one. Raises SolverError when a speed fails.");
  m.def("linearize", &RunLinearize, py::arg("case"), py::arg("omega") = py::none(),
        py::arg("shape_functions") = py::none(), py::arg("max_iterations") = 40,
        py::arg("blade") = 0,
        "Equilibrium of blade `blade` (0-based), then M, D and K of the equations of motion\n"
        "linearized about it (Linearization, dense NumPy arrays over the free DOFs).");
  m.def("simulate", &RunSimulate, py::arg("case"), py::arg("t_end"), py::arg("dt"),
        py::arg("from_state") = "equilibrium", py::arg("rho_inf") = 0.9, py::arg("substeps") = 1,
        py::arg("omega") = py::none(), py::arg("shape_functions") = py::none(),
        py::arg("max_iterations") = 40,
        "Time integration (`rotorbeam simulate`, generalized-alpha) from t = 0 to t_end [s],\n"
        "a sample every dt [s]; from_state 'equilibrium' (at the initial speed) or\n"
        "'undeformed'; rho_inf the spectral radius at infinite frequency (1: no numerical\n"
        "damping); substeps integration steps per output interval; the hub speed follows\n"
        "rotor.omega_profile. Returns a Simulation. Raises SolverError when a step (or the\n"
        "initial equilibrium) fails; its `result` is the Simulation up to there (completed\n"
        "False). Ctrl-C stops the run (KeyboardInterrupt).");
}

}  // namespace rotorbeam::python
