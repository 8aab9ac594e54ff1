// Benchmarks of the eq. (1) assembly, the static residual, the rotating equilibrium, the
// modal analysis, a Campbell sweep and a time-integration step for the general blade case
// (validation/support/test_cases.h), clamped and (assembly, residual) on its articulated
// root chain, with force elements (assembly), over the element count. Run single-threaded, e.g.
//   taskset -c 1 build/bench/rotorbeam_bench --benchmark_min_time=0.2
// What each measures: bench/README.md; the figures: docs/performance.md.

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <Eigen/SparseLU>
#include <stdexcept>
#include <string>
#include <vector>

#include "rotorbeam/analysis/blade_system.h"
#include "rotorbeam/analysis/campbell.h"
#include "rotorbeam/analysis/equilibrium.h"
#include "rotorbeam/analysis/modal_model.h"
#include "rotorbeam/analysis/modes.h"
#include "rotorbeam/analysis/simulation.h"
#include "rotorbeam/analysis/stability.h"
#include "rotorbeam/mbs/model.h"
#include "support/test_cases.h"

namespace {

constexpr double kOmega = 40.0;  // [rad/s]

// The general blade clamped at the hub, or on its articulated root chain (three hinges and
// a rigid body: the hinge rows and borders of eq. (1)), or on that chain with a pitch link
// (a spring_damper from the hub to the frame after the pitch hinge) and a spring_damper from
// the hub to a blade section (the force elements' rows and their Jacobians).
enum class Root { clamped, articulated, force_elements };

rotorbeam::Model MakeModel(int elements, Root root = Root::clamped) {
  namespace t = rotorbeam::testing;
  rotorbeam::Case c =
      root == Root::clamped ? t::GeneralBladeCase(kOmega) : t::ArticulatedBladeCase(kOmega);
  c.blade.mesh.elements = elements;
  if (root == Root::force_elements) {
    c.root[5].name = "horn";  // the pitch hinge
    rotorbeam::ForceElementSpec link, tip;
    link.from = t::AtFrame(-1, Eigen::Vector3d(0.3, 0.1, -0.2));
    link.to = t::AtFrame(5, Eigen::Vector3d(0.0, 0.1, 0.0));
    link.elastic.coefficient = 1e6;
    tip.from = t::AtFrame(-1, Eigen::Vector3d(1.2, 0.3, -0.5));
    tip.to = t::OnBlade(1.2, 0.05, -0.02);
    tip.elastic.coefficient = 2e4;
    tip.damping.coefficient = 50.0;
    c.force_elements = {link, tip};
  }
  return rotorbeam::BuildModel(c);
}

// The model and its rotating equilibrium, computed outside the timed loops: plain full Newton
// steps (stiffness-only Linearize + SparseLU, what the library's Newton assembles too) down
// to the round-off floor, handed to SolveEquilibrium as its start, which accepts it (or
// refines it), so that the set-up does not depend on the library's Newton path.
struct Setup {
  rotorbeam::Model model;
  Eigen::VectorXd q;
};

Eigen::VectorXd FullNewton(const rotorbeam::Model& model, int* iterations = nullptr) {
  const rotorbeam::BladeDrive motion = rotorbeam::SteadyDrive(model, kOmega);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.free_dofs());
  Eigen::SparseLU<rotorbeam::SparseMatrix> lu;
  int it = 0;
  for (; it < 40; ++it) {
    const rotorbeam::Linearization lin = rotorbeam::Linearize(model, q, motion, true);
    lu.compute(lin.K);
    if (lu.info() != Eigen::Success) break;
    const Eigen::VectorXd dq = lu.solve(-lin.residual);
    q += dq;
    if (!q.allFinite()) break;
    if (dq.lpNorm<Eigen::Infinity>() <= 1e-12 * q.lpNorm<Eigen::Infinity>()) break;
  }
  if (iterations) *iterations = it + 1;
  return q;
}

