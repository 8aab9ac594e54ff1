#include "rotorbeam/analysis/blade_assembly.h"

#include <vector>

#include "rotorbeam/beam/strain_energy.h"
#include "rotorbeam/ffr/element_terms.h"
#include "rotorbeam/ffr/load_terms.h"
#include "rotorbeam/mbs/chain_jacobian.h"
#include "rotorbeam/mbs/time_functions.h"

namespace rotorbeam {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using RowVector6d = Eigen::Matrix<double, 1, 6>;
using Matrix6x12 = Eigen::Matrix<double, 6, 12>;

// The partial velocity of joint variable j for a frame: a unit rate of it moves the frame's
// origin at t_j and turns the frame at n_j (a hinge: n_j its axis, t_j = n_j x (0 - o_j)).
// A wrench w = (force F, moment M about the frame's origin) in that frame does the virtual
// work P_j w = t_j . F + n_j . M (for a hinge n_j . (M - o_j x F), its moment about the
// axis): the rigid-body rows of eq. (1) projected on the joint.
RowVector6d PartialVelocity(const FrameJacobian& f, int j) {
  RowVector6d P;
  P.head<3>() = f.t[j].transpose();
  P.tail<3>() = f.n[j].transpose();
  return P;
}

// d(P_j w)/dx through t_j and n_j alone, w held: F^T dt + M^T dn.
Eigen::RowVectorXd HingeMomentByAxis(const FrameJacobian& f, int j, const Vector6d& w) {
  return w.head<3>().transpose() * f.dt[j] + w.tail<3>().transpose() * f.dn[j];
}

// P_j of every joint variable and of the hub's spin (the last), once per evaluation.
std::vector<RowVector6d> PartialVelocities(const FrameJacobian& f) {
  std::vector<RowVector6d> P;
  for (int j = 0; j < static_cast<int>(f.n.size()); ++j) P.push_back(PartialVelocity(f, j));
  return P;
}

// A rigid body of the chain in its frame: the wrench of gravity and inertia m (g - a_c) at
// the cg c and -(I alpha + omega x I omega), about the frame's origin, and its derivatives by
// the frame's motion (a, omega, alpha, g).
Vector6d RigidBodyWrench(const RigidBodySpec& rb, const FrameMotion& m, Matrix6x12* d) {
  const Eigen::Vector3d& c = rb.cg;
  const Eigen::Matrix3d& I = rb.inertia;
  const Eigen::Vector3d wc = m.omega.cross(c), Iw = I * m.omega;
  const Eigen::Vector3d a_c = m.a + m.alpha.cross(c) + m.omega.cross(wc);
  const Eigen::Vector3d f = rb.mass * (m.g - a_c);
  const Eigen::Vector3d mc = -(I * m.alpha + m.omega.cross(Iw));
  Vector6d w;
  w.head<3>() = f;
  w.tail<3>() = mc + c.cross(f);
  if (d) {
    const Eigen::Matrix3d Id = Eigen::Matrix3d::Identity(), C = Skew<double>(c);
    Eigen::Matrix<double, 3, 12> df, dmc = Eigen::Matrix<double, 3, 12>::Zero();
    // d(omega x (omega x c))/domega = -(omega x c)~ - omega~ c~
    df << -rb.mass * Id, rb.mass * (Skew<double>(wc) + Skew<double>(m.omega) * C), rb.mass * C,
        rb.mass * Id;
    // d(omega x I omega)/domega = omega~ I - (I omega)~
    dmc.middleCols<3>(3) = Skew<double>(Iw) - Skew<double>(m.omega) * I;
    dmc.middleCols<3>(6) = -I;
    d->topRows<3>() = df;
    d->bottomRows<3>() = dmc + C * df;
  }
  return w;
}

// Where blade rows and columns go: full index -> generalized index (negative: the clamped
// root node's DOFs, which have none).
int Generalized(int full) { return full - kNodeDofs; }

void Scatter(int o, const Matrix16d& m, Triplets* t) {
  for (int i = 0; i < kElementDofs; ++i) {
    if (Generalized(o + i) < 0) continue;
    for (int j = 0; j < kElementDofs; ++j)
      if (Generalized(o + j) >= 0 && m(i, j) != 0.0)
        t->emplace_back(Generalized(o + i), Generalized(o + j), m(i, j));
  }
}

// Border blocks of element rows x hinge columns (col) and hinge rows x element columns (row);
// the hinge rows and columns start at nf.
template <typename Col, typename Row>
void Border(int o, int nf, const Col& col, const Row& row, Triplets* t) {
  for (int i = 0; i < kElementDofs; ++i) {
    if (Generalized(o + i) < 0) continue;
    for (int j = 0; j < col.cols(); ++j) {
      if (col(i, j) != 0.0) t->emplace_back(Generalized(o + i), nf + j, col(i, j));
      if (row(j, i) != 0.0) t->emplace_back(nf + j, Generalized(o + i), row(j, i));
    }
  }
}

void Dense(int nf, const Eigen::MatrixXd& m, Triplets* t) {
  for (int i = 0; i < m.rows(); ++i)
    for (int j = 0; j < m.cols(); ++j)
      if (m(i, j) != 0.0) t->emplace_back(nf + i, nf + j, m(i, j));
}

// The joint-block rows of one wrench's derivative by the chain variables x = (beta, beta',
// beta''): the stiffness, damping and mass columns.
void AddChainDerivative(const Eigen::RowVectorXd& dh_dx, int j, Eigen::MatrixXd* Khh,
                        Eigen::MatrixXd* Dhh, Eigen::MatrixXd* Mhh) {
  const int nj = static_cast<int>(Khh->cols());
  Khh->row(j) -= dh_dx.head(nj);
  Dhh->row(j) -= dh_dx.segment(nj, nj);
  Mhh->row(j) -= dh_dx.tail(nj);
}

}  // namespace

