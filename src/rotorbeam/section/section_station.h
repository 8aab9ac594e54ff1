#pragma once
// One station of spanwise section properties (paper Table 1, `blade.sections`).

#include <Eigen/Core>

namespace rotorbeam {

/// Cross-section properties at arc length s (paper Table 1 and docs/case-file.md).
struct SectionStation {
  double s = 0.0;  ///< [m] arc length along the reference axis
  double I00 = 0.0, I10 = 0.0, I01 = 0.0, I20 = 0.0, I02 = 0.0, I11 = 0.0;  ///< mass moments
  double EA = 0.0, EI_flap = 0.0, EI_lag = 0.0, EI_cross = 0.0, GJ = 0.0;
  Eigen::Vector2d tension_center = Eigen::Vector2d::Zero();  ///< (xi, eta) [m]
  Eigen::Vector2d shear_center = Eigen::Vector2d::Zero();    ///< (xi, eta) [m]
  double EA_polar = 0.0;                                     ///< [N m^2]
  Eigen::Vector2d GA = Eigen::Vector2d::Zero();              ///< (xi, eta) [N]; 0 = rigid
};

}  // namespace rotorbeam
