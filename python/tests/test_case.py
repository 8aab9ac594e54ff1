"""Cases from files and dicts, their errors, and the model."""

import json
import math

import numpy as np
import pytest

import rotorbeam
from conftest import (PITCH_LINK, PROPELLER, TWISTED, assert_json_close, sha256_of,
                      without_provenance)


def test_load_case_reads_the_file():
    case = rotorbeam.load_case(str(PROPELLER))
    assert isinstance(case, rotorbeam.Case)
    assert case.name == "propeller-moment"
    assert case.source == str(PROPELLER)
    assert case.omega == 100.0
    assert case.blades == 1
    assert case.shape_functions == "complemented"
    assert case.geometric_stiffness is True
    assert case.section_count == 4
    np.testing.assert_array_equal(case.gravity, [0, 0, 0])
    assert "propeller-moment" in repr(case)


def test_with_options_overrides_a_copy():
    case = rotorbeam.load_case(str(PROPELLER))
    other = case.with_options(omega=50.0, shape_functions="translational")
    assert (other.omega, other.shape_functions) == (50.0, "translational")
    assert (case.omega, case.shape_functions) == (100.0, "complemented")
    with pytest.raises(ValueError, match="shape_functions"):
        case.with_options(shape_functions="rotational")
    with pytest.raises(ValueError, match="omega"):
        case.with_options(omega=-1.0)


@pytest.mark.parametrize("path", [PROPELLER, TWISTED, PITCH_LINK])
def test_to_dict_round_trips(path):
    case = rotorbeam.load_case(str(path))
    data = case.to_dict()
    again = rotorbeam.case_from_dict(data)
    assert again.to_dict() == data
    assert again.source == "<dict>"
    json.dumps(data)  # plain Python data
    # the same case: the same results, to the last bit; the provenance names the input
    from_dict, from_file = rotorbeam.modes(again, count=4).to_dict(), rotorbeam.modes(case, count=4).to_dict()
    assert without_provenance(from_dict) == without_provenance(from_file)
    assert from_file["provenance"]["inputs"] == [{"file": str(path), "sha256": sha256_of(path)}]
    assert [i["file"] for i in from_dict["provenance"]["inputs"]] == ["<dict>"]


def test_case_from_dict_equals_load_case_for_the_same_data(tmp_path):
    data = {
        "name": "uniform",
        "rotor": {"omega": 20.0, "blades": 2},
        "root": [{"offset": (0.3, 0, 0)}, {"rotate": "pitch", "angle_deg": 4}],
        "blade": {
            "axis": [{"x": 0, "y": 0, "z": 0}, {"x": 4.0, "y": 0, "z": 0, "twist_deg": -6}],
            "sections": [{"s": 0.0, "I00": 8.0, "I20": 0.2, "I02": 0.01, "EA": 3e8,
                          "EI_flap": 1.5e5, "EI_lag": 3e6, "GJ": np.float64(1.2e5)}],
            "point_masses": [{"s": 4.0, "mass": 1.5, "offset": np.array([0.0, 0.02, 0.0])}],
            "mesh": {"elements": 12},
        },
        "model": {"shape_functions": "complemented", "geometric_stiffness": True},
    }
    from_dict = rotorbeam.case_from_dict(data)
    path = tmp_path / "uniform.yaml"
    # JSON is YAML: the same data as a case file
    path.write_text(json.dumps(data, default=lambda a: a.tolist()), encoding="utf-8")
    from_file = rotorbeam.load_case(str(path))
    assert from_dict.to_dict() == from_file.to_dict()
    a, b = rotorbeam.modes(from_dict, count=6).to_dict(), rotorbeam.modes(from_file, count=6).to_dict()
    assert without_provenance(a) == without_provenance(b)
    assert b["provenance"]["inputs"] == [{"file": str(path), "sha256": sha256_of(path)}]


def bad_propeller(edit):
    data = rotorbeam.load_case(str(PROPELLER)).to_dict()
    edit(data)
    return data


