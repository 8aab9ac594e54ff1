#include "rotorbeam/analysis/equilibrium_summary.h"

#include <numbers>

namespace rotorbeam {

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
    s.hinges_deg[model.chain.hinges[j].name + "_deg"] =
        eq.q(model.HingeIndex(j)) * 180.0 / std::numbers::pi;
  }
  return s;
}

}  // namespace rotorbeam
