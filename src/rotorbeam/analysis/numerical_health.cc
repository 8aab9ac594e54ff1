#include "rotorbeam/analysis/numerical_health.h"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "rotorbeam/analysis/blade_system.h"
#include "rotorbeam/mbs/radial_axis.h"

namespace rotorbeam {
namespace {

constexpr int kIterations = 60;  // power and inverse iteration steps

// Deterministic start vector with a component along every eigenvector in practice.
Eigen::VectorXd Start(Eigen::Index n) {
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i) x(i) = 1.0 + 0.5 * std::sin(1.0 + 3.7 * static_cast<double>(i));
  return x.normalized();
}

void CheckAngle(const std::string& path, double angle_deg, const HealthLimits& limits,
                std::vector<std::string>* out) {
  if (std::abs(angle_deg) > limits.angle_deg) {
    out->push_back(fmt::format("{} = {:g} degrees is more than a full turn (beyond +-{:g}): a "
                               "typo, or another unit?",
                               path, angle_deg, limits.angle_deg));
  }
}

// Every `_deg` key of the case (root[i].neutral_deg, root[i].angle_deg, blade.axis[i].twist_deg).
void CheckAngles(const Case& c, const HealthLimits& limits, std::vector<std::string>* out) {
  for (size_t i = 0; i < c.root.size(); ++i) {
    const RootStep& step = c.root[i];
    const std::string path = fmt::format("root[{}]", i);
    if (step.kind == RootStep::Kind::hinge) {
      CheckAngle(path + ".neutral_deg", step.neutral_deg, limits, out);
    }
    if (step.kind == RootStep::Kind::rotate) {
      CheckAngle(path + ".angle_deg", step.angle_deg, limits, out);
    }
  }
  for (size_t i = 0; i < c.blade.axis.size(); ++i) {
    CheckAngle(fmt::format("blade.axis[{}].twist_deg", i), c.blade.axis[i].twist_deg, limits,
               out);
  }
}

// R as stations by radius mean it (radial_axis.h): the tip's distance from the hub centre.
void CheckTipSpeed(const Case& c, const HealthLimits& limits, std::vector<std::string>* out) {
  const double radius = std::abs(MakeRadialAxis(c.root, c.blade.axis).radius());
  const auto check = [&](const std::string& path, double omega) {
    const double speed = std::abs(omega) * radius;
    if (!(speed > limits.tip_speed)) return false;
    out->push_back(fmt::format(
        "{} = {:g} rad/s gives a tip speed omega * R = {:.4g} m/s (R = {:.4g} m), above Mach 1 "
        "({:g} m/s): an rpm entered as rad/s?",
        path, omega, speed, radius, limits.tip_speed));
    return true;
  };
  if (check("rotor.omega", c.rotor.omega)) return;  // one warning: the profile repeats it
  const OmegaProfile& profile = c.rotor.omega_profile;
  if (profile.type == OmegaProfile::Type::smooth_ramp) {
    check("rotor.omega_profile.omega", profile.omega);
  }
  for (size_t i = 0; i < profile.table.size(); ++i) {
    if (check(fmt::format("rotor.omega_profile.points[{}][1]", i), profile.table[i].second)) break;
  }
}

void CheckSections(const Case& c, const HealthLimits& limits, std::vector<std::string>* out) {
  const std::vector<SectionStation>& st = c.blade.sections;
  // Case::inputs holds the case file and its section table if it has one.
  const std::string list = c.inputs.size() > 1 ? "blade.sections_file" : "blade.sections";
  // Torsion: without I20 + I02 the torsion DOFs have no inertia, so the eigen-analysis puts
  // them at infinite frequency and no torsion mode is in the table.
  const bool no_torsional_inertia = std::all_of(
      st.begin(), st.end(), [](const SectionStation& s) { return s.I20 + s.I02 == 0.0; });
  const bool torsion_stiff = std::any_of(st.begin(), st.end(),
                                         [](const SectionStation& s) { return s.GJ > 0.0; });
  if (no_torsional_inertia && torsion_stiff) {
    out->push_back(fmt::format(
        "{0}: I20 + I02 = 0 at every station while GJ > 0: the blade has no torsional inertia, "
        "so its torsion modes vanish from the table (give {0}[i].I20 and I02, the mass moments "
        "about the axis)",
        list));
  }
  struct Key {
    const char* name;
    bool stiffness;
    double (*get)(const SectionStation&);
  };
  static const Key kKeys[] = {
      {"I00", false, [](const SectionStation& s) { return s.I00; }},
      {"I20", false, [](const SectionStation& s) { return s.I20; }},
      {"I02", false, [](const SectionStation& s) { return s.I02; }},
      {"EA", true, [](const SectionStation& s) { return s.EA; }},
      {"EI_flap", true, [](const SectionStation& s) { return s.EI_flap; }},
      {"EI_lag", true, [](const SectionStation& s) { return s.EI_lag; }},
      {"GJ", true, [](const SectionStation& s) { return s.GJ; }},
      {"GA_xi", true, [](const SectionStation& s) { return s.GA(0); }},
      {"GA_eta", true, [](const SectionStation& s) { return s.GA(1); }}};
  for (size_t i = 1; i < st.size(); ++i) {
    // A jump (two stations at one s) is written on purpose, a quasi-rigid cuff beside a
    // flexible blade say: only its cost in digits is worth a warning. Between stations apart
    // the property is interpolated linearly, and a factor of property_jump over one interval
    // is what a unit slip makes.
    const bool jump = st[i].s == st[i - 1].s;
    for (const Key& k : kKeys) {
      if (jump && !k.stiffness) continue;
      const double a = k.get(st[i - 1]), b = k.get(st[i]);
      if (!(a > 0 && b > 0)) continue;  // GA 0: Euler-Bernoulli there; I20, I02 may be 0
      const double ratio = std::max(a, b) / std::min(a, b);
      if (!(ratio > (jump ? limits.stiffness_jump : limits.property_jump))) continue;
      const bool costly = k.stiffness && ratio > limits.stiffness_jump;
      out->push_back(fmt::format(
          "{0}[{1}].{2} = {3:g} and {0}[{4}].{2} = {5:g} differ by a factor of {6:.3g} (more "
          "than {7:g}): a unit slip?{8}",
          list, i, k.name, b, i - 1, a, ratio,
          costly ? limits.stiffness_jump : limits.property_jump,
          costly ? " A jump this large costs digits in every solve" : ""));
    }
  }
}

}  // namespace

