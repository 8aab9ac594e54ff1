#pragma once
// Prescribed time histories: the hub speed law (`rotor.omega_profile`) and the time
// factor of an external load (`blade.loads[i].time`).

#include "rotorbeam/mbs/case.h"

namespace rotorbeam {

/// The hub's rotation at time t: angle psi [rad] (0 at t = 0), speed omega [rad/s] and its
/// rate omega_dot [rad/s^2], about +z.
struct HubRotation {
  double psi = 0;
  double omega = 0;
  double omega_dot = 0;
};

/// The hub rotation law of the rotor: constant `rotor.omega` without a profile; the smooth
/// ramp omega(t) = W/T (t - T/(2 pi) sin(2 pi t/T)) for t < T, W after (Kane, Ryan and
/// Banerjee 1987); a table linear in t, held at its end values outside.
HubRotation HubRotationAt(const Rotor& rotor, double t);

/// The factor [-] of a load's force and moment at time t.
double TimeFactor(const TimeFunction& f, double t);

}  // namespace rotorbeam
