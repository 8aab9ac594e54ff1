"""Every analysis from Python against the built command line's --json for the same case and
options, and the arrays against the to_dict() values and each other."""

import math
import subprocess

import numpy as np
import pytest

import rotorbeam
from conftest import CASES, PITCH_LINK, PROPELLER, TWISTED, assert_json_close, without_provenance


@pytest.fixture(scope="module")
def propeller():
    return rotorbeam.load_case(str(PROPELLER))


@pytest.fixture(scope="module")
def twisted():
    return rotorbeam.load_case(str(TWISTED))


@pytest.mark.parametrize("path, kwargs, args", [
    (PROPELLER, {}, []),
    (PROPELLER, {"shape_functions": "translational"}, ["--shape-functions", "translational"]),
    (PROPELLER, {"omega": 30.0}, ["--omega", "30"]),
    (TWISTED, {"max_iterations": 20}, ["--max-iterations", "20"]),
    (PITCH_LINK, {}, []),
])
def test_equilibrium_equals_the_cli(path, kwargs, args, cli, tmp_path):
    eq = rotorbeam.equilibrium(rotorbeam.load_case(str(path)), **kwargs)
    expected = cli("equilibrium", path, *args, tmp=tmp_path)
    assert_json_close(eq.to_dict(), expected)
    assert eq.converged
    assert eq.omega == expected["omega"]
    assert eq.iterations == expected["iterations"]
    np.testing.assert_array_equal(eq.tip_displacement, expected["tip"]["displacement"])
    assert eq.tip_elastic_twist_deg == expected["tip"]["elastic_twist_deg"]
    np.testing.assert_array_equal(eq.root_force, expected["root_loads"]["force"])
    np.testing.assert_array_equal(eq.root_moment, expected["root_loads"]["moment"])
    assert eq.hinges_deg == expected["hinges"]
    assert eq.q.shape == (rotorbeam.build_model(rotorbeam.load_case(str(path))).free_dofs,)


def test_force_elements_equal_the_cli(cli, tmp_path):
    case = rotorbeam.load_case(str(PITCH_LINK))
    data = case.to_dict()
    data["force_elements"].append({
        "name": "bearing", "type": "bushing",
        "from": {"body": "hub", "point": [0.3, 0, 0]}, "to": {"body": "cuff", "point": [0, 0, 0]},
        "stiffness": [1e7, 1e7, 1e7, 1e3, 2e4, 2e4]})
    data["force_elements"].append({
        "name": "tip_spring", "type": "spring_damper",
        "from": {"body": "hub", "point": [6.45, 0.1, -1.0]},
        "to": {"body": "blade", "s": 6.0, "offset": [0.1, 0.0]}, "stiffness": 1e3})
    eq = rotorbeam.equilibrium(rotorbeam.case_from_dict(data))
    path = tmp_path / "case.yaml"
    path.write_text(rotorbeam._case_text.to_yaml(data))
    expected = cli("equilibrium", path, tmp=tmp_path)["force_elements"]
    assert set(eq.force_elements) == {"pitch_link", "lag_damper", "bearing", "tip_spring"}
    assert eq.force_elements["tip_spring"] == expected["tip_spring"]
    link = eq.force_elements["pitch_link"]
    assert link == expected["pitch_link"]
    assert link["type"] == "spring_damper" and link["force"] < 0  # compressed by the blade
    bearing = eq.force_elements["bearing"]
    assert bearing["deflection"].shape == (6,) and bearing["load"].shape == (6,)
    np.testing.assert_array_equal(bearing["deflection"], expected["bearing"]["deflection"])
    np.testing.assert_array_equal(bearing["load"], expected["bearing"]["load"])
    # springs: load = stiffness * deflection
    np.testing.assert_allclose(bearing["load"], np.array([1e7, 1e7, 1e7, 1e3, 2e4, 2e4]) *
                               bearing["deflection"], rtol=1e-12)


def test_equilibrium_reproduces_eq_17(propeller):
    # the verification row (docs/verification.md): -0.749891 deg at 1 deg pre-pitch, 100 rad/s
    assert rotorbeam.equilibrium(propeller).tip_elastic_twist_deg == pytest.approx(-0.749891, abs=1e-6)


