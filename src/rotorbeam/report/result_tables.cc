#include "rotorbeam/report/result_tables.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <vector>

#include "rotorbeam/mbs/root_chain.h"

namespace rotorbeam {

std::string CampbellCsv(const CampbellResult& c) {
  std::string out = "omega_rad_s";
  for (const CampbellBranch& b : c.branches)
    out += fmt::format(",{0}_hz,{0}_per_rev,{0}_damping_ratio", b.label);
  out += "\n";
  for (size_t k = 0; k < c.omega.size(); ++k) {
    out += fmt::format("{:.10g}", c.omega[k]);
    for (const CampbellBranch& b : c.branches) {
      const double f = b.frequency_hz[k], per_rev = b.frequency_per_rev[k];
      out += std::isnan(per_rev) ? fmt::format(",{:.10g},", f)
                                 : fmt::format(",{:.10g},{:.10g}", f, per_rev);
      out += fmt::format(",{:.6g}", b.damping_ratio[k]);
    }
    out += "\n";
  }
  return out;
}

std::string StabilityCsv(const StabilityResult& s) {
  std::string out = "omega_rad_s,label,frequency_hz,damping_ratio,real_part_1_s\n";
  for (size_t k = 0; k < s.omega.size(); ++k)
    for (const StabilityBranch& b : s.branches) {
      if (std::isnan(b.frequency_hz[k])) continue;
      out += fmt::format("{:.10g},{},{:.10g},{:.6g},{:.10g}\n", s.omega[k], b.label,
                         b.frequency_hz[k], b.damping_ratio[k], b.real_part[k]);
    }
  return out;
}

std::string ModeShapesCsv(const Model& model, const ModesResult& modes) {
  std::string out =
      "mode,blade,multiplicity,frequency_hz,damping_ratio,type,rigid,generalized_mass,s_m,"
      "u_axial,u_lag,u_flap,rot_torsion,rot_lag,rot_flap\n";
  int number = 0;
  for (const Mode& m : modes.modes) {
    ++number;
    if (m.multiplicity == 0) continue;  // another blade's copy of a mode listed already
    for (int i = 0; i <= model.element_count(); ++i) {
      // The node's motion (hinges included, real part of the normalized shape) along the
      // span basis of the element outboard of it (the last element's at the tip); the
      // rotations as the slopes of the flap and lag translations: rot_flap = d(u_flap)/ds
      // is the rotation about -lag, rot_lag = d(u_lag)/ds the rotation about flap.
      // blade b's modes are in its own floating frame (its root chain may differ)
      const SpanBasis b =
          SpanBasisAt(model.BladeModel(m.blade), std::min(i, model.element_count() - 1));
      const Eigen::Vector3d t = m.nodes.row(i).head<3>().transpose().real();
      const Eigen::Vector3d r = m.nodes.row(i).tail<3>().transpose().real();
      out += fmt::format(
          "{},{},{},{:.8g},{:.6g},{},{},{:.6g},{:.8g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n",
          number, m.blade + 1, m.multiplicity, m.frequency_hz, m.damping_ratio, ToString(m.type),
          m.rigid ? 1 : 0, m.generalized_mass, model.node_s[i], b.axial.dot(t), b.lag.dot(t),
          b.flap.dot(t), b.axial.dot(r), b.flap.dot(r), -b.lag.dot(r));
    }
  }
  return out;
}

std::string DeflectionCsv(const Model& model, const Eigen::VectorXd& q) {
  const int nh = model.hinge_count();
  std::vector<double> beta(nh), zero(nh, 0.0);
  for (int j = 0; j < nh; ++j) beta[j] = q(model.HingeIndex(j));
  const ChainFrame<double> rest = EvaluateChain<double>(model.chain, {}, zero, zero, zero).ffr;
  const ChainFrame<double> now = EvaluateChain<double>(model.chain, {}, beta, zero, zero).ffr;
  std::string out =
      "s_m,x0_m,y0_m,z0_m,x_m,y_m,z_m,u_x,u_y,u_z,rot_x,rot_y,rot_z,elastic_twist_deg\n";
  for (int i = 0; i <= model.element_count(); ++i) {
    const int e = std::min(i, model.element_count() - 1);
    const Eigen::Vector3d X =
        i < model.element_count() ? model.elements[i].X_A : model.elements.back().X_B;
    Eigen::Vector3d u = Eigen::Vector3d::Zero(), theta = Eigen::Vector3d::Zero();
    if (i > 0) {  // the root node is clamped to the floating frame
      const int o = Model::NodeOffset(i) - kNodeDofs;
      u = q.segment<3>(o);
      theta = q.segment<3>(o + 3);
    }
    const Eigen::Vector3d x0 = rest.p + rest.R * X, x = now.p + now.R * (X + u);
    const double twist = model.elements[e].E.col(0).dot(theta) * 180.0 / std::numbers::pi;
    out += fmt::format(
        "{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},"
        "{:.6g}\n",
        model.node_s[i], x0(0), x0(1), x0(2), x(0), x(1), x(2), u(0), u(1), u(2), theta(0),
        theta(1), theta(2), twist);
  }
  return out;
}

}  // namespace rotorbeam
