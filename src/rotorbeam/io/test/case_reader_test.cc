// Tests of the case reader: a valid case reads to the right values and defaults, and every
// class of bad input (docs/case-file.md, "Rules") throws InputError naming the key path, the line and
// column, and what was expected.

#include "rotorbeam/io/case_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rotorbeam/mbs/input_error.h"
#include "rotorbeam/mbs/model.h"
#include "support/source_dir.h"

namespace rotorbeam {
namespace {

// Uses every key of docs/case-file.md; values are distinct so that a mix-up shows.
constexpr std::string_view kFullCase = R"(name: propeller-moment
rotor:
  omega: 100.0
  blades: 3
  gravity: [0, 0, -9.81]
  omega_profile:
    type: smooth_ramp
    omega: 6.0
    duration: 15.0
root:
  - offset: [0.2, 0, 0]
  - hinge: flap
    stiffness: 10.0
    damping: 0.5
    neutral_deg: 2.0
  - rotate: pitch
    angle_deg: 1.0
  - rigid_body: { mass: 1.5, cg: [0.1, 0, 0], inertia: [[0.1, 0, 0], [0, 0.2, 0.01], [0, 0.01, 0.3]] }
blade:
  axis:
    - { x: 0.0, y: 0.0, z: 0.0, twist_deg: 0.0 }
    - { x: 1.0, y: 0.0, z: 0.0, twist_deg: -8.0 }
  sections:
    - s: 0.0
      I00: 1.0
      I10: 0.01
      I01: 0.002
      I20: 0.1
      I02: 0.01
      I11: 0.003
      EA: 1.0e8
      EI_flap: 1.0e5
      EI_lag: 1.0e6
      EI_cross: 2.0e4
      GJ: 1.0e4
      tension_center: [0.01, 0.001]
      shear_center: [0.02, 0.002]
      EA_polar: 5.0
      GA: [1.0e7, 2.0e7]
    - s: 1.0
      I00: 0.5
      EA: 5.0e7
      EI_flap: 5.0e4
      EI_lag: 5.0e5
      GJ: 5.0e3
      GA: [3.0e7, 4.0e7]
  point_masses:
    - { s: 1.0, mass: 0.5, offset: [0, 0.01, 0] }
  mesh:
    elements: 20
model:
  shape_functions: translational
  geometric_stiffness: false
)";

// Only the required keys.
constexpr std::string_view kMinimalCase = R"(rotor:
  omega: 0
blade:
  axis:
    - {x: 0, y: 0, z: 0}
    - {x: 2, y: 0, z: 0}
  sections:
    - {s: 0, I00: 1, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1}
  mesh: {elements: 4}
)";

constexpr const char* kSource = "test.yaml";

/// `text` with its only occurrence of `from` replaced by `to`.
std::string Replace(std::string_view text, std::string_view from, std::string_view to) {
  std::string out(text);
  const std::size_t at = out.find(from);
  if (at == std::string::npos || out.find(from, at + 1) != std::string::npos) {
    ADD_FAILURE() << "'" << from << "' is not in the case exactly once";
    return out;
  }
  return out.replace(at, from.size(), to);
}

/// 1-based line, and column, of the first occurrence of `needle` in `text`.
int LineOf(std::string_view text, std::string_view needle) {
  const std::size_t at = text.find(needle);
  if (at == std::string::npos) {
    ADD_FAILURE() << "'" << needle << "' not found";
    return -1;
  }
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}
int ColumnOf(std::string_view text, std::string_view needle) {
  const std::size_t at = text.find(needle);
  const std::size_t line_start = text.rfind('\n', at);
  return static_cast<int>(line_start == std::string::npos ? at + 1 : at - line_start);
}

