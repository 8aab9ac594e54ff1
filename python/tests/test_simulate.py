"""simulate from Python against `rotorbeam simulate --json`, and its arrays."""

import subprocess

import numpy as np
import pytest

import rotorbeam
from conftest import CASES, HUB_SUPPORT, PROPELLER, TWISTED, assert_json_close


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
    for b, blade in enumerate(expected["blades"], start=1):  # 1-based, as in the JSON
        np.testing.assert_array_equal(result.tip_displacement_of(b), blade["tip_displacement"])
        np.testing.assert_array_equal(result.tip_elastic_twist_deg_of(b), blade["tip_elastic_twist_deg"])
        for key, values in result.energy_of(b).items():
            np.testing.assert_array_equal(values, blade["energy"][key])
        loads = result.root_loads_of(b)
        np.testing.assert_array_equal(loads["force"], blade["root_loads"]["force"])
        np.testing.assert_array_equal(loads["moment"], blade["root_loads"]["moment"])
        assert {k: list(v) for k, v in result.hinges_deg_of(b).items()} == blade["hinges_deg"]
    assert result.tip_displacement_of(1).shape == (n, 3)


def test_simulate_from_equilibrium_stays_there():
    case = rotorbeam.load_case(str(PROPELLER))
    result = rotorbeam.simulate(case, t_end=0.02, dt=0.01)
    twist = result.tip_elastic_twist_deg_of(1)
    assert twist[0] == pytest.approx(rotorbeam.equilibrium(case).tip_elastic_twist_deg, rel=1e-9)
    np.testing.assert_allclose(twist, twist[0], rtol=1e-6)
    assert result.t[-1] == pytest.approx(0.02)
    with pytest.raises(IndexError, match="blade: expected 1 to 1"):
        result.energy_of(2)
    with pytest.raises(IndexError, match="1-based"):
        result.energy_of(0)


def test_simulate_checks_its_options():
    case = rotorbeam.load_case(str(PROPELLER))
    with pytest.raises(ValueError, match="from_state"):
        rotorbeam.simulate(case, 0.1, 0.01, from_state="rest")
    with pytest.raises(ValueError, match="rho_inf"):
        rotorbeam.simulate(case, 0.1, 0.01, rho_inf=1.5)
    with pytest.raises(ValueError, match="dt"):
        rotorbeam.simulate(case, 0.1, 0.0)


@pytest.fixture
def constant_speed_case(tmp_path):
    """The articulated rotor (4 blades, gravity, hinges, a damper) at its constant speed, the
    tip force step early: what --model modal accepts, with a response to reduce."""
    text = (CASES / "articulated_rotor.yaml").read_text(encoding="utf-8")
    text = "\n".join(line for line in text.splitlines() if "omega_profile" not in line)
    assert "start: 5.0" in text
    path = tmp_path / "constant_speed.yaml"
    path.write_text(text.replace("start: 5.0", "start: 0.01") + "\n", encoding="utf-8")
    return path


def test_simulate_modal_equals_the_cli(constant_speed_case, cli_simulate, tmp_path):
    case = rotorbeam.load_case(str(constant_speed_case))
    result = rotorbeam.simulate(case, t_end=0.05, dt=0.01, substeps=2, model="modal",
                                modal_modes=6)
    expected = cli_simulate("simulate", constant_speed_case, "--t-end", "0.05", "--dt", "0.01",
                            "--substeps", "2", "--model", "modal", "--modal-modes", "6",
                            tmp=tmp_path)
    assert expected["model"] == "modal"
    assert_json_close(result.to_dict(), expected)
    assert result.completed and len(result) == 6
    tip = result.tip_displacement_of(1)
    assert np.ptp(tip[:, 2]) > 1e-6  # the step moved the tip: not a trivial comparison
    full = rotorbeam.simulate(case, t_end=0.05, dt=0.01, substeps=2)
    assert full.to_dict()["model"] == "full"
    assert rotorbeam.simulate(case, t_end=0.05, dt=0.01, substeps=2,
                              model="full").to_dict() == full.to_dict()


