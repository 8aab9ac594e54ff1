// Stations by radius (docs/case-file.md, "Stations by radius"): a section row or a point mass given by r
// or r_R is the station of arc length s at that radius of the undeformed axis behind the root
// chain; the same blade by s, by r and by r_R is the same model; a last station within 1e-6
// of the tip is the tip; bad stations are refused naming the key path.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "rotorbeam/analysis/modes.h"
#include "rotorbeam/io/case_reader.h"
#include "rotorbeam/mbs/input_error.h"
#include "rotorbeam/mbs/model.h"

namespace rotorbeam {
namespace {

constexpr const char* kSource = "radial.yaml";

// A hinged blade behind a root offset of 0.5 m, the axis 4.5 m long: R = 5 m. STATION_k are
// the stations at s = 0, 1, 2.5, 4.5 (r = 0.5, 1.5, 3, 5; r_R = 0.1, 0.3, 0.6, 1), MASS the
// point mass at s = 3.5 (r = 4, r_R = 0.8).
constexpr std::string_view kCase = R"(rotor: {omega: 0}
root:
  - offset: [0.5, 0, 0]
  - hinge: flap
    stiffness: 1000
blade:
  axis:
    - {x: 0, y: 0, z: 0}
    - {x: 4.5, y: 0, z: 0}
  sections:
    - {STATION_0, I00: 10, I20: 0.2, I02: 0.01, EA: 1e8, EI_flap: 2e5, EI_lag: 3e6, GJ: 4e4}
    - {STATION_1, I00: 8, I20: 0.15, I02: 0.01, EA: 9e7, EI_flap: 1.5e5, EI_lag: 2e6, GJ: 3e4}
    - {STATION_2, I00: 6, I20: 0.1, I02: 0.01, EA: 8e7, EI_flap: 1e5, EI_lag: 1e6, GJ: 2e4}
    - {STATION_3, I00: 4, I20: 0.05, I02: 0.005, EA: 6e7, EI_flap: 5e4, EI_lag: 5e5, GJ: 1e4}
  point_masses:
    - {MASS, mass: 2, offset: [0, 0.05, 0]}
  mesh: {elements: 12}
)";

std::string Replace(std::string text, std::string_view from, std::string_view to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) {
    ADD_FAILURE() << "'" << from << "' not found";
    return text;
  }
  return text.replace(at, from.size(), to);
}

/// kCase with its stations given by `key` with the values `values` (four stations, the mass).
std::string CaseBy(std::string_view key, const std::vector<std::string>& values) {
  std::string text(kCase);
  for (std::size_t i = 0; i < 4; ++i) {
    text = Replace(text, "STATION_" + std::to_string(i), std::string(key) + ": " + values[i]);
  }
  return Replace(text, "MASS", std::string(key) + ": " + values[4]);
}

const std::string kByS = CaseBy("s", {"0", "1", "2.5", "4.5", "3.5"});
const std::string kByR = CaseBy("r", {"0.5", "1.5", "3", "5", "4"});
const std::string kByRR = CaseBy("r_R", {"0.1", "0.3", "0.6", "1", "0.8"});