/// The InputError that reading `yaml` throws (a failure if it throws none).
InputError ErrorOf(const std::string& yaml) {
  try {
    ReadCaseString(yaml, kSource);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << yaml;
  return InputError("", "", "");
}

std::string Message(const InputError& e) { return e.what(); }

TEST(CaseReader, FullCaseReadsEveryKey) {
  const Case c = ReadCaseString(std::string(kFullCase), kSource);
  EXPECT_EQ(c.name, "propeller-moment");
  EXPECT_EQ(c.source, kSource);
  EXPECT_EQ(c.rotor.omega, 100.0);
  EXPECT_EQ(c.rotor.blades, 3);
  EXPECT_EQ(c.rotor.gravity, Eigen::Vector3d(0, 0, -9.81));
  EXPECT_EQ(c.rotor.omega_profile.type, OmegaProfile::Type::smooth_ramp);
  EXPECT_EQ(c.rotor.omega_profile.omega, 6.0);
  EXPECT_EQ(c.rotor.omega_profile.duration, 15.0);

  ASSERT_EQ(c.root.size(), 4u);
  EXPECT_EQ(c.root[0].kind, RootStep::Kind::offset);
  EXPECT_EQ(c.root[0].offset, Eigen::Vector3d(0.2, 0, 0));
  EXPECT_EQ(c.root[1].kind, RootStep::Kind::hinge);
  EXPECT_EQ(c.root[1].hinge, HingeAxis::flap);
  EXPECT_EQ(c.root[1].stiffness, 10.0);
  EXPECT_EQ(c.root[1].damping, 0.5);
  EXPECT_EQ(c.root[1].neutral_deg, 2.0);
  EXPECT_EQ(c.root[2].kind, RootStep::Kind::rotate);
  EXPECT_EQ(c.root[2].rotate, RotateAxis::pitch);
  EXPECT_EQ(c.root[2].angle_deg, 1.0);
  EXPECT_EQ(c.root[3].kind, RootStep::Kind::rigid_body);
  EXPECT_EQ(c.root[3].rigid_body.mass, 1.5);
  EXPECT_EQ(c.root[3].rigid_body.cg, Eigen::Vector3d(0.1, 0, 0));
  Eigen::Matrix3d inertia;
  inertia << 0.1, 0, 0, 0, 0.2, 0.01, 0, 0.01, 0.3;
  EXPECT_EQ(c.root[3].rigid_body.inertia, inertia);

  ASSERT_EQ(c.blade.axis.size(), 2u);
  EXPECT_EQ(c.blade.axis[1].position, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(c.blade.axis[1].twist_deg, -8.0);  // degrees, as entered

  ASSERT_EQ(c.blade.sections.size(), 2u);
  const SectionStation& root = c.blade.sections[0];
  EXPECT_EQ(root.s, 0.0);
  EXPECT_EQ(root.I00, 1.0);
  EXPECT_EQ(root.I10, 0.01);
  EXPECT_EQ(root.I01, 0.002);
  EXPECT_EQ(root.I20, 0.1);
  EXPECT_EQ(root.I02, 0.01);
  EXPECT_EQ(root.I11, 0.003);
  EXPECT_EQ(root.EA, 1.0e8);
  EXPECT_EQ(root.EI_flap, 1.0e5);
  EXPECT_EQ(root.EI_lag, 1.0e6);
  EXPECT_EQ(root.EI_cross, 2.0e4);
  EXPECT_EQ(root.GJ, 1.0e4);
  EXPECT_EQ(root.tension_center, Eigen::Vector2d(0.01, 0.001));
  EXPECT_EQ(root.shear_center, Eigen::Vector2d(0.02, 0.002));
  EXPECT_EQ(root.EA_polar, 5.0);
  EXPECT_EQ(root.GA, Eigen::Vector2d(1.0e7, 2.0e7));
  const SectionStation& tip = c.blade.sections[1];
  EXPECT_EQ(tip.s, 1.0);
  EXPECT_EQ(tip.GJ, 5.0e3);
  EXPECT_EQ(tip.I10, 0.0);  // optional keys default to 0
  EXPECT_EQ(tip.I20, 0.0);
  EXPECT_EQ(tip.EI_cross, 0.0);
  EXPECT_EQ(tip.EA_polar, 0.0);
  EXPECT_EQ(tip.tension_center, Eigen::Vector2d::Zero());

  ASSERT_EQ(c.blade.point_masses.size(), 1u);
  EXPECT_EQ(c.blade.point_masses[0].s, 1.0);
  EXPECT_EQ(c.blade.point_masses[0].mass, 0.5);
  EXPECT_EQ(c.blade.point_masses[0].offset, Eigen::Vector3d(0, 0.01, 0));
  EXPECT_EQ(c.blade.mesh.elements, 20);
  EXPECT_TRUE(c.blade.mesh.nodes_s.empty());
  EXPECT_EQ(c.model.shape_functions, ShapeFunctions::translational);
  EXPECT_FALSE(c.model.geometric_stiffness);
}

TEST(CaseReader, MinimalCaseTakesTheDocumentedDefaults) {
  const Case c = ReadCaseString(std::string(kMinimalCase), kSource);
  EXPECT_EQ(c.name, "");
  EXPECT_EQ(c.rotor.omega, 0.0);
  EXPECT_EQ(c.rotor.blades, 1);
  EXPECT_EQ(c.rotor.gravity, Eigen::Vector3d::Zero());
  EXPECT_EQ(c.rotor.omega_profile.type, OmegaProfile::Type::constant);
  EXPECT_TRUE(c.root.empty());  // clamped at the hub centre
  EXPECT_EQ(c.blade.axis[0].twist_deg, 0.0);
  ASSERT_EQ(c.blade.sections.size(), 1u);  // one station: uniform blade
  const SectionStation& st = c.blade.sections[0];
  EXPECT_EQ(st.I10, 0.0);
  EXPECT_EQ(st.I01, 0.0);
  EXPECT_EQ(st.I20, 0.0);
  EXPECT_EQ(st.I02, 0.0);
  EXPECT_EQ(st.I11, 0.0);
  EXPECT_EQ(st.EI_cross, 0.0);
  EXPECT_EQ(st.shear_center, Eigen::Vector2d::Zero());
  EXPECT_EQ(st.GA, Eigen::Vector2d::Zero());
  EXPECT_TRUE(c.blade.point_masses.empty());
  EXPECT_EQ(c.blade.mesh.elements, 4);
  EXPECT_EQ(c.model.shape_functions, ShapeFunctions::complemented);
  EXPECT_TRUE(c.model.geometric_stiffness);
}

TEST(CaseReader, TableProfileExplicitNodesAndBentAxis) {
  // Axis of two segments, lengths 3 and 4 (total 7), turning by exactly 90 degrees.
  const std::string yaml = R"(rotor:
  omega: 10
  omega_profile: {type: table, points: [[0, 0], [1.5, 5], [3, 10]]}
blade:
  axis:
    - {x: 0, y: 0, z: 0}
    - {x: 3, y: 0, z: 0}
    - {x: 3, y: -4, z: 0}
  sections:
    - {s: 0, I00: 1, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1}
    - {s: 3, I00: 1, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1}
    - {s: 3, I00: 2, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1}
    - {s: 6.999999999999, I00: 2, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1}
  mesh: {nodes_s: [0, 3, 5, 7]}
)";
  const Case c = ReadCaseString(yaml, kSource);
  ASSERT_EQ(c.rotor.omega_profile.table.size(), 3u);
  EXPECT_EQ(c.rotor.omega_profile.type, OmegaProfile::Type::table);
  EXPECT_EQ(c.rotor.omega_profile.table[1], std::make_pair(1.5, 5.0));
  ASSERT_EQ(c.blade.sections.size(), 4u);
  EXPECT_EQ(c.blade.sections[2].I00, 2.0);  // a jump at s = 3
  EXPECT_EQ(c.blade.sections[3].s, 7.0);    // within 1e-9 of the length: put at the tip
  EXPECT_EQ(c.blade.mesh.elements, 0);
  EXPECT_EQ(c.blade.mesh.nodes_s, (std::vector<double>{0, 3, 5, 7}));
}

TEST(CaseReader, MessageNamesFileLineColumnKeyPathAndExpectation) {
  const std::string yaml = Replace(kFullCase, "GJ: 5.0e3", "GJ: -3");
  const InputError e = ErrorOf(yaml);
  EXPECT_EQ(e.file(), kSource);
  EXPECT_EQ(e.key_path(), "blade.sections[1].GJ");
  EXPECT_EQ(e.line(), LineOf(yaml, "GJ: -3"));
  EXPECT_EQ(e.column(), ColumnOf(yaml, "-3"));
  EXPECT_EQ(Message(e), "test.yaml:" + std::to_string(e.line()) + ":" + std::to_string(e.column()) +
                            ": blade.sections[1].GJ: expected a positive number, got -3");
}

// A blade change is the case with the values set at its key paths: blade 3's case equals the
// case read with those values written into it, [*] setting every list item; the others keep
// the common case, and the change's text is kept for writing the case back.
TEST(CaseReader, ABladeChangeIsTheCaseWithItsValuesSet) {
  const std::string changed =
      Replace(Replace(Replace(kFullCase, "    damping: 0.5", "    damping: 0.0"), "GJ: 5.0e3",
                      "GJ: 7.0e3"),
              "GJ: 1.0e4", "GJ: 7.0e3");
  const std::string base = Replace(
      kFullCase, "  blades: 3\n",
      "  blades: 3\n  blade_changes:\n    - { blade: 3, set: { \"root[1].damping\": 0.0, "
      "\"blade.sections[*].GJ\": 7.0e3 } }\n");
  const Case c = ReadCaseString(base, "test.yaml");
  const Case expected = ReadCaseString(changed, "test.yaml");
  ASSERT_EQ(c.blade_changes.size(), 1u);
  EXPECT_EQ(c.blade_changes[0].blade, 2);
  EXPECT_EQ(c.blade_changes[0].set,
            (std::vector<std::pair<std::string, std::string>>{{"root[1].damping", "0.0"},
                                                              {"blade.sections[*].GJ", "7.0e3"}}));
  const Case third = BladeCase(c, 2);
  EXPECT_EQ(third.root[1].damping, expected.root[1].damping);
  ASSERT_EQ(third.blade.sections.size(), expected.blade.sections.size());
  for (std::size_t i = 0; i < third.blade.sections.size(); ++i) {
    EXPECT_EQ(third.blade.sections[i].GJ, expected.blade.sections[i].GJ) << i;
    EXPECT_EQ(third.blade.sections[i].I00, expected.blade.sections[i].I00) << i;
  }
  EXPECT_EQ(expected.blade.sections[0].GJ, 7.0e3);
  EXPECT_TRUE(third.blade_changes.empty());
  EXPECT_EQ(BladeCase(c, 0).root[1].damping, 0.5);
  EXPECT_TRUE(BladeCase(c, 0).blade_changes.empty());
  EXPECT_EQ(c.inputs.size(), 1u);
  EXPECT_EQ(third.inputs.size(), 1u);  // the case's file, for the provenance of blade 3's results
  // what is common to the rotor is the case's, also when it is changed after reading (the
  // command line's --omega and --shape-functions): every blade's model has it
  Case overridden = c;
  overridden.rotor.omega = 12.5;
  overridden.model.shape_functions = ShapeFunctions::translational;
  const Model m = BuildModel(overridden);
  EXPECT_EQ(m.BladeModel(2).rotor.omega, 12.5);
  EXPECT_EQ(m.BladeModel(2).options.shape_functions, ShapeFunctions::translational);
  // a key path through a map the case does not have
  const InputError e = ErrorOf(Replace(
      kFullCase, "  blades: 3\n",
      "  blades: 3\n  blade_changes:\n    - { blade: 2, set: { \"root[0].rigid_body.mass\": 2.0 } }\n"));
  EXPECT_EQ(e.key_path(), "rotor.blade_changes[0].set.root[0].rigid_body.mass");
  EXPECT_NE(Message(e).find("the case has no root[0].rigid_body to change"), std::string::npos)
      << Message(e);
}

TEST(CaseReader, DuplicateKeyIsAnErrorAtItsSecondOccurrence) {
  const std::string yaml = Replace(kFullCase, "  blades: 3\n", "  blades: 3\n  omega: 50\n");
  const InputError e = ErrorOf(yaml);
  EXPECT_EQ(e.key_path(), "rotor.omega");
  EXPECT_EQ(e.line(), LineOf(yaml, "omega: 50"));
  EXPECT_EQ(e.column(), 3);
  EXPECT_NE(Message(e).find("duplicate key 'omega' (first given on line 3)"), std::string::npos);
}

TEST(CaseReader, UnknownKeyIsAnErrorListingTheExpectedKeys) {
  const std::string yaml = Replace(kFullCase, "GJ: 5.0e3", "GJJ: 5.0e3");
  const InputError e = ErrorOf(yaml);
  EXPECT_EQ(e.key_path(), "blade.sections[1].GJJ");
  EXPECT_EQ(e.line(), LineOf(yaml, "GJJ"));
  EXPECT_NE(Message(e).find("unknown key 'GJJ' (expected one of: s, r, r_R, I00,"), std::string::npos);

  EXPECT_EQ(ErrorOf(Replace(kFullCase, "model:", "modle:")).key_path(), "modle");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "twist_deg: -8.0", "twist: -8.0")).key_path(),
            "blade.axis[1].twist");
}

