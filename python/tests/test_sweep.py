"""sweep(), import_bmodes() and the arguments' errors from Python, against the built command
line's output for the same case and options."""

import math

import numpy as np
import pytest

import rotorbeam
from conftest import CASES, SOURCE_DIR, TWISTED, assert_json_close, without_provenance

ARTICULATED = CASES / "articulated_rotor.yaml"
CERT_TEST = SOURCE_DIR / "src/rotorbeam/io/test/bmodes_certtest/Test01_nonunif_blade.bmi"


def test_speed_sweep_equals_the_cli(cli, tmp_path):
    result = rotorbeam.sweep(rotorbeam.load_case(str(TWISTED)), omega_range=(0, 30, 4), modes=3)
    expected = cli("sweep", TWISTED, "--omega-range", "0:30:4", "--modes", "3", tmp=tmp_path)
    assert_json_close(result.to_dict(), expected)
    assert result.parameter == "omega_rad_s" and result.input is None
    np.testing.assert_array_equal(result.values, [0, 10, 20, 30])
    np.testing.assert_array_equal(result.omega, result.values)
    assert result.converged == [True] * 4 and result.messages == [""] * 4
    for i, point in enumerate(expected["points"]):
        np.testing.assert_array_equal(result.tip_displacement[i], point["tip"]["displacement"])
        assert result.tip_elastic_twist_deg[i] == point["tip"]["elastic_twist_deg"]
        np.testing.assert_array_equal(result.root_force[i], point["root_loads"]["force"])
        np.testing.assert_array_equal(result.frequency_hz[i],
                                      [m["frequency_hz"] for m in point["modes"]])
    # the same speeds as a list
    listed = rotorbeam.sweep(rotorbeam.load_case(str(TWISTED)), speeds=[0, 10, 20, 30], modes=3)
    assert listed.to_dict() == result.to_dict()


def test_pitch_sweep_equals_the_cli(cli, tmp_path):
    case = rotorbeam.load_case(str(ARTICULATED))
    result = rotorbeam.sweep(case, pitch=[4.0, 8.0, 12.0])
    expected = cli("sweep", ARTICULATED, "--pitch", "4:12:3", tmp=tmp_path)
    assert_json_close(result.to_dict(), expected)
    assert result.parameter == "pitch_deg"
    assert result.input == expected["sweep"]["input"]
    np.testing.assert_array_equal(result.hinges_deg["pitch_deg"],
                                  [p["hinges"]["pitch_deg"] for p in expected["points"]])
    assert result.frequency_hz.shape == (3, 0)
    # each point is the equilibrium of the case with that collective (the pitch hinge's
    # neutral angle): started from the previous point, it converges to the same state
    d = case.to_dict()
    step = next(i for i, s in enumerate(d["root"]) if s.get("hinge") == "pitch")
    d["root"][step]["neutral_deg"] = 12.0
    alone = rotorbeam.equilibrium(rotorbeam.case_from_dict(d))
    np.testing.assert_allclose(result.tip_displacement[2], alone.tip_displacement,
                               rtol=1e-8, atol=1e-12)


def test_a_failed_point_is_reported_not_raised(tmp_path):
    # one Newton iteration per continuation step does not reach 30 rad/s from rest
    result = rotorbeam.sweep(rotorbeam.load_case(str(TWISTED)), speeds=[30.0], max_iterations=1)
    assert result.converged == [False]
    assert "did not converge" in result.messages[0]
    assert math.isnan(result.tip_elastic_twist_deg[0])
    assert result.to_dict()["points"][0]["tip"] is None


def test_a_case_without_pitch_input_cannot_be_swept_in_pitch():
    d = rotorbeam.load_case(str(TWISTED)).to_dict()
    d["root"] = [s for s in d["root"] if s.get("rotate") != "pitch" and s.get("hinge") != "pitch"]
    with pytest.raises(rotorbeam.InputError) as info:
        rotorbeam.sweep(rotorbeam.case_from_dict(d), pitch=[1.0, 2.0])
    assert info.value.key_path == "root"
    assert "no pitch to sweep" in str(info.value)


@pytest.mark.parametrize("kwargs, key_path", [
    ({}, "pitch / omega_range / speeds"),
    ({"pitch": [1.0], "speeds": [1.0]}, "pitch / omega_range / speeds"),
    ({"pitch": [100.0]}, "pitch"),
    ({"speeds": []}, "speeds"),
    ({"speeds": [-1.0]}, "speeds"),
    ({"omega_range": (0, 10)}, "omega_range"),
    ({"speeds": [1.0], "modes": -1}, "modes"),
    ({"speeds": [1.0], "max_iterations": 0}, "max_iterations"),
    ({"speeds": [1.0], "shape_functions": "none"}, "shape_functions"),
    ({"speeds": [1.0], "omega": 10.0}, "omega"),
    ({"omega_range": (0, 10, 10001)}, "omega_range"),
    ({"omega_range": (0, 10, float("inf"))}, "omega_range"),
])
def test_bad_arguments_are_input_errors_naming_the_argument(kwargs, key_path):
    with pytest.raises(rotorbeam.InputError) as info:
        rotorbeam.sweep(rotorbeam.load_case(str(TWISTED)), **kwargs)
    assert isinstance(info.value, ValueError)
    assert info.value.key_path == key_path
    assert info.value.file == "arguments"
    assert str(info.value).startswith(f"arguments: {key_path}: expected")


def test_every_analysis_reports_a_bad_argument_as_an_input_error():
    case = rotorbeam.load_case(str(TWISTED))
    for call, key_path in [(lambda: rotorbeam.equilibrium(case, max_iterations=0), "max_iterations"),
                           (lambda: rotorbeam.modes(case, count=0), "count"),
                           (lambda: rotorbeam.campbell(case, omega_range=(5, 1, 3)), "omega_range"),
                           (lambda: rotorbeam.linearize(case, blade=9), "blade"),
                           (lambda: rotorbeam.simulate(case, t_end=0.1, dt=0.01, model="x"), "model")]:
        with pytest.raises(rotorbeam.InputError) as info:
            call()
        assert info.value.key_path == key_path


def test_import_bmodes_writes_what_the_cli_writes(cli, tmp_path):
    import subprocess
    ours = tmp_path / "python.yaml"
    case = rotorbeam.import_bmodes(str(CERT_TEST), out=str(ours))
    theirs = tmp_path / "cli.yaml"
    proc = subprocess.run([cli.binary, "import-bmodes", str(CERT_TEST), "-o", str(theirs)],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert ours.read_text() == theirs.read_text()
    assert case.to_dict() == rotorbeam.load_case(str(theirs)).to_dict()
    assert without_provenance(rotorbeam.modes(case, count=3).to_dict()) == \
        without_provenance(rotorbeam.modes(rotorbeam.load_case(str(theirs)), count=3).to_dict())


def test_import_bmodes_refuses_a_bad_file(tmp_path):
    bad = tmp_path / "bad.bmi"
    bad.write_text("not a BModes file\n")
    with pytest.raises(rotorbeam.InputError) as info:
        rotorbeam.import_bmodes(str(bad))
    assert info.value.file == str(bad)
