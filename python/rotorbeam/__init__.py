"""rotorbeam: structural dynamics of helicopter rotor blades (FFR beam with complemented
shape functions), from Python.

The whole C++ library, through thin bindings (the extension module ``rotorbeam._core``):
the same case files, the same analyses and the same results as the command line.

Cases
    load_case(path)             read and validate a case file (YAML)
    import_bmodes(path, out=None)  the case of a BModes v3 blade file (writes it to out)
    case_from_dict(d)           the same from a dict of the same schema
    Case.to_dict()              the case as such a dict (edit it for parameter studies)
    build_model(case)           the discretized blade (Model: mesh, DOF map)

Analyses (each takes a Case; options as the CLI's)
    equilibrium(case, omega=None, shape_functions=None, max_iterations=40)
    modes(case, ..., count=10)
    campbell(case, omega_range=(start, stop, count), ..., count=10)
    linearize(case, omega=None, ...)           M, D, K as NumPy arrays
    simulate(case, t_end, dt, from_state="equilibrium", rho_inf=0.9, substeps=1)
    sweep(case, pitch=[...] | omega_range=(start, stop, count) | speeds=[...], modes=0)
    stability(case, omega_range=(start, stop, count), method="auto", modes=10)

Every result has NumPy arrays (frequencies, complex mode shapes, time series) and
``to_dict()``, which is exactly what ``rotorbeam COMMAND --json`` writes.

Errors
    InputError (a ValueError)   bad case or argument: str(e) is the CLI's message;
                                e.key_path (an argument's name), e.file ('arguments' for an
                                argument), e.line, e.column
    SolverError (a RuntimeError) a failed computation (no converged equilibrium, ...)

Pictures: rotorbeam.plotting (campbell, modeshapes, plot_time_series, stability; matplotlib).

Example::

    import rotorbeam
    case = rotorbeam.load_case("cases/propeller_moment.yaml")
    m = rotorbeam.modes(case, omega=100, count=3)
    print(m.frequency_hz, m.types)
    d = case.to_dict(); d["blade"]["sections"][0]["GJ"] *= 2
    stiffer = rotorbeam.case_from_dict(d)
"""

__version__ = "0.1.0"

try:
    from ._core import (  # noqa: F401  (the public API)
        Campbell,
        CampbellBranch,
        Case,
        Equilibrium,
        InputError,
        Linearization,
        Mode,
        Model,
        Modes,
        Simulation,
        SolverError,
        Stability,
        StabilityBranch,
        Sweep,
        build_model,
        campbell,
        equilibrium,
        import_bmodes,
        linearize,
        load_case,
        modes,
        simulate,
        stability,
        sweep,
    )
    from . import _core

    for _name in ["Campbell", "CampbellBranch", "Case", "Equilibrium", "Linearization", "Mode",
                  "Model", "Modes", "Simulation", "Stability", "StabilityBranch", "Sweep"]:
        getattr(_core, _name).__module__ = __name__  # help() and repr say rotorbeam.X
except ImportError as _error:  # the source tree without a build: plotting works alone
    _core = None
    _core_error = _error

__all__ = [
    "Campbell", "CampbellBranch", "Case", "Equilibrium", "InputError", "Linearization", "Mode",
    "Model", "Modes", "Simulation", "SolverError", "Stability", "StabilityBranch", "Sweep",
    "build_model", "campbell", "case_from_dict", "equilibrium", "import_bmodes", "linearize",
    "load_case", "modes", "simulate", "stability", "sweep",
]


def case_from_dict(data, source="<dict>"):
    """A validated Case from a dict of the case-file schema (docs/case-file.md).

    The dict is checked by the same reader as a YAML file: a bad value raises InputError
    whose message and ``key_path`` name the key (e.g. ``blade.sections[3].GJ``); ``file`` is
    ``source`` and there is no line or column. Numbers may be Python or NumPy numbers, lists
    may be tuples or NumPy arrays.
    """
    if _core is None:
        raise ImportError(_missing_core_message()) from _core_error
    from ._case_text import to_yaml

    if not isinstance(data, dict):
        raise TypeError(f"case_from_dict: expected a dict, got {type(data).__name__}")
    return _core._case_from_yaml(to_yaml(data), source, False)


def _missing_core_message():
    return ("rotorbeam's compiled module rotorbeam._core is not here: use the package from "
            "the build tree (PYTHONPATH=<build>/python) or install it with cmake --install "
            f"({_core_error})")


def __getattr__(name):
    if _core is None and name in __all__:
        raise ImportError(_missing_core_message()) from _core_error
    raise AttributeError(f"module 'rotorbeam' has no attribute '{name}'")
