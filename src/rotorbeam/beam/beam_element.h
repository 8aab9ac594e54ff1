#pragma once
// The straight two-node beam element (docs/equations.md, "Element"): cubic Hermite fields for the
// axial u, chordwise v, normal w displacement and the torsion phi in the element frame;
// shared nodal translations and small rotations in the floating frame; BAM's differential
// DOFs (axial strain u' and twist rate phi' at each element end, paper footnote 1).
//
// Element DOF vector q (16), contiguous in the global vector:
//   [0..2]  t_A     translation of node A [m] (FFR)
//   [3..5]  theta_A rotation vector of node A [rad] (FFR)
//   [6]     u'_A    axial strain at the A end      [7]  phi'_A twist rate at the A end [rad/m]
//   [8]     u'_B    axial strain at the B end      [9]  phi'_B twist rate at the B end
//   [10..12] t_B, [13..15] theta_B.

#include <Eigen/Core>
#include <array>
#include <functional>
#include <vector>

#include "rotorbeam/math/quadrature.h"
#include "rotorbeam/section/section_station.h"

namespace rotorbeam {

constexpr int kElementDofs = 16;
constexpr int kNodeDofs = 6;
constexpr int kDifferentialDofs = 4;
using Vector16d = Eigen::Matrix<double, kElementDofs, 1>;
using Matrix16d = Eigen::Matrix<double, kElementDofs, kElementDofs>;
template <typename T>
using Vec16 = Eigen::Matrix<T, kElementDofs, 1>;
/// Rows 0-2: S_tra, rows 3-5: S_rot (paper eq. 2), both in the FFR.
using ShapeMatrix = Eigen::Matrix<double, 6, kElementDofs>;

/// Section data at one quadrature point of an element.
struct SectionPoint {
  double x = 0;       ///< zeta / L in [0, 1]
  double weight = 0;  ///< quadrature weight times L [m]
  Eigen::Vector3d X = Eigen::Vector3d::Zero();  ///< undeformed reference point in the FFR [m]
  Eigen::Matrix3d R0 = Eigen::Matrix3d::Identity();  ///< section frame (zeta, xi, eta) in FFR
  // Mass moments in the local section frame (paper Table 1).
  double I00 = 0;                                   ///< [kg/m]
  Eigen::Vector3d s1_loc = Eigen::Vector3d::Zero();  ///< (0, I10, I01) [kg]
  Eigen::Matrix3d U2_loc = Eigen::Matrix3d::Zero();  ///< int rho u_A u_A^T, eq. (7) [kg m]
  // Stiffness in the section frame.
  double EA = 0, GJ = 0, EA_polar = 0;
  Eigen::Matrix2d EI = Eigen::Matrix2d::Zero();  ///< [[EI_flap, -EI_cross], [-EI_cross, EI_lag]]
  Eigen::Vector2d tension_center = Eigen::Vector2d::Zero();  ///< (xi, eta) [m]
  Eigen::Vector2d GA = Eigen::Vector2d::Zero();  ///< shear stiffness (xi, eta) [N]; 0 = rigid
  double cos_beta = 1, sin_beta = 0;  ///< twist of the section frame relative to E
  ShapeMatrix S = ShapeMatrix::Zero();  ///< S_tra, S_rot at x (set by FinalizeElement)
};

struct BeamElement {
  double s0 = 0, s1 = 0;  ///< arc lengths of the end nodes [m]
  double L = 0;           ///< length [m]
  Eigen::Vector3d X_A = Eigen::Vector3d::Zero(), X_B = Eigen::Vector3d::Zero();  ///< FFR [m]
  /// Element frame: columns e_zeta (along the axis), e_2, e_3, in the FFR; the untwisted
  /// frame turned about e_zeta by the twist at the element middle (so e_2, e_3 are the
  /// middle section's xi, eta).
  Eigen::Matrix3d E = Eigen::Matrix3d::Identity();
  double twist_mid = 0;  ///< that twist [rad]; section twists beta are relative to it
  /// Shear-center offset in the element frame (0, p2, p3), at the element middle [m].
  Eigen::Vector3d p_sc = Eigen::Vector3d::Zero();
  /// Shear flexibility 12 EI / (GA L^2) of bending in the (e1, e2) and (e1, e3) planes,
  /// element mean (0: Euler-Bernoulli); the interpolation of v, theta_3 and w, theta_2.
  double Phi_v = 0, Phi_w = 0;
  std::array<SectionPoint, Gauss4::kPoints> points;
  /// Point masses on this element: inertia only, weight 1 (I00 etc. are then a mass [kg],
  /// first moments [kg m] and second moments [kg m^2]).
  std::vector<SectionPoint> lumped;
  // Precomputed by FinalizeElement for the strain energy (beam/strain_energy.h):
  /// d(local deformation)/dq at q = 0: the small-displacement kinematics.
  Eigen::Matrix<double, 13, kElementDofs> J0 = Eigen::Matrix<double, 13, kElementDofs>::Zero();
  /// Per quadrature point: the rows of (u', v', w') of the reference line in q (element frame).
  std::array<Eigen::Matrix<double, 3, kElementDofs>, Gauss4::kPoints> slope_rows{};
  /// Per quadrature point: section strains (eps_t, kappa_xi, kappa_eta, phi', gamma_xi,
  /// gamma_eta) as a linear map of s = [local deformation (13), axial strain at the points (4)].
  std::array<Eigen::Matrix<double, 6, 17>, Gauss4::kPoints> strain_map{};
  /// Stiffness of the small-displacement kinematics (geometric stiffness off).
  Matrix16d K_linear = Matrix16d::Zero();
};

/// A section point at x = zeta/L with quadrature weight [m] (1 for a point mass), undeformed
/// position X (FFR), element frame E and twist beta [rad] of the section about E's first axis.
SectionPoint MakeSectionPoint(const SectionStation& st, double x, double weight,
                              const Eigen::Vector3d& X, const Eigen::Matrix3d& E, double beta);

/// A finalized element from X_A to X_B (FFR) with untwisted frame E (first column along the
/// axis), twist beta_a..beta_b [rad] linear along it and section properties section(x) at
/// x = zeta/L; the shear-center offset and the shear flexibility (in the middle section's
/// planes) are taken at the element middle. s0 = arc length of A.
BeamElement MakeElement(double s0, const Eigen::Vector3d& X_A, const Eigen::Vector3d& X_B,
                        const Eigen::Matrix3d& E, double beta_a, double beta_b,
                        const std::function<SectionStation(double x)>& section);

/// S_tra and S_rot of the element at x = zeta/L (v' = theta_eta, w' = -theta_xi,
/// taken for the shear-center line so that its offset couples bending and torsion; with
/// shear flexibility the Timoshenko interpolation of math/timoshenko.h).
ShapeMatrix ShapeFunctionsAt(const BeamElement& el, double x);

/// Finishes an element whose geometry and section points are set: computes each point's S
/// and the strain-energy maps.
void FinalizeElement(BeamElement* el);

}  // namespace rotorbeam
