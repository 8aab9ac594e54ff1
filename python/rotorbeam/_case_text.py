"""A case given as a Python dict -> YAML text for the C++ case reader (the one validator).

The dict is written as YAML flow collections (JSON-like), every number as a plain scalar in
its shortest round-trip form, non-finite floats as YAML's .nan/.inf (which the reader then
refuses with the key path), strings double-quoted. No checks of the schema here: the reader
does all of them.
"""

import math
import numbers


def to_yaml(value, path="case"):
    """YAML text of a dict/list/number/str/bool/None tree (NumPy scalars and arrays too)."""
    parts = []
    _emit(value, path, parts)
    return "".join(parts) + "\n"


def _emit(value, path, out):
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):
        value = value.tolist()  # NumPy arrays and scalars
    if value is None:
        out.append("null")
    elif isinstance(value, bool):
        out.append("true" if value else "false")
    elif isinstance(value, numbers.Integral):
        out.append(str(int(value)))
    elif isinstance(value, numbers.Real):
        x = float(value)
        if math.isnan(x):
            out.append(".nan")
        elif math.isinf(x):
            out.append(".inf" if x > 0 else "-.inf")
        else:
            out.append(repr(x))
    elif isinstance(value, str):
        out.append(_quoted(value))
    elif isinstance(value, dict):
        out.append("{")
        for i, (key, item) in enumerate(value.items()):
            if not isinstance(key, str):
                raise TypeError(f"{path}: keys of a case dict are strings, got {key!r}")
            if i:
                out.append(", ")
            out.append(_quoted(key) + ": ")
            _emit(item, f"{path}.{key}", out)
        out.append("}")
    elif isinstance(value, (list, tuple)):
        out.append("[")
        for i, item in enumerate(value):
            if i:
                out.append(", ")
            _emit(item, f"{path}[{i}]", out)
        out.append("]")
    else:
        raise TypeError(f"{path}: cannot write a {type(value).__name__} into a case")


def _quoted(text):
    # A YAML double-quoted scalar: JSON's escapes are YAML's, bar the few YAML adds.
    out = ['"']
    for ch in text:
        code = ord(ch)
        if ch == '"':
            out.append('\\"')
        elif ch == "\\":
            out.append("\\\\")
        elif code < 0x20 or code == 0x7F:
            out.append(f"\\x{code:02x}")
        else:
            out.append(ch)
    out.append('"')
    return "".join(out)
