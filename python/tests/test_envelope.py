"""Solver robustness over the operating envelope of every example case: rotor
speed 0 to 1.5 x nominal, collective pitch -10 to 20 deg where the case has a pitch (a rigid
pitch rotation or a pitch hinge's neutral angle), both shape-function choices; equilibrium
and modes must succeed everywhere with finite, non-negative frequencies and damping ratios
in [-1, 1]. A case's blades on a hub support are taken on a fixed hub."""

import copy
import math

import pytest

import rotorbeam
from conftest import CASES

SPEEDS = [k / 6 * 1.5 for k in range(7)]  # fractions of the nominal speed
PITCHES_DEG = [-10, -5, 0, 5, 10, 15, 20]


def _with_pitch(data, pitch_deg):
    d = copy.deepcopy(data)
    for step in d.get("root", []):
        if step.get("rotate") == "pitch":
            step["angle_deg"] = pitch_deg
        if step.get("hinge") == "pitch":
            step["neutral_deg"] = pitch_deg
    return d


def _has_pitch(data):
    return any(s.get("rotate") == "pitch" or s.get("hinge") == "pitch"
               for s in data.get("root", []))


@pytest.mark.parametrize("name", sorted(p.stem for p in CASES.glob("*.yaml")))
@pytest.mark.parametrize("shape_functions", ["complemented", "translational"])
def test_equilibrium_and_modes_over_the_envelope(name, shape_functions):
    data = rotorbeam.load_case(str(CASES / f"{name}.yaml")).to_dict()
    data["rotor"]["blades"] = 1  # identical blades: one shows whether the solvers converge
    data.pop("hub", None)  # on a fixed hub: modes are of blades on a fixed hub
    nominal = data["rotor"]["omega"]
    pitches = PITCHES_DEG if _has_pitch(data) else [None]
    for pitch in pitches:
        case = rotorbeam.case_from_dict(data if pitch is None else _with_pitch(data, pitch))
        for fraction in SPEEDS:
            omega = fraction * nominal
            where = f"{name}, pitch {pitch} deg, omega {omega:g} rad/s, {shape_functions}"
            result = rotorbeam.modes(case, omega=omega, shape_functions=shape_functions,
                                     count=6).to_dict()
            assert result["equilibrium"]["converged"], where
            for mode in result["modes"]:
                assert math.isfinite(mode["frequency_hz"]) and mode["frequency_hz"] >= 0, where
                assert -1 <= mode["damping_ratio"] <= 1, where
