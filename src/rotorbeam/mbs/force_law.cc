#include "rotorbeam/mbs/force_law.h"

#include <algorithm>

namespace rotorbeam {

int ForceLaw::Segment(double x) const {
  const auto& t = spec_.table;
  const auto after = std::upper_bound(t.begin(), t.end(), x,
                                      [](double v, const auto& point) { return v < point.first; });
  const int i = static_cast<int>(after - t.begin()) - 1;
  return std::clamp(i, 0, static_cast<int>(t.size()) - 2);
}

double ForceLaw::Slope(double x) const {
  if (spec_.table.empty()) return spec_.coefficient;
  const int i = Segment(x);
  const auto& [x0, f0] = spec_.table[i];
  const auto& [x1, f1] = spec_.table[i + 1];
  return (f1 - f0) / (x1 - x0);
}

double ForceLaw::Force(double x) const {
  if (spec_.table.empty()) return spec_.coefficient * x;
  const int i = Segment(x);
  const auto& [x0, f0] = spec_.table[i];
  return f0 + Slope(x) * (x - x0);
}

double ForceLaw::Energy(double x) const {
  if (spec_.table.empty()) return 0.5 * spec_.coefficient * x * x;
  // The integral over each piece between 0 and x: trapezoids, exact for a linear piece.
  const auto piece = [this](double a, double b) { return 0.5 * (Force(a) + Force(b)) * (b - a); };
  const double lo = std::min(0.0, x), hi = std::max(0.0, x);
  double sum = 0.0, a = lo;
  for (const auto& [xi, fi] : spec_.table) {
    if (xi <= a || xi >= hi) continue;
    sum += piece(a, xi);
    a = xi;
  }
  sum += piece(a, hi);
  return x >= 0.0 ? sum : -sum;
}

}  // namespace rotorbeam
