#pragma once
// Spanwise section properties: stations by arc length s, linear in between; two stations
// at the same s make a jump.

#include <vector>

#include "rotorbeam/section/section_station.h"

namespace rotorbeam {

class SectionTable {
 public:
  /// `stations` sorted by s, at most two at one s (validated by the case reader).
  explicit SectionTable(std::vector<SectionStation> stations);

  /// Which side of a jump a query exactly at a jump takes.
  enum class Side { before, after };

  /// Properties at arc length s [m], linearly interpolated; constant beyond the ends.
  SectionStation At(double s, Side side = Side::after) const;

  /// Arc lengths where the properties jump (a node must sit at each).
  std::vector<double> Jumps() const;

  const std::vector<SectionStation>& stations() const { return stations_; }

 private:
  std::vector<SectionStation> stations_;
};

/// Linear blend (1-t) a + t b of every property of two stations.
SectionStation Blend(const SectionStation& a, const SectionStation& b, double t);

}  // namespace rotorbeam
