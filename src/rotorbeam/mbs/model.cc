#include "rotorbeam/mbs/model.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "rotorbeam/math/rotation.h"
#include "rotorbeam/mbs/input_error.h"
#include "rotorbeam/mbs/structural_damping.h"
#include "rotorbeam/section/section_table.h"

namespace rotorbeam {
namespace {

// A force and moment (FFR) at arc length s [m] of the blade (eq. 16), on the element there.
void AddPointLoad(Model* model, double s, const Eigen::Vector3d& force,
                  const Eigen::Vector3d& moment, const TimeFunction& time) {
  size_t e = 0;
  while (e + 1 < model->elements.size() && s > model->elements[e].s1) ++e;
  const BeamElement& el = model->elements[e];
  model->loads.push_back({static_cast<int>(e), std::clamp((s - el.s0) / el.L, 0.0, 1.0), force,
                          moment, time});
}

constexpr double kDeg = std::numbers::pi / 180.0;

// The polyline reference axis: vertices, their arc lengths and twists.
struct Polyline {
  std::vector<Eigen::Vector3d> p;
  std::vector<double> s;
  std::vector<double> twist;  // [rad]

  explicit Polyline(const std::vector<AxisPoint>& axis) {
    double acc = 0;
    for (size_t i = 0; i < axis.size(); ++i) {
      if (i > 0) acc += (axis[i].position - axis[i - 1].position).norm();
      p.push_back(axis[i].position);
      s.push_back(acc);
      twist.push_back(axis[i].twist_deg * kDeg);
    }
  }
  double length() const { return s.back(); }
  // Segment containing arc length s (the one after a vertex when s is on it).
  size_t Segment(double sq) const {
    for (size_t k = 0; k + 2 < s.size(); ++k)
      if (sq < s[k + 1]) return k;
    return s.size() - 2;
  }
  Eigen::Vector3d Direction(size_t k) const { return (p[k + 1] - p[k]).normalized(); }
  Eigen::Vector3d Position(double sq) const {
    const size_t k = Segment(sq);
    return p[k] + (sq - s[k]) * Direction(k);
  }
  double Twist(double sq) const {
    const size_t k = Segment(sq);
    const double t = std::clamp((sq - s[k]) / (s[k + 1] - s[k]), 0.0, 1.0);
    return (1 - t) * twist[k] + t * twist[k + 1];
  }
};

// Smallest rotation taking x onto d (docs/case-file.md: the untwisted section frame of a segment).
Eigen::Matrix3d FrameAlong(const Eigen::Vector3d& d) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d axis = x.cross(d);
  const double sn = axis.norm(), cs = x.dot(d);
  if (sn < 1e-15) return Eigen::Matrix3d::Identity();
  return RotationFromVector<double>(Eigen::Vector3d(axis / sn * std::atan2(sn, cs)));
}

// Node arc lengths: the user's mesh with a node at each required location: the nearest node
// moved there (it is at most half an element away, so the two elements beside it keep at
// least half their length), or, when that node is itself required, one inserted.
std::vector<double> PlaceNodes(const MeshSpec& mesh, double length,
                               const std::vector<double>& required) {
  std::vector<double> nodes = mesh.nodes_s;
  if (nodes.empty()) {
    for (int i = 0; i <= mesh.elements; ++i) nodes.push_back(length * i / mesh.elements);
  }
  nodes.front() = 0;
  nodes.back() = length;
  std::vector<bool> fixed(nodes.size(), false);
  fixed.front() = fixed.back() = true;
  const double eps = 1e-9 * length;
  for (double r : required) {
    if (r <= eps || r >= length - eps) continue;
    const auto it = std::lower_bound(nodes.begin(), nodes.end(), r);
    const size_t hi = it - nodes.begin(), lo = hi - 1;
    const size_t near = (nodes[hi] - r < r - nodes[lo]) ? hi : lo;
    if (std::abs(nodes[near] - r) <= eps) {
      fixed[near] = true;
      continue;
    }
    const double h = nodes[hi] - nodes[lo];
    if (!fixed[near] && std::abs(nodes[near] - r) <= 0.5 * h) {
      nodes[near] = r;
      fixed[near] = true;
    } else {
      nodes.insert(nodes.begin() + hi, r);
      fixed.insert(fixed.begin() + hi, true);
    }
  }
  return nodes;
}

}  // namespace