TEST(CaseReader, MissingRequiredKeyIsNamedWithItsParentsPosition) {
  const std::string yaml = Replace(kFullCase, "  omega: 100.0\n", "");
  const InputError e = ErrorOf(yaml);
  EXPECT_EQ(e.key_path(), "rotor.omega");
  EXPECT_EQ(e.line(), LineOf(yaml, "blades"));  // the rotor map starts there now
  EXPECT_NE(Message(e).find("missing required key 'omega'"), std::string::npos);

  EXPECT_EQ(ErrorOf(Replace(kMinimalCase, "  mesh: {elements: 4}\n", "")).key_path(), "blade.mesh");
  EXPECT_EQ(ErrorOf(Replace(kMinimalCase, "EI_lag: 1, ", "")).key_path(),
            "blade.sections[0].EI_lag");
  EXPECT_EQ(ErrorOf(Replace(kMinimalCase, "x: 2, ", "")).key_path(), "blade.axis[1].x");
}

TEST(CaseReader, YamlSyntaxErrorKeepsTheParsersPosition) {
  const std::string yaml = Replace(kFullCase, "gravity: [0, 0, -9.81]", "gravity: [0, 0, -9.81");
  const InputError e = ErrorOf(yaml);
  EXPECT_EQ(e.key_path(), "");
  EXPECT_GT(e.line(), 0);
  EXPECT_NE(Message(e).find("YAML syntax error"), std::string::npos);

  const InputError tab = ErrorOf("rotor:\n\tomega: 1\n");
  EXPECT_EQ(tab.line(), 2);
}

