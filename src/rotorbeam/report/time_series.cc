#include "rotorbeam/report/time_series.h"

#include <algorithm>
#include <fmt/format.h>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "rotorbeam/io/provenance.h"

namespace rotorbeam {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

std::vector<std::string> HingeNames(const Model& model) {
  std::vector<std::string> names;
  for (const ChainHinge& h : model.chain.hinges) names.push_back(h.name);
  return names;
}

// The support's coordinates as the outputs name them: x_m ... roll_deg, and their factors.
std::vector<std::string> SupportNames(const Model& model) {
  std::vector<std::string> names;
  for (const SupportAxisSpec& a : model.support) names.push_back(SupportCoordinateName(a.direction));
  return names;
}
std::vector<double> SupportFactors(const Model& model) {
  std::vector<double> f;
  for (const SupportAxisSpec& a : model.support) f.push_back(SupportCoordinateFactor(a.direction));
  return f;
}

}  // namespace

std::string TimeSeriesHeader(const Model& model) {
  std::string out = "t_s,psi_deg,omega_rad_s";
  for (int b = 0; b < model.blade_count(); ++b) {
    const std::string p = b == 0 ? "" : fmt::format("b{}_", b + 1);
    for (const std::string& h : HingeNames(model)) out += fmt::format(",{}{}_deg", p, h);
    for (const char* c :
         {"tip_ux_m", "tip_uy_m", "tip_uz_m", "tip_elastic_twist_deg", "kinetic_J",
          "kinetic_relative_J", "transport_J", "strain_J", "potential_J", "jacobi_J",
          "root_fx_N", "root_fy_N", "root_fz_N", "root_mx_Nm", "root_my_Nm", "root_mz_Nm",
          "drive_torque_Nm", "drive_work_J"})
      out += "," + p + c;
  }
  for (const std::string& name : SupportNames(model)) out += ",support_" + name;
  if (model.support_count() > 0) out += ",support_kinetic_J,support_potential_J";
  return out + ",energy_less_drive_work_J\n";
}

std::string TimeSeriesRow(const Model& model, const SimulationSample& s) {
  std::string out = fmt::format("{:.10g},{:.10g},{:.10g}", s.t, s.psi * kDeg, s.omega);
  for (const BladeSample& b : s.blades) {
    for (Eigen::Index j = 0; j < b.hinges.size(); ++j) out += fmt::format(",{:.10g}", b.hinges(j) * kDeg);
    const BladeEnergy& e = b.energy;
    out += fmt::format(",{:.10g},{:.10g},{:.10g},{:.10g}", b.tip_displacement(0),
                       b.tip_displacement(1), b.tip_displacement(2), b.tip_elastic_twist * kDeg);
    out += fmt::format(",{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g}", e.kinetic,
                       e.kinetic_relative, e.transport, e.strain, e.potential(), e.jacobi());
    out += fmt::format(",{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}", b.root_loads.force(0),
                       b.root_loads.force(1), b.root_loads.force(2), b.root_loads.moment(0),
                       b.root_loads.moment(1), b.root_loads.moment(2));
    out += fmt::format(",{:.10g},{:.12g}", b.drive_torque, b.drive_work);
  }
  const std::vector<double> factors = SupportFactors(model);
  for (Eigen::Index k = 0; k < s.support.size(); ++k)
    out += fmt::format(",{:.10g}", s.support(k) * factors[k]);
  if (s.support.size() > 0) {
    out += fmt::format(",{:.12g},{:.12g}", s.support_energy.kinetic, s.support_energy.potential);
  }
  return out + fmt::format(",{:.12g}\n", s.EnergyLessDriveWork());
}

// A blade's row in its spill file: tip displacement (3), elastic twist [deg], the hinge angles
// [deg], the seven energies, root force (3) and moment (3), the drive torque. The hub's: t,
// psi [deg], omega, the energy less the drive's work, then on a support its coordinates and
// its two energies.
namespace {
constexpr std::size_t kTip = 0, kTwist = 3, kHinges = 4;
constexpr std::size_t kEnergies = 7;
const char* const kEnergyNames[kEnergies] = {"kinetic",   "kinetic_relative", "transport",
                                             "strain",    "potential",        "jacobi",
                                             "drive_work"};
constexpr std::size_t kHubColumns = 4;
std::string Quoted(const std::string& key) { return nlohmann::json(key).dump(); }
}  // namespace

