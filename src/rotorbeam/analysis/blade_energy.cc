#include "rotorbeam/analysis/blade_energy.h"

#include "rotorbeam/beam/strain_energy.h"
#include "rotorbeam/ffr/section_moments.h"

namespace rotorbeam {
namespace {

// Kinetic energy of a section (per length, or a point mass) moving with its reference
// point's velocity V and angular velocity W: (I00 |V|^2 + 2 V . (W x s1) + W^T J2 W) / 2.
double SectionKinetic(double I00, const SectionMomentsFFR<double>& sm, const Eigen::Vector3d& V,
                      const Eigen::Vector3d& W) {
  return 0.5 * (I00 * V.squaredNorm() + 2 * V.dot(W.cross(sm.s1)) + W.dot(sm.J2 * W));
}

}  // namespace

BladeEnergy CalcBladeEnergy(const Model& model, const Eigen::VectorXd& z, const Eigen::VectorXd& zd,
                            const BladeDrive& drive) {
  // The joint variables: hinge angles, and the support's coordinates if z has them.
  const int nf = model.flexible_dofs(), nh = model.hinge_count();
  const int nj = static_cast<int>(z.size()) - nf;
  std::vector<double> beta(nj), beta_d(nj), zero(nj, 0.0);
  for (int j = 0; j < nj; ++j) {
    beta[j] = z(nf + j);
    beta_d[j] = zd(nf + j);
  }
  std::vector<double> hinge_rates = zero, support_rates = zero;
  for (int j = 0; j < nj; ++j) (j < nh ? hinge_rates : support_rates)[j] = beta_d[j];
  const HubMotion hub{drive.omega, 0.0, drive.azimuth, drive.load_factor * model.rotor.gravity};
  HubMotion still = hub;
  still.omega = 0;
  // absolute; relative to the hub frame (hub still, support at rest); transport: the hub
  // frame's motion (spin and support) with the hinges and the blade frozen
  const ChainState<double> abs = EvaluateChain<double>(model.chain, hub, beta, beta_d, zero);
  const ChainState<double> rel = EvaluateChain<double>(model.chain, still, beta, hinge_rates, zero);
  const ChainState<double> tra = EvaluateChain<double>(model.chain, hub, beta, support_rates, zero);
  const Eigen::Vector3d p_F = abs.ffr.R.transpose() * abs.ffr.p;  // FFR origin, FFR components

  BladeEnergy E;
  const Eigen::VectorXd q = ExpandToFull(model, z), qd = ExpandToFull(model, zd);
  for (int e = 0; e < model.element_count(); ++e) {
    const BeamElement& el = model.elements[e];
    const Vector16d qe = q.segment<kElementDofs>(Model::ElementOffset(e));
    const Vector16d qde = qd.segment<kElementDofs>(Model::ElementOffset(e));
    E.strain += StrainEnergy(el, qe, model.options.geometric_stiffness);
    auto add = [&](const SectionPoint& p, double w) {
      const Eigen::Matrix<double, 6, 1> r = p.S * qe, v = p.S * qde;
      const Eigen::Vector3d u = p.X + r.head<3>(), du = v.head<3>(), wf = v.tail<3>();
      const SectionMomentsFFR<double> sm =
          RotateSectionMoments<double>(p, Eigen::Vector3d(r.tail<3>()));
      const auto kinetic = [&](const ChainFrame<double>& f, bool flexible) {
        const Eigen::Vector3d V = f.v + f.omega.cross(u) + (flexible ? du : Eigen::Vector3d::Zero());
        const Eigen::Vector3d W = f.omega + (flexible ? wf : Eigen::Vector3d::Zero());
        return w * SectionKinetic(p.I00, sm, V, W);
      };
      E.kinetic += kinetic(abs.ffr, true);
      E.kinetic_relative += kinetic(rel.ffr, true);
      E.transport += kinetic(tra.ffr, false);
      E.gravity -= w * (p.I00 * abs.ffr.g.dot(p_F + u) + abs.ffr.g.dot(sm.s1));
    };
    for (const SectionPoint& p : el.points) add(p, p.weight);
    for (const SectionPoint& p : el.lumped) add(p, 1.0);
  }
  for (size_t k = 0; k < model.chain.bodies.size(); ++k) {
    const RigidBodySpec& b = model.chain.bodies[k].spec;
    const auto kinetic = [&](const ChainFrame<double>& f) {
      const Eigen::Vector3d v = f.v + f.omega.cross(b.cg);
      return 0.5 * (b.mass * v.squaredNorm() + f.omega.dot(b.inertia * f.omega));
    };
    const ChainFrame<double>& f = abs.bodies[k];
    E.kinetic += kinetic(f);
    E.kinetic_relative += kinetic(rel.bodies[k]);
    E.transport += kinetic(tra.bodies[k]);
    E.gravity -= b.mass * f.g.dot(f.R.transpose() * f.p + b.cg);
  }
  // The support's translation lifts the whole blade and chain: -m g . x_hub.
  double mass = model.blade_mass;
  for (const ChainBody& b : model.chain.bodies) mass += b.spec.mass;
  E.gravity -= mass * hub.g_inertial.dot(abs.hub_position);
  for (int j = 0; j < nh; ++j) {
    const ChainHinge& h = model.chain.hinges[j];
    E.springs += 0.5 * h.stiffness * (beta[j] - h.neutral) * (beta[j] - h.neutral);
  }
  for (const ForceElement& f : model.force_elements) {
    E.springs +=
        ForceElementEnergy(model.chain, f, ForceElementVariables(model, ForceElementDofs(f), z));
  }
  return E;
}

}  // namespace rotorbeam
