"""rotorbeam.stability(): the same analysis as `rotorbeam stability`, its result as arrays."""

import math

import numpy as np
import pytest

import rotorbeam
from conftest import GROUND_RESONANCE, assert_json_close


@pytest.fixture(scope="module")
def ground_resonance():
    return rotorbeam.load_case(str(GROUND_RESONANCE))


def test_stability_equals_the_cli(ground_resonance, cli, tmp_path):
    result = rotorbeam.stability(ground_resonance, omega_range=(10, 30, 3), modes=3)
    expected = cli("stability", GROUND_RESONANCE, "--omega-range", "10:30:3", "--modes", "3",
                   tmp=tmp_path)
    assert_json_close(result.to_dict(), expected)
    assert result.method == "mbc" and result.modes_per_blade == 3
    np.testing.assert_array_equal(result.omega, [10, 20, 30])
    assert result.labels == [m["label"] for m in expected["modes"]]
    assert result.frequency_hz.shape == (len(result.labels), 3)
    reg = result.branch("L1 regressing")
    json_reg = next(m for m in expected["modes"] if m["label"] == "L1 regressing")
    np.testing.assert_array_equal(reg.real_part, json_reg["real_part"])
    assert result.stable == [True, True, True] and result.unstable == []
    assert result.failure == ["", "", ""]
    with pytest.raises(KeyError):
        result.branch("X9 sideways")


def test_one_damper_off_is_unstable_by_floquet(ground_resonance):
    d = ground_resonance.to_dict()
    d["rotor"]["blade_changes"] = [{"blade": 4, "set": {"root[2].damping": 0.0}}]
    case = rotorbeam.case_from_dict(d)
    result = rotorbeam.stability(case, omega_range=(20, 30, 3), modes=2)
    assert result.method == "floquet"
    assert len(result.unstable) == 1
    start, stop, growth = result.unstable[0]
    assert 20 <= start < stop <= 30 and growth > 0.1
    # the largest real part per speed, from the arrays, is the range's
    assert np.nanmax(result.real_part) == pytest.approx(growth, rel=1e-15)
    # the speeds solved one after another: the same numbers
    in_turn = rotorbeam.stability(case, omega_range=(20, 30, 3), modes=2, threads=1)
    assert np.array_equal(in_turn.real_part, result.real_part, equal_nan=True)
    assert np.array_equal(in_turn.frequency_hz, result.frequency_hz, equal_nan=True)


def test_stability_checks_its_arguments(ground_resonance):
    with pytest.raises(ValueError, match="method"):
        rotorbeam.stability(ground_resonance, method="hill")
    with pytest.raises(ValueError, match="omega_range"):
        rotorbeam.stability(ground_resonance, omega_range=(10, 10, 3))
    with pytest.raises(ValueError, match="modes"):
        rotorbeam.stability(ground_resonance, omega_range=(10, 20, 2), modes=0)
    with pytest.raises(ValueError, match="threads"):
        rotorbeam.stability(ground_resonance, omega_range=(10, 20, 2), threads=0)
    with pytest.raises(ValueError, match="a blade's generalized coordinates"):
        rotorbeam.stability(ground_resonance, omega_range=(10, 20, 2), modes=500)
    d = ground_resonance.to_dict()
    d["rotor"]["blades"] = 2
    with pytest.raises(ValueError, match="three blades"):
        rotorbeam.stability(rotorbeam.case_from_dict(d), omega_range=(10, 20, 2), method="mbc")
    assert math.isfinite(rotorbeam.stability(rotorbeam.case_from_dict(d), omega_range=(10, 20, 2),
                                             modes=2).real_part[0, 0])