def cli_error(cli, *args):
    """The message of a `rotorbeam` run that must exit 2, less the "rotorbeam: error: "."""
    proc = subprocess.run([cli.binary, *map(str, args), "--quiet"], capture_output=True,
                          text=True, timeout=600)
    assert proc.returncode == 2, proc.stderr
    prefix = "rotorbeam: error: "
    assert proc.stderr.startswith(prefix), proc.stderr
    return proc.stderr[len(prefix):].rstrip("\n")


def test_simulate_modal_refuses_what_the_cli_refuses(constant_speed_case, cli_simulate):
    spin_up = CASES / "spin_up.yaml"
    for path, kwargs, args, key in [
        (spin_up, {}, [], "rotor.omega_profile"),
        (constant_speed_case, {"from_state": "undeformed"}, ["--from", "undeformed"], "--from"),
        (constant_speed_case, {"modal_modes": 100000}, ["--modal-modes", "100000"],
         "--modal-modes"),
    ]:
        with pytest.raises(rotorbeam.InputError) as info:
            rotorbeam.simulate(rotorbeam.load_case(str(path)), 0.1, 0.01, model="modal", **kwargs)
        assert info.value.key_path == key
        assert str(info.value) == cli_error(cli_simulate, "simulate", path, "--model", "modal",
                                            *args)


def test_simulate_checks_its_model_options():
    case = rotorbeam.load_case(str(PROPELLER))
    with pytest.raises(ValueError, match="model: expected 'full' or 'modal', got 'reduced'"):
        rotorbeam.simulate(case, 0.1, 0.01, model="reduced")
    with pytest.raises(ValueError, match="modal_modes"):
        rotorbeam.simulate(case, 0.1, 0.01, model="modal", modal_modes=0)
    with pytest.raises(ValueError, match="modal_modes"):  # as the CLI: checked for either model
        rotorbeam.simulate(case, 0.1, 0.01, modal_modes=0)


def test_a_rotor_on_a_hub_support(cli_simulate, tmp_path):
    # the case round-trips with its support; simulate and equilibrium give the CLI's results,
    # the support's series by name; the analyses of blades on a fixed hub refuse it as the CLI
    case = rotorbeam.load_case(str(HUB_SUPPORT))
    data = case.to_dict()
    assert data["hub"]["support"]["y"] == {"mass": 3283.6, "stiffness": 1.2405e6, "damping": 25539.4}
    assert rotorbeam.case_from_dict(data).to_dict() == data
    result = rotorbeam.simulate(case, 0.3, 0.01)
    expected = cli_simulate("simulate", HUB_SUPPORT, "--t-end", "0.3", "--dt", "0.01", tmp=tmp_path)
    assert_json_close(result.to_dict(), expected)
    assert set(result.support) == {"x_m", "y_m", "z_m"}
    np.testing.assert_array_equal(result.support["z_m"], expected["support"]["z_m"])
    np.testing.assert_array_equal(result.energy_less_drive_work, expected["energy_less_drive_work"])
    np.testing.assert_array_equal(result.drive_torque_of(2), expected["blades"][1]["drive_torque_Nm"])
    eq = cli_simulate("equilibrium", HUB_SUPPORT, tmp=tmp_path)
    assert rotorbeam.equilibrium(case).to_dict()["support"] == eq["support"]
    for run, args in [(lambda: rotorbeam.modes(case), ["modes"]),
                      (lambda: rotorbeam.campbell(case, omega_range=(0.0, 20.0, 3)),
                       ["campbell", "--omega-range", "0:20:3"]),
                      (lambda: rotorbeam.simulate(case, 0.1, 0.01, model="modal"),
                       ["simulate", "--model", "modal"])]:
        with pytest.raises(rotorbeam.InputError) as info:
            run()
        assert info.value.key_path == "hub.support"
        assert str(info.value) == cli_error(cli_simulate, args[0], HUB_SUPPORT, *args[1:])
