#pragma once
// The reference axis by radius (docs/case-file.md, "Stations by radius"): the radial distance r from the
// hub centre of each vertex of the undeformed axis, its x component in the hub frame with
// every hinge at zero. The pose comes from the root chain itself (PoseAtZeroAngles), so that
// a station given by r lands where the model puts that radius, cones and offsets included.

#include <cstddef>
#include <vector>

#include "rotorbeam/mbs/case.h"

namespace rotorbeam {

struct RadialAxis {
  std::vector<double> s;  ///< [m] arc length of each axis vertex (as the model sums it)
  std::vector<double> r;  ///< [m] radius of each axis vertex

  /// R, the blade's radius: the tip's r, i.e. the root offset plus the radial extent of the
  /// axis.
  double radius() const { return r.back(); }
  /// The first vertex whose r is not above the previous one's (the axis doubles back in x or
  /// runs across it), or 0 when r increases along the whole axis: only then is a radius one
  /// point of the axis.
  std::size_t FirstTurnBack() const;
  /// The arc length at radius `radius` [m], linear along each segment and extrapolated
  /// linearly beyond the ends (so that the caller can say how far outside a value is). Only
  /// meaningful when FirstTurnBack() == 0.
  double ArcLength(double radius) const;
};

/// The radii of `axis` behind the chain `root` (both validated by the reader).
RadialAxis MakeRadialAxis(const std::vector<RootStep>& root, const std::vector<AxisPoint>& axis);

}  // namespace rotorbeam