TEST(CaseReader, NonFiniteNumbersAreErrors) {
  const std::string nan = Replace(kFullCase, "EA: 1.0e8", "EA: .nan");
  const InputError e = ErrorOf(nan);
  EXPECT_EQ(e.key_path(), "blade.sections[0].EA");
  EXPECT_EQ(e.line(), LineOf(nan, ".nan"));
  EXPECT_NE(Message(e).find("(finite), got .nan"), std::string::npos);

  EXPECT_EQ(ErrorOf(Replace(kFullCase, "omega: 100.0", "omega: .inf")).key_path(), "rotor.omega");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "neutral_deg: 2.0", "neutral_deg: -.Inf")).key_path(),
            "root[1].neutral_deg");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "[0, 0, -9.81]", "[0, 0, -1e999]")).key_path(),
            "rotor.gravity[2]");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "I01: 0.002", "I01: nan")).key_path(),
            "blade.sections[0].I01");
}

// Magnitudes past 1e15 (SI) are not physical for a blade (case_reader.cc kMaxMagnitude):
// refused with the key path; 1e15 itself and the quasi-rigid 1e12 of the demo case are read.
TEST(CaseReader, NonPhysicalMagnitudesAreErrors) {
  const std::string huge = Replace(kFullCase, "EA: 1.0e8", "EA: 1.0e300");
  const InputError e = ErrorOf(huge);
  EXPECT_EQ(e.key_path(), "blade.sections[0].EA");
  EXPECT_EQ(e.line(), LineOf(huge, "1.0e300"));
  EXPECT_NE(Message(e).find("magnitude at most 1e+15"), std::string::npos) << Message(e);
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "[0, 0, -9.81]", "[0, 0, -2e15]")).key_path(),
            "rotor.gravity[2]");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "offset: [0.2, 0, 0]", "offset: [1e16, 0, 0]")).key_path(),
            "root[0].offset[0]");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "omega: 100.0", "omega: 1e200")).key_path(), "rotor.omega");
  EXPECT_EQ(ReadCaseString(Replace(kFullCase, "EA: 1.0e8", "EA: 1.0e15"), kSource)
                .blade.sections[0].EA,
            1e15);
  EXPECT_EQ(ReadCaseString(Replace(kFullCase, "[0, 0, -9.81]", "[0, 0, -1e15]"), kSource)
                .rotor.gravity(2),
            -1e15);
}

