#include "rotorbeam/mbs/force_element.h"

#include <algorithm>

#include "rotorbeam/math/jet2.h"

namespace rotorbeam {
namespace {

using Pair = Jet2<2>;  // derivatives in two directions: a gradient pair and one Hessian entry

template <typename T>
Vec3<T> MarkerPoint(const FramePose<T>& f, const MarkerSpec& m) {
  return f.p + f.R * m.point.cast<T>();
}

// e of the element (the header's definitions) into e[0..), its size returned.
template <typename T>
int Deflection(const RootChain& chain, const ForceElement& f, const std::vector<T>& beta, T* e) {
  const FramePose<T> a = PoseAfterStep<T>(chain, f.from.root_step, beta);
  const FramePose<T> b = PoseAfterStep<T>(chain, f.to.root_step, beta);
  const Vec3<T> d = MarkerPoint(b, f.to) - MarkerPoint(a, f.from);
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
  Eigen::MatrixXd G;               // de/dbeta, size(e) x hinges
  std::vector<Eigen::MatrixXd> H;  // Hessian of each e_k (with `hessians`)
};

// One pass per pair i <= j of the element's hinges, seeded beta_i in direction 0 and beta_j in
// direction 1: its e_k.g(0) is de_k/dbeta_i and its e_k.h(0, 1) the Hessian entry (i, j).
// Without Hessians the passes i = j alone.
Derivatives Differentiate(const RootChain& chain, const ForceElement& f,
                          const std::vector<double>& beta, bool hessians) {
  const int nu = f.hinges;
  double values[6];
  const int m = Deflection<double>(chain, f, beta, values);
  Derivatives out;
  out.e = Eigen::Map<const Eigen::VectorXd>(values, m);
  out.G.resize(m, nu);
  if (hessians) out.H.assign(m, Eigen::MatrixXd(nu, nu));
  Pair e[6];
  std::vector<Pair> b(beta.begin(), beta.end());
  for (int i = 0; i < nu; ++i) {
    for (int j = i; j < (hessians ? nu : i + 1); ++j) {
      b[i].g(0) = 1;
      b[j].g(1) += 1;
      Deflection<Pair>(chain, f, b, e);
      for (int k = 0; k < m; ++k) {
        if (j == i) out.G(k, i) = e[k].g(0);
        if (!hessians) continue;
        out.H[k](i, j) = e[k].h(0, 1);
        out.H[k](j, i) = e[k].h(0, 1);
      }
      b[i].g.setZero();
      b[j].g.setZero();
    }
  }
  return out;
}

}  // namespace

ForceElement MakeForceElement(const ForceElementSpec& spec, const RootChain& chain) {
  ForceElement f;
  f.type = spec.type;
  f.name = spec.name;
  f.key_path = spec.key_path;
  f.from = spec.from;
  f.to = spec.to;
  f.hinges = std::max(HingesUpTo(chain, spec.from.root_step), HingesUpTo(chain, spec.to.root_step));
  f.elastic = ForceLaw(spec.elastic);
  f.damping = ForceLaw(spec.damping);
  f.stiffness = spec.stiffness;
  f.damping6 = spec.damping6;
  const std::vector<double> zero(chain.hinges.size(), 0.0);
  const FramePose<double> a = PoseAfterStep<double>(chain, spec.from.root_step, zero);
  const FramePose<double> b = PoseAfterStep<double>(chain, spec.to.root_step, zero);
  const Eigen::Vector3d d = MarkerPoint(b, spec.to) - MarkerPoint(a, spec.from);
  f.free_length = spec.free_length_reference ? d.norm() : spec.free_length;
  f.d_0 = a.R.transpose() * d;
  f.R_0 = a.R.transpose() * b.R;
  return f;
}

ForceElementLoads EvaluateForceElement(const RootChain& chain, const ForceElement& f,
                                       const std::vector<double>& beta,
                                       const std::vector<double>& beta_d, bool jacobians) {
  const int nu = f.hinges;
  const Derivatives d = Differentiate(chain, f, beta, jacobians);
  const Eigen::VectorXd rates = Eigen::Map<const Eigen::VectorXd>(beta_d.data(), nu);
  ForceElementLoads out;
  out.e = d.e;
  out.e_rate = d.G * rates;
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
  Eigen::MatrixXd E(m, nu);
  for (int k = 0; k < m; ++k) E.row(k) = (d.H[k] * rates).transpose();
  out.K = d.G.transpose() * (slope_e.asDiagonal() * d.G + slope_rate.asDiagonal() * E);
  for (int k = 0; k < m; ++k) out.K += out.sigma(k) * d.H[k];
  out.D = d.G.transpose() * slope_rate.asDiagonal() * d.G;
  return out;
}

double ForceElementEnergy(const RootChain& chain, const ForceElement& f,
                          const std::vector<double>& beta) {
  double e[6];
  const int m = Deflection<double>(chain, f, beta, e);
  if (f.type == ForceElementSpec::Type::spring_damper) return f.elastic.Energy(e[0]);
  double sum = 0.0;
  for (int k = 0; k < m; ++k) sum += 0.5 * f.stiffness(k) * e[k] * e[k];
  return sum;
}

}  // namespace rotorbeam
