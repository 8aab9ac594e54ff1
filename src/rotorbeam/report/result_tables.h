#pragma once
// CSV tables of results (a header row, SI units named in it).

#include <string>

#include "rotorbeam/analysis/campbell.h"
#include "rotorbeam/analysis/modes.h"
#include "rotorbeam/analysis/stability.h"
#include "rotorbeam/mbs/model.h"

namespace rotorbeam {

/// One row per speed: omega [rad/s], then per branch its frequency [Hz], per rev and
/// damping ratio.
std::string CampbellCsv(const CampbellResult& c);

/// `stability --out` (stability.csv): one row per speed and mode, omega [rad/s], the mode's
/// label, frequency in the non-rotating frame [Hz], damping ratio and real part [1/s]; a
/// failed speed has no rows.
std::string StabilityCsv(const StabilityResult& s);

/// Mode shapes at the nodes (`modes --out`, mode_shapes.csv): per mode and node, the arc
/// length and the real part of the node's motion in the hub-fixed directions along the axis,
/// in the rotor plane across it (lag, toward the lead) and normal to it (flap, up)
/// (SpanBasisAt), the hinges' rigid motion included (Mode::nodes); rotations as torsion
/// (about the axis) and the slopes of the lag and flap translations. The shape normalized to
/// a largest nodal translation [m] or rotation [rad] (the hinges' motion included) of 1, with its
/// generalized mass. Of identical blades' modes, each once, with its multiplicity.
std::string ModeShapesCsv(const Model& model, const ModesResult& modes);

/// The deformed blade at an equilibrium q (`equilibrium --out`, deflection.csv), per node:
/// the arc length; the node's position in the hub frame, undeformed (hinges at zero) and
/// deformed (the hinges at their angles and the elastic displacement) [m]; the elastic
/// displacement and rotation relative to the floating frame, in its axes [m, rad]; and the
/// elastic twist about the axis [deg].
std::string DeflectionCsv(const Model& model, const Eigen::VectorXd& q);

}  // namespace rotorbeam