Setup MakeSetup(benchmark::State& state, Root root = Root::clamped) {
  Setup s{MakeModel(static_cast<int>(state.range(0)), root), {}};
  const Eigen::VectorXd start = FullNewton(s.model);
  const rotorbeam::EquilibriumResult eq = rotorbeam::SolveEquilibrium(s.model, kOmega, {}, &start);
  if (!eq.converged) throw std::runtime_error("equilibrium did not converge: " + eq.message);
  s.q = eq.q;
  return s;
}

// "elements" is the requested mesh count N; "model_elements" what BuildModel made of it
// (nodes are inserted at property jumps and axis vertices); BigO is fitted against N.
void SetCounters(benchmark::State& state, const rotorbeam::Model& model) {
  state.counters["elements"] = static_cast<double>(state.range(0));
  state.counters["model_elements"] = model.element_count();
  state.counters["free_dofs"] = model.free_dofs();
  state.SetComplexityN(state.range(0));
}

// One Linearize (residual, K, D, M, K_elastic) or one residual alone, at the equilibrium.
void Assemble(benchmark::State& state, Root root) {
  const Setup s = MakeSetup(state, root);
  const rotorbeam::BladeDrive motion = rotorbeam::SteadyDrive(s.model, kOmega);
  for (auto _ : state) {
    rotorbeam::Linearization lin = rotorbeam::Linearize(s.model, s.q, motion);
    benchmark::DoNotOptimize(lin);
  }
  SetCounters(state, s.model);
}

void Residual(benchmark::State& state, Root root) {
  const Setup s = MakeSetup(state, root);
  const rotorbeam::BladeDrive motion = rotorbeam::SteadyDrive(s.model, kOmega);
  for (auto _ : state) {
    Eigen::VectorXd r = rotorbeam::CalcResidual(s.model, s.q, motion);
    benchmark::DoNotOptimize(r.data());
    benchmark::ClobberMemory();
  }
  SetCounters(state, s.model);
}

void BM_AssembleTerms(benchmark::State& state) { Assemble(state, Root::clamped); }
void BM_AssembleArticulated(benchmark::State& state) { Assemble(state, Root::articulated); }
void BM_AssembleForceElements(benchmark::State& state) { Assemble(state, Root::force_elements); }
void BM_Residual(benchmark::State& state) { Residual(state, Root::clamped); }
void BM_ResidualArticulated(benchmark::State& state) { Residual(state, Root::articulated); }

void BM_Equilibrium(benchmark::State& state) {
  const rotorbeam::Model model = MakeModel(static_cast<int>(state.range(0)));
  int iterations = 0;
  for (auto _ : state) {
    rotorbeam::EquilibriumResult eq = rotorbeam::SolveEquilibrium(model, kOmega);
    if (!eq.converged) {
      state.SkipWithError(("equilibrium did not converge: " + eq.message).c_str());
      break;
    }
    iterations = eq.iterations;
    benchmark::DoNotOptimize(eq.q.data());
  }
  state.counters["newton_iterations"] = iterations;
  SetCounters(state, model);
}

// Reference for BM_Equilibrium, not a library function: the bench's own full-step Newton
// from zero (the setup above), i.e. what the solve costs when the full Newton step is taken.
void BM_FullStepNewton(benchmark::State& state) {
  const rotorbeam::Model model = MakeModel(static_cast<int>(state.range(0)));
  int iterations = 0;
  for (auto _ : state) {
    Eigen::VectorXd q = FullNewton(model, &iterations);
    benchmark::DoNotOptimize(q.data());
  }
  state.counters["newton_iterations"] = iterations;
  SetCounters(state, model);
}

void BM_Modes(benchmark::State& state) {
  const Setup s = MakeSetup(state);
  for (auto _ : state) {
    rotorbeam::ModesResult modes = rotorbeam::SolveModes(s.model, s.q, kOmega, 10);
    if (!modes.ok) {
      state.SkipWithError(("modes failed: " + modes.message).c_str());
      break;
    }
    benchmark::DoNotOptimize(modes.modes.data());
  }
  SetCounters(state, s.model);
}

