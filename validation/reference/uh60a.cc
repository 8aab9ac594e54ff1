#include "reference/uh60a.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "rotorbeam/math/symmetric_eigen.h"

namespace rotorbeam {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi, kDeg = std::numbers::pi / 180;

// The sections' properties at arc length s, linear between stations; at a jump (two stations
// with equal s) the outboard one.
SectionStation SectionAt(const std::vector<SectionStation>& st, double s) {
  size_t i = 0;
  while (i + 2 < st.size() && st[i + 1].s <= s) ++i;
  const SectionStation &a = st[i], &b = st[i + 1];
  const double t = b.s > a.s ? std::clamp((s - a.s) / (b.s - a.s), 0.0, 1.0) : 1.0;
  SectionStation r;
  r.s = s;
  r.I00 = a.I00 + t * (b.I00 - a.I00);
  r.I20 = a.I20 + t * (b.I20 - a.I20);
  r.I02 = a.I02 + t * (b.I02 - a.I02);
  r.GJ = a.GJ + t * (b.GJ - a.GJ);
  return r;
}

// The axis polyline at arc length s: position (blade-root frame) and twist [deg].
struct AxisSample {
  Eigen::Vector3d p;
  double twist_deg;
};
AxisSample AxisAt(const std::vector<AxisPoint>& axis, double s) {
  double s0 = 0;
  for (size_t i = 0; i + 1 < axis.size(); ++i) {
    const double len = (axis[i + 1].position - axis[i].position).norm();
    if (s <= s0 + len || i + 2 == axis.size()) {
      const double t = len > 0 ? std::clamp((s - s0) / len, 0.0, 1.0) : 0.0;
      return {axis[i].position + t * (axis[i + 1].position - axis[i].position),
              axis[i].twist_deg + t * (axis[i + 1].twist_deg - axis[i].twist_deg)};
    }
    s0 += len;
  }
  return {axis.front().position, axis.front().twist_deg};
}

double AxisLength(const std::vector<AxisPoint>& axis) {
  double len = 0;
  for (size_t i = 0; i + 1 < axis.size(); ++i)
    len += (axis[i + 1].position - axis[i].position).norm();
  return len;
}

}  // namespace

std::vector<double> FanPlot::At(double ratio) const {
  for (size_t k = 0; k < speed_ratio.size(); ++k) {
    if (std::abs(speed_ratio[k] - ratio) < 1e-9) {
      std::vector<double> row;
      for (const auto& branch : hz) row.push_back(branch[k]);
      return row;
    }
  }
  throw std::runtime_error("fan plot: no row at speed ratio " + std::to_string(ratio));
}

FanPlot ReadFanPlot(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  FanPlot f;
  std::string line, word;
  // comma-separated; commas read as blanks
  auto next_line = [&in](std::string* l) {
    if (!std::getline(in, *l)) return false;
    std::replace(l->begin(), l->end(), ',', ' ');
    return true;
  };
  next_line(&line);
  std::istringstream header(line);
  header >> word;  // "x"
  while (header >> word) f.labels.push_back(word);
  f.hz.resize(f.labels.size());
  while (next_line(&line)) {
    std::istringstream row(line);
    double x;
    if (!(row >> x)) continue;
    f.speed_ratio.push_back(x);
    for (auto& branch : f.hz) {
      double v;
      if (!(row >> v)) throw std::runtime_error(path + ": short row: " + line);
      branch.push_back(v);
    }
  }
  if (f.labels.empty() || f.speed_ratio.empty()) throw std::runtime_error(path + ": no table");
  return f;
}

std::map<std::string, FanPlotPoints> ReadRawFanPlot(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::map<std::string, FanPlotPoints> branches;
  FanPlotPoints* current = nullptr;
  std::string line, first, second;
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream row(line);
    if (!(row >> first >> second)) continue;
    if (first == "x") {
      current = &branches[second];
      continue;
    }
    if (current == nullptr) throw std::runtime_error(path + ": a point before a branch label");
    current->speed_ratio.push_back(std::stod(first));
    current->hz.push_back(std::stod(second));
  }
  if (branches.empty()) throw std::runtime_error(path + ": no branches");
  return branches;
}

double HingeWithSpringFit::HzAt(double speed_ratio) const {
  const double w = speed_ratio * omega0;
  return std::sqrt(spring_over_inertia + nu0_squared * w * w) / kTwoPi;
}