TEST(CaseReader, WrongTypesAreErrors) {
  const std::string quoted = Replace(kFullCase, "EI_lag: 1.0e6", "EI_lag: \"1.0e6\"");
  const InputError e = ErrorOf(quoted);
  EXPECT_EQ(e.key_path(), "blade.sections[0].EI_lag");
  EXPECT_NE(Message(e).find("expected a positive number, got the quoted string \"1.0e6\""),
            std::string::npos);

  const InputError map_for_list =
      ErrorOf(Replace(kMinimalCase, "  sections:\n    - {s: 0,", "  sections:\n    {s: 0,"));
  EXPECT_EQ(map_for_list.key_path(), "blade.sections");
  EXPECT_NE(Message(map_for_list).find("expected a list of section stations, got a map"),
            std::string::npos);

  EXPECT_EQ(ErrorOf(Replace(kFullCase, "omega: 100.0", "omega: [100]")).key_path(), "rotor.omega");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "omega: 100.0", "omega:")).key_path(), "rotor.omega");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "omega: 100.0", "omega: 0x64")).key_path(), "rotor.omega");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "[0.2, 0, 0]", "[0.2, 0]")).key_path(), "root[0].offset");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "geometric_stiffness: false", "geometric_stiffness: no"))
                .key_path(),
            "model.geometric_stiffness");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "hinge: flap", "hinge: flapp")).key_path(), "root[1].hinge");
  EXPECT_EQ(
      ErrorOf(Replace(kFullCase, "shape_functions: translational", "shape_functions: original"))
          .key_path(),
      "model.shape_functions");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "name: propeller-moment", "name: [a, b]")).key_path(),
            "name");
}

TEST(CaseReader, IntegersMustBeWholeAndInRange) {
  const std::string half = Replace(kFullCase, "blades: 3", "blades: 2.5");
  const InputError e = ErrorOf(half);
  EXPECT_EQ(e.key_path(), "rotor.blades");
  EXPECT_EQ(e.line(), LineOf(half, "2.5"));
  EXPECT_NE(Message(e).find("expected a whole number from 1 to 64, got 2.5"), std::string::npos);
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "blades: 3", "blades: 65")).key_path(), "rotor.blades");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "blades: 3", "blades: 0")).key_path(), "rotor.blades");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "elements: 20", "elements: 10001")).key_path(),
            "blade.mesh.elements");
  EXPECT_EQ(ReadCaseString(Replace(kFullCase, "blades: 3", "blades: 4.0"), kSource).rotor.blades,
            4);
}

TEST(CaseReader, UnsortedSectionsAreAnError) {
  const std::string yaml =
      Replace(kMinimalCase, "    - {s: 0, I00: 1, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1}\n",
              "    - {s: 0, I00: 1, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1}\n"
              "    - {s: 1.5, I00: 1, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1}\n"
              "    - {s: 1.0, I00: 1, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1}\n"
              "    - {s: 2, I00: 1, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1}\n");
  const InputError e = ErrorOf(yaml);
  EXPECT_EQ(e.key_path(), "blade.sections[2].s");
  EXPECT_EQ(e.line(), LineOf(yaml, "s: 1.0"));
  EXPECT_EQ(e.column(), ColumnOf(yaml, "1.0,"));
  EXPECT_NE(Message(e).find("got s = 1 after s = 1.5"), std::string::npos);
}

TEST(CaseReader, StationsMustCoverTheAxisWithAtMostTwoPerPoint) {
  const std::string three =
      Replace(kFullCase, "    - s: 1.0\n",
              "    - {s: 0.5, I00: 1, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1, GA: [1, 1]}\n"
              "    - {s: 0.5, I00: 1, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1, GA: [1, 1]}\n"
              "    - {s: 0.5, I00: 1, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1, GA: [1, 1]}\n"
              "    - s: 1.0\n");
  EXPECT_EQ(ErrorOf(three).key_path(), "blade.sections[3].s");
  const InputError short_tip = ErrorOf(Replace(kFullCase, "    - s: 1.0\n", "    - s: 0.9\n"));
  EXPECT_EQ(short_tip.key_path(), "blade.sections[1].s");
  EXPECT_NE(Message(short_tip).find("expected the last station at the axis length s = 1"),
            std::string::npos);
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "    - s: 0.0\n", "    - s: 0.1\n")).key_path(),
            "blade.sections[0].s");
  EXPECT_EQ(ErrorOf(Replace(kMinimalCase, "{s: 0,", "{s: 2.5,")).key_path(), "blade.sections[0].s");
  const std::string root_jump = Replace(
      kFullCase, "    - s: 1.0\n",
      "    - {s: 0, I00: 1, EA: 1, EI_flap: 1, EI_lag: 1, GJ: 1, GA: [1, 1]}\n    - s: 1.0\n");
  EXPECT_EQ(ErrorOf(root_jump).key_path(), "blade.sections[1].s");
  // A single station anywhere on the axis is a uniform blade.
  EXPECT_EQ(
      ReadCaseString(Replace(kMinimalCase, "{s: 0,", "{s: 1.2,"), kSource).blade.sections[0].s,
      1.2);
}