// A 40-speed Campbell sweep, 0 to 40 rad/s, 8 branches (docs/performance.md): per speed the
// equilibrium from the previous ones and the modes about it.
void BM_Campbell(benchmark::State& state) {
  const rotorbeam::Model model = MakeModel(static_cast<int>(state.range(0)));
  std::vector<double> omega(40);
  for (int k = 0; k < 40; ++k) omega[k] = kOmega * k / 39;
  for (auto _ : state) {
    const rotorbeam::CampbellResult r = rotorbeam::SolveCampbell(model, omega, 8);
    if (!r.ok) {
      state.SkipWithError(("campbell failed: " + r.message).c_str());
      break;
    }
    benchmark::DoNotOptimize(r.branches.data());
  }
  SetCounters(state, model);
}

// The articulated test blade (three hinges, a rigid body, structural damping) with a tip pulse.
// The articulated test blade(s) of `blades` x `elements` at 40 rad/s, on the hub support given,
// with a tip pulse just after the start.
rotorbeam::Model PulsedArticulatedRotor(int blades, int elements,
                                        std::vector<rotorbeam::SupportAxisSpec> support = {}) {
  rotorbeam::Case c = rotorbeam::testing::ArticulatedBladeCase(kOmega);
  c.rotor.blades = blades;
  c.blade.mesh.elements = elements;
  c.support = std::move(support);
  rotorbeam::ExternalLoad tip;  // a pulse at the tip
  tip.s = rotorbeam::BuildModel(c).axis_length;
  tip.force = Eigen::Vector3d(0, 50, 100);
  tip.time.type = rotorbeam::TimeFunction::Type::pulse;
  tip.time.start = 0.001;
  tip.time.duration = 0.005;
  c.blade.loads.push_back(tip);
  return rotorbeam::BuildModel(c);
}

// `steps` steps of 1 deg azimuth, timed; counters: steps and Newton iterations per step.
// Time / steps is the cost of a step (the start's equilibrium is included, ~2%).
void TimeSteps(benchmark::State& state, const rotorbeam::Model& model, int steps_per_run) {
  rotorbeam::SimulationOptions o;
  o.dt = 3.14159265 / 180 / kOmega;
  o.t_end = steps_per_run * o.dt;
  long steps = 0, iterations = 0;
  for (auto _ : state) {
    const rotorbeam::SimulationResult r =
        rotorbeam::Simulate(model, o, [](const rotorbeam::SimulationSample&) {});
    if (!r.ok) {
      state.SkipWithError(r.message.c_str());
      break;
    }
    steps += r.steps;
    iterations += r.iterations;
  }
  state.counters["steps"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kAvgIterations);
  state.counters["iterations_per_step"] = static_cast<double>(iterations) / std::max(1L, steps);
}

// Time integration of the articulated blade (three hinges, a rigid body, structural damping)
// at 40 rad/s, 1 deg azimuth steps, free vibration after a tip pulse: the cost of one blade
// step (residual evaluations, a factorization now and then), per step; 4 blades on a fixed
// hub cost 4 times that (each blade is its own system). Counter: Newton iterations per step.
void BM_SimulateStep(benchmark::State& state) {
  const rotorbeam::Model model = PulsedArticulatedRotor(1, static_cast<int>(state.range(0)));
  TimeSteps(state, model, 200);
  state.counters["model_elements"] = model.element_count();
  state.SetComplexityN(state.range(0));
}

