#include "rotorbeam/analysis/equilibrium_summary.h"

#include <cmath>
#include <numbers>

namespace rotorbeam {

double WrapAngleDeg(double angle_rad) {
  // std::remainder gives [-pi, pi]; the one angle of two names is reported as +180.
  const double a = std::remainder(angle_rad, 2 * std::numbers::pi);
  return (a == -std::numbers::pi ? std::numbers::pi : a) * 180.0 / std::numbers::pi;
}

EquilibriumSummary Summarize(const Model& model, const EquilibriumResult& eq) {
  EquilibriumSummary s;
  s.omega = eq.omega;
  s.converged = eq.converged;
  s.iterations = eq.iterations;
  s.residual = eq.residual;
  s.tip_displacement = TipDisplacement(model, eq.q);
  s.tip_elastic_twist_deg = TipElasticTwist(model, eq.q) * 180.0 / std::numbers::pi;
  s.root_loads = CalcRootLoads(model, eq.q, SteadyDrive(model, eq.omega));
  for (int j = 0; j < model.hinge_count(); ++j) {
    s.hinges_deg[model.chain.hinges[j].name + "_deg"] = WrapAngleDeg(eq.q(model.HingeIndex(j)));
  }
  for (const ForceElement& f : model.force_elements) {
    const Eigen::VectorXd x = ForceElementVariables(model, ForceElementDofs(f), eq.q);
    const ForceElementLoads l =
        EvaluateForceElement(model.chain, f, x, Eigen::VectorXd::Zero(x.size()), false);
    s.force_elements.push_back({f.name, f.type, l.e, l.sigma});
  }
  if (eq.q.size() == model.extended_dofs()) {  // on a support (SolveReportedEquilibrium)
    for (int k = 0; k < model.support_count(); ++k) {
      const SupportDirection d = model.support[k].direction;
      s.support.emplace_back(SupportCoordinateName(d),
                             eq.q(model.SupportIndex(k)) * SupportCoordinateFactor(d));
    }
  }
  return s;
}

}  // namespace rotorbeam