@pytest.mark.parametrize("path, kwargs, args", [
    (PROPELLER, {"count": 6}, ["--modes", "6"]),
    (PROPELLER, {"count": 3, "omega": 0.0}, ["--modes", "3", "--omega", "0"]),
    (PROPELLER, {"count": 4, "shape_functions": "translational"},
     ["--modes", "4", "--shape-functions", "translational"]),
    (TWISTED, {}, []),
])
def test_modes_equal_the_cli(path, kwargs, args, cli, tmp_path):
    result = rotorbeam.modes(rotorbeam.load_case(str(path)), **kwargs)
    expected = cli("modes", path, *args, tmp=tmp_path)
    assert_json_close(result.to_dict(), expected)
    modes = expected["modes"]
    assert len(result) == len(modes) == len(result.modes)
    np.testing.assert_array_equal(result.frequency_hz, [m["frequency_hz"] for m in modes])
    np.testing.assert_array_equal(result.damping_ratio, [m["damping_ratio"] for m in modes])
    per_rev = [np.nan if m["frequency_per_rev"] is None else m["frequency_per_rev"] for m in modes]
    np.testing.assert_array_equal(result.frequency_per_rev, per_rev)
    assert result.types == [m["type"] for m in modes]
    keys = ["flap", "lag", "torsion", "axial"]
    np.testing.assert_array_equal(result.energy_fractions,
                                  [[m["energy_fractions"][k] for k in keys] for m in modes])
    assert [m.blade for m in result] == [m["blade"] for m in modes]
    # the nested equilibrium of the JSON has no provenance of its own; Equilibrium.to_dict() has
    equilibrium = result.equilibrium.to_dict()
    assert_json_close(without_provenance(equilibrium), expected["equilibrium"])
    assert equilibrium["provenance"] == expected["provenance"]


