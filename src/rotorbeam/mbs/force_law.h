#pragma once
// The force law of a spring_damper (docs/case-file.md, "Force elements"): linear,
// force = c x, or a table of (x, force) points, piecewise linear and extrapolated linearly
// beyond its first and last segments (a hydraulic lag damper's blow-off, a bump stop).

#include "rotorbeam/mbs/case.h"

namespace rotorbeam {

class ForceLaw {
 public:
  ForceLaw() = default;
  explicit ForceLaw(const ForceLawSpec& spec) : spec_(spec) {}

  /// Force at x [N].
  double Force(double x) const;
  /// dForce/dx at x: the slope of the segment x is on (at a table point, the one after it).
  double Slope(double x) const;
  /// The work integral of Force from 0 to x [J]: a spring's potential energy.
  double Energy(double x) const;
  bool is_zero() const { return spec_.table.empty() && spec_.coefficient == 0.0; }

 private:
  // The table segment that x is on: 0 to size - 2.
  int Segment(double x) const;

  ForceLawSpec spec_;
};

}  // namespace rotorbeam