double EstimateMassCondition(const Model& model) {
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(model.free_dofs());
  SparseMatrix M = Linearize(model, z, SteadyDrive(model, 0.0)).M;
  if (M.rows() == 0) return 1.0;
  // (0) Jacobi scaling S M S, S = diag(M)^(-1/2): the DOFs have different units (m, rad,
  // strain), and the condition of M itself measures those, not the matrix's health.
  const Eigen::VectorXd d = M.diagonal();
  if (!(d.array() > 0).all()) return std::numeric_limits<double>::infinity();
  const Eigen::VectorXd scale = d.cwiseSqrt().cwiseInverse();
  M = scale.asDiagonal() * M * scale.asDiagonal();
  Eigen::SimplicialLDLT<SparseMatrix> ldlt(M);
  if (ldlt.info() != Eigen::Success || (ldlt.vectorD().array() <= 0).any()) {
    return std::numeric_limits<double>::infinity();
  }
  // (1) lambda_max: power iteration on M; (2) 1 / lambda_min: power iteration on M^-1.
  Eigen::VectorXd x = Start(M.rows()), y = Start(M.rows());
  double lambda_max = 0, inverse_lambda_min = 0;
  for (int k = 0; k < kIterations; ++k) {
    const Eigen::VectorXd mx = M * x;
    lambda_max = x.dot(mx);  // Rayleigh quotient, |x| = 1
    x = mx.normalized();
    const Eigen::VectorXd my = ldlt.solve(y);
    inverse_lambda_min = y.dot(my);
    y = my.normalized();
  }
  return lambda_max * inverse_lambda_min;
}

std::vector<std::string> CheckNumericalHealth(const Case& c, const Model& model,
                                              const HealthLimits& limits) {
  std::vector<std::string> out;
  CheckAngles(c, limits, &out);
  CheckTipSpeed(c, limits, &out);
  CheckSections(c, limits, &out);
  const double cond = EstimateMassCondition(model);
  if (!std::isfinite(cond)) {
    out.push_back("the mass matrix (at rest) is not positive definite: check the mass moments "
                  "(I00, I20, I02), point masses and rigid bodies");
  } else if (cond > limits.mass_condition) {
    out.push_back(fmt::format(
        "the mass matrix (at rest) is badly conditioned: condition number about {:.3g} (more "
        "than {:g}); results may have lost digits. Check for tiny or huge mass moments "
        "(I00, I20, I02), point masses or rigid bodies, or elements of very different lengths",
        cond, limits.mass_condition));
  }
  // A changed blade's own warnings, those it shares with the others said once.
  for (std::size_t i = 0; i < c.blade_changes.size(); ++i) {
    const int blade = c.blade_changes[i].blade;
    for (const std::string& w :
         CheckNumericalHealth(BladeCase(c, blade), model.BladeModel(blade), limits)) {
      if (std::find(out.begin(), out.end(), w) == out.end()) {
        out.push_back(fmt::format("blade {} (rotor.blade_changes[{}]): {}", blade + 1, i, w));
      }
    }
  }
  return out;
}

}  // namespace rotorbeam