InputError ErrorOf(const std::string& yaml) {
  try {
    ReadCaseString(yaml, kSource);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << yaml;
  return InputError("", "", "");
}

bool Says(const InputError& e, std::string_view text) {
  return std::string_view(e.what()).find(text) != std::string_view::npos;
}

TEST(StationsByRadius, TheSameBladeByArcLengthRadiusAndFractionIsTheSameModel) {
  const Case by_s = ReadCaseString(kByS, kSource);
  const Model reference = BuildModel(by_s);
  const ModesResult reference_modes =
      SolveModes(reference, Eigen::VectorXd::Zero(reference.free_dofs()), 0.0, 6);
  ASSERT_TRUE(reference_modes.ok) << reference_modes.message;
  for (const std::string& yaml : {kByR, kByRR}) {
    const Case c = ReadCaseString(yaml, kSource);
    ASSERT_EQ(c.blade.sections.size(), by_s.blade.sections.size());
    for (std::size_t i = 0; i < c.blade.sections.size(); ++i) {
      EXPECT_NEAR(c.blade.sections[i].s, by_s.blade.sections[i].s, 1e-14) << i;
    }
    EXPECT_EQ(c.blade.sections.back().s, 4.5);  // the tip exactly
    ASSERT_EQ(c.blade.point_masses.size(), 1u);
    EXPECT_NEAR(c.blade.point_masses[0].s, 3.5, 1e-14);
    const Model m = BuildModel(c);
    EXPECT_NEAR(m.blade_mass, reference.blade_mass, 1e-12 * reference.blade_mass);
    ASSERT_EQ(m.node_s.size(), reference.node_s.size());
    const ModesResult modes = SolveModes(m, Eigen::VectorXd::Zero(m.free_dofs()), 0.0, 6);
    ASSERT_TRUE(modes.ok) << modes.message;
    ASSERT_EQ(modes.modes.size(), reference_modes.modes.size());
    for (std::size_t k = 0; k < modes.modes.size(); ++k) {
      const double f = reference_modes.modes[k].frequency_hz;
      EXPECT_NEAR(modes.modes[k].frequency_hz, f, 1e-9 * std::max(1.0, f)) << k;
    }
  }
}

TEST(StationsByRadius, RadiusIsAlongTheAxisProjectionBehindTheRootChain) {
  // A cone of 60 degrees halves the radial extent of the axis: r = 0.2 + s / 2, R = 1.2.
  const std::string coned = R"(rotor: {omega: 0}
root:
  - offset: [0.2, 0, 0]
  - rotate: cone
    angle_deg: 60
blade:
  axis: [{x: 0, y: 0, z: 0}, {x: 2, y: 0, z: 0}]
  sections:
    - {s: 0, I00: 1, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1}
    - {r: 0.7, I00: 1, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1}
    - {r_R: 1, I00: 1, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1}
  mesh: {elements: 4}
)";
  const Case c = ReadCaseString(coned, kSource);
  EXPECT_NEAR(c.blade.sections[1].s, 1.0, 1e-12);
  EXPECT_EQ(c.blade.sections[2].s, 2.0);
  // A swept tip: r grows by 0.3 m over the last segment's 0.5 m.
  const std::string swept = R"(rotor: {omega: 0}
blade:
  axis: [{x: 0, y: 0, z: 0}, {x: 1, y: 0, z: 0}, {x: 1.3, y: -0.4, z: 0}]
  sections:
    - {r_R: 0, I00: 1, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1}
    - {s: 1.5, I00: 1, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1}
  point_masses: [{r: 1.15, mass: 1}]
  mesh: {elements: 4}
)";
  const Case s = ReadCaseString(swept, kSource);
  EXPECT_EQ(s.blade.sections[0].s, 0.0);
  EXPECT_NEAR(s.blade.point_masses[0].s, 1.25, 1e-12);
}

// Regression: the length of a swept tip is irrational, and a last station copied to 7 digits
// (1.023607 for 0.8 + sqrt(0.05) = 1.02360680...) was refused as short of the tip.
TEST(StationsByRadius, ALastStationWithinAMillionthOfTheTipIsTheTip) {
  const std::string yaml = R"(rotor: {omega: 0}
blade:
  axis: [{x: 0, y: 0, z: 0}, {x: 0.8, y: 0, z: 0}, {x: 1.0, y: -0.1, z: 0}]
  sections:
    - {s: 0, I00: 1, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1}
    - {s: 1.023607, I00: 1, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1}
  point_masses: [{s: 1.023607, mass: 1}]
  mesh: {elements: 4}
)";
  const double length = 0.8 + std::sqrt(0.05);
  const Case c = ReadCaseString(yaml, kSource);
  EXPECT_EQ(c.blade.sections[1].s, BuildModel(c).axis_length);
  EXPECT_NEAR(c.blade.sections[1].s, length, 1e-15);
  EXPECT_EQ(c.blade.point_masses[0].s, c.blade.sections[1].s);
  // Short by more than that is still short.
  const InputError e = ErrorOf(Replace(yaml, "{s: 1.023607, I00", "{s: 1.02359, I00"));
  EXPECT_EQ(e.key_path(), "blade.sections[1].s");
  EXPECT_TRUE(Says(e, "expected the last station at the axis length")) << e.what();
}