Linearization AssembleBlade(const Model& model, const Eigen::VectorXd& z,
                            const Eigen::VectorXd& zd, const Eigen::VectorXd& zdd,
                            const BladeDrive& drive, Jacobians jac) {
  // The joint variables: the hinge angles, then the support's coordinates if z has them.
  const int nf = model.flexible_dofs(), nh = model.hinge_count();
  const int n = static_cast<int>(z.size()), nj = n - nf;
  const Eigen::VectorXd q = ExpandToFull(model, z), qd = ExpandToFull(model, zd),
                        qdd = ExpandToFull(model, zdd);
  const bool geometric = model.options.geometric_stiffness;
  const bool need_k = jac != Jacobians::none, need_dm = jac == Jacobians::all;
  const ElementDerivatives derivatives = !need_k   ? ElementDerivatives::none
                                         : nj > 0 ? ElementDerivatives::state_and_frame
                                                  : ElementDerivatives::flexible_state;

  std::vector<double> b(nj), bd(nj), bdd(nj);
  for (int j = 0; j < nj; ++j) {
    b[j] = z(nf + j);
    bd[j] = zd(nf + j);
    bdd[j] = zdd(nf + j);
  }
  const HubMotion hub{drive.omega, drive.omega_dot, drive.azimuth,
                      drive.load_factor * model.rotor.gravity};
  const ChainJacobian chain =
      EvaluateChainJacobian(model.chain, hub, b, bd, bdd, need_k && nj > 0);
  const FrameJacobian& ffr = chain.ffr;
  const std::vector<RowVector6d> P_ffr = PartialVelocities(ffr);

  Eigen::VectorXd r = Eigen::VectorXd::Zero(model.full_dofs()), f_int = r;
  Eigen::VectorXd rh = Eigen::VectorXd::Zero(nj);
  Eigen::MatrixXd Khh = Eigen::MatrixXd::Zero(nj, nj), Dhh = Khh, Mhh = Khh;
  // The drive torque about the hub's spin axis: the spin's partial velocity (after the
  // joints' in the frames' twists) on the same wrenches.
  double drive_torque = 0;
  Triplets tk, tke, td, tm;
  if (need_k) {  // an element's block and its hinge borders; the hinge block
    const size_t per_element = kElementDofs * kElementDofs + 2 * kElementDofs * nj;
    const size_t count = model.element_count() * per_element + nj * nj + model.D_ff.nonZeros();
    tk.reserve(count);
    if (need_dm) {
      tke.reserve(count);
      td.reserve(count);
      tm.reserve(count);
    }
  }

  // Per element: the flexible rows of eq. (1); its rigid-body rows (a wrench at the FFR
  // origin) on each hinge, h_j = P_j Q_rigid, whose derivatives by the element's DOFs are
  // P_j dQ_rigid/dq and by the chain variables P_j dQ_rigid/dm dm/dx plus those through P_j.
  Eigen::MatrixXd dQf_dx(kElementDofs, 3 * nj);
  Eigen::Matrix<double, Eigen::Dynamic, kElementDofs> h_q(nj, kElementDofs), h_qd = h_q, h_M = h_q;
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
    const ElementTerms t =
        CalcElementTerms(el, qe, qde, qdde, ffr.m, model.options.shape_functions, derivatives);
    const Vector6d w = t.Q.head<kRigidRows>();
    r.segment<kElementDofs>(o) += fe - t.Q.tail<kElementDofs>();
    f_int.segment<kElementDofs>(o) += fe;
    for (int j = 0; j < nj; ++j) rh(j) -= P_ffr[j] * w;
    drive_torque -= P_ffr[nj] * w;
    if (!need_k) continue;
    Scatter(o, ke - t.dQ_dq.bottomRows<kElementDofs>(), &tk);
    if (nj > 0) {
      dQf_dx.noalias() = t.dQ_dm.bottomRows<kElementDofs>() * ffr.dm;
      for (int j = 0; j < nj; ++j) {
        const RowVector6d& P = P_ffr[j];
        h_q.row(j) = P * t.dQ_dq.topRows<kRigidRows>();
        h_qd.row(j) = P * t.dQ_dqd.topRows<kRigidRows>();
        h_M.row(j) = P * t.M.topRows<kRigidRows>();
        AddChainDerivative((P * t.dQ_dm.topRows<kRigidRows>()) * ffr.dm +
                               HingeMomentByAxis(ffr, j, w),
                           j, &Khh, &Dhh, &Mhh);
      }
      Border(o, nf, -dQf_dx.leftCols(nj), -h_q, &tk);
      if (need_dm) {
        Border(o, nf, -dQf_dx.middleCols(nj, nj), -h_qd, &td);
        Border(o, nf, -dQf_dx.rightCols(nj), h_M, &tm);
      }
    }
    if (!need_dm) continue;
    Scatter(o, ke, &tke);
    Scatter(o, -t.dQ_dqd.bottomRows<kElementDofs>(), &td);
    Scatter(o, t.M.bottomRows<kElementDofs>(), &tm);
  }

  // External loads, eq. (16) on the flexible rows; on the hinges the wrench of the load at
  // its deformed point (FFR components, not following the section).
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
    Vector6d w;
    w.head<3>() = F;
    w.tail<3>() = Mo + u.cross(F);
    drive_torque -= P_ffr[nj] * w;
    for (int j = 0; j < nj; ++j) {
      rh(j) -= P_ffr[j] * w;
      if (!need_k) continue;
      // d/dq n.(u x F) = (F x n)^T S_tra
      const Eigen::Matrix<double, 1, 16> row = F.cross(ffr.n[j]).transpose() * S.topRows<3>();
      for (int i = 0; i < kElementDofs; ++i)
        if (Generalized(o + i) >= 0 && row(i) != 0.0)
          tk.emplace_back(nf + j, Generalized(o + i), -row(i));
      Khh.row(j) -= HingeMomentByAxis(ffr, j, w).head(nj);
    }
  }

  // Rigid bodies of the chain, on the hinges upstream of them.
  for (size_t k = 0; k < model.chain.bodies.size(); ++k) {
    const FrameJacobian& fb = chain.bodies[k];
    Matrix6x12 dw;
    const Vector6d w = RigidBodyWrench(model.chain.bodies[k].spec, fb.m, need_k ? &dw : nullptr);
    drive_torque -= PartialVelocity(fb, nj) * w;
    for (int j = 0; j < nj; ++j) {
      const RowVector6d P = PartialVelocity(fb, j);
      rh(j) -= P * w;
      if (need_k) AddChainDerivative((P * dw) * fb.dm + HingeMomentByAxis(fb, j, w), j, &Khh,
                                     &Dhh, &Mhh);
    }
  }

  // Hinge springs to the neutral angle and dampers.
  for (int j = 0; j < nh; ++j) {
    const ChainHinge& h = model.chain.hinges[j];
    const int k = model.HingeIndex(j);
    rh(j) += h.stiffness * (z(k) - h.neutral) + h.damping * zd(k);
    if (!need_k) continue;
    Khh(j, j) += h.stiffness;
    Dhh(j, j) += h.damping;
  }

  // Force elements, on the hinges that move their markers and the DOFs of the elements that
  // blade markers are on (the clamped root node's rows into the root loads).
  for (const ForceElement& f : model.force_elements) {
    const std::vector<ForceElementDof> dofs = ForceElementDofs(f);
    const ForceElementLoads l =
        EvaluateForceElement(model.chain, f, ForceElementVariables(model, dofs, z),
                             ForceElementVariables(model, dofs, zd), need_k);
    const int nv = static_cast<int>(dofs.size());
    for (int a = 0; a < nv; ++a) (dofs[a].hinge ? rh(dofs[a].index) : r(dofs[a].index)) += l.Q(a);
    if (!need_k) continue;
    const auto row = [nf](const ForceElementDof& d) {
      return d.hinge ? nf + d.index : Generalized(d.index);
    };
    for (int a = 0; a < nv; ++a) {
      for (int c = 0; c < nv; ++c) {
        const int i = row(dofs[a]), j = row(dofs[c]);
        if (dofs[a].hinge && dofs[c].hinge) {  // the hinge block is dense, added at the end
          Khh(dofs[a].index, dofs[c].index) += l.K(a, c);
          Dhh(dofs[a].index, dofs[c].index) += l.D(a, c);
          continue;
        }
        if (i < 0 || j < 0) continue;
        if (l.K(a, c) != 0.0) tk.emplace_back(i, j, l.K(a, c));
        if (need_dm && l.D(a, c) != 0.0) td.emplace_back(i, j, l.D(a, c));
      }
    }
  }

  Linearization lin;
  lin.root_loads.force = -r.head<3>();
  lin.root_loads.moment = -r.segment<3>(3);
  lin.residual.resize(n);
  lin.residual.head(nf) = r.tail(nf);
  lin.residual.tail(nj) = rh;
  lin.drive_torque = drive_torque;
  lin.f_internal = Eigen::VectorXd::Zero(n);
  lin.f_internal.head(nf) = f_int.tail(nf);
  // Structural damping, eq. (1): D_ff r_I'.
  if (model.D_ff.rows() == nf) {
    lin.residual.head(nf) += model.D_ff * zd.head(nf);
    if (need_dm) {
      for (int col = 0; col < model.D_ff.outerSize(); ++col)
        for (SparseMatrix::InnerIterator it(model.D_ff, col); it; ++it)
          td.emplace_back(it.row(), it.col(), it.value());
    }
  }
  if (!need_k) return lin;
  const auto build = [n](const Triplets& t) {
    SparseMatrix m(n, n);
    m.setFromTriplets(t.begin(), t.end());
    return m;
  };
  Dense(nf, Khh, &tk);
  lin.K = build(tk);
  if (need_dm) {
    Dense(nf, Dhh, &td);
    Dense(nf, Mhh, &tm);
    lin.K_elastic = build(tke);
    lin.D = build(td);
    lin.M = build(tm);
  }
  return lin;
}

}  // namespace rotorbeam
