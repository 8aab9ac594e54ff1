#include "rotorbeam/mbs/force_element.h"

#include <fmt/format.h>

#include <algorithm>

#include "rotorbeam/math/jet2.h"
#include "rotorbeam/mbs/input_error.h"

namespace rotorbeam {
namespace {

using Pair = Jet2<2>;  // derivatives in two directions: a gradient pair and one Hessian entry

// The step whose frame a marker is fixed in: its root step, the last (the floating frame)
// for the blade, -1 (the hub frame) for the hub.
int FrameStep(const RootChain& chain, const Marker& m) {
  return m.on_blade() ? static_cast<int>(chain.steps.size()) - 1 : m.root_step;
}

// The marker's point and frame from the pose of the frame it is fixed in (FrameStep), at the
// variables x; `q` the index in x of its element's first DOF (blade markers). The frame's
// scalar F is double where it is a constant of the pass: products with it then cost a
// scaling each. Without `oriented` (a spring_damper needs the point alone) a blade marker's
// frame is left out: its section's rotation turns the offset vector alone.
template <typename T, typename F>
FramePose<T> Place(const FramePose<F>& frame, const Marker& m, const T* x, int q, bool oriented) {
  if (!m.on_blade()) {
    return {Mat3<T>(frame.R.template cast<T>()),
            Vec3<T>((frame.p + frame.R * m.point).template cast<T>())};
  }
  const Eigen::Map<const Vec16<T>> qe(x + q);
  const Eigen::Matrix<T, 6, 1> r = m.S * qe;
  const Vec3<T> theta = r.template tail<3>();
  Mat3<T> R = frame.R.template cast<T>();
  Vec3<T> c;
  if (oriented) {
    const Mat3<T> Rs = RotationFromVector<T>(theta) * m.R_0;
    c = Rs * m.c;
    R = frame.R * Rs;
  } else {
    c = RotateByVector<T>(theta, Vec3<T>((m.R_0 * m.c).template cast<T>()));
  }
  const Vec3<T> u = r.template head<3>() + c + m.X.cast<T>();
  return {R, Vec3<T>(frame.p.template cast<T>() + frame.R * u)};
}

// The marker's pose at the variables x; `frame`, where given, the pose of its frame already
// computed: a pass that differentiates by element DOFs alone leaves it constant.
template <typename T>
FramePose<T> MarkerPose(const RootChain& chain, const Marker& m, const std::vector<T>& beta,
                        const T* x, int q, const FramePose<double>* frame, bool oriented) {
  if (frame != nullptr) return Place<T, double>(*frame, m, x, q, oriented);
  return Place<T, T>(PoseAfterStep<T>(chain, FrameStep(chain, m), beta), m, x, q, oriented);
}

// e of the element (the header's definitions) at the variables x into e[0..), its size
// returned; `frames`, where given, the poses of the markers' frames (from, to).
template <typename T>
int Deflection(const RootChain& chain, const ForceElement& f, const T* x, T* e,
               const FramePose<double>* frames = nullptr) {
  std::vector<T> beta(chain.hinges.size(), T(0.0));
  for (int j = 0; j < f.hinges; ++j) beta[j] = x[j];
  const int q_from = f.hinges, q_to = f.hinges + (f.from.on_blade() ? kElementDofs : 0);
  const bool oriented = f.type == ForceElementSpec::Type::bushing;
  const FramePose<T> a = MarkerPose<T>(chain, f.from, beta, x, q_from, frames, oriented);
  const FramePose<T> b =
      MarkerPose<T>(chain, f.to, beta, x, q_to, frames ? frames + 1 : nullptr, oriented);
  const Vec3<T> d = b.p - a.p;
  using std::sqrt;
  if (f.type == ForceElementSpec::Type::spring_damper) {
    e[0] = sqrt(d.squaredNorm()) - T(f.free_length);
    return 1;
  }
  const Vec3<T> t = a.R.transpose() * d - f.d_0.cast<T>();
  const Vec3<T> theta =
      RotationVectorOfAnyAngle<T>(Mat3<T>(a.R.transpose() * b.R * f.R_0.transpose().cast<T>()));
  for (int k = 0; k < 3; ++k) {
    e[k] = t(k);
    e[3 + k] = theta(k);
  }
  return 6;
}

struct Derivatives {
  Eigen::VectorXd e;
  Eigen::MatrixXd G;               // de/dx, size(e) x variables
  std::vector<Eigen::MatrixXd> H;  // Hessian of each e_k (with `hessians`)
};

// One pass per pair i <= j of the variables, seeded x_i in direction 0 and x_j in direction 1:
// its e_k.g(0) is de_k/dx_i and its e_k.h(0, 1) the Hessian entry (i, j). Without Hessians
// the passes i = j alone. Where neither is a hinge angle (a blade marker's element DOFs, most
// of the pairs), the markers' frames are constants, computed once.
Derivatives Differentiate(const RootChain& chain, const ForceElement& f, const Eigen::VectorXd& x,
                          bool hessians) {
  const int n = f.variable_count();
  double values[6];
  const int m = Deflection<double>(chain, f, x.data(), values);
  Derivatives out;
  out.e = Eigen::Map<const Eigen::VectorXd>(values, m);
  out.G.resize(m, n);
  if (hessians) out.H.assign(m, Eigen::MatrixXd(n, n));
  std::vector<double> beta(chain.hinges.size(), 0.0);
  for (int j = 0; j < f.hinges; ++j) beta[j] = x(j);
  const FramePose<double> frames[2] = {PoseAfterStep<double>(chain, FrameStep(chain, f.from), beta),
                                       PoseAfterStep<double>(chain, FrameStep(chain, f.to), beta)};
  Pair e[6];
  std::vector<Pair> v(x.data(), x.data() + n);
  for (int i = 0; i < n; ++i) {
    for (int j = i; j < (hessians ? n : i + 1); ++j) {
      v[i].g(0) = 1;
      v[j].g(1) += 1;
      Deflection<Pair>(chain, f, v.data(), e, i >= f.hinges ? frames : nullptr);
      for (int k = 0; k < m; ++k) {
        if (j == i) out.G(k, i) = e[k].g(0);
        if (!hessians) continue;
        out.H[k](i, j) = e[k].h(0, 1);
        out.H[k](j, i) = e[k].h(0, 1);
      }
      v[i].g.setZero();
      v[j].g.setZero();
    }
  }
  return out;
}

}  // namespace

int HingesMoving(const RootChain& chain, MarkerSpec::Body body, int root_step) {
  return body == MarkerSpec::Body::blade ? chain.hinge_count() : HingesUpTo(chain, root_step);
}

bool MarkersMoveApart(const RootChain& chain, const MarkerSpec& a, const MarkerSpec& b) {
  // the blade's elasticity moves its sections
  if (a.body == MarkerSpec::Body::blade || b.body == MarkerSpec::Body::blade) return true;
  return HingesMoving(chain, a.body, a.root_step) != HingesMoving(chain, b.body, b.root_step);
}

ForceElement MakeForceElement(const ForceElementSpec& spec, const RootChain& chain,
                              const Marker& from, const Marker& to, const std::string& source) {
  ForceElement f;
  f.type = spec.type;
  f.name = spec.name;
  f.key_path = spec.key_path;
  f.from = from;
  f.to = to;
  f.hinges = std::max(HingesMoving(chain, from.body, from.root_step),
                      HingesMoving(chain, to.body, to.root_step));
  f.elastic = ForceLaw(spec.elastic);
  f.damping = ForceLaw(spec.damping);
  f.stiffness = spec.stiffness;
  f.damping6 = spec.damping6;
  const std::vector<double> zero(chain.hinges.size(), 0.0);
  const Eigen::VectorXd x = Eigen::VectorXd::Zero(f.variable_count());
  const FramePose<double> a =
      MarkerPose<double>(chain, from, zero, x.data(), f.hinges, nullptr, true);
  const FramePose<double> b = MarkerPose<double>(
      chain, to, zero, x.data(), f.hinges + (from.on_blade() ? kElementDofs : 0), nullptr, true);
  const Eigen::Vector3d d = b.p - a.p;
  if (spec.type == ForceElementSpec::Type::spring_damper && !(d.norm() > 1e-9)) {
    throw InputError(source, spec.key_path + ".to",
                     fmt::format("expected markers apart with every hinge at zero and the blade "
                                 "undeformed: a spring_damper acts along the line between them, "
                                 "but they are {:.3g} m apart",
                                 d.norm()));
  }
  f.free_length = spec.free_length_reference ? d.norm() : spec.free_length;
  f.d_0 = a.R.transpose() * d;
  f.R_0 = a.R.transpose() * b.R;
  return f;
}

ForceElementLoads EvaluateForceElement(const RootChain& chain, const ForceElement& f,
                                       const Eigen::VectorXd& x, const Eigen::VectorXd& x_d,
                                       bool jacobians) {
  const int n = f.variable_count();
  const Derivatives d = Differentiate(chain, f, x, jacobians);
  ForceElementLoads out;
  out.e = d.e;
  out.e_rate = d.G * x_d;
  const int m = static_cast<int>(d.e.size());
  Eigen::VectorXd slope_e(m), slope_rate(m);  // the diagonal d sigma/de, d sigma/de'
  out.sigma.resize(m);
  if (f.type == ForceElementSpec::Type::spring_damper) {
    out.sigma(0) = f.elastic.Force(d.e(0)) + f.damping.Force(out.e_rate(0));
    slope_e(0) = f.elastic.Slope(d.e(0));
    slope_rate(0) = f.damping.Slope(out.e_rate(0));
  } else {
    slope_e = f.stiffness;
    slope_rate = f.damping6;
    out.sigma = f.stiffness.cwiseProduct(d.e) + f.damping6.cwiseProduct(out.e_rate);
  }
  out.Q = d.G.transpose() * out.sigma;
  if (!jacobians) return out;
  Eigen::MatrixXd E(m, n);
  for (int k = 0; k < m; ++k) E.row(k) = (d.H[k] * x_d).transpose();
  out.K = d.G.transpose() * (slope_e.asDiagonal() * d.G + slope_rate.asDiagonal() * E);
  for (int k = 0; k < m; ++k) out.K += out.sigma(k) * d.H[k];
  out.D = d.G.transpose() * slope_rate.asDiagonal() * d.G;
  return out;
}

double ForceElementEnergy(const RootChain& chain, const ForceElement& f,
                          const Eigen::VectorXd& x) {
  double e[6];
  const int m = Deflection<double>(chain, f, x.data(), e);
  if (f.type == ForceElementSpec::Type::spring_damper) return f.elastic.Energy(e[0]);
  double sum = 0.0;
  for (int k = 0; k < m; ++k) sum += 0.5 * f.stiffness(k) * e[k] * e[k];
  return sum;
}

}  // namespace rotorbeam
