"""Plain values for file metadata: settings and case tables as JSON, arrays kept apart."""

from __future__ import annotations

import dataclasses
import enum
import json
import math
import os
from collections.abc import Callable
from typing import Any

import numpy as np

from ..exceptions import ResultFileError

__all__ = ["plain", "to_json", "from_json", "split_arrays", "join_arrays"]

_ARRAY = "__mrctl_array__"


def plain(value: Any) -> Any:
    """``value`` as plain Python (dict, list, str, int, float, bool, None).

    Dataclasses (e.g. a settings object) become dicts of their fields, enums their
    value, numpy scalars and arrays Python numbers and nested lists, tuples and sets
    lists, paths strings. Anything else is refused, so a file never holds a ``repr``.

    Examples
    --------
    >>> import numpy as np
    >>> plain({"dt": np.float64(5e-4), "v_max": np.array([5.0, 5.0]), "seed": (1, 2)})
    {'dt': 0.0005, 'v_max': [5.0, 5.0], 'seed': [1, 2]}
    """
    if isinstance(value, np.generic):
        return value.item()
    if value is None or isinstance(value, (bool, str, int, float)):
        return value
    if isinstance(value, np.ndarray):
        return value.tolist()
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: plain(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if isinstance(value, enum.Enum):
        return plain(value.value)
    if isinstance(value, dict):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, set, frozenset)):
        return [plain(v) for v in value]
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    raise ResultFileError(f"{type(value).__name__} is not a plain value (dict, list, number, "
                          "string, bool, None, numpy array or dataclass of them)",
                          argument="settings")


def _finite_json(value: Any) -> Any:
    """Non-finite floats as tagged strings: strict JSON has no NaN or infinity."""
    if isinstance(value, float) and not math.isfinite(value):
        return {"__float__": repr(value)}
    if isinstance(value, dict):
        return {k: _finite_json(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_finite_json(v) for v in value]
    return value


def _float_hook(d: dict[str, Any]) -> Any:
    return float(d["__float__"]) if set(d) == {"__float__"} else d


def to_json(value: Any) -> str:
    """Strict JSON of ``plain(value)`` (floats round-trip exactly, NaN and inf tagged)."""
    return json.dumps(_finite_json(plain(value)), allow_nan=False)


def from_json(text: str) -> Any:
    """Inverse of `to_json`."""
    return json.loads(text, object_hook=_float_hook)


def split_arrays(tree: Any, prefix: str, out: dict[str, np.ndarray]) -> Any:
    """``tree`` with each ndarray replaced by a marker naming it; the arrays go to
    ``out`` under dotted names starting with ``prefix``."""
    if isinstance(tree, np.ndarray):
        out[prefix] = tree
        return {_ARRAY: prefix}
    if isinstance(tree, dict):
        return {str(k): split_arrays(v, f"{prefix}.{k}", out) for k, v in tree.items()}
    if isinstance(tree, (list, tuple)):
        return [split_arrays(v, f"{prefix}.{i}", out) for i, v in enumerate(tree)]
    return plain(tree)


def join_arrays(tree: Any, get: Callable[[str], np.ndarray]) -> Any:
    """Inverse of `split_arrays`: markers replaced by ``get(name)``."""
    if isinstance(tree, dict):
        if set(tree) == {_ARRAY}:
            return get(tree[_ARRAY])
        return {k: join_arrays(v, get) for k, v in tree.items()}
    if isinstance(tree, list):
        return [join_arrays(v, get) for v in tree]
    return tree
