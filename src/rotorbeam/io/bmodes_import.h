#pragma once
// Import of a BModes v3 blade (main `.bmi` file and its section-property file) as a rotorbeam
// case. The mapping of every field, its signs and what is rejected are in
// docs/bmodes.md; the field names below are BModes' own (User's Guide to BModes, Bir 2007,
// "Main input file" and "Section properties file").

#include <string>
#include <vector>

#include "rotorbeam/mbs/case.h"

namespace rotorbeam {

/// Where a value was read: file and 1-based line (for messages and provenance comments).
struct BModesSource {
  std::string file;
  int line = 0;
};

/// One row of the section-property file, as entered (BModes' wind-turbine conventions).
struct BModesSection {
  BModesSource source;
  double sec_loc = 0;     ///< [-] distance from the blade root / flexible length
  double str_tw = 0;      ///< [deg] structural twist, positive toward feather
  double tw_iner = 0;     ///< [deg] orientation of the principal inertia axes, same sign
  double mass_den = 0;    ///< [kg/m]
  double flp_iner = 0;    ///< [kg m] flap mass moment of inertia (about the chordwise axis)
  double edge_iner = 0;   ///< [kg m] edge mass moment of inertia (about the normal axis)
  double flp_stff = 0;    ///< [N m^2]
  double edge_stff = 0;   ///< [N m^2]
  double tor_stff = 0;    ///< [N m^2]
  double axial_stff = 0;  ///< [N]
  double cg_offst = 0;    ///< [m] chordwise, from the reference axis, positive toward the TE
  double sc_offst = 0;    ///< [m] the same for the shear center
  double tc_offst = 0;    ///< [m] the same for the tension center
};

/// The BModes fields that define a blade, as entered, each with the line it came from.
struct BModesBlade {
  std::string bmi_file;
  std::string sec_props_file;  ///< resolved relative to the .bmi file's folder
  std::string title;
  double rot_rpm = 0, rpm_mult = 1;      ///< [rpm], [-]
  double radius = 0, hub_rad = 0;        ///< [m] along the coned blade axis
  double precone = 0, bl_thp = 0;        ///< [deg]
  double tip_mass = 0;                   ///< [kg]
  double cm_loc = 0, cm_axial = 0;       ///< [m] tip-mass c.m. offsets (chordwise, axial)
  double ixx_tip = 0, iyy_tip = 0, izz_tip = 0;  ///< [kg m^2] about the tip-mass c.m.
  double ixy_tip = 0, izx_tip = 0, iyz_tip = 0;  ///< [kg m^2] products of inertia
  /// The ten property multipliers, in file order.
  double sec_mass_mult = 1, flp_iner_mult = 1, lag_iner_mult = 1, flp_stff_mult = 1,
         edge_stff_mult = 1, tor_stff_mult = 1, axial_stff_mult = 1, cg_offst_mult = 1,
         sc_offst_mult = 1, tc_offst_mult = 1;
  std::vector<double> el_loc;  ///< [-] element boundaries / flexible length
  std::vector<BModesSection> sections;
  /// Line of each field in the .bmi file, by BModes name (for provenance comments).
  std::vector<std::pair<std::string, int>> lines;

  int LineOf(const std::string& field) const;
  double flexible_length() const { return radius - hub_rad; }
};

/// Reads and checks a BModes v3 blade. Throws InputError naming the file, line and field for
/// a malformed file, a tower, guy wires, a hub connection other than cantilevered, or a value
/// that has no rotorbeam equivalent.
BModesBlade ReadBModesBlade(const std::string& bmi_path);

/// The same from text (`bmi_name` names it in messages); the section-property file is read
/// from `sec_props_text` instead of the file the .bmi names.
BModesBlade ReadBModesBladeString(const std::string& bmi_text, const std::string& bmi_name,
                                  const std::string& sec_props_text);

/// The equivalent rotorbeam case (docs/bmodes.md): one blade, clamped at the hub radius behind
/// the precone and pitch, mesh nodes at el_loc and between them (each BModes element split
/// into equal ones), a tip mass as rigidly attached point masses.
Case MakeCaseFromBModes(const BModesBlade& blade);

/// The case as YAML (docs/case-file.md), each value with a comment saying where it came from.
std::string WriteBModesCaseYaml(const BModesBlade& blade, const Case& c);

/// The whole import of `rotorbeam import-bmodes` and Python's import_bmodes(): the blade, its
/// case file's text, and that text read back (source `case_name`) by the case reader and
/// checked by the model builder as `check` does. A failure there is a value the importer let
/// through, thrown as InputError against the BModes file.
struct BModesImport {
  BModesBlade blade;
  std::string yaml;
  Case c;  ///< ReadCaseString(yaml, case_name)
};
BModesImport ImportBModes(const std::string& bmi_path, const std::string& case_name);

}  // namespace rotorbeam
