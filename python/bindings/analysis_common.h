#pragma once
// What the analysis bindings share (python/bindings/*_bindings.cc, one analysis each): the
// CLI's option checks and the small conversions of results. Private to the bindings.

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>
#include <pybind11/eigen.h>

#include "bindings.h"
#include "rotorbeam/analysis/equilibrium.h"
#include "rotorbeam/analysis/equilibrium_summary.h"
#include "rotorbeam/analysis/modes.h"

namespace rotorbeam::python {

inline constexpr double kDeg = 180.0 / std::numbers::pi;

/// An equilibrium held for Python (also inside Modes and Linearization).
struct EquilibriumOut {
  EquilibriumSummary summary;
  Eigen::VectorXd q;               ///< free DOFs of blade 1
  std::vector<CaseInput> inputs;   ///< the case's files, for to_dict()'s provenance
};

// ---- the CLI's option checks (main.cc ranges)

inline void CheckCount(const char* name, long value, long lo, long hi) {
  if (value < lo || value > hi) {
    BadArgument(name, "expected an integer from " + std::to_string(lo) + " to " +
                          std::to_string(hi) + ", got " + std::to_string(value));
  }
}

inline void CheckNumber(const char* name, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream text;
    text << "expected a number from " << lo << " to " << hi << ", got " << value;
    BadArgument(name, text.str());
  }
}

inline EquilibriumOptions NewtonOptions(int max_iterations) {
  CheckCount("max_iterations", max_iterations, 1, 1000);
  EquilibriumOptions e;
  e.max_iterations = max_iterations;
  return e;
}

// Speeds START:STOP:COUNT as the CLI's ParseRange (app/value_range.cc) makes them for
// `campbell --omega-range`.
inline std::vector<double> SpeedRange(double start, double stop, long count) {
  if (!std::isfinite(start) || !std::isfinite(stop) || start < 0 || stop < start || stop > 1e6) {
    BadArgument("omega_range", "expected (start, stop, count) with 0 <= start <= stop <= 1e6");
  }
  CheckCount("omega_range count", count, 2, 100000);
  std::vector<double> omega(count);
  for (long i = 0; i < count; ++i) omega[i] = start + (stop - start) * i / (count - 1);
  omega.back() = stop;
  return omega;
}

// The argument omega_range = (start, stop, count): its count checked to be an integer before
// the cast, then SpeedRange.
inline std::vector<double> OmegaRange(const std::vector<double>& range) {
  const double count = range.size() == 3 ? range[2] : 0.5;
  if (!(count >= 0 && count <= 1e9) || count != std::floor(count)) {
    BadArgument("omega_range", "expected (start, stop, count), count an integer");
  }
  return SpeedRange(range[0], range[1], static_cast<long>(count));
}

inline py::dict Fractions(const EnergyFractions& e) {
  return py::dict(py::arg("flap") = e.flap, py::arg("lag") = e.lag,
                  py::arg("torsion") = e.torsion, py::arg("axial") = e.axial);
}

inline Eigen::RowVector4d FractionsRow(const EnergyFractions& e) {
  return {e.flap, e.lag, e.torsion, e.axial};
}

// Frequency per rev; NaN at rest (the JSON's null).
inline double PerRev(double frequency_hz, double omega) {
  const double rev_hz = std::abs(omega) / (2 * std::numbers::pi);
  return rev_hz > 0 ? frequency_hz / rev_hz : std::nan("");
}

}  // namespace rotorbeam::python