@pytest.mark.parametrize("edit, key_path, expected", [
    (lambda d: d["blade"]["sections"][3].update(GJ=-1.0), "blade.sections[3].GJ", "positive"),
    (lambda d: d["blade"]["sections"][1].update(EA=math.nan), "blade.sections[1].EA", ""),
    (lambda d: d["rotor"].update(omgea=3.0), "rotor.omgea", "unknown key"),
    (lambda d: d["rotor"].pop("omega"), "rotor.omega", "missing"),
    (lambda d: d["blade"]["mesh"].update(elements=2.5), "blade.mesh.elements", "whole number"),
    (lambda d: d["model"].update(shape_functions="rotational"), "model.shape_functions", "complemented"),
    (lambda d: d["blade"]["sections"][2].update(s="0.4"), "blade.sections[2].s", "quoted string"),
])
def test_bad_dict_raises_input_error_with_the_key_path(edit, key_path, expected):
    with pytest.raises(rotorbeam.InputError) as info:
        rotorbeam.case_from_dict(bad_propeller(edit))
    error = info.value
    assert isinstance(error, ValueError)
    assert error.key_path == key_path
    assert error.file == "<dict>"
    assert error.line is None and error.column is None
    assert str(error).startswith(f"<dict>: {key_path}: ")
    assert expected in str(error)


def test_bad_file_raises_input_error_with_the_cli_message(tmp_path, cli):
    text = PROPELLER.read_text(encoding="utf-8").replace("GJ: 1100.633 }", "GJ: -5 }", 1)
    path = tmp_path / "bad.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(rotorbeam.InputError) as info:
        rotorbeam.load_case(str(path))
    error = info.value
    assert error.key_path == "blade.sections[0].GJ"
    assert error.file == str(path)
    assert error.line == text.splitlines().index(
        next(l for l in text.splitlines() if "GJ: -5" in l)) + 1
    assert error.column > 0
    assert str(error).startswith(f"{path}:{error.line}:{error.column}: blade.sections[0].GJ: ")
    # the CLI says the same (exit 2)
    import subprocess
    proc = subprocess.run([cli.binary, "check", str(path)], capture_output=True, text=True)
    assert proc.returncode == 2
    assert proc.stderr.strip() == f"rotorbeam: error: {error}"


def test_missing_file_raises_input_error():
    with pytest.raises(rotorbeam.InputError, match="cannot open"):
        rotorbeam.load_case("/nonexistent/case.yaml")


def test_case_from_dict_rejects_what_is_not_case_data():
    with pytest.raises(TypeError):
        rotorbeam.case_from_dict([1, 2])
    with pytest.raises(TypeError, match="case.rotor"):
        rotorbeam.case_from_dict({"rotor": {1: 2}})
    with pytest.raises(TypeError, match="set"):
        rotorbeam.case_from_dict({"name": {1, 2}})


def test_build_model():
    case = rotorbeam.load_case(str(TWISTED))
    model = rotorbeam.build_model(case)
    assert isinstance(model, rotorbeam.Model)
    assert model.element_count == 20
    assert len(model.node_s) == 21
    assert model.node_s[0] == 0 and model.node_s[-1] == pytest.approx(5.0)
    assert model.full_dofs == 10 * 20 + 6
    assert model.flexible_dofs == model.full_dofs - 6
    assert model.free_dofs == model.flexible_dofs + model.hinge_count
    assert model.hinge_count == 0 and model.hinge_names == []
    assert model.blade_count == 4
    assert model.blade_mass == pytest.approx(50.0)
    assert model.axis_length == pytest.approx(5.0)
    np.testing.assert_allclose(model.p_HF, [0.3, 0, 0])
    np.testing.assert_allclose(model.R_HF @ model.R_HF.T, np.eye(3), atol=1e-15)
    z = np.arange(model.free_dofs, dtype=float)
    full = model.expand_to_full(z)
    np.testing.assert_array_equal(full[:6], 0)
    np.testing.assert_array_equal(full[6:], z)


def test_force_element_markers_are_checked_with_their_key_path():
    data = rotorbeam.load_case(str(PITCH_LINK)).to_dict()
    data["force_elements"][0]["to"]["body"] = "hron"
    with pytest.raises(rotorbeam.InputError) as info:
        rotorbeam.case_from_dict(data)
    assert info.value.key_path == "force_elements[0].to.body"
    assert "hub, blade, cuff, horn" in str(info.value)
