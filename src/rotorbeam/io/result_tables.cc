#include "rotorbeam/io/result_tables.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace rotorbeam {

std::string CampbellCsv(const CampbellResult& c) {
  std::string out = "omega_rad_s";
  for (const CampbellBranch& b : c.branches)
    out += fmt::format(",{0}_hz,{0}_per_rev,{0}_damping_ratio", b.label);
  out += "\n";
  for (size_t k = 0; k < c.omega.size(); ++k) {
    const double rev_hz = std::abs(c.omega[k]) / (2 * std::numbers::pi);
    out += fmt::format("{:.10g}", c.omega[k]);
    for (const CampbellBranch& b : c.branches) {
      const double f = b.frequency_hz[k];
      out += rev_hz > 0 ? fmt::format(",{:.10g},{:.10g}", f, f / rev_hz)
                        : fmt::format(",{:.10g},", f);
      out += fmt::format(",{:.6g}", b.damping_ratio[k]);
    }
    out += "\n";
  }
  return out;
}

std::string ModeShapesCsv(const Model& model, const ModesResult& modes) {
  std::string out =
      "mode,frequency_hz,type,s_m,u_axial,u_lag,u_flap,rot_torsion,rot_lag,rot_flap\n";
  for (size_t k = 0; k < modes.modes.size(); ++k) {
    const Mode& m = modes.modes[k];
    for (int i = 0; i <= model.element_count(); ++i) {
      const SpanBasis b = SpanBasisAt(model, std::min(i, model.element_count() - 1));
      Eigen::Vector3d t = Eigen::Vector3d::Zero(), r = Eigen::Vector3d::Zero();
      if (i > 0) {  // the root node is clamped
        const int o = Model::NodeOffset(i) - kNodeDofs;
        t = m.shape.segment<3>(o).real();
        r = m.shape.segment<3>(o + 3).real();
      }
      out += fmt::format("{},{:.8g},{},{:.8g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", k + 1,
                         m.frequency_hz, ToString(m.type), model.node_s[i], b.axial.dot(t), b.lag.dot(t),
                         b.flap.dot(t), b.axial.dot(r), b.lag.dot(r), b.flap.dot(r));
    }
  }
  return out;
}

}  // namespace rotorbeam
