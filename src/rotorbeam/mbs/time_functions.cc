#include "rotorbeam/mbs/time_functions.h"

#include <cmath>
#include <numbers>

namespace rotorbeam {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

HubRotation SmoothRamp(double W, double T, double t) {
  HubRotation h;
  if (t >= T) {
    // psi(T) = W T / 2: the ramp's mean speed is W / 2.
    h.psi = 0.5 * W * T + W * (t - T);
    h.omega = W;
    return h;
  }
  const double c = kTwoPi / T;
  h.omega = W / T * (t - std::sin(c * t) / c);
  h.omega_dot = W / T * (1 - std::cos(c * t));
  h.psi = W / T * (0.5 * t * t + (std::cos(c * t) - 1) / (c * c));
  return h;
}

// Piecewise-linear omega(t) through the points; psi its exact integral.
HubRotation Table(const std::vector<std::pair<double, double>>& pts, double t) {
  HubRotation h;
  double psi = 0, t_prev = 0, w_prev = pts.front().second;
  for (const auto& [ti, wi] : pts) {
    if (t <= ti) {
      // Before the first point w_prev = wi: the speed is held.
      const double slope = ti > t_prev ? (wi - w_prev) / (ti - t_prev) : 0.0;
      h.omega = w_prev + slope * (t - t_prev);
      h.omega_dot = slope;
      h.psi = psi + 0.5 * (w_prev + h.omega) * (t - t_prev);
      return h;
    }
    psi += 0.5 * (w_prev + wi) * (ti - t_prev);
    t_prev = ti;
    w_prev = wi;
  }
  h.omega = w_prev;
  h.psi = psi + w_prev * (t - t_prev);
  return h;
}

}  // namespace

HubRotation HubRotationAt(const Rotor& rotor, double t) {
  const OmegaProfile& p = rotor.omega_profile;
  switch (p.type) {
    case OmegaProfile::Type::smooth_ramp:
      return SmoothRamp(p.omega, p.duration, t);
    case OmegaProfile::Type::table:
      return Table(p.table, t);
    case OmegaProfile::Type::constant:
      break;
  }
  return {rotor.omega * t, rotor.omega, 0.0};
}

double TimeFactor(const TimeFunction& f, double t) {
  switch (f.type) {
    case TimeFunction::Type::step:
      return t >= f.start ? 1.0 : 0.0;
    case TimeFunction::Type::pulse:
      return t >= f.start && t < f.start + f.duration ? 1.0 : 0.0;
    case TimeFunction::Type::table: {
      const auto& pts = f.table;
      if (t <= pts.front().first) return pts.front().second;
      for (size_t i = 1; i < pts.size(); ++i) {
        if (t <= pts[i].first) {
          const double u = (t - pts[i - 1].first) / (pts[i].first - pts[i - 1].first);
          return (1 - u) * pts[i - 1].second + u * pts[i].second;
        }
      }
      return pts.back().second;
    }
    case TimeFunction::Type::constant:
      break;
  }
  return 1.0;
}

}  // namespace rotorbeam
