#include "rotorbeam/report/result_json.h"

#include <cmath>
#include <numbers>

#include "rotorbeam/io/provenance.h"

namespace rotorbeam {
namespace {

nlohmann::json Vec(const Eigen::Vector3d& v) { return {v(0), v(1), v(2)}; }

nlohmann::json Fractions(const EnergyFractions& e) {
  return {{"flap", e.flap}, {"lag", e.lag}, {"torsion", e.torsion}, {"axial", e.axial}};
}

// Values per speed, NaN as null.
nlohmann::json OrNull(const std::vector<double>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (double x : v) out.push_back(std::isnan(x) ? nlohmann::json(nullptr) : nlohmann::json(x));
  return out;
}

}  // namespace

nlohmann::json ToJson(const StabilityResult& s) {
  nlohmann::json modes = nlohmann::json::array(), unstable = nlohmann::json::array(),
                 failed = nlohmann::json::array(), stable = nlohmann::json::array();
  for (const StabilityBranch& b : s.branches) {
    modes.push_back({{"label", b.label},
                     {"frequency_hz", OrNull(b.frequency_hz)},
                     {"damping_ratio", OrNull(b.damping_ratio)},
                     {"real_part", OrNull(b.real_part)}});
  }
  for (const UnstableRange& u : s.unstable)
    unstable.push_back({{"from", u.from}, {"to", u.to}, {"max_real_part", u.max_real_part}});
  for (size_t k = 0; k < s.omega.size(); ++k) {
    if (!s.failure[k].empty()) {
      failed.push_back({{"omega", s.omega[k]}, {"message", s.failure[k]}});
      stable.push_back(nullptr);
      continue;
    }
    stable.push_back(!s.unstable_at[k]);
  }
  return {{"omega", s.omega},
          {"method", NameOf(s.method)},
          {"modes_per_blade", s.modes},
          {"modes", modes},
          {"unstable", unstable},
          {"stable", stable},
          {"failed", failed},
          {"unresolved", s.unresolved},
          {"completed", !s.interrupted},
          {"interrupted", s.interrupted}};
}

nlohmann::json ToJson(const EquilibriumSummary& s) {
  nlohmann::json hinges = nlohmann::json::object();
  for (const auto& [name, value] : s.hinges_deg) hinges[name] = value;
  nlohmann::json elements = nlohmann::json::object();
  for (const ForceElementReport& f : s.force_elements) {
    const std::vector<double> e(f.deflection.begin(), f.deflection.end()),
        load(f.load.begin(), f.load.end());
    const std::string type(NameOf(f.type));
    if (f.type == ForceElementSpec::Type::spring_damper) {
      elements[f.name] = {{"type", type}, {"elongation", e[0]}, {"force", load[0]}};
    } else {
      elements[f.name] = {{"type", type}, {"deflection", e}, {"load", load}};
    }
  }
  nlohmann::json out = {{"omega", s.omega},
          {"converged", s.converged},
          {"iterations", s.iterations},
          {"residual", s.residual},
          {"tip",
           {{"displacement", Vec(s.tip_displacement)},
            {"elastic_twist_deg", s.tip_elastic_twist_deg}}},
          {"hinges", hinges},
          {"force_elements", elements},
          {"root_loads",
           {{"force", Vec(s.root_loads.force)}, {"moment", Vec(s.root_loads.moment)}}}};
  if (!s.support.empty()) {
    nlohmann::json support = nlohmann::json::object();
    for (const auto& [name, value] : s.support) support[name] = value;
    out["support"] = support;
  }
  return out;
}

nlohmann::json ToJson(const EquilibriumSummary& eq, const ModesResult& modes) {
  nlohmann::json list = nlohmann::json::array();
  const double rev_hz = std::abs(eq.omega) / (2 * std::numbers::pi);
  for (const Mode& m : modes.modes) {
    list.push_back(
        {{"frequency_hz", m.frequency_hz},
         {"frequency_per_rev",
          rev_hz > 0 ? nlohmann::json(m.frequency_hz / rev_hz) : nlohmann::json(nullptr)},
         {"damping_ratio", m.damping_ratio},
         {"real_part", m.real_part()},
         {"overdamped", m.overdamped()},
         {"type", ToString(m.type)},
         {"rigid", m.rigid},
         {"generalized_mass", m.generalized_mass},
         {"blade", m.blade + 1},
         {"energy_fractions", Fractions(m.energy)}});
  }
  return {{"omega", eq.omega}, {"equilibrium", ToJson(eq)}, {"stable", modes.stable},
          {"modes", list}};
}

namespace {

// One branch of the `campbell` JSON.
nlohmann::json BranchJson(const CampbellResult& c, const CampbellBranch& b) {
  nlohmann::json per_rev = nlohmann::json::array(), fractions = nlohmann::json::array();
  for (size_t k = 0; k < c.omega.size(); ++k) {
    per_rev.push_back(std::isnan(b.frequency_per_rev[k]) ? nlohmann::json(nullptr)
                                                         : nlohmann::json(b.frequency_per_rev[k]));
    fractions.push_back(Fractions(b.energy[k]));
  }
  return {{"label", b.label},
          {"type", ToString(b.type)},
          {"rigid", b.rigid},
          {"frequency_hz", b.frequency_hz},
          {"frequency_per_rev", per_rev},
          {"damping_ratio", b.damping_ratio},
          {"real_part", b.real_part},
          {"overdamped", b.overdamped},
          {"energy_fractions", fractions}};
}

// Per speed: whether its equilibrium is stable.
nlohmann::json Stable(const CampbellResult& c) {
  nlohmann::json stable = nlohmann::json::array();
  for (const std::string& why : c.instability) stable.push_back(why.empty());
  return stable;
}

}  // namespace

nlohmann::json ToJson(const CampbellResult& c) {
  nlohmann::json branches = nlohmann::json::array();
  for (const CampbellBranch& b : c.branches) branches.push_back(BranchJson(c, b));
  return {{"omega", c.omega},
          {"stable", Stable(c)},
          {"modes", branches},
          {"completed", !c.interrupted},
          {"interrupted", c.interrupted}};
}

nlohmann::json ToJson(const SweepResult& run) {
  const bool completed = run.points.size() == run.requested;
  std::vector<double> values;
  for (const SweepPoint& p : run.points) values.push_back(p.value);
  nlohmann::json sweep = {{"parameter", ToString(run.parameter)},
                          {"values", values},
                          {"shape_functions", ToString(run.shape_functions)},
                          {"completed", completed},
                          {"interrupted", !completed}};
  if (run.pitch_input) sweep["input"] = run.pitch_input->Describe();
  nlohmann::json points = nlohmann::json::array();
  for (const SweepPoint& p : run.points) {
    nlohmann::json j;
    if (p.summary) {
      j = ToJson(*p.summary);
    } else {  // the same keys, the results null
      j = {{"omega", p.eq.omega},          {"converged", false},
           {"iterations", p.eq.iterations}, {"residual", p.eq.residual},
           {"tip", nullptr},               {"hinges", nullptr},
           {"root_loads", nullptr}};
    }
    if (!p.failure.empty()) j["message"] = p.failure;
    if (p.modes && p.modes->ok) {
      j["stable"] = p.modes->stable;
      j["modes"] = ToJson(*p.summary, *p.modes)["modes"];
    }
    points.push_back(std::move(j));
  }
  return {{"sweep", sweep}, {"points", points}};
}

void WriteCampbellJson(const CampbellResult& c, const std::vector<CaseInput>& inputs,
                       const std::vector<std::string>& warnings, std::ostream& out) {
  out << "{\n \"omega\": " << nlohmann::json(c.omega).dump()
      << ",\n \"stable\": " << Stable(c).dump() << ",\n \"modes\": [";
  for (size_t i = 0; i < c.branches.size(); ++i) {
    out << (i ? ",\n  " : "\n  ") << BranchJson(c, c.branches[i]).dump();
  }
  out << "\n ],\n \"completed\": " << nlohmann::json(!c.interrupted).dump()
      << ",\n \"interrupted\": " << nlohmann::json(c.interrupted).dump()
      << ",\n \"warnings\": " << nlohmann::json(warnings).dump()
      << ",\n \"provenance\": " << ProvenanceJson(inputs).dump() << "\n}\n";
}

}  // namespace rotorbeam
