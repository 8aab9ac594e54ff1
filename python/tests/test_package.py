"""The package itself: its API, docstrings, help(), and the pictures."""

import pydoc
import subprocess
import sys

import pytest

import rotorbeam
from rotorbeam import plotting
from conftest import PROPELLER, SOURCE_DIR

PUBLIC_FUNCTIONS = ["load_case", "case_from_dict", "build_model", "equilibrium", "modes",
                    "campbell", "linearize", "simulate"]
PUBLIC_CLASSES = ["Case", "Model", "Equilibrium", "Mode", "Modes", "Campbell", "CampbellBranch",
                  "Linearization", "Simulation", "InputError", "SolverError"]


def test_everything_public_has_a_docstring():
    assert rotorbeam.__doc__ and "load_case" in rotorbeam.__doc__
    for name in PUBLIC_FUNCTIONS + PUBLIC_CLASSES:
        obj = getattr(rotorbeam, name)
        assert obj.__doc__ and len(obj.__doc__.strip()) > 20, name
    for cls in PUBLIC_CLASSES[:-2]:
        for attr, member in vars(getattr(rotorbeam, cls)).items():
            if not attr.startswith("_"):
                assert member.__doc__, f"{cls}.{attr}"
    assert set(PUBLIC_FUNCTIONS + PUBLIC_CLASSES) <= set(rotorbeam.__all__)


def test_help_is_readable():
    text = pydoc.render_doc(rotorbeam, renderer=pydoc.plaintext)
    for name in ["load_case", "case_from_dict", "campbell", "InputError"]:
        assert name in text
    doc = pydoc.render_doc(rotorbeam.modes, renderer=pydoc.plaintext)
    assert "count" in doc and "SolverError" in doc


def test_exception_classes():
    assert issubclass(rotorbeam.InputError, ValueError)
    assert issubclass(rotorbeam.SolverError, RuntimeError)
    assert rotorbeam.InputError.__module__ == "rotorbeam"


def test_plotting_from_result_objects(tmp_path):
    case = rotorbeam.load_case(str(PROPELLER))
    c = rotorbeam.campbell(case, omega_range=(0, 100, 3), count=2)
    assert plotting.campbell([(c, "S complemented"), (c.to_dict(), "again")],
                             str(tmp_path / "cb"), title="t") == 4
    assert (tmp_path / "cb.png").stat().st_size > 0
    assert plotting.modeshapes(rotorbeam.modes(case, count=2), str(tmp_path / "ms")) == 2
    assert (tmp_path / "ms.svg").stat().st_size > 0


def test_plot_time_series(tmp_path):
    case = rotorbeam.load_case(str(PROPELLER))
    sim = rotorbeam.simulate(case, t_end=0.02, dt=0.005, from_state="undeformed")
    assert plotting.plot_time_series(sim, str(tmp_path / "ts"), title="propeller") == 3
    assert (tmp_path / "ts.png").stat().st_size > 0
    svg = (tmp_path / "ts.svg").read_text(encoding="utf-8")
    assert 'id="tip-elastic-twist"' in svg and 'id="energy-jacobi"' in svg
    fig = plotting.plot_time_series(sim.to_dict())  # no file: the figure
    assert len(fig.axes) == 3
    with pytest.raises(ValueError, match="blade"):
        plotting.plot_time_series(sim, blade=2)


def test_plotting_command_line_is_unchanged(tmp_path):
    # what the CLI runs: python3 -m rotorbeam.plotting campbell --input F --label L --out S
    c = rotorbeam.campbell(rotorbeam.load_case(str(PROPELLER)), omega_range=(0, 100, 3), count=2)
    path = tmp_path / "campbell.json"
    import json
    path.write_text(json.dumps(c.to_dict()), encoding="utf-8")
    proc = subprocess.run([sys.executable, "-m", "rotorbeam.plotting", "campbell", "--input",
                           str(path), "--label", "S complemented", "--out", str(tmp_path / "c"),
                           "--per-rev"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert (tmp_path / "c.png").is_file() and (tmp_path / "c.svg").is_file()


def test_source_tree_package_works_without_the_extension(tmp_path):
    # the CLI puts python/ (no _core there) on PYTHONPATH for its pictures
    env = {"PYTHONPATH": str(SOURCE_DIR / "python"), "PATH": "/usr/bin:/bin"}
    code = ("import rotorbeam, rotorbeam.plotting\n"
            "try:\n    rotorbeam.load_case\nexcept ImportError as e:\n    print('missing:', e)\n")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                          cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert "missing: rotorbeam's compiled module" in proc.stdout