SimulationJson::Spill::Spill(std::size_t width) : file_(std::tmpfile()), width_(width) {
  if (file_ == nullptr) throw std::runtime_error("cannot create a temporary file for the JSON");
}

SimulationJson::Spill::~Spill() { std::fclose(file_); }

void SimulationJson::Spill::Append(const std::vector<double>& row) {
  if (std::fwrite(row.data(), sizeof(double), width_, file_) != width_) {
    throw std::runtime_error("cannot write the temporary file of the JSON (disk full?)");
  }
  ++rows_;
}

void SimulationJson::Spill::WriteColumn(std::size_t offset, std::size_t width,
                                        std::ostream& out) const {
  if (std::fflush(file_) != 0 || std::fseek(file_, 0, SEEK_SET) != 0) {
    throw std::runtime_error("cannot read back the temporary file of the JSON");
  }
  constexpr std::size_t kBlockRows = 4096;
  std::vector<double> block(kBlockRows * width_);
  out << '[';
  for (std::size_t done = 0; done < rows_;) {
    const std::size_t n = std::min(kBlockRows, rows_ - done);
    if (std::fread(block.data(), sizeof(double), n * width_, file_) != n * width_) {
      throw std::runtime_error("cannot read back the temporary file of the JSON");
    }
    for (std::size_t k = 0; k < n; ++k) {
      const double* x = &block[k * width_ + offset];
      out << (done + k ? "," : "");
      if (width == 1) {
        out << nlohmann::json(x[0]).dump();
      } else {
        out << '[';
        for (std::size_t j = 0; j < width; ++j) out << (j ? "," : "") << nlohmann::json(x[j]).dump();
        out << ']';
      }
    }
    done += n;
  }
  out << ']';
  std::fseek(file_, 0, SEEK_END);  // Add() continues at the end
}

SimulationJson::SimulationJson(const Model& model)
    : hinge_names_(HingeNames(model)),
      support_names_(SupportNames(model)),
      support_factors_(SupportFactors(model)),
      hub_(std::make_unique<Spill>(kHubColumns + support_names_.size() +
                                   (support_names_.empty() ? 0 : 2))) {
  for (int b = 0; b < model.blade_count(); ++b) {
    blades_.push_back(std::make_unique<Spill>(kHinges + hinge_names_.size() + kEnergies + 7));
  }
}

SimulationJson::~SimulationJson() = default;

void SimulationJson::Add(const SimulationSample& s) {
  row_ = {s.t, s.psi * kDeg, s.omega, s.EnergyLessDriveWork()};
  for (Eigen::Index k = 0; k < s.support.size(); ++k) row_.push_back(s.support(k) * support_factors_[k]);
  if (s.support.size() > 0) row_.insert(row_.end(), {s.support_energy.kinetic, s.support_energy.potential});
  hub_->Append(row_);
  for (size_t b = 0; b < s.blades.size() && b < blades_.size(); ++b) {
    const BladeSample& x = s.blades[b];
    const BladeEnergy& e = x.energy;
    row_ = {x.tip_displacement(0), x.tip_displacement(1), x.tip_displacement(2),
            x.tip_elastic_twist * kDeg};
    for (size_t h = 0; h < hinge_names_.size(); ++h) row_.push_back(x.hinges(h) * kDeg);
    row_.insert(row_.end(), {e.kinetic, e.kinetic_relative, e.transport, e.strain, e.potential(),
                             e.jacobi(), x.drive_work});
    row_.insert(row_.end(), {x.root_loads.force(0), x.root_loads.force(1), x.root_loads.force(2),
                             x.root_loads.moment(0), x.root_loads.moment(1),
                             x.root_loads.moment(2), x.drive_torque});
    blades_[b]->Append(row_);
  }
}