TEST(CaseReader, ShearStiffnessIsZeroEverywhereOrPositiveEverywhere) {
  const std::string yaml = Replace(kFullCase, "GA: [3.0e7, 4.0e7]", "GA: [3.0e7, 0]");
  const InputError e = ErrorOf(yaml);
  EXPECT_EQ(e.key_path(), "blade.sections[1].GA");
  EXPECT_EQ(e.line(), LineOf(yaml, "GA: [3.0e7, 0]"));
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "GA: [3.0e7, 4.0e7]", "GA: [3.0e7, -1]")).key_path(),
            "blade.sections[1].GA[1]");
}

TEST(CaseReader, DegenerateAxesAreErrors) {
  const std::string zero = Replace(kMinimalCase, "{x: 2, y: 0, z: 0}", "{x: 0, y: 0, z: 0}");
  const InputError e = ErrorOf(zero);
  EXPECT_EQ(e.key_path(), "blade.axis");
  EXPECT_EQ(e.line(), LineOf(zero, "    - {x"));
  EXPECT_NE(Message(e).find("non-zero length"), std::string::npos);

  const std::string doubled = Replace(kMinimalCase, "    - {x: 2, y: 0, z: 0}\n",
                                      "    - {x: 2, y: 0, z: 0}\n    - {x: 2, y: 0, z: 0}\n");
  EXPECT_EQ(ErrorOf(doubled).key_path(), "blade.axis[2]");

  const std::string back = Replace(kMinimalCase, "    - {x: 2, y: 0, z: 0}\n",
                                   "    - {x: 2, y: 0, z: 0}\n    - {x: 1, y: 0.5, z: 0}\n");
  const InputError turn = ErrorOf(back);
  EXPECT_EQ(turn.key_path(), "blade.axis[1]");
  EXPECT_NE(Message(turn).find("turns by 153.435 degrees"), std::string::npos);

  EXPECT_EQ(ErrorOf(Replace(kMinimalCase, "    - {x: 2, y: 0, z: 0}\n", "")).key_path(),
            "blade.axis");
}

TEST(CaseReader, NonRealizableMassDistributionIsAnError) {
  // I11^2 = 0.0016 > I20 I02 = 0.001.
  const std::string i11 = Replace(kFullCase, "I11: 0.003", "I11: 0.04");
  const InputError e = ErrorOf(i11);
  EXPECT_EQ(e.key_path(), "blade.sections[0].I11");
  EXPECT_EQ(e.line(), LineOf(i11, "I11: 0.04"));
  EXPECT_NE(Message(e).find("not realizable: expected I11^2 <= I20*I02"), std::string::npos);
  // I10^2 = 0.16 > I00 I20 = 0.1.
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "I10: 0.01", "I10: 0.4")).key_path(),
            "blade.sections[0].I10");
  // A first moment needs a second moment: I01 != 0 with I02 = 0.
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "GJ: 5.0e3", "GJ: 5.0e3\n      I01: 0.1")).key_path(),
            "blade.sections[1].I01");
  // On the Cauchy-Schwarz boundary (a thin line of mass) it is realizable.
  EXPECT_NO_THROW(
      ReadCaseString(Replace(kFullCase, "I11: 0.003", "I11: 0.0316227766016838"), kSource));
}

TEST(CaseReader, StiffnessAndMassMustBePositive) {
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "GJ: 1.0e4", "GJ: -3")).key_path(), "blade.sections[0].GJ");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "EI_flap: 1.0e5", "EI_flap: 0")).key_path(),
            "blade.sections[0].EI_flap");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "I00: 0.5", "I00: 0")).key_path(), "blade.sections[1].I00");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "I20: 0.1", "I20: -0.1")).key_path(),
            "blade.sections[0].I20");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "EA_polar: 5.0", "EA_polar: -5.0")).key_path(),
            "blade.sections[0].EA_polar");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "mass: 0.5", "mass: -0.5")).key_path(),
            "blade.point_masses[0].mass");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "{ s: 1.0, mass", "{ s: 1.1, mass")).key_path(),
            "blade.point_masses[0].s");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "omega: 100.0", "omega: -1")).key_path(), "rotor.omega");
  // EI_cross^2 = 1e11 = EI_flap EI_lag: singular.
  const InputError e =
      ErrorOf(Replace(kFullCase, "EI_cross: 2.0e4", "EI_cross: -316227.76601683794"));
  EXPECT_EQ(e.key_path(), "blade.sections[0].EI_cross");
  EXPECT_NE(Message(e).find("positive definite bending stiffness"), std::string::npos);
}