def test_mode_shapes_are_complex_arrays(propeller, cli, tmp_path):
    result = rotorbeam.modes(propeller, count=3)
    n = result.model.free_dofs
    assert result.shapes.shape == (3, n) and result.shapes.dtype == np.complex128
    for i, mode in enumerate(result):
        np.testing.assert_array_equal(mode.shape, result.shapes[i])
        assert mode.frequency_hz == pytest.approx(abs(mode.eigenvalue.imag) / (2 * math.pi), rel=1e-12)
        assert isinstance(mode.energy_fractions, dict)
    assert result[-1].frequency_hz == result.frequency_hz[-1]
    np.testing.assert_array_equal(result.eigenvalues, [m.eigenvalue for m in result])
    assert result.frequencies_of_type("torsion")[0] == pytest.approx(18.1958, rel=1e-5)
    with pytest.raises(ValueError, match="flap, lag, torsion or axial"):
        result.frequencies_of_type("rigid")
    # the spanwise shape as an array: a row per node, translation and rotation
    nodes = len(result.model.node_s)
    for mode in result:
        assert mode.node_motion.shape == (nodes, 6) and mode.node_motion.dtype == np.complex128
        np.testing.assert_array_equal(mode.node_motion[0, :], 0)  # the clamped root
        assert mode.generalized_mass > 0
    # the mode-shape table is the CLI's mode_shapes.csv
    out = tmp_path / "shapes"
    proc = subprocess.run([cli.binary, "modes", str(PROPELLER), "--modes", "3", "--quiet",
                           "--out", str(out)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert result.mode_shapes_csv() == (out / "mode_shapes.csv").read_text(encoding="utf-8")


def test_campbell_equals_the_cli(propeller, cli, tmp_path):
    result = rotorbeam.campbell(propeller, omega_range=(0, 100, 6), count=3)
    expected = cli("campbell", PROPELLER, "--omega-range", "0:100:6", "--modes", "3", tmp=tmp_path)
    assert_json_close(result.to_dict(), expected)
    np.testing.assert_array_equal(result.omega, expected["omega"])
    assert result.labels == [b["label"] for b in expected["modes"]]
    np.testing.assert_array_equal(result.frequency_hz, [b["frequency_hz"] for b in expected["modes"]])
    np.testing.assert_array_equal(result.damping_ratio, [b["damping_ratio"] for b in expected["modes"]])
    assert np.isnan(result.frequency_per_rev[:, 0]).all()
    np.testing.assert_array_equal(result.frequency_per_rev[:, 1:],
                                  [b["frequency_per_rev"][1:] for b in expected["modes"]])
    t1 = result.branch("T1")
    assert t1.type == "torsion"
    assert t1.frequency_hz[-1] == pytest.approx(18.1958, rel=1e-5)
    assert t1.energy_fractions.shape == (6, 4)
    # per rev on the branch as in the JSON: frequency over omega / (2 pi), NaN at rest
    t1_json = next(b for b in expected["modes"] if b["label"] == "T1")
    assert np.isnan(t1.frequency_per_rev[0])
    np.testing.assert_allclose(t1.frequency_per_rev[1:], t1_json["frequency_per_rev"][1:],
                               rtol=1e-15)
    np.testing.assert_allclose(t1.frequency_per_rev[1:],
                               t1.frequency_hz[1:] / (result.omega[1:] / (2 * np.pi)), rtol=1e-14)
    np.testing.assert_array_equal(t1.real_part, t1_json["real_part"])
    with pytest.raises(KeyError):
        result.branch("X9")
    # one result drawn alone, without a (source, label) list
    from rotorbeam import plotting
    assert plotting.campbell(result, str(tmp_path / "one")) == 3
    assert (tmp_path / "one.png").stat().st_size > 0


def test_campbell_default_range_and_speeds(twisted, cli, tmp_path):
    default = rotorbeam.campbell(twisted, count=4, shape_functions="translational")
    expected = cli("campbell", TWISTED, "--modes", "4", "--shape-functions", "translational",
                   tmp=tmp_path)
    assert_json_close(default.to_dict(), expected)
    assert len(default.omega) == 11 and default.omega[-1] == 30.0
    by_list = rotorbeam.campbell(twisted, speeds=list(default.omega), count=4,
                                 shape_functions="translational")
    assert by_list.to_dict() == default.to_dict()


def test_campbell_range_ends_at_stop(propeller, cli, tmp_path):
    # 0.1 + (0.3 - 0.1) is 0.30000000000000004 in doubles: the last speed is STOP itself.
    result = rotorbeam.campbell(propeller, omega_range=(0.1, 0.3, 3), count=1)
    expected = cli("campbell", PROPELLER, "--omega-range", "0.1:0.3:3", "--modes", "1", tmp=tmp_path)
    assert list(result.omega) == expected["omega"] == [0.1, 0.2, 0.3]


def test_campbell_max_iterations_is_each_speeds(twisted, cli, tmp_path):
    with pytest.raises(rotorbeam.SolverError, match="at omega = 10 rad/s: .*residual"):
        rotorbeam.campbell(twisted, omega_range=(0, 30, 4), count=2, max_iterations=1)
    result = rotorbeam.campbell(twisted, omega_range=(0, 30, 4), count=2, max_iterations=2)
    expected = cli("campbell", TWISTED, "--omega-range", "0:30:4", "--modes", "2",
                   "--max-iterations", "2", tmp=tmp_path)
    assert_json_close(result.to_dict(), expected)
    with pytest.raises(ValueError, match="max_iterations"):
        rotorbeam.campbell(twisted, max_iterations=0)


def test_campbell_rejects_a_bad_range(propeller):
    for bad in [(0, 100, 1), (50, 10, 5), (-1, 10, 3), (0, 10), (0, 2e6, 3)]:
        with pytest.raises(ValueError, match="omega_range"):
            rotorbeam.campbell(propeller, omega_range=bad)
    with pytest.raises(ValueError, match="count"):
        rotorbeam.campbell(propeller, count=0)


def test_linearize_gives_the_matrices_of_the_modes(propeller):
    lin = rotorbeam.linearize(propeller)
    n = rotorbeam.build_model(propeller).free_dofs
    for A in (lin.M, lin.D, lin.K, lin.K_elastic):
        assert isinstance(A, np.ndarray) and A.shape == (n, n)
    np.testing.assert_allclose(lin.M, lin.M.T, rtol=0, atol=1e-12 * abs(lin.M).max())
    assert np.linalg.eigvalsh(lin.M).min() > 0
    np.testing.assert_array_equal(lin.q, rotorbeam.equilibrium(propeller).q)
    assert lin.equilibrium.to_dict() == rotorbeam.equilibrium(propeller).to_dict()
    assert lin.omega == 100.0 and lin.blade == 0
    # a dense eigen-solution of the first-order form, an independent route to the modes
    Minv = np.linalg.inv(lin.M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ lin.K, -Minv @ lin.D]])
    lam = np.linalg.eigvals(A)
    f = np.sort(np.abs(lam.imag[lam.imag > 0])) / (2 * math.pi)
    np.testing.assert_allclose(f[:4], rotorbeam.modes(propeller, count=4).frequency_hz, rtol=1e-7)


