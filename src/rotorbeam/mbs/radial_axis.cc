#include "rotorbeam/mbs/radial_axis.h"


#include "rotorbeam/mbs/root_chain.h"

namespace rotorbeam {

std::size_t RadialAxis::FirstTurnBack() const {
  for (std::size_t k = 1; k < r.size(); ++k) {
    if (!(r[k] > r[k - 1])) return k;
  }
  return 0;
}

double RadialAxis::ArcLength(double radius) const {
  // The segment holding `radius`; the first and the last extend beyond the ends.
  std::size_t k = 0;
  while (k + 2 < r.size() && radius > r[k + 1]) ++k;
  return s[k] + (radius - r[k]) / (r[k + 1] - r[k]) * (s[k + 1] - s[k]);
}

RadialAxis MakeRadialAxis(const std::vector<RootStep>& root, const std::vector<AxisPoint>& axis) {
  const ZeroAnglePose pose = PoseAtZeroAngles(MakeRootChain(root));
  RadialAxis out;
  double s = 0.0;
  for (std::size_t i = 0; i < axis.size(); ++i) {
    // Summed as the model's polyline sums it, so that s at the tip is its axis length exactly.
    if (i > 0) s += (axis[i].position - axis[i - 1].position).norm();
    out.s.push_back(s);
    out.r.push_back((pose.p + pose.R * axis[i].position).x());
  }
  return out;
}

}  // namespace rotorbeam
