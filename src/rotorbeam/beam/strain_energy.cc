#include "rotorbeam/beam/strain_energy.h"

#include <cmath>
#include <unsupported/Eigen/AutoDiff>

#include "rotorbeam/math/hermite.h"
#include "rotorbeam/math/jet2.h"
#include "rotorbeam/math/rotation.h"
#include "rotorbeam/math/timoshenko.h"

namespace rotorbeam {
namespace {

constexpr int kLocal = 13, kNodes9 = 9, kS = 17, kStrains = 6;
template <typename T>
using Vec9 = Eigen::Matrix<T, kNodes9, 1>;
using Vector6d = Eigen::Matrix<double, kStrains, 1>;
using Matrix6d = Eigen::Matrix<double, kStrains, kStrains>;
using VectorSd = Eigen::Matrix<double, kS, 1>;
using MatrixSd = Eigen::Matrix<double, kS, kS>;
using Matrix9d = Eigen::Matrix<double, kNodes9, kNodes9>;
// Local deformation d: [0] u_B, [1] v_B, [2] w_B (node B relative to A, less the undeformed
// length, in the corotated frame), [3..5] theta_A, [6..8] theta_B (nodal rotations relative
// to the corotated frame), [9] u'_A, [10] phi'_A, [11] u'_B, [12] phi'_B.

// z = P q: [t_B - t_A, theta_A, theta_B].
Eigen::Matrix<double, kNodes9, kElementDofs> NodeMap() {
  Eigen::Matrix<double, kNodes9, kElementDofs> P = Eigen::Matrix<double, kNodes9, kElementDofs>::Zero();
  P.block<3, 3>(0, 10).setIdentity();
  P.block<3, 3>(0, 0) = -Eigen::Matrix3d::Identity();
  P.block<3, 3>(3, 3).setIdentity();
  P.block<3, 3>(6, 13).setIdentity();
  return P;
}

// Corotational kinematics, the rotational part, from the nodal rotation vectors
// th = [theta_A, theta_B]: (1) nodal triads Q = R(theta) E; (2) the corotated frame Rc: first
// axis the mean of the nodal first axes, second from the mean of the nodal second axes;
// (3) the nodal rotations relative to Rc (exact log of the relative rotation).
template <typename T>
void CorotatedFrame(const BeamElement& el, const Eigen::Matrix<T, 6, 1>& th, Mat3<T>* Rc,
                    Vec3<T>* th_A, Vec3<T>* th_B) {
  using std::sqrt;
  const Mat3<T> E = el.E.cast<T>();
  const Mat3<T> Q_A = RotationFromVector<T>(Vec3<T>(th.template head<3>())) * E;  // (1)
  const Mat3<T> Q_B = RotationFromVector<T>(Vec3<T>(th.template tail<3>())) * E;
  Vec3<T> e1 = Q_A.col(0) + Q_B.col(0);                                             // (2)
  e1 /= sqrt(e1.squaredNorm());
  Vec3<T> e3 = e1.cross(Vec3<T>(Q_A.col(1) + Q_B.col(1)));
  e3 /= sqrt(e3.squaredNorm());
  Rc->col(0) = e1;
  Rc->col(1) = e3.cross(e1);
  Rc->col(2) = e3;
  *th_A = RotationVectorFromMatrix<T>(Mat3<T>(Rc->transpose() * Q_A));            // (3)
  *th_B = RotationVectorFromMatrix<T>(Mat3<T>(Rc->transpose() * Q_B));
}

// d[0..8] from z = [t_B - t_A, theta_A, theta_B]: the position of B relative to A in Rc,
// less (L, 0, 0), and the relative rotations. The axial component without cancellation:
// e1.X_AB - L = L (e1.E1 - 1) = -L |e1 - E1|^2 / 2.
template <typename T>
Vec9<T> CorotatedNodes(const BeamElement& el, const Vec9<T>& z) {
  Mat3<T> Rc;
  Vec3<T> th_A, th_B;
  CorotatedFrame<T>(el, Eigen::Matrix<T, 6, 1>(z.template tail<6>()), &Rc, &th_A, &th_B);
  const Vec3<T> dt = z.template head<3>();
  Vec9<T> d;
  d.template head<3>() = Rc.transpose() * (Vec3<T>((el.X_B - el.X_A).cast<T>()) + dt);
  d(0) = T(-0.5 * el.L) * Vec3<T>(Rc.col(0) - el.E.col(0).cast<T>()).squaredNorm() +
         Rc.col(0).dot(dt);
  d.template segment<3>(3) = th_A;
  d.template segment<3>(6) = th_B;
  return d;
}

// Section strains at quadrature point gi from s = [d, eps0]: Hermite fields in the
// corotated frame, the bending slopes those of the shear-center line (its offset p_sc
// couples torsion into v, w), Timoshenko interpolation of (v_s, theta_3) and (w_s, -theta_2).
// Linear in s.
template <typename T>
Eigen::Matrix<T, kStrains, 1> SectionStrains(const BeamElement& el, int gi,
                                             const Eigen::Matrix<T, kS, 1>& s) {
  const T phi_A = s(3), phi_B = s(6);
  const double p2 = el.p_sc(1), p3 = el.p_sc(2);
  const T phi[4] = {phi_A, s(10), phi_B, s(12)};
  const T vs[4] = {-p3 * phi_A, s(5), s(1) - p3 * phi_B, s(8)};
  const T ws[4] = {p2 * phi_A, -s(4), s(2) + p2 * phi_B, -s(7)};
  const SectionPoint& g = el.points[gi];
  const Hermite h(g.x, el.L);
  const TimoshenkoBasis tv(g.x, el.L, el.Phi_v), tw(g.x, el.L, el.Phi_w);
  T dphi(0), dvs(0), th3(0), dth3(0), dws(0), mth2(0), dmth2(0);
  for (int i = 0; i < 4; ++i) {
    dphi += h.d1[i] * phi[i];
    dvs += tv.dv[i] * vs[i];
    th3 += tv.theta[i] * vs[i];
    dth3 += tv.dtheta[i] * vs[i];
    dws += tw.dv[i] * ws[i];
    mth2 += tw.theta[i] * ws[i];
    dmth2 += tw.dtheta[i] * ws[i];
  }
  // curvature (about e2, e3) and shear strain (along e2, e3) into the section frame
  const T k2 = -dmth2, k3 = dth3;
  const T g2 = dvs - th3, g3 = dws - mth2;  // v_s' - theta_3, w_s' + theta_2
  Eigen::Matrix<T, kStrains, 1> e;
  e(1) = g.cos_beta * k2 + g.sin_beta * k3;   // kappa_xi
  e(2) = -g.sin_beta * k2 + g.cos_beta * k3;  // kappa_eta
  e(0) = s(kLocal + gi) + e(1) * g.tension_center(1) - e(2) * g.tension_center(0);  // eps_t
  e(3) = dphi;
  e(4) = g.cos_beta * g2 + g.sin_beta * g3;   // gamma_xi
  e(5) = -g.sin_beta * g2 + g.cos_beta * g3;  // gamma_eta
  return e;
}

// Energy density of the section strains e and its derivatives:
// W = EA eps^2/2 + kappa^T EI kappa/2 + GJ phi'^2/2 + GA gamma^2/2 [+ EA_polar eps phi'^2/2].
struct Density {
  double W;
  Vector6d grad;
  Matrix6d hess;
};

Density SectionDensity(const SectionPoint& g, const Vector6d& e, bool geometric) {
  Matrix6d C = Matrix6d::Zero();
  C(0, 0) = g.EA;
  C.block<2, 2>(1, 1) = g.EI;
  C(3, 3) = g.GJ;
  C(4, 4) = g.GA(0);
  C(5, 5) = g.GA(1);
  Density d{0.5 * e.dot(C * e), C * e, C};
  if (geometric && g.EA_polar != 0) {  // tension-torsion
    const double ep = g.EA_polar;
    d.W += 0.5 * ep * e(0) * e(3) * e(3);
    d.grad(0) += 0.5 * ep * e(3) * e(3);
    d.grad(3) += ep * e(0) * e(3);
    d.hess(0, 3) += ep * e(3);
    d.hess(3, 0) += ep * e(3);
    d.hess(3, 3) += ep * e(0);
  }
  return d;
}

// The axial strain at the points, Green: eps0 = u' + (u'^2 + v'^2 + w'^2)/2 with the slopes
// (u', v', w') = slope_rows q of the displacement field S_tra q; the linear one: u' of d.
struct Kinematics {
  VectorSd s;                                 // intermediate strains
  Eigen::Matrix<double, kS, kElementDofs> J;  // ds/dq
  // With the Hessian: second derivatives in th = [theta_A, theta_B] of the frame Rc (entry
  // (j, k) at 3 k + j), of its first derivatives, and of the relative rotations; and
  // p = X_AB + t_B - t_A. d_k = Rc.col(k).p (- L for k = 0) for k < 3, so its Hessian in z
  // has the blocks sum_j p_j d2Rc_jk (th, th) and dRc_jk (dt_j, th).
  std::array<Eigen::Matrix<double, 6, 6>, 9> H_Rc;
  Eigen::Matrix<double, 9, 6> dRc;
  std::array<Eigen::Matrix<double, 6, 6>, 6> H_th;
  Eigen::Vector3d p;
};

// sum_k g_k d^2 d_k / dz^2 for the first nine intermediate strains.
Matrix9d ContractedHessian(const Kinematics& k, const VectorSd& g) {
  Matrix9d H = Matrix9d::Zero();
  for (int c = 0; c < 3; ++c) {      // d_c = Rc.col(c).p
    for (int j = 0; j < 3; ++j) {
      const int e = 3 * c + j;
      H.bottomRightCorner<6, 6>() += g(c) * k.p(j) * k.H_Rc[e];
      H.block<1, 6>(j, 3) += g(c) * k.dRc.row(e);
    }
  }
  H.bottomLeftCorner<6, 3>() = H.topRightCorner<3, 6>().transpose();
  for (int r = 0; r < 6; ++r) H.bottomRightCorner<6, 6>() += g(3 + r) * k.H_th[r];
  return H;
}

Kinematics EvaluateKinematics(const BeamElement& el, const Vector16d& q, bool with_hessian) {
  static const Eigen::Matrix<double, kNodes9, kElementDofs> P = NodeMap();
  Kinematics k;
  k.J.setZero();
  const Vec9<double> z = P * q;
  // The frame Rc and the relative rotations depend on the six rotation components alone:
  // automatic differentiation in those (of second order for the Hessian); the relative position p
  // enters linearly.
  Eigen::Matrix<double, kNodes9, kNodes9> Jz = Eigen::Matrix<double, kNodes9, kNodes9>::Zero();
  Eigen::Matrix3d Rv;
  if (with_hessian) {
    using J = Jet2<6>;
    Eigen::Matrix<J, 6, 1> th;
    for (int i = 0; i < 6; ++i) th(i) = J::Variable(z(3 + i), i);
    Mat3<J> Rc;
    Vec3<J> th_A, th_B;
    CorotatedFrame<J>(el, th, &Rc, &th_A, &th_B);
    for (int c = 0; c < 3; ++c) {
      for (int j = 0; j < 3; ++j) {
        const J& x = Rc(j, c);
        Rv(j, c) = x.v;
        k.dRc.row(3 * c + j) = x.g.transpose();
        k.H_Rc[3 * c + j] = x.h;
      }
    }
    const Vec3<J>* rel[2] = {&th_A, &th_B};
    for (int r = 0; r < 6; ++r) {
      const J& x = (*rel[r / 3])(r % 3);
      k.s(3 + r) = x.v;
      Jz.block<1, 6>(3 + r, 3) = x.g.transpose();
      k.H_th[r] = x.h;
    }
  } else {
    using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;
    Eigen::Matrix<AD, 6, 1> th;
    for (int i = 0; i < 6; ++i) th(i) = AD(z(3 + i), 6, i);
    Mat3<AD> Rc;
    Vec3<AD> th_A, th_B;
    CorotatedFrame<AD>(el, th, &Rc, &th_A, &th_B);
    for (int c = 0; c < 3; ++c) {
      for (int j = 0; j < 3; ++j) {
        Rv(j, c) = Rc(j, c).value();
        k.dRc.row(3 * c + j) = Rc(j, c).derivatives().transpose();
      }
    }
    const Vec3<AD>* rel[2] = {&th_A, &th_B};
    for (int r = 0; r < 6; ++r) {
      const AD& x = (*rel[r / 3])(r % 3);
      k.s(3 + r) = x.value();
      Jz.block<1, 6>(3 + r, 3) = x.derivatives().transpose();
    }
  }
  // d = Rc^T p - (L, 0, 0), its first component written without the cancellation of
  // Rc.col(0).p - L: -L |Rc.col(0) - E.col(0)|^2 / 2 + Rc.col(0).dt.
  const Eigen::Vector3d dt = z.head<3>();
  k.p = el.X_B - el.X_A + dt;
  k.s.head<3>() = Rv.transpose() * k.p;
  k.s(0) = -0.5 * el.L * (Rv.col(0) - el.E.col(0)).squaredNorm() + Rv.col(0).dot(dt);
  for (int c = 0; c < 3; ++c) {
    Jz.block<1, 3>(c, 0) = Rv.col(c).transpose();
    for (int j = 0; j < 3; ++j) Jz.block<1, 6>(c, 3) += k.p(j) * k.dRc.row(3 * c + j);
  }
  k.J.topRows<kNodes9>() = Jz.lazyProduct(P);
  for (int i = 0; i < 4; ++i) {
    k.s(kNodes9 + i) = q(6 + i);
    k.J(kNodes9 + i, 6 + i) = 1;
  }
  for (int g = 0; g < Gauss4::kPoints; ++g) {
    const Eigen::Vector3d du = el.slope_rows[g] * q;
    k.s(kLocal + g) = du(0) + 0.5 * du.squaredNorm();
    k.J.row(kLocal + g) = (el.slope_rows[g].transpose() * (du + Eigen::Vector3d::UnitX())).transpose();
  }
  return k;
}

// Gradient and Hessian of F(s) = sum_g w_g W(E_g s).
void EnergyInStrains(const BeamElement& el, const VectorSd& s, bool geometric, double* W,
                     VectorSd* grad, MatrixSd* hess) {
  *W = 0;
  grad->setZero();
  if (hess) hess->setZero();
  for (int g = 0; g < Gauss4::kPoints; ++g) {
    const auto& E = el.strain_map[g];
    const Density d = SectionDensity(el.points[g], E * s, geometric);
    const double w = el.points[g].weight;
    *W += w * d.W;
    *grad += w * E.transpose() * d.grad;
    if (hess) *hess += (w * E.transpose()).lazyProduct(d.hess * E);
  }
}

}  // namespace

void PrecomputeStrainMaps(BeamElement* el) {
  // J0: the linearization of the local deformation at q = 0.
  {
    using AD = Eigen::AutoDiffScalar<Vector16d>;
    static const Eigen::Matrix<double, kNodes9, kElementDofs> P = NodeMap();
    Vec9<AD> z;
    for (int i = 0; i < kNodes9; ++i) z(i) = AD(0.0, Vector16d(P.row(i).transpose()));
    const Vec9<AD> d = CorotatedNodes<AD>(*el, z);
    el->J0.setZero();
    for (int r = 0; r < kNodes9; ++r) el->J0.row(r) = d(r).derivatives().transpose();
    for (int i = 0; i < 4; ++i) el->J0(kNodes9 + i, 6 + i) = 1;
  }
  // Slope rows (u', v', w') of the reference line in the element frame, from the fields of
  // ShapeFunctionsAt: the Hermite u, and the Timoshenko v_s, w_s plus the shear-center
  // offset times phi'.
  const Eigen::Matrix3d Et = el->E.transpose();
  const double p2 = el->p_sc(1), p3 = el->p_sc(2);
  for (int g = 0; g < Gauss4::kPoints; ++g) {
    const double x = el->points[g].x;
    const Hermite h(x, el->L);
    const TimoshenkoBasis tv(x, el->L, el->Phi_v), tw(x, el->L, el->Phi_w);
    Eigen::Matrix<double, 3, kElementDofs> R = Eigen::Matrix<double, 3, kElementDofs>::Zero();
    const int t[2] = {0, 10}, r[2] = {3, 13}, strain[2] = {6, 8}, rate[2] = {7, 9};
    for (int k = 0; k < 2; ++k) {
      // u' = sum h.d1 (u_node, u'_end)
      R.block<1, 3>(0, t[k]) += h.d1[2 * k] * Et.row(0);
      R(0, strain[k]) += h.d1[2 * k + 1];
      // phi' = sum h.d1 (phi_node, phi'_end)
      Eigen::Matrix<double, 1, kElementDofs> dphi = Eigen::Matrix<double, 1, kElementDofs>::Zero();
      dphi.segment<3>(r[k]) = h.d1[2 * k] * Et.row(0);
      dphi(rate[k]) = h.d1[2 * k + 1];
      // v' = v_s' + p3 phi', v_s data (t2 - p3 phi, theta_3); w' = w_s' - p2 phi',
      // w_s data (t3 + p2 phi, -theta_2)
      R.block<1, 3>(1, t[k]) += tv.dv[2 * k] * Et.row(1);
      R.block<1, 3>(1, r[k]) += -p3 * tv.dv[2 * k] * Et.row(0) + tv.dv[2 * k + 1] * Et.row(2);
      R.block<1, 3>(2, t[k]) += tw.dv[2 * k] * Et.row(2);
      R.block<1, 3>(2, r[k]) += p2 * tw.dv[2 * k] * Et.row(0) - tw.dv[2 * k + 1] * Et.row(1);
      R.row(1) += p3 * dphi;
      R.row(2) -= p2 * dphi;
    }
    el->slope_rows[g] = R;
    // Strain map: SectionStrains is linear in s.
    using AD = Eigen::AutoDiffScalar<VectorSd>;
    Eigen::Matrix<AD, kS, 1> s;
    for (int i = 0; i < kS; ++i) s(i) = AD(0.0, kS, i);
    const Eigen::Matrix<AD, kStrains, 1> e = SectionStrains<AD>(*el, g, s);
    for (int i = 0; i < kStrains; ++i) el->strain_map[g].row(i) = e(i).derivatives().transpose();
  }
  // Small-displacement stiffness: s = [J0 q, u' at the points from J0 q].
  Eigen::Matrix<double, kS, kElementDofs> Js = Eigen::Matrix<double, kS, kElementDofs>::Zero();
  Js.topRows<kLocal>() = el->J0;
  for (int g = 0; g < Gauss4::kPoints; ++g) {
    const Hermite h(el->points[g].x, el->L);
    Js.row(kLocal + g) = h.d1[2] * el->J0.row(0) + h.d1[1] * el->J0.row(9) + h.d1[3] * el->J0.row(11);
  }
  double W;
  VectorSd grad;
  MatrixSd hess;
  EnergyInStrains(*el, VectorSd::Zero(), false, &W, &grad, &hess);
  el->K_linear = Js.transpose() * hess * Js;
}

double StrainEnergy(const BeamElement& el, const Vector16d& q, bool geometric) {
  if (!geometric) return 0.5 * q.dot(el.K_linear * q);
  const Kinematics k = EvaluateKinematics(el, q, false);
  double W;
  VectorSd grad;
  EnergyInStrains(el, k.s, true, &W, &grad, nullptr);
  return W;
}

Vector16d ElasticForce(const BeamElement& el, const Vector16d& q, bool geometric) {
  if (!geometric) return el.K_linear * q;
  const Kinematics k = EvaluateKinematics(el, q, false);
  double W;
  VectorSd grad;
  EnergyInStrains(el, k.s, true, &W, &grad, nullptr);
  return k.J.transpose() * grad;
}

void ElasticForceAndTangent(const BeamElement& el, const Vector16d& q, bool geometric,
                            Vector16d* f, Matrix16d* K) {
  if (!geometric) {
    *K = el.K_linear;
    *f = el.K_linear * q;
    return;
  }
  static const Eigen::Matrix<double, kNodes9, kElementDofs> P = NodeMap();
  const Kinematics k = EvaluateKinematics(el, q, true);
  double W;
  VectorSd grad;
  MatrixSd hess;
  EnergyInStrains(el, k.s, true, &W, &grad, &hess);
  *f = k.J.transpose() * grad;
  // Products of these small fixed sizes coefficient-wise (lazyProduct): the blocked general
  // product costs several times the arithmetic here.
  *K = k.J.transpose().lazyProduct(hess * k.J);  // (1) J_s^T F_ss J_s
  *K += P.transpose().lazyProduct(ContractedHessian(k, grad) * P);  // (2) the curvature of d(z)
  for (int g = 0; g < Gauss4::kPoints; ++g)  // (3) the Green strains' constant Hessians
    *K += grad(kLocal + g) * (el.slope_rows[g].transpose() * el.slope_rows[g]);
}

ElementStrainState StrainState(const BeamElement& el, const Vector16d& q) {
  const Kinematics k = EvaluateKinematics(el, q, false);
  ElementStrainState st;
  for (int g = 0; g < Gauss4::kPoints; ++g) {
    const double eps = el.strain_map[g].row(0).dot(k.s);
    if (std::abs(eps) > std::abs(st.axial_strain)) st.axial_strain = eps;
  }
  st.chord_along_axis = el.E.col(0).dot(k.p) / el.L;
  return st;
}

}  // namespace rotorbeam