TEST(StationsByRadius, ExactlyOneOfSRAndRRIsAStation) {
  const InputError both = ErrorOf(Replace(kByS, "{s: 1,", "{s: 1, r: 1.5,"));
  EXPECT_EQ(both.key_path(), "blade.sections[1].r");
  EXPECT_TRUE(Says(both, "expected exactly one of s, r, r_R")) << both.what();
  EXPECT_GT(both.line(), 0);
  const InputError none = ErrorOf(Replace(kByS, "{s: 1,", "{"));
  EXPECT_EQ(none.key_path(), "blade.sections[1].s");
  EXPECT_TRUE(Says(none, "expected one of the keys s")) << none.what();
  const InputError mass = ErrorOf(Replace(kByS, "{s: 3.5, mass", "{r_R: 0.7, r: 3.5, mass"));
  EXPECT_EQ(mass.key_path(), "blade.point_masses[0].r");
  const InputError quoted = ErrorOf(Replace(kByR, "{r: 1.5,", "{r: '1.5',"));
  EXPECT_EQ(quoted.key_path(), "blade.sections[1].r");
}

TEST(StationsByRadius, ARadiusOffTheBladeIsRefusedInItsOwnTerms) {
  const InputError beyond = ErrorOf(Replace(kByR, "{r: 5,", "{r: 5.1,"));
  EXPECT_EQ(beyond.key_path(), "blade.sections[3].r");
  EXPECT_TRUE(Says(beyond, "from its root at r = 0.5 m to its tip at R = 5 m, got 5.1"))
      << beyond.what();
  const InputError inboard = ErrorOf(Replace(kByRR, "{r_R: 0.8, mass", "{r_R: 0.05, mass"));
  EXPECT_EQ(inboard.key_path(), "blade.point_masses[0].r_R");
  EXPECT_TRUE(Says(inboard, "from 0.1 (its root) to 1 (its tip), got 0.05")) << inboard.what();
  // Within 1e-6 of the tip is the tip.
  EXPECT_EQ(ReadCaseString(Replace(kByRR, "{r_R: 1,", "{r_R: 1.0000004,"), kSource)
                .blade.sections.back()
                .s,
            4.5);
}

TEST(StationsByRadius, AnAxisThatDoublesBackInXHasNoStationsByRadius) {
  // Swept aft by 60 degrees at the root, the axis's second segment turns another 58 degrees
  // aft: in the hub frame it runs inboard.
  const std::string yaml = R"(rotor: {omega: 0}
root:
  - rotate: sweep
    angle_deg: 60
blade:
  axis: [{x: 0, y: 0, z: 0}, {x: 1, y: 0, z: 0}, {x: 1.5, y: -0.8, z: 0}]
  sections:
    - {s: 0, I00: 1, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1}
    - {STATION, I00: 1, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1}
  mesh: {elements: 4}
)";
  EXPECT_NO_THROW(ReadCaseString(Replace(yaml, "STATION", "s: 1.9433981132056606"), kSource));
  const InputError e = ErrorOf(Replace(yaml, "STATION", "r_R: 1"));
  EXPECT_EQ(e.key_path(), "blade.sections[1].r_R");
  EXPECT_TRUE(Says(e, "blade.axis[2]")) << e.what();
  EXPECT_TRUE(Says(e, "doubles back in x")) << e.what();
}

}  // namespace
}  // namespace rotorbeam