Model BuildModel(const Case& c) {
  Model m;
  m.name = c.name;
  m.rotor = c.rotor;
  m.options = c.model;
  m.chain = MakeRootChain(c.root, c.support);
  m.support = c.support;
  const ZeroAnglePose pose = PoseAtZeroAngles(m.chain);
  m.R_HF = pose.R;
  m.p_HF = pose.p;

  const Polyline axis(c.blade.axis);
  const SectionTable table(c.blade.sections);
  m.axis_length = axis.length();
  std::vector<double> required = table.Jumps();
  for (size_t k = 1; k + 1 < axis.s.size(); ++k) required.push_back(axis.s[k]);
  std::sort(required.begin(), required.end());
  m.node_s = PlaceNodes(c.blade.mesh, axis.length(), required);

  for (size_t e = 0; e + 1 < m.node_s.size(); ++e) {
    const double s0 = m.node_s[e], s1 = m.node_s[e + 1];
    const double beta_a = axis.Twist(s0), beta_b = axis.Twist(s1);
    const auto section = [&](double x) { return table.At(s0 + x * (s1 - s0)); };
    BeamElement el = MakeElement(s0, axis.Position(s0), axis.Position(s1),
                                 FrameAlong(axis.Direction(axis.Segment(0.5 * (s0 + s1)))),
                                 beta_a, beta_b, section);
    for (const SectionPoint& p : el.points) m.blade_mass += p.I00 * p.weight;
    m.elements.push_back(std::move(el));
  }

  for (const PointMass& pm : c.blade.point_masses) {
    size_t e = 0;
    while (e + 1 < m.elements.size() && pm.s > m.elements[e].s1) ++e;
    BeamElement& el = m.elements[e];
    const double x = std::clamp((pm.s - el.s0) / el.L, 0.0, 1.0);
    const double beta = axis.Twist(el.s0) + x * (axis.Twist(el.s1) - axis.Twist(el.s0));
    SectionStation st;
    st.I00 = pm.mass;
    st.I10 = pm.mass * pm.offset(1);
    st.I01 = pm.mass * pm.offset(2);
    SectionPoint p = MakeSectionPoint(st, x, 1.0, el.X_A + x * el.L * el.E.col(0), el.E,
                                      beta - el.twist_mid);
    p.s1_loc = pm.mass * pm.offset;
    p.U2_loc = pm.mass * pm.offset * pm.offset.transpose();
    el.lumped.push_back(p);
    m.blade_mass += pm.mass;
  }
  for (BeamElement& el : m.elements) FinalizeElement(&el);
  // Force elements, their blade markers at the section point of their station.
  const auto marker = [&](const MarkerSpec& spec) {
    Marker mk;
    mk.body = spec.body;
    mk.root_step = spec.root_step;
    mk.point = spec.point;
    if (!mk.on_blade()) return mk;
    size_t e = 0;
    while (e + 1 < m.elements.size() && spec.s > m.elements[e].s1) ++e;
    const BeamElement& el = m.elements[e];
    const double x = std::clamp((spec.s - el.s0) / el.L, 0.0, 1.0);
    const double beta = axis.Twist(el.s0) + x * (axis.Twist(el.s1) - axis.Twist(el.s0));
    mk.element = static_cast<int>(e);
    mk.X = el.X_A + x * el.L * el.E.col(0);
    mk.R_0 = MakeSectionPoint(SectionStation{}, x, 1.0, mk.X, el.E, beta - el.twist_mid).R0;
    mk.S = ShapeFunctionsAt(el, x);
    mk.c = Eigen::Vector3d(0.0, spec.offset(0), spec.offset(1));
    return mk;
  };
  for (const ForceElementSpec& f : c.force_elements) {
    m.force_elements.push_back(
        MakeForceElement(f, m.chain, marker(f.from), marker(f.to), c.source));
  }
  for (const ExternalLoad& l : c.blade.loads) AddPointLoad(&m, l.s, l.force, l.moment, l.time);
  m.D_ff = AssembleStructuralDamping(m, c.source);
  // The changed blades: each its own model, with the hinges of this one (the outputs name
  // them once for all blades).
  if (!c.blade_changes.empty()) m.changed_index.assign(m.blade_count(), -1);
  for (size_t i = 0; i < c.blade_changes.size(); ++i) {
    Model changed = BuildModel(BladeCase(c, c.blade_changes[i].blade));
    bool hinges = changed.hinge_count() == m.hinge_count();
    for (int j = 0; hinges && j < m.hinge_count(); ++j)
      hinges = changed.chain.hinges[j].name == m.chain.hinges[j].name;
    const std::string path = fmt::format("rotor.blade_changes[{}]", i);
    const int blade = c.blade_changes[i].blade + 1;
    if (!hinges) {
      throw InputError(c.source, path,
                       fmt::format("blade {} so changed has other hinges than the others; a "
                                   "blade change may change their values, not which hinges "
                                   "there are",
                                   blade));
    }
    if (changed.node_s != m.node_s) {
      throw InputError(c.source, path,
                       fmt::format("blade {} so changed has other mesh nodes than the others; "
                                   "a blade change may not move them (blade.mesh, the axis "
                                   "vertices and the section jumps place them)",
                                   blade));
    }
    m.changed_index[c.blade_changes[i].blade] = static_cast<int>(m.changed.size());
    m.changed.push_back(std::move(changed));
  }
  return m;
}

std::vector<ForceElementDof> ForceElementDofs(const ForceElement& f) {
  std::vector<ForceElementDof> dofs;
  for (int j = 0; j < f.hinges; ++j) dofs.push_back({true, j});
  for (const Marker* mk : {&f.from, &f.to}) {
    if (!mk->on_blade()) continue;
    for (int i = 0; i < kElementDofs; ++i) {
      dofs.push_back({false, Model::ElementOffset(mk->element) + i});
    }
  }
  return dofs;
}

Eigen::VectorXd ForceElementVariables(const Model& model, const std::vector<ForceElementDof>& dofs,
                                      const Eigen::VectorXd& z) {
  Eigen::VectorXd x(dofs.size());
  for (size_t k = 0; k < dofs.size(); ++k) {
    const ForceElementDof& d = dofs[k];
    const int i = d.hinge ? model.HingeIndex(d.index) : d.index - kNodeDofs;
    x(k) = i >= 0 ? z(i) : 0.0;
  }
  return x;
}


}  // namespace rotorbeam