// The same rotor of B blades of N elements on a hub support (x and y springs and masses):
// the blades and the support integrated as one system, the cost of one rotor step, to set
// beside B times BM_SimulateStep.
void BM_SimulateCoupledStep(benchmark::State& state) {
  TimeSteps(state,
            PulsedArticulatedRotor(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                                   {{rotorbeam::SupportDirection::x, 500.0, 2.0e6, 5.0e3},
                                    {rotorbeam::SupportDirection::y, 400.0, 1.5e6, 4.0e3}}),
            100);
}

// Building the modal model of one blade: equilibrium, linearization, the 10 lowest modes of
// (K, M), the projections and the output derivatives (central differences).
void BM_BuildModalModel(benchmark::State& state) {
  const rotorbeam::Model model = PulsedArticulatedRotor(1, static_cast<int>(state.range(0)));
  rotorbeam::ModalOptions mo;
  mo.modes = 10;
  for (auto _ : state) {
    const rotorbeam::ModalModel modal = rotorbeam::BuildModalModel(model, mo);
    if (!modal.ok) {
      state.SkipWithError(modal.message.c_str());
      break;
    }
    benchmark::DoNotOptimize(modal.blades.front().K.data());
  }
  state.counters["model_elements"] = model.element_count();
  state.SetComplexityN(state.range(0));
}

// One step of the modal model of BM_SimulateStep's blade (10 modes; the model built outside
// the timed loop), 3600 steps of 1 deg, every step an output (sink empty), per step.
void BM_SimulateModalStep(benchmark::State& state) {
  const rotorbeam::Model model = PulsedArticulatedRotor(1, static_cast<int>(state.range(0)));
  rotorbeam::ModalOptions mo;
  mo.modes = 10;
  const rotorbeam::ModalModel modal = rotorbeam::BuildModalModel(model, mo);
  if (!modal.ok) {
    state.SkipWithError(modal.message.c_str());
    return;
  }
  rotorbeam::SimulationOptions o;
  o.dt = 3.14159265 / 180 / kOmega;
  o.t_end = 3600 * o.dt;
  long steps = 0;
  for (auto _ : state) {
    const rotorbeam::SimulationResult r = rotorbeam::SimulateModal(
        model, modal, o, [](const rotorbeam::SimulationSample& s) { benchmark::DoNotOptimize(s); });
    steps += r.steps;
  }
  state.counters["s_per_step"] = benchmark::Counter(
      static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["model_elements"] = model.element_count();
}

void ElementCounts(benchmark::internal::Benchmark* b) {
  for (int n : {10, 20, 40, 80, 320}) b->Arg(n);
  b->ArgName("N");
}

}  // namespace

BENCHMARK(BM_AssembleTerms)->Apply(ElementCounts)->Unit(benchmark::kMicrosecond)->Complexity();
BENCHMARK(BM_AssembleArticulated)
    ->Apply(ElementCounts)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity();
BENCHMARK(BM_AssembleForceElements)->Arg(10)->Arg(40)->ArgName("N")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ResidualArticulated)
    ->Apply(ElementCounts)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity();
BENCHMARK(BM_Residual)->Apply(ElementCounts)->Unit(benchmark::kMicrosecond)->Complexity();
// 30-75 s per solve at N >= 80: one iteration each.
BENCHMARK(BM_Equilibrium)
    ->Apply(ElementCounts)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Complexity();
BENCHMARK(BM_FullStepNewton)->Apply(ElementCounts)->Unit(benchmark::kMillisecond)->Complexity();
BENCHMARK(BM_Modes)->Apply(ElementCounts)->Unit(benchmark::kMillisecond)->Complexity();
BENCHMARK(BM_Campbell)->Arg(10)->Arg(20)->Arg(40)->ArgName("N")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulateStep)->Arg(10)->Arg(20)->Arg(40)->Arg(80)->ArgName("N")
    ->Unit(benchmark::kMillisecond)->Complexity();
