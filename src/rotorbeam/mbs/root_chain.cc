#include "rotorbeam/mbs/root_chain.h"

#include <fmt/format.h>
#include <numbers>

namespace rotorbeam {

RootChain MakeRootChain(const std::vector<RootStep>& root,
                        const std::vector<SupportAxisSpec>& support) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  RootChain chain;
  for (const SupportAxisSpec& a : support) chain.support.push_back(a.direction);
  int count[3] = {0, 0, 0};
  for (size_t i = 0; i < root.size(); ++i) {
    const RootStep& step = root[i];
    const std::string path = "root[" + std::to_string(i) + "]";
    RootChain::Step s;
    switch (step.kind) {
      case RootStep::Kind::offset:
        s.kind = RootChain::Step::Kind::offset;
        s.offset = step.offset;
        break;
      case RootStep::Kind::rotate: {
        const double a = step.angle_deg * kDeg;
        // docs/case-file.md signs: pitch LE up about +x; cone tip up = about -y; sweep tip aft = about -z
        s.kind = RootChain::Step::Kind::rotate;
        s.rotation = step.rotate == RotateAxis::pitch  ? RotX(a)
                     : step.rotate == RotateAxis::cone ? RotY(-a)
                                                       : RotZ(-a);
        break;
      }
      case RootStep::Kind::hinge: {
        // The same signs as the rigid rotations: flap tip up (-y), lag tip aft (-z), pitch
        // leading edge up (+x).
        const int k = static_cast<int>(step.hinge);
        ChainHinge h;
        h.name = NameOf(step.hinge);
        if (++count[k] > 1) h.name = fmt::format("{}_{}", NameOf(step.hinge), count[k]);
        h.key_path = path;
        h.axis = step.hinge == HingeAxis::flap  ? Eigen::Vector3d(0, -1, 0)
                 : step.hinge == HingeAxis::lag ? Eigen::Vector3d(0, 0, -1)
                                                : Eigen::Vector3d(1, 0, 0);
        h.stiffness = step.stiffness;
        h.damping = step.damping;
        h.neutral = step.neutral_deg * kDeg;
        s.kind = RootChain::Step::Kind::hinge;
        s.index = chain.hinge_count();
        chain.hinges.push_back(h);
        break;
      }
      case RootStep::Kind::rigid_body:
        s.kind = RootChain::Step::Kind::body;
        s.index = static_cast<int>(chain.bodies.size());
        chain.bodies.push_back({step.rigid_body, path});
        break;
    }
    chain.steps.push_back(s);
  }
  return chain;
}

int HingesUpTo(const RootChain& chain, int step) {
  int count = 0;
  for (int i = 0; i <= step; ++i) count += chain.steps[i].kind == RootChain::Step::Kind::hinge;
  return count;
}

ZeroAnglePose PoseAtZeroAngles(const RootChain& chain) {
  const std::vector<double> zero(chain.hinges.size(), 0.0);
  const ChainState<double> state = EvaluateChain<double>(chain, {}, zero, zero, zero);
  return {state.ffr.R, state.ffr.p};
}

}  // namespace rotorbeam
