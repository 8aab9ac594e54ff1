"""Shared fixtures: the source tree, the built command line, and a numerical comparison of
JSON results (the Python package against `rotorbeam COMMAND --json`)."""

import hashlib
import json
import math
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("ROTORBEAM_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
CASES = SOURCE_DIR / "cases"
PROPELLER = CASES / "propeller_moment.yaml"
TWISTED = CASES / "twisted_blade.yaml"
PITCH_LINK = CASES / "pitch_link.yaml"
HUB_SUPPORT = CASES / "hub_support.yaml"
GROUND_RESONANCE = CASES / "ground_resonance.yaml"
UH60A = CASES / "uh60a.yaml"

REL_TOL = 1e-9  # the CLI and the bindings run the same code: agreement to round-off


@pytest.fixture(scope="session")
def cli():
    """run(args...) -> the JSON the built `rotorbeam` writes with --json (exit 0 required)."""
    binary = os.environ.get("ROTORBEAM_BINARY")
    if not binary or not os.access(binary, os.X_OK):
        pytest.skip("ROTORBEAM_BINARY (the built command line) is not set")

    def run(*args, tmp):
        out = pathlib.Path(tmp) / "result.json"
        proc = subprocess.run([binary, *map(str, args), "--quiet", "--json", str(out)],
                              capture_output=True, text=True, timeout=600)
        assert proc.returncode == 0, proc.stderr
        result = json.loads(out.read_text(encoding="utf-8"))
        # The package does not run the plausibility checks (analysis/numerical_health.h): its
        # to_dict() has no "warnings", so they are left out of the comparison.
        assert isinstance(result.pop("warnings"), list)
        return result

    run.binary = binary
    return run


def assert_json_close(actual, expected, path="$", rel=REL_TOL):
    """Equal structure, equal strings/bools/None, numbers within rel (relative)."""
    if isinstance(expected, dict):
        assert isinstance(actual, dict), path
        assert sorted(actual) == sorted(expected), f"{path}: keys {sorted(actual)} != {sorted(expected)}"
        for key in expected:
            assert_json_close(actual[key], expected[key], f"{path}.{key}", rel)
    elif isinstance(expected, list):
        assert isinstance(actual, list) and len(actual) == len(expected), path
        for i, (a, e) in enumerate(zip(actual, expected)):
            assert_json_close(a, e, f"{path}[{i}]", rel)
    elif isinstance(expected, bool) or expected is None or isinstance(expected, str):
        assert actual == expected, f"{path}: {actual!r} != {expected!r}"
    else:
        assert isinstance(actual, (int, float)) and not isinstance(actual, bool), path
        assert math.isclose(actual, expected, rel_tol=rel, abs_tol=0.0), \
            f"{path}: {actual!r} != {expected!r}"


def sha256_of(path):
    """SHA-256 of a file's bytes, by Python's hashlib (the reference for the results' hashes)."""
    return hashlib.sha256(pathlib.Path(path).read_bytes()).hexdigest()


def without_provenance(result):
    """A result dict less its "provenance" (for comparing results of different inputs)."""
    return {k: v for k, v in result.items() if k != "provenance"}