BENCHMARK(BM_SimulateCoupledStep)
    ->Args({1, 20})
    ->Args({2, 20})
    ->Args({4, 20})
    ->Args({4, 10})
    ->Args({4, 40})
    ->ArgNames({"B", "N"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildModalModel)->Arg(10)->Arg(20)->Arg(40)->Arg(80)->ArgName("N")
    ->Unit(benchmark::kMillisecond)->Complexity();
BENCHMARK(BM_SimulateModalStep)->Arg(10)->Arg(20)->Arg(40)->Arg(80)->ArgName("N")
    ->Unit(benchmark::kMillisecond);

// The rotor of cases/ground_resonance.yaml (articulated blades with lag dampers on x and y
// springs) with B blades of N elements, and blade B's damper off where `dissimilar`.
rotorbeam::Model GroundResonanceRotor(int blades, int elements, bool dissimilar) {
  rotorbeam::testing::UniformBeam b;
  b.length = 7.3152;
  b.I00 = 12.97;
  b.I20 = 0.02;
  b.I02 = 0.002;
  b.EA = 1.0e9;
  b.EI_flap = 3.0e5;
  b.EI_lag = 6.0e6;
  b.GJ = 1.5e5;
  b.elements = elements;
  rotorbeam::Case c = rotorbeam::testing::UniformBeamCase(b, 27.0);
  c.rotor.blades = blades;
  c.rotor.gravity = Eigen::Vector3d(0, 0, -9.81);
  c.root = {rotorbeam::testing::Offset(0.3048), rotorbeam::testing::Hinge(rotorbeam::HingeAxis::flap),
            rotorbeam::testing::Hinge(rotorbeam::HingeAxis::lag, 0.0, 6000.0)};
  c.support = {{rotorbeam::SupportDirection::x, 8026.6, 1.2405e6, 51078.7},
               {rotorbeam::SupportDirection::y, 3283.6, 1.2405e6, 25539.4}};
  if (dissimilar) {
    rotorbeam::Case off = c;
    off.root[2].damping = 0.0;
    c.blade_changes = {{blades - 1, {{"root[2].damping", "0.0"}}}};
    c.changed_blades = {off};
  }
  return rotorbeam::BuildModel(c);
}

// `rotorbeam stability` of that rotor over 10 speeds from 10 to 30 rad/s, M modes per blade:
// multiblade coordinates (F 0, identical blades) or Floquet theory (F 1, blade B's damper
// off), Floquet's speeds on T threads. Wall time per iteration / 10 is the cost of a speed;
// items/s the speeds per second.
void BM_Stability(benchmark::State& state) {
  const bool floquet = state.range(0) == 1;
  const rotorbeam::Model model = GroundResonanceRotor(static_cast<int>(state.range(1)),
                                                      static_cast<int>(state.range(2)), floquet);
  rotorbeam::StabilityOptions o;
  o.method = floquet ? rotorbeam::StabilityMethod::floquet : rotorbeam::StabilityMethod::mbc;
  o.modes = static_cast<int>(state.range(3));
  o.threads = static_cast<int>(state.range(4));
  std::vector<double> omega;
  for (int k = 0; k < 10; ++k) omega.push_back(10.0 + 20.0 * k / 9);
  for (auto _ : state) {
    const rotorbeam::StabilityResult r = rotorbeam::SolveStability(model, omega, o);
    if (r.any_failed()) {
      state.SkipWithError("a speed failed");
      break;
    }
    benchmark::DoNotOptimize(r.branches.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(omega.size()));
}
BENCHMARK(BM_Stability)
    ->Args({0, 4, 20, 10, 1})
    ->Args({0, 4, 20, 5, 1})
    ->Args({0, 4, 40, 10, 1})
    ->Args({0, 8, 20, 10, 1})
    ->Args({1, 4, 20, 10, 1})
    ->Args({1, 4, 20, 10, 2})
    ->Args({1, 4, 20, 5, 1})
    ->Args({1, 4, 40, 10, 1})
    ->Args({1, 3, 20, 10, 1})
    ->ArgNames({"F", "B", "N", "M", "T"})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