void SimulationJson::Write(const SimulationResult& r, const std::vector<CaseInput>& inputs,
                           const std::vector<std::string>& warnings, std::ostream& out) const {
  // The members of a blade's object, from its spill file (`in`: the indentation).
  const auto blade = [&](const Spill& f, const std::string& in) {
    const std::size_t nh = hinge_names_.size(), energies = kHinges + nh;
    out << in << "\"tip_displacement\": ";
    f.WriteColumn(kTip, 3, out);
    out << ",\n" << in << "\"tip_elastic_twist_deg\": ";
    f.WriteColumn(kTwist, 1, out);
    out << ",\n" << in << "\"hinges_deg\": {";
    for (std::size_t h = 0; h < nh; ++h) {
      out << (h ? ", " : "") << Quoted(hinge_names_[h] + "_deg") << ": ";
      f.WriteColumn(kHinges + h, 1, out);
    }
    out << "},\n" << in << "\"energy\": {";
    for (std::size_t k = 0; k < kEnergies; ++k) {
      out << (k ? ", " : "") << Quoted(kEnergyNames[k]) << ": ";
      f.WriteColumn(energies + k, 1, out);
    }
    out << "},\n" << in << "\"root_loads\": {\"force\": ";
    f.WriteColumn(energies + kEnergies, 3, out);
    out << ", \"moment\": ";
    f.WriteColumn(energies + kEnergies + 3, 3, out);
    out << "},\n" << in << "\"drive_torque_Nm\": ";
    f.WriteColumn(energies + kEnergies + 6, 1, out);
  };
  out << "{\n";
  if (!blades_.empty()) {  // blade 1's series at the top level
    blade(*blades_.front(), " ");
    out << ",\n";
  }
  out << " \"t\": ";
  hub_->WriteColumn(0, 1, out);
  out << ",\n \"psi_deg\": ";
  hub_->WriteColumn(1, 1, out);
  out << ",\n \"omega\": ";
  hub_->WriteColumn(2, 1, out);
  out << ",\n \"energy_less_drive_work\": ";
  hub_->WriteColumn(3, 1, out);
  if (!support_names_.empty()) {
    out << ",\n \"support\": {";
    for (std::size_t k = 0; k < support_names_.size(); ++k) {
      out << Quoted(support_names_[k]) << ": ";
      hub_->WriteColumn(kHubColumns + k, 1, out);
      out << ", ";
    }
    out << "\"energy\": {\"kinetic\": ";
    hub_->WriteColumn(kHubColumns + support_names_.size(), 1, out);
    out << ", \"potential\": ";
    hub_->WriteColumn(kHubColumns + support_names_.size() + 1, 1, out);
    out << "}}";
  }
  out << ",\n \"blades\": [";
  for (std::size_t b = 0; b < blades_.size(); ++b) {
    out << (b ? ",\n  {\n" : "\n  {\n");
    blade(*blades_[b], "   ");
    out << "\n  }";
  }
  out << "\n ],\n";
  nlohmann::json outcome = {{"completed", r.ok},
                            {"interrupted", r.interrupted},
                            {"steps", r.steps},
                            {"newton_iterations", r.iterations},
                            {"factorizations", r.factorizations},
                            {"model", r.model},
                            {"warnings", warnings},
                            {"provenance", ProvenanceJson(inputs)}};
  if (!r.ok) outcome["message"] = r.message;
  bool first = true;
  for (const auto& [key, value] : outcome.items()) {
    out << (first ? "" : ",\n") << " " << Quoted(key) << ": " << value.dump();
    first = false;
  }
  out << "\n}\n";
}

nlohmann::json SimulationJson::Finish(const SimulationResult& r,
                                      const std::vector<CaseInput>& inputs) const {
  std::ostringstream text;
  Write(r, inputs, {}, text);
  // The Python package does not run the plausibility checks: no `warnings` rather than an
  // empty list that would say there are none.
  nlohmann::json j = nlohmann::json::parse(text.str());
  j.erase("warnings");
  return j;
}

}  // namespace rotorbeam
