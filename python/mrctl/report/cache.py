"""A cache of expensive report results (fits), keyed by a hash of their inputs, kept in
the output folder (``<out>/.cache/``): a second `mrctl reproduce` into the same folder
reuses them, and gets the same numbers (the arrays are stored exactly). The key holds
the inputs and the code (`code_version`): other data or other code recompute."""

from __future__ import annotations

import hashlib
import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["input_hash", "cached_arrays", "code_version"]


_CODE: list[str] = []


def code_version() -> str:
    """SHA-256 of mrctl's code as installed: every ``.py`` file of the package and the
    compiled core (``_core*``), by relative path and bytes. Computed once per process
    (about 0.05 s): a result cached by `input_hash` is recomputed after any change to
    the code, not only to the version number."""
    if not _CODE:
        root = Path(__file__).resolve().parents[1]
        h = hashlib.sha256()
        files = sorted(p for p in root.rglob("*") if p.is_file() and (
            p.suffix == ".py" or (p.parent == root and p.name.startswith("_core."))))
        for p in files:
            h.update(p.relative_to(root).as_posix().encode() + b"\0")
            h.update(p.read_bytes())
        _CODE.append(h.hexdigest())
    return _CODE[0]


def input_hash(*parts: Any) -> str:
    """SHA-256 of the parts: arrays by dtype, shape and bytes; the rest by ``repr``; with
    mrctl's version and `code_version`, so that other code recomputes."""
    from .. import __version__

    h = hashlib.sha256(__version__.encode())
    h.update(code_version().encode())
    for p in parts:
        if isinstance(p, np.ndarray):
            a = np.ascontiguousarray(p)
            h.update(f"{a.dtype.str}{a.shape}".encode())
            h.update(a.tobytes())
        else:
            h.update(repr(p).encode())
    return h.hexdigest()[:32]


def cached_arrays(out: Path | None, name: str, key: str,
                  compute: Callable[[], tuple[dict[str, np.ndarray], dict[str, Any]]]
                  ) -> tuple[dict[str, np.ndarray], dict[str, Any], bool]:
    """``(arrays, meta, hit)``: the stored result of ``compute`` under ``key``, or a new
    one (stored). ``compute`` returns arrays and JSON-able metadata. A cache that cannot
    be read or written is ignored."""
    path = None if out is None else Path(out) / ".cache" / f"{name}-{key}.npz"
    if path is not None and path.is_file():
        try:
            with np.load(path, allow_pickle=False) as z:
                arrays = {k: z[k] for k in z.files if k != "__meta__"}
                meta = json.loads(str(z["__meta__"]))
            return arrays, meta, True
        except (OSError, ValueError, KeyError):
            pass
    arrays, meta = compute()
    if path is not None:
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = path.with_suffix(".tmp.npz")
            payload: dict[str, Any] = {"__meta__": np.array(json.dumps(meta)), **arrays}
            np.savez(tmp, **payload)
            tmp.replace(path)
        except OSError:
            pass
    return arrays, meta, False
