"""simulate from Python against `rotorbeam simulate --json`, and its arrays."""

import subprocess

import numpy as np
import pytest

import rotorbeam
from conftest import PROPELLER, TWISTED, assert_json_close


@pytest.fixture(scope="module")
def cli_simulate(cli):
    proc = subprocess.run([cli.binary, "simulate", "--help"], capture_output=True, text=True)
    if proc.returncode != 0:
        pytest.skip("the built command line has no simulate command yet")
    return cli


@pytest.mark.parametrize("path, kwargs, args", [
    (PROPELLER, {"t_end": 0.05, "dt": 0.005, "from_state": "undeformed"},
     ["--t-end", "0.05", "--dt", "0.005", "--from", "undeformed"]),
    (TWISTED, {"t_end": 0.02, "dt": 0.01, "rho_inf": 0.5, "substeps": 2, "omega": 20.0},
     ["--t-end", "0.02", "--dt", "0.01", "--rho-inf", "0.5", "--substeps", "2", "--omega", "20"]),
])
def test_simulate_equals_the_cli(path, kwargs, args, cli_simulate, tmp_path):
    result = rotorbeam.simulate(rotorbeam.load_case(str(path)), **kwargs)
    expected = cli_simulate("simulate", path, *args, tmp=tmp_path)
    assert_json_close(result.to_dict(), expected)
    assert result.completed
    n = len(expected["t"])
    assert len(result) == n
    np.testing.assert_array_equal(result.t, expected["t"])
    np.testing.assert_array_equal(result.psi_deg, expected["psi_deg"])
    np.testing.assert_array_equal(result.omega, expected["omega"])
    for b, blade in enumerate(expected["blades"]):
        np.testing.assert_array_equal(result.tip_displacement_of(b), blade["tip_displacement"])
        np.testing.assert_array_equal(result.tip_elastic_twist_deg_of(b), blade["tip_elastic_twist_deg"])
        for key, values in result.energy_of(b).items():
            np.testing.assert_array_equal(values, blade["energy"][key])
        loads = result.root_loads_of(b)
        np.testing.assert_array_equal(loads["force"], blade["root_loads"]["force"])
        np.testing.assert_array_equal(loads["moment"], blade["root_loads"]["moment"])
        assert {k: list(v) for k, v in result.hinges_deg_of(b).items()} == blade["hinges_deg"]
    assert result.tip_displacement_of(0).shape == (n, 3)


def test_simulate_from_equilibrium_stays_there():
    case = rotorbeam.load_case(str(PROPELLER))
    result = rotorbeam.simulate(case, t_end=0.02, dt=0.01)
    twist = result.tip_elastic_twist_deg_of(0)
    assert twist[0] == pytest.approx(rotorbeam.equilibrium(case).tip_elastic_twist_deg, rel=1e-9)
    np.testing.assert_allclose(twist, twist[0], rtol=1e-6)
    assert result.t[-1] == pytest.approx(0.02)
    with pytest.raises(IndexError):
        result.energy_of(1)


def test_simulate_checks_its_options():
    case = rotorbeam.load_case(str(PROPELLER))
    with pytest.raises(ValueError, match="from_state"):
        rotorbeam.simulate(case, 0.1, 0.01, from_state="rest")
    with pytest.raises(ValueError, match="rho_inf"):
        rotorbeam.simulate(case, 0.1, 0.01, rho_inf=1.5)
    with pytest.raises(ValueError, match="dt"):
        rotorbeam.simulate(case, 0.1, 0.0)
