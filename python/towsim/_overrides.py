"""``set=`` overrides: a dict ``{"waves.height": 1.0}`` or a list of ``"key.path=value"``
strings, turned into the (key path, YAML text) pairs the CLI's ``--set`` gives the scene
reader."""

import math
import numbers
from collections.abc import Mapping



def yaml_value(value):
    """A Python value as YAML text: bools, numbers, strings (as given: YAML text, like the CLI's
    ``--set`` values), lists and dicts (flow style), None as null."""
    if value is None:
        return "null"
    if isinstance(value, bool) or type(value).__name__ == "bool_":
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        v = float(value)
        if math.isnan(v):
            return ".nan"
        if math.isinf(v):
            return ".inf" if v > 0 else "-.inf"
        return repr(v)
    if isinstance(value, str):
        return value
    if isinstance(value, Mapping):
        return "{" + ", ".join(f"{k}: {_nested(v)}" for k, v in value.items()) + "}"
    if isinstance(value, (list, tuple)) or hasattr(value, "tolist"):
        seq = value.tolist() if hasattr(value, "tolist") else value
        return "[" + ", ".join(_nested(v) for v in seq) + "]"
    raise TypeError(f"set=: cannot write a {type(value).__name__} as a scene value: {value!r}")


def _nested(value):
    # Strings inside a list or mapping are quoted, so a comma or colon stays in the value.
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    return yaml_value(value)


def parse(text):
    """``"key.path=value"`` as the CLI's ``--set`` parses it (SceneError without the ``=``)."""
    from . import _core

    return _core._parse_override(text)


def overrides(sets):
    """The (key path, YAML text) pairs of ``set=``: None, a mapping, or an iterable of
    ``"key=value"`` strings or (key, value) pairs."""
    if sets is None:
        return []
    if isinstance(sets, Mapping):
        return [(str(k), yaml_value(v)) for k, v in sets.items()]
    if isinstance(sets, str):
        raise TypeError('set= takes a dict {"key.path": value} or a list of "key.path=value" '
                        f"strings, not the string {sets!r}")
    out = []
    for item in sets:
        if isinstance(item, str):
            out.append(parse(item))
        elif isinstance(item, tuple) and len(item) == 2:
            out.append((str(item[0]), yaml_value(item[1])))
        else:
            raise TypeError(f'set=: expected "key.path=value" or (key, value), got {item!r}')
    return out