TEST(CaseReader, MeshNeedsExactlyOneOfElementsOrNodes) {
  const std::string both = Replace(kMinimalCase, "{elements: 4}", "{elements: 4, nodes_s: [0, 2]}");
  const InputError e = ErrorOf(both);
  EXPECT_EQ(e.key_path(), "blade.mesh");
  EXPECT_EQ(e.line(), LineOf(both, "mesh"));
  EXPECT_NE(Message(e).find("got both"), std::string::npos);
  const InputError neither = ErrorOf(Replace(kMinimalCase, "{elements: 4}", "{}"));
  EXPECT_EQ(neither.key_path(), "blade.mesh");
  EXPECT_NE(Message(neither).find("got neither"), std::string::npos);

  EXPECT_EQ(ErrorOf(Replace(kMinimalCase, "{elements: 4}", "{nodes_s: [0, 1, 1, 2]}")).key_path(),
            "blade.mesh.nodes_s[2]");
  EXPECT_EQ(ErrorOf(Replace(kMinimalCase, "{elements: 4}", "{nodes_s: [0, 1, 1.9]}")).key_path(),
            "blade.mesh.nodes_s[2]");
  EXPECT_EQ(ErrorOf(Replace(kMinimalCase, "{elements: 4}", "{nodes_s: [0.1, 2]}")).key_path(),
            "blade.mesh.nodes_s[0]");
  EXPECT_EQ(ErrorOf(Replace(kMinimalCase, "{elements: 4}", "{nodes_s: [0, 3]}")).key_path(),
            "blade.mesh.nodes_s[1]");
}

TEST(CaseReader, RootStepsAreCheckedByKind) {
  const std::string yaml = Replace(kFullCase, "stiffness: 10.0", "stiffness: -10.0");
  const InputError e = ErrorOf(yaml);
  EXPECT_EQ(e.key_path(), "root[1].stiffness");
  EXPECT_EQ(e.line(), LineOf(yaml, "stiffness: -10.0"));
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "damping: 0.5", "damping: -0.5")).key_path(),
            "root[1].damping");
  EXPECT_EQ(
      ErrorOf(Replace(kFullCase, "- offset: [0.2, 0, 0]", "- offset: [0.2, 0, 0]\n    hinge: lag"))
          .key_path(),
      "root[0].hinge");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "neutral_deg: 2.0", "angle_deg: 2.0")).key_path(),
            "root[1].angle_deg");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "    angle_deg: 1.0\n", "")).key_path(),
            "root[2].angle_deg");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "- offset: [0.2, 0, 0]", "- {}")).key_path(), "root[0]");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "- offset: [0.2, 0, 0]", "- flap")).key_path(), "root[0]");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "rotate: pitch", "rotate: twist")).key_path(),
            "root[2].rotate");
}

TEST(CaseReader, RigidBodyNeedsPositiveMassAndRealizableInertia) {
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "mass: 1.5", "mass: 0")).key_path(),
            "root[3].rigid_body.mass");
  const InputError asym = ErrorOf(Replace(kFullCase, "[0, 0.2, 0.01]", "[0, 0.2, 0.02]"));
  EXPECT_EQ(asym.key_path(), "root[3].rigid_body.inertia[2][1]");
  EXPECT_NE(Message(asym).find("symmetric"), std::string::npos);
  const InputError indefinite = ErrorOf(Replace(kFullCase, "[[0.1, 0, 0]", "[[-0.1, 0, 0]"));
  EXPECT_EQ(indefinite.key_path(), "root[3].rigid_body.inertia");
  EXPECT_NE(Message(indefinite).find("positive semi-definite"), std::string::npos);
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "[0, 0.01, 0.3]]", "[0, 0.01]]")).key_path(),
            "root[3].rigid_body.inertia[2]");
  // Zero inertia (a point mass) and a missing one are fine.
  const Case c = ReadCaseString(
      Replace(kFullCase, ", inertia: [[0.1, 0, 0], [0, 0.2, 0.01], [0, 0.01, 0.3]]", ""), kSource);
  EXPECT_EQ(c.root[3].rigid_body.inertia, Eigen::Matrix3d::Zero());
}

TEST(CaseReader, OmegaProfileIsCheckedByType) {
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "duration: 15.0", "duration: 0")).key_path(),
            "rotor.omega_profile.duration");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "duration: 15.0", "points: [[0, 1], [1, 2]]")).key_path(),
            "rotor.omega_profile.points");
  EXPECT_EQ(ErrorOf(Replace(kFullCase, "type: smooth_ramp", "type: linear")).key_path(),
            "rotor.omega_profile.type");
  const std::string table =
      Replace(kFullCase, "    type: smooth_ramp\n    omega: 6.0\n    duration: 15.0\n",
              "    type: table\n    points: [[0, 0], [2, 5], [2, 6]]\n");
  const InputError e = ErrorOf(table);
  EXPECT_EQ(e.key_path(), "rotor.omega_profile.points[2][0]");
  EXPECT_NE(Message(e).find("increasing strictly, got 2 after 2"), std::string::npos);
  EXPECT_EQ(ErrorOf(Replace(table, "[[0, 0], [2, 5], [2, 6]]", "[[0, 0]]")).key_path(),
            "rotor.omega_profile.points");
  EXPECT_EQ(ErrorOf(Replace(table, "[[0, 0], [2, 5], [2, 6]]", "[[0, 0], [1, 2, 3]]")).key_path(),
            "rotor.omega_profile.points[1]");
}

