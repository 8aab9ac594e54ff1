#include "rotorbeam/analysis/sweep.h"

#include <fmt/format.h>
#include <numbers>

#include "rotorbeam/mbs/input_error.h"
#include "rotorbeam/mbs/model.h"

namespace rotorbeam {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

void SetPitch(Case* c, const PitchInput& p, double pitch_deg) {
  RootStep& s = c->root[p.step];
  (p.hinge ? s.neutral_deg : s.angle_deg) = pitch_deg;
}

}  // namespace

const char* ToString(SweepParameter p) {
  return p == SweepParameter::pitch ? "pitch_deg" : "omega_rad_s";
}

std::string PitchInput::Describe() const {
  return fmt::format("root[{}] {}", step,
                     hinge ? "pitch hinge neutral_deg" : "rotate: pitch angle_deg");
}

PitchInput FindPitchInput(const Case& c) {
  std::optional<size_t> hinge, rotate;
  for (size_t i = 0; i < c.root.size(); ++i) {
    const RootStep& s = c.root[i];
    if (!hinge && s.kind == RootStep::Kind::hinge && s.hinge == HingeAxis::pitch) hinge = i;
    if (!rotate && s.kind == RootStep::Kind::rotate && s.rotate == RotateAxis::pitch) rotate = i;
  }
  PitchInput p;
  if (hinge) {
    p.step = *hinge;
    p.hinge = true;
    if (!(c.root[p.step].stiffness > 0)) {
      throw InputError(c.source, fmt::format("root[{}].stiffness", p.step),
                       "a pitch sweep sets the pitch hinge spring's neutral_deg, which a hinge "
                       "without a spring does not hold: give the pitch hinge a stiffness "
                       "(the pitch link's)");
    }
    p.hinge_index = 0;  // the model's hinges are the chain's, in order
    for (size_t i = 0; i < p.step; ++i) p.hinge_index += c.root[i].kind == RootStep::Kind::hinge;
  } else if (rotate) {
    p.step = *rotate;
  } else {
    throw InputError(c.source, "root",
                     "the case has no pitch to sweep: its root chain has neither a pitch hinge "
                     "with a spring (the sweep sets its neutral_deg) nor a `rotate: pitch` (the "
                     "sweep sets its angle_deg)");
  }
  return p;
}

SweepResult SolveSweep(Case c, const SweepRequest& request, const SweepPointFn& after_point) {
  const bool pitch = request.parameter == SweepParameter::pitch;
  SweepResult run;
  run.parameter = request.parameter;
  run.requested = request.values.size();
  run.shape_functions = c.model.shape_functions;
  if (pitch) run.pitch_input = FindPitchInput(c);
  std::optional<Model> model;  // a speed sweep keeps one model; a pitch sweep rebuilds it
  Eigen::VectorXd q_last;      // the last converged point: the next one's start
  double value_last = 0;
  for (double v : request.values) {
    if (pitch) {
      SetPitch(&c, *run.pitch_input, v);
      model.reset();
    }
    if (!model) model.emplace(BuildModel(c));
    const Model& m = *model;
    if (run.hinge_names.empty()) {
      for (int j = 0; j < m.hinge_count(); ++j)
        run.hinge_names.push_back(m.chain.hinges[j].name + "_deg");
    }
    const double omega = pitch ? c.rotor.omega : v;
    Eigen::VectorXd start = q_last;
    // The control input turns the whole blade on the pitch link: predict the pitch hinge's
    // angle to move with it.
    if (q_last.size() && pitch && run.pitch_input->hinge)
      start(m.HingeIndex(run.pitch_input->hinge_index)) += (v - value_last) * kDeg;
    SweepPoint pt;
    pt.value = v;
    pt.eq = SolveEquilibrium(m, omega, request.equilibrium, q_last.size() ? &start : nullptr);
    if (pt.eq.converged) {
      q_last = pt.eq.q;
      value_last = v;
      pt.summary = Summarize(m, pt.eq);
      if (request.mode_count > 0) {
        pt.modes = SolveModes(m, pt.eq.q, omega, request.mode_count);
        if (!pt.modes->ok) pt.failure = "modes: " + pt.modes->message;
      }
    } else {
      pt.failure = pt.eq.message;
    }
    if (!pt.failure.empty()) ++run.failed;
    run.points.push_back(std::move(pt));
    if (after_point && !after_point(run.points.back())) break;
  }
  return run;
}

}  // namespace rotorbeam