def test_linearize_other_blade_and_speed(twisted):
    lin = rotorbeam.linearize(twisted, omega=10.0, blade=2)
    assert lin.omega == 10.0 and lin.blade == 2
    with pytest.raises(ValueError, match="blade"):
        rotorbeam.linearize(twisted, blade=4)


def test_no_equilibrium_raises_solver_error(propeller, cli, tmp_path):
    # one Newton iteration per step cannot reach 1e5 rad/s
    with pytest.raises(rotorbeam.SolverError) as info:
        rotorbeam.equilibrium(propeller, omega=1e5, max_iterations=1)
    assert isinstance(info.value, RuntimeError)
    assert info.value.result is None
    proc = subprocess.run([cli.binary, "equilibrium", str(PROPELLER), "--omega", "1e5",
                           "--max-iterations", "1", "--quiet"], capture_output=True, text=True)
    assert proc.returncode == 1
    # the last line (a plausibility warning for 1e5 rad/s comes before it)
    assert proc.stderr.strip().splitlines()[-1] == f"rotorbeam: {info.value}"
    with pytest.raises(rotorbeam.SolverError):
        rotorbeam.modes(propeller, omega=1e5, max_iterations=1)


def test_options_are_checked(propeller):
    with pytest.raises(ValueError, match="max_iterations"):
        rotorbeam.equilibrium(propeller, max_iterations=0)
    with pytest.raises(ValueError, match="count"):
        rotorbeam.modes(propeller, count=501)
    with pytest.raises(ValueError, match="shape_functions"):
        rotorbeam.modes(propeller, shape_functions="none")


def test_blade_changes_equal_the_cli(cli, tmp_path):
    # a lag damper inoperative on blade 3 of the articulated rotor: the case round-trips with
    # its change, its modes are the CLI's, and blade 3's lag mode is less damped than blade 1's
    data = rotorbeam.load_case(str(CASES / "articulated_rotor.yaml")).to_dict()
    data["rotor"].pop("omega_profile", None)
    lag = next(i for i, s in enumerate(data["root"]) if s.get("hinge") == "lag")
    data["rotor"]["blade_changes"] = [{"blade": 3, "set": {f"root[{lag}].damping": 0.0}}]
    case = rotorbeam.case_from_dict(data)
    assert case.to_dict() == data
    path = tmp_path / "case.yaml"
    path.write_text(rotorbeam._case_text.to_yaml(data))
    result = rotorbeam.modes(case, count=6)
    assert_json_close(without_provenance(result.to_dict()),
                      without_provenance(cli("modes", path, "--modes", "6", tmp=tmp_path)))
    lag_damping = {m.blade: m.damping_ratio for m in result.modes if m.type == "lag"}
    assert lag_damping[3] < 0.5 * lag_damping[1]  # structural damping is left
    with pytest.raises(rotorbeam.InputError) as info:
        data["rotor"]["blade_changes"][0]["set"] = {"root[0].dampin": 1.0}
        rotorbeam.case_from_dict(data)
    assert info.value.key_path == "rotor.blade_changes[0].set.root[0].dampin"