HingeWithSpringFit FitHingeWithSpring(const FanPlotPoints& branch, double omega0,
                                      double x_min) {
  // normal equations of omega^2 = a + b Omega^2
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t k = 0; k < branch.speed_ratio.size(); ++k) {
    if (branch.speed_ratio[k] < x_min) continue;
    const double w = branch.speed_ratio[k] * omega0, x = w * w;
    const double y = std::pow(kTwoPi * branch.hz[k], 2);
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  if (n < 3) throw std::invalid_argument("FitHingeWithSpring: fewer than 3 points");
  HingeWithSpringFit f;
  f.omega0 = omega0;
  f.points = int(n);
  f.nu0_squared = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  f.spring_over_inertia = (sy - f.nu0_squared * sx) / n;
  return f;
}

RigidLagHingeEstimate RigidLagHinge(const Case& c, double omega) {
  RigidLagHingeEstimate r;
  Eigen::Vector3d pos = Eigen::Vector3d::Zero(), hinge = Eigen::Vector3d::Zero();
  bool after_lag = false;
  double S_x = 0, spring = 0;
  for (const RootStep& step : c.root) {
    switch (step.kind) {
      case RootStep::Kind::offset:
        pos += step.offset;
        break;
      case RootStep::Kind::rotate:
        throw std::invalid_argument("RigidLagHinge: a root chain without rotations");
      case RootStep::Kind::hinge:
        if (step.hinge == HingeAxis::lag) {
          after_lag = true;
          hinge = pos;
          spring = step.stiffness;
          r.damping = step.damping;
        }
        break;
      case RootStep::Kind::rigid_body:
        if (after_lag) {
          const Eigen::Vector3d d = pos + step.rigid_body.cg - hinge;
          const double m = step.rigid_body.mass;
          r.inertia += m * (d.x() * d.x() + d.y() * d.y()) + step.rigid_body.inertia(2, 2);
          S_x += m * d.x();
        }
        break;
    }
  }
  if (!after_lag) throw std::invalid_argument("RigidLagHinge: no lag hinge");
  const double L = AxisLength(c.blade.axis);
  const int n = 20000;  // midpoint rule
  for (int k = 0; k < n; ++k) {
    const double s = (k + 0.5) * L / n;
    const SectionStation st = SectionAt(c.blade.sections, s);
    const Eigen::Vector3d d = pos + AxisAt(c.blade.axis, s).p - hinge;
    r.inertia += (st.I00 * (d.x() * d.x() + d.y() * d.y()) + st.I20) * L / n;
    S_x += st.I00 * d.x() * L / n;
  }
  r.stiffness = omega * omega * hinge.x() * S_x + spring;
  r.natural_hz = std::sqrt(r.stiffness / r.inertia) / kTwoPi;
  r.damping_ratio = r.damping / (2 * std::sqrt(r.stiffness * r.inertia));
  r.damped_hz = r.natural_hz * std::sqrt(std::max(0.0, 1 - r.damping_ratio * r.damping_ratio));
  return r;
}

double TorsionRodFrequency(const Case& c, double omega, int elements) {
  double k_root = 0, I_root = 0, pitch_deg = 0;
  bool after_pitch = false;
  for (const RootStep& step : c.root) {
    if (step.kind == RootStep::Kind::hinge && step.hinge == HingeAxis::pitch) {
      after_pitch = true;
      k_root = step.stiffness;
      pitch_deg += step.neutral_deg;
    }
    if (step.kind == RootStep::Kind::rotate && step.rotate == RotateAxis::pitch)
      pitch_deg += step.angle_deg;
    if (step.kind == RootStep::Kind::rigid_body && after_pitch) {
      const Eigen::Vector3d& cg = step.rigid_body.cg;
      I_root += step.rigid_body.inertia(0, 0) +
                step.rigid_body.mass * (cg.y() * cg.y() + cg.z() * cg.z());
    }
  }
  const int n = elements;
  const double L = AxisLength(c.blade.axis), h = L / n, w2 = omega * omega;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + 1, n + 1), M = K;
  for (int e = 0; e < n; ++e) {
    const double s = (e + 0.5) * h;
    const SectionStation st = SectionAt(c.blade.sections, s);
    const double theta = (pitch_deg + AxisAt(c.blade.axis, s).twist_deg) * kDeg;
    const double k_p = w2 * (st.I20 - st.I02) * std::cos(2 * theta);
    Eigen::Matrix2d ke, me;
    ke << 1, -1, -1, 1;
    me << 2, 1, 1, 2;
    K.block<2, 2>(e, e) += st.GJ / h * ke + k_p * h / 6 * me;
    M.block<2, 2>(e, e) += (st.I20 + st.I02) * h / 6 * me;
  }
  K(0, 0) += k_root;
  M(0, 0) += I_root;
  if (!after_pitch) K(0, 0) += 1e12 * K(1, 1);  // no pitch hinge: clamped
  return std::sqrt(SolveSymmetricDefinite(K, M, Eigenvectors::skipped).lambda(0)) / kTwoPi;
}

}  // namespace rotorbeam
