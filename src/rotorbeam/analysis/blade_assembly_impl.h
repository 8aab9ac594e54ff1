#pragma once
// The blade assembly of blade_system.cc for NH hinges (templates), included by the five
// blade_assembly_<NH>.cc, one explicit instantiation of AssembleFor<NH> each, so that the
// hinge counts compile side by side (the chain's automatic differentiation types make each a
// long translation unit). Only for those files; the entry point is blade_assembly.h.

#include "rotorbeam/analysis/blade_assembly.h"  // first: Eigen/Core before Eigen's AutoDiff

#include <cmath>
#include <type_traits>
#include <unsupported/Eigen/AutoDiff>
#include <vector>
#include "rotorbeam/beam/strain_energy.h"
#include "rotorbeam/ffr/load_terms.h"
#include "rotorbeam/ffr/point_load_jacobian.h"
#include "rotorbeam/ffr/point_loads.h"
#include "rotorbeam/mbs/time_functions.h"

namespace rotorbeam::blade_assembly {

using Triplets = std::vector<Eigen::Triplet<double>>;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

template <int N>
using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;

inline double Value(double x) { return x; }
template <typename D>
double Value(const Eigen::AutoDiffScalar<D>& x) {
  return x.value();
}
template <typename T>
Eigen::Vector3d Values(const Vec3<T>& v) {
  return {Value(v(0)), Value(v(1)), Value(v(2))};
}

// Gradient of a chain scalar (double, or AD in the 3 NH chain variables beta, beta', beta'').
template <int NH, typename C>
Eigen::Matrix<double, 1, 3 * NH> ChainRow(const C& x) {
  if constexpr (std::is_same_v<C, double>) {
    return Eigen::Matrix<double, 1, 3 * NH>::Zero();
  } else {
    return x.derivatives().transpose();
  }
}

// Jacobian of a chain vector by the chain variables.
template <int NH, typename C>
Eigen::Matrix<double, 3, 3 * NH> ChainJacobian(const Vec3<C>& v) {
  Eigen::Matrix<double, 3, 3 * NH> J;
  for (int i = 0; i < 3; ++i) J.row(i) = ChainRow<NH>(v(i));
  return J;
}

// One element's share of the generalized forces Q (applied: inertial, gravity) and, for a
// Jacobian assembly, their derivatives: by the element's DOFs and rates (dq, dqd) and by the
// chain variables (dg: beta, beta', beta''), for the flexible rows (Q) and the hinge rows (Qh);
// and the mass rows (M_ff and the hinge rows' M_hf).
template <int NH>
struct ElementTerms {
  static constexpr int G = 3 * NH;
  Vector16d Q = Vector16d::Zero();
  Matrix16d dQ_dq = Matrix16d::Zero(), dQ_dqd = Matrix16d::Zero(), M = Matrix16d::Zero();
  Eigen::Matrix<double, 16, G> dQ_dg = Eigen::Matrix<double, 16, G>::Zero();
  Eigen::Matrix<double, NH, 1> Qh = Eigen::Matrix<double, NH, 1>::Zero();
  Eigen::Matrix<double, NH, 16> dQh_dq = Eigen::Matrix<double, NH, 16>::Zero();
  Eigen::Matrix<double, NH, 16> dQh_dqd = Eigen::Matrix<double, NH, 16>::Zero();
  Eigen::Matrix<double, NH, 16> Mh = Eigen::Matrix<double, NH, 16>::Zero();
  Eigen::Matrix<double, NH, G> dQh_dg = Eigen::Matrix<double, NH, G>::Zero();
};

// Eqs. (14), (15) and the relative-acceleration terms of eq. (1) at one mass point, projected
// onto the flexible DOFs with S (inertial moment for the complemented S only) and onto each
// hinge j as the moment about its axis n_j through o_j (the rigid-body rows of eq. (1) by
// the hinge's partial velocities; always complete: those integrals do not depend on S).
// With kJac, also the derivatives: the section loads' analytic Jacobians by the point's
// S r_I, S r_I' and by the frame motion (CalcSectionLoadsAndJacobians), the latter chained
// with the chain's derivatives (C: AD in the 3 NH chain variables), as are n_j and o_j.
// The relative-acceleration loads -G6 S r_I'' enter the values only (the linearization is
// about r_I'' = 0; M holds their coefficient).
template <int NH, bool kJac, typename C>
void AddMassPoint(const SectionPoint& p, double w, const Vector16d& qe, const Vector16d& qde,
                  const Vector16d& qdde, const ChainFrame<C>& ffr, bool complemented,
                  ElementTerms<NH>* t) {
  constexpr int G = 3 * NH;
  const Vector6d r = p.S * qe, v = p.S * qde, acc = p.S * qdde;
  const Eigen::Vector3d u_m = p.X + r.head<3>(), theta = r.tail<3>(), du = v.head<3>(),
                        wf = v.tail<3>();
  const FrameMotion m{Values(ffr.a), Values(ffr.omega), Values(ffr.alpha), Values(ffr.g)};
  SectionLoadsAndJacobians lj;
  if constexpr (kJac) {
    lj = CalcSectionLoadsAndJacobians(p, u_m, theta, du, wf, m);
  } else {
    lj.moments = RotateSectionMoments<double>(p, theta);
    lj.loads = CalcSectionLoads<double>(p, lj.moments, u_m, du, wf,
                                        FrameMotionT<double>{m.a, m.omega, m.alpha, m.g});
  }
  const SectionLoads<double>& sl = lj.loads;
  // the section's mass matrix, eq. (13)'s integrand
  const Matrix6d G6 = SectionMass(p, lj.moments);
  const Vector6d rel = -G6 * acc;  // relative acceleration: (force, moment)
  const Eigen::Vector3d f = sl.force + rel.head<3>();
  Eigen::Vector3d mom = sl.moment_gravity + rel.tail<3>();
  const Eigen::Vector3d mom_flex = complemented ? Eigen::Vector3d(mom + sl.moment_inertial) : mom;
  mom += sl.moment_inertial;

  // Fixed-size halves: a comma initializer's runtime-sized blocks draw a false
  // -Warray-bounds from GCC 12 where AVX is on (ROTORBEAM_NATIVE).
  Vector6d lv;
  lv.head<3>() = f;
  lv.tail<3>() = mom_flex;
  t->Q += w * (p.S.transpose() * lv);
  if constexpr (!kJac) {  // the residual alone
    for (int j = 0; j < NH; ++j) {
      const Eigen::Vector3d n = Values(ffr.n[j]), o = Values(ffr.o[j]);
      t->Qh(j) += w * n.dot(mom + (u_m - o).cross(f));
    }
  } else {
    // Rows (force, moment): the moment is the flexible rows' mom_flex, and the hinge rows'
    // full mom; columns the point's state (S r_I, S r_I') and the frame motion (a, omega,
    // alpha, g).
    const SectionLoadDerivatives &ds = lj.d_state, &dm = lj.d_frame;
    Eigen::Matrix<double, 6, 12> ld, lm;
    ld << ds.topRows<3>(), ds.middleRows<3>(3);
    lm << dm.topRows<3>(), dm.middleRows<3>(3);
    if (complemented) {
      ld.bottomRows<3>() += ds.bottomRows<3>();
      lm.bottomRows<3>() += dm.bottomRows<3>();
    }
    // The mass and derivative rows. Products of these small fixed sizes coefficient-wise
    // (lazyProduct): the blocked general product costs several times the arithmetic here.
    const Eigen::Matrix<double, 16, 6> St = w * p.S.transpose();
    t->M += St.lazyProduct(G6 * p.S);
    t->dQ_dq += St.lazyProduct(ld.leftCols<6>() * p.S);
    t->dQ_dqd += St.lazyProduct(ld.rightCols<6>() * p.S);
    if constexpr (NH > 0) {
      // d(a, omega, alpha, g)/d(chain variables)
      Eigen::Matrix<double, 12, G> dframe;
      dframe << ChainJacobian<NH>(ffr.a), ChainJacobian<NH>(ffr.omega),
          ChainJacobian<NH>(ffr.alpha), ChainJacobian<NH>(ffr.g);
      t->dQ_dg += St.lazyProduct(lm * dframe);
      // The hinge rows: h_j = n_j . (mom + d_j x f), d_j = u_m - o_j.
      const Eigen::Matrix<double, 3, 12> mom_s = ds.middleRows<3>(3) + ds.bottomRows<3>(),
                                         mom_m = dm.middleRows<3>(3) + dm.bottomRows<3>();
      const Eigen::Matrix<double, 3, 12> f_s = ds.topRows<3>(), f_m = dm.topRows<3>();
      for (int j = 0; j < NH; ++j) {
        const Eigen::Vector3d n = Values(ffr.n[j]), o = Values(ffr.o[j]);
        const Eigen::Vector3d d = u_m - o, mom_o = mom + d.cross(f);  // about o_j
        t->Qh(j) += w * n.dot(mom_o);
        // M_hf: the relative-acceleration loads have the moment -n^T [d~ I] G6 S r_I''.
        Eigen::Matrix<double, 3, 6> arm;
        arm << Skew<double>(d), Eigen::Matrix3d::Identity();
        t->Mh.row(j) += w * (n.transpose() * arm * G6 * p.S);
        // n^T (dmom + d~ df) + n^T (du_m x f): n^T d~ = (n x d)^T, n^T (x~ f) = (f x n)^T x
        const Eigen::RowVector3d nd = n.cross(d).transpose();
        Eigen::Matrix<double, 1, 12> dh_s = n.transpose() * mom_s + nd * f_s;
        dh_s.leftCols<3>() += f.cross(n).transpose();
        const Eigen::Matrix<double, 1, 12> dh_m = n.transpose() * mom_m + nd * f_m;
        // and through n_j and o_j: (mom + d x f)^T dn - n^T (do x f) = ... + (n x f)^T do
        const Eigen::Matrix<double, 1, G> dh_g =
            dh_m * dframe + mom_o.transpose() * ChainJacobian<NH>(ffr.n[j]) +
            n.cross(f).transpose() * ChainJacobian<NH>(ffr.o[j]);
        t->dQh_dq.row(j) += w * (dh_s.leftCols<6>() * p.S);
        t->dQh_dqd.row(j) += w * (dh_s.rightCols<6>() * p.S);
        t->dQh_dg.row(j) += w * dh_g;
      }
    }
  }
}

// Chain variables as the chain scalar C: seeded AD (beta_j at j, beta'_j at NH + j, beta''_j
// at 2 NH + j) or plain values.
template <int NH, typename C>
void ChainVariables(const Model& model, const Eigen::VectorXd& z, const Eigen::VectorXd& zd,
                    const Eigen::VectorXd& zdd, std::vector<C>* b, std::vector<C>* bd,
                    std::vector<C>* bdd) {
  for (int j = 0; j < NH; ++j) {
    const int k = model.HingeIndex(j);
    if constexpr (std::is_same_v<C, double>) {
      b->push_back(z(k));
      bd->push_back(zd(k));
      bdd->push_back(zdd(k));
    } else {
      b->push_back(C(z(k), 3 * NH, j));
      bd->push_back(C(zd(k), 3 * NH, NH + j));
      bdd->push_back(C(zdd(k), 3 * NH, 2 * NH + j));
    }
  }
}

// The whole blade: kJac for the Jacobians; C the chain scalar (double for the residual alone
// or without hinges, else AD in the chain variables).
template <int NH, bool kJac, typename C>
Linearization Assemble(const Model& model, const Eigen::VectorXd& z, const Eigen::VectorXd& zd,
                       const Eigen::VectorXd& zdd, const BladeDrive& drive, Jacobians jac) {
  constexpr int G = 3 * NH;
  const int nf = model.flexible_dofs(), n = model.free_dofs();
  const Eigen::VectorXd q = ExpandToFull(model, z), qd = ExpandToFull(model, zd),
                        qdd = ExpandToFull(model, zdd);
  const bool geometric = model.options.geometric_stiffness;
  const bool complemented = model.options.shape_functions == ShapeFunctions::complemented;
  const bool need_k = jac != Jacobians::none, need_dm = jac == Jacobians::all;

  std::vector<C> b, bd, bdd;
  ChainVariables<NH, C>(model, z, zd, zdd, &b, &bd, &bdd);
  HubMotion hub{drive.omega, drive.omega_dot, drive.azimuth,
                drive.load_factor * model.rotor.gravity};
  const ChainState<C> chain = EvaluateChain<C>(model.chain, hub, b, bd, bdd);

  Eigen::VectorXd r = Eigen::VectorXd::Zero(model.full_dofs()), f_int = r;
  Eigen::VectorXd rh = Eigen::VectorXd::Zero(NH);
  Eigen::MatrixXd Khh = Eigen::MatrixXd::Zero(NH, NH), Dhh = Khh, Mhh = Khh;
  Triplets tk, tke, td, tm;
  if (need_k) {  // an element's block and its hinge borders; the hinge block
    const size_t per_element = kElementDofs * kElementDofs + 2 * kElementDofs * NH;
    const size_t count = model.element_count() * per_element + NH * NH + model.D_ff.nonZeros();
    tk.reserve(count);
    if (need_dm) {
      tke.reserve(count);
      td.reserve(count);
      tm.reserve(count);
    }
  }
  // Full index -> generalized index (-1: the clamped root node).
  const auto gen = [](int full) { return full - kNodeDofs; };
  const auto scatter = [&](int o, const Matrix16d& m, Triplets* t) {
    for (int i = 0; i < kElementDofs; ++i) {
      if (gen(o + i) < 0) continue;
      for (int j = 0; j < kElementDofs; ++j)
        if (gen(o + j) >= 0 && m(i, j) != 0.0) t->emplace_back(gen(o + i), gen(o + j), m(i, j));
    }
  };
  // Border blocks: element rows x hinge columns and hinge rows x element columns.
  const auto border = [&](int o, const Eigen::Matrix<double, 16, NH>& col,
                          const Eigen::Matrix<double, NH, 16>& row, Triplets* t) {
    for (int i = 0; i < kElementDofs; ++i) {
      if (gen(o + i) < 0) continue;
      for (int j = 0; j < NH; ++j) {
        if (col(i, j) != 0.0) t->emplace_back(gen(o + i), nf + j, col(i, j));
        if (row(j, i) != 0.0) t->emplace_back(nf + j, gen(o + i), row(j, i));
      }
    }
  };

  for (int e = 0; e < model.element_count(); ++e) {
    const BeamElement& el = model.elements[e];
    const int o = Model::ElementOffset(e);
    const Vector16d qe = q.segment<kElementDofs>(o), qde = qd.segment<kElementDofs>(o),
                    qdde = qdd.segment<kElementDofs>(o);
    Vector16d fe;
    Matrix16d ke;
    if (need_k) {
      ElasticForceAndTangent(el, qe, geometric, &fe, &ke);
    } else {
      fe = ElasticForce(el, qe, geometric);
    }
    ElementTerms<NH> t;
    for (const SectionPoint& p : el.points)
      AddMassPoint<NH, kJac, C>(p, p.weight, qe, qde, qdde, chain.ffr, complemented, &t);
    for (const SectionPoint& p : el.lumped)
      AddMassPoint<NH, kJac, C>(p, 1.0, qe, qde, qdde, chain.ffr, complemented, &t);
    // Q holds the relative-acceleration loads -M r_I'' (and Qh their moments).
    r.segment<kElementDofs>(o) += fe - t.Q;
    f_int.segment<kElementDofs>(o) += fe;
    rh -= t.Qh;
    if (!need_k) continue;
    scatter(o, ke - t.dQ_dq, &tk);
    if constexpr (NH > 0) {
      border(o, -t.dQ_dg.template leftCols<NH>(), -t.dQh_dq, &tk);
      Khh -= t.dQh_dg.template leftCols<NH>();
      if (need_dm) {
        border(o, -t.dQ_dg.template middleCols<NH>(NH), -t.dQh_dqd, &td);
        border(o, -t.dQ_dg.template rightCols<NH>(), t.Mh, &tm);
        Dhh -= t.dQh_dg.template middleCols<NH>(NH);
        Mhh -= t.dQh_dg.template rightCols<NH>();
      }
    }
    if (!need_dm) continue;
    scatter(o, ke, &tke);
    scatter(o, -t.dQ_dqd, &td);
    scatter(o, t.M, &tm);
  }

  // External loads, eq. (16) on the flexible rows; on hinge j the moment about its axis of
  // the load at its deformed point (FFR components, not following the section).
  for (const PointLoad& l : model.loads) {
    const double factor = drive.load_factor * TimeFactor(l.time, drive.time);
    if (factor == 0.0) continue;
    const BeamElement& el = model.elements[l.element];
    const int o = Model::ElementOffset(l.element);
    const Eigen::Vector3d F = factor * l.force, Mo = factor * l.moment;
    r.segment<kElementDofs>(o) -= CalcPointLoad(el, l.x, F, Mo);
    const ShapeMatrix S = ShapeFunctionsAt(el, l.x);
    const Eigen::Vector3d u =
        el.X_A + l.x * el.L * el.E.col(0) + S.topRows<3>() * q.segment<kElementDofs>(o);
    for (int j = 0; j < NH; ++j) {
      const Vec3<C>& nj = chain.ffr.n[j];
      const C h = nj.dot(Mo.cast<C>() + (u.cast<C>() - chain.ffr.o[j]).cross(F.cast<C>()));
      rh(j) -= Value(h);
      if (!need_k) continue;
      // d/dq n.(u x F) = (F x n)^T S_tra
      const Eigen::Matrix<double, 1, 16> row = F.cross(Values(nj)).transpose() * S.topRows<3>();
      for (int i = 0; i < kElementDofs; ++i)
        if (gen(o + i) >= 0 && row(i) != 0.0) tk.emplace_back(nf + j, gen(o + i), -row(i));
      Khh.row(j) -= ChainRow<NH>(h).template leftCols<NH>();
    }
  }

  // Rigid bodies of the chain: m (g - a_c) at the cg and -(I alpha + omega x I omega), as
  // moments about the axes of the hinges upstream of them.
  for (size_t k = 0; k < model.chain.bodies.size(); ++k) {
    const RigidBodySpec& rb = model.chain.bodies[k].spec;
    const ChainFrame<C>& fb = chain.bodies[k];
    const Vec3<C> c = rb.cg.cast<C>();
    const Mat3<C> I = rb.inertia.cast<C>();
    const Vec3<C> a_c = fb.a + fb.alpha.cross(c) + fb.omega.cross(fb.omega.cross(c));
    const Vec3<C> f = C(rb.mass) * (fb.g - a_c);
    const Vec3<C> mc = -(I * fb.alpha + fb.omega.cross(I * fb.omega));
    for (size_t j = 0; j < fb.n.size(); ++j) {
      const C h = fb.n[j].dot(mc + (c - fb.o[j]).cross(f));
      rh(j) -= Value(h);
      if (!need_k) continue;
      const Eigen::Matrix<double, 1, G> dh = ChainRow<NH>(h);
      Khh.row(j) -= dh.template leftCols<NH>();
      Dhh.row(j) -= dh.template middleCols<NH>(NH);
      Mhh.row(j) -= dh.template rightCols<NH>();
    }
  }

  // Hinge springs to the neutral angle and dampers.
  for (int j = 0; j < NH; ++j) {
    const ChainHinge& h = model.chain.hinges[j];
    const int k = model.HingeIndex(j);
    rh(j) += h.stiffness * (z(k) - h.neutral) + h.damping * zd(k);
    Khh(j, j) += h.stiffness;
    Dhh(j, j) += h.damping;
  }

  Linearization lin;
  lin.root_loads.force = -r.head<3>();
  lin.root_loads.moment = -r.segment<3>(3);
  lin.residual.resize(n);
  lin.residual.head(nf) = r.tail(nf);
  lin.residual.tail(NH) = rh;
  lin.f_internal = Eigen::VectorXd::Zero(n);
  lin.f_internal.head(nf) = f_int.tail(nf);
  // Structural damping, eq. (1): D_ff r_II.
  if (model.D_ff.rows() == nf) {
    lin.residual.head(nf) += model.D_ff * zd.head(nf);
    if (need_dm) {
      for (int col = 0; col < model.D_ff.outerSize(); ++col)
        for (SparseMatrix::InnerIterator it(model.D_ff, col); it; ++it)
          td.emplace_back(it.row(), it.col(), it.value());
    }
  }
  if (!need_k) return lin;
  const auto dense = [&](const Eigen::MatrixXd& m, Triplets* t) {
    for (int i = 0; i < NH; ++i)
      for (int j = 0; j < NH; ++j)
        if (m(i, j) != 0.0) t->emplace_back(nf + i, nf + j, m(i, j));
  };
  const auto build = [n](const Triplets& t) {
    SparseMatrix m(n, n);
    m.setFromTriplets(t.begin(), t.end());
    return m;
  };
  dense(Khh, &tk);
  lin.K = build(tk);
  if (need_dm) {
    dense(Dhh, &td);
    dense(Mhh, &tm);
    lin.K_elastic = build(tke);
    lin.D = build(td);
    lin.M = build(tm);
  }
  return lin;
}

template <int NH>
Linearization AssembleFor(const Model& model, const Eigen::VectorXd& z, const Eigen::VectorXd& zd,
                          const Eigen::VectorXd& zdd, const BladeDrive& drive, Jacobians jac) {
  if (jac == Jacobians::none) return Assemble<NH, false, double>(model, z, zd, zdd, drive, jac);
  using C = std::conditional_t<NH == 0, double, AD<3 * NH>>;
  return Assemble<NH, true, C>(model, z, zd, zdd, drive, jac);
}

}  // namespace rotorbeam::blade_assembly