TEST(CaseReader, DocumentMustBeOneMap) {
  EXPECT_NE(Message(ErrorOf("")).find("empty"), std::string::npos);
  EXPECT_NE(Message(ErrorOf("# only a comment\n")).find("empty"), std::string::npos);
  const InputError list = ErrorOf("- rotor\n- blade\n");
  EXPECT_EQ(list.key_path(), "");
  EXPECT_EQ(list.line(), 1);
  EXPECT_NE(Message(list).find("expected a case"), std::string::npos);
  const InputError two = ErrorOf(std::string(kMinimalCase) + "---\n" + std::string(kMinimalCase));
  EXPECT_NE(Message(two).find("expected one YAML document, got more than one"), std::string::npos);
}

// yaml-cpp 0.7's LoadAll never returns on these (a yaml-cpp 0.7 bug).
TEST(CaseReader, StrayCommaIsASyntaxErrorNotAHang) {
  const InputError comma = ErrorOf(",\n");
  EXPECT_EQ(comma.line(), 1);
  EXPECT_NE(Message(comma).find("YAML syntax error"), std::string::npos);
  const InputError after = ErrorOf(std::string(kMinimalCase) + "--- ,\n");
  EXPECT_NE(Message(after).find("expected one YAML document"), std::string::npos);
}

TEST(CaseReader, ResourceLimitsAreErrorsNotCrashes) {
  const InputError deep = ErrorOf("rotor: " + std::string(100000, '[') + "\n");
  EXPECT_NE(Message(deep).find("nesting deeper"), std::string::npos);
  const InputError big = ErrorOf(std::string(kMinimalCase) + "#" + std::string(1 << 20, 'x'));
  EXPECT_NE(Message(big).find("1 MiB"), std::string::npos);
  std::string many_values = "rotor: [0";
  for (int i = 0; i < 250'000; ++i) many_values += ",0";
  EXPECT_NE(Message(ErrorOf(many_values + "]\n")).find("more than 250000 YAML nodes"),
            std::string::npos);
  const InputError name =
      ErrorOf("name: " + std::string(5000, 'n') + "\n" + std::string(kMinimalCase));
  EXPECT_EQ(name.key_path(), "name");
  std::string many_nodes = "0";
  for (int i = 0; i < 2001; ++i) many_nodes += ", 1";  // 2002 values; the count comes first
  const InputError nodes =
      ErrorOf(Replace(kMinimalCase, "{elements: 4}", "{nodes_s: [" + many_nodes + "]}"));
  EXPECT_EQ(nodes.key_path(), "blade.mesh.nodes_s");
  EXPECT_NE(Message(nodes).find("at most 2001"), std::string::npos);
}

TEST(CaseReader, FileErrorsAndFileSource) {
  const InputError missing = [] {
    try {
      ReadCaseFile("/nonexistent/case.yaml");
    } catch (const InputError& e) {
      return e;
    }
    return InputError("", "", "");
  }();
  EXPECT_EQ(missing.file(), "/nonexistent/case.yaml");
  EXPECT_EQ(missing.key_path(), "");
  EXPECT_NE(Message(missing).find("cannot open"), std::string::npos);
  EXPECT_THROW(ReadCaseFile(::testing::TempDir()), InputError);

  const std::string path = ::testing::TempDir() + "/case_reader_test_case.yaml";
  {
    std::ofstream out(path, std::ios::binary);
    out << kMinimalCase;
  }
  const Case c = ReadCaseFile(path);
  EXPECT_EQ(c.source, path);
  EXPECT_EQ(c.blade.mesh.elements, 4);

  std::filesystem::resize_file(path, (std::uintmax_t{16} << 20) + 1);  // sparse, cheap
  EXPECT_THROW(ReadCaseFile(path), InputError);
  std::filesystem::remove(path);
}

// validation/bad_input/: every file listed in expectations.txt is refused, by the reader or the
// model builder (which knows the mesh), with a message that contains its expected text, and
// every file in the folder is listed.
TEST(CaseReader, BadInputFolderMatchesItsExpectations) {
  const std::filesystem::path dir = testing::SourcePath("validation/bad_input");
  std::ifstream list(dir / "expectations.txt");
  ASSERT_TRUE(list) << "cannot open " << (dir / "expectations.txt");
  std::set<std::string> listed;
  std::string line;
  while (std::getline(list, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t tab = line.find('\t');
    ASSERT_NE(tab, std::string::npos) << line;
    const std::string file = line.substr(0, tab);
    const std::string expected = line.substr(tab + 1);
    listed.insert(file);
    try {
      BuildModel(ReadCaseFile((dir / file).string()));
      ADD_FAILURE() << file << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos)
          << file << ": '" << e.what() << "' does not contain '" << expected << "'";
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    }
  }
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".yaml") {
      EXPECT_EQ(listed.count(entry.path().filename().string()), 1u)
          << entry.path() << " is not in expectations.txt";
    }
  }
  EXPECT_GE(listed.size(), 15u);
}

}  // namespace
}  // namespace rotorbeam
