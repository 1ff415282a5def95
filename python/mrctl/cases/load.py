"""`load_case`: read and validate a TOML case file (keys and units of `schema`).

What a case file may read. A case file is data, often someone else's: it must not be
able to read the machine. Its ``excitation.file`` is resolved relative to the case
file's folder (relative to the working directory for a case given as a string), symbolic
links followed, and must then lie inside one of the **allowed folders**:

* the case file's folder and its subfolders (the working directory for a string case);
* the records bundled with mrctl (``mrctl/records/data``);
* the folders the caller allows: ``allow_paths=[...]`` of `load_case` / `parse_case`, or
  on the command line ``mrctl --allow-path DIR ...`` (repeatable; also the environment
  variable ``MRCTL_ALLOW_PATH``, folders separated by ``os.pathsep``).

The same rule holds for the folders an ``[ida]`` table names: ``ida.records`` (a folder
of AT2 files, unless it names a bundled record set) and ``ida.store`` (the folder the
finished runs are written to), so a case file can neither read nor write outside them.

The working directory is not allowed by itself (a service started in ``/`` would allow
everything). Anything else is a `CaseFileError` naming the key, with ``reason`` "outside
the allowed folders" and the folders in ``roots``; the record file
itself must be a regular file no larger than `mrctl.limits.max_file_bytes` (a named
pipe, ``/dev/zero`` or a directory is refused, not read), and no error quotes its
content. The case file itself is read under the same size and regular-file rules.
"""

from __future__ import annotations

import math
import os
import sys
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

if sys.version_info >= (3, 11):
    import tomllib
else:  # Python 3.10
    import tomli as tomllib

import numpy as np

from .._files import ALLOW_PATHS, check_within, read_file
from .._validate import show
from ..closed_loop import Settings
from ..exceptions import (
    CaseFileError,
    FileAccessError,
    FileMissingError,
    MrctlError,
    NotARegularFileError,
)
from .schema import (
    ARRAY_TABLES,
    CHANNEL_DIMENSIONS,
    DIMENSIONS,
    REQUIRED_TABLES,
    SCHEMA,
    Field,
    any_unit_factor,
    split_quantity,
    unit_factor,
)

__all__ = ["Case", "load_case", "parse_case", "allowed_folders", "ALLOW_PATHS"]

#: Deepest nesting of tables and arrays a case file may have (TOML parsers recurse).
MAX_DEPTH = 64


@dataclass(frozen=True)
class Case:
    """A validated case: ``data[table][key]`` in SI (quantities converted, arrays as
    nested lists), plain Python values only, so a case pickles (Dask workers).

    Attributes
    ----------
    path : str
        The case file (or ``"<string>"``).
    data : dict
        The tables of the file, validated; ``failures`` a list of dicts.
    """

    path: str
    data: dict[str, Any] = field(default_factory=dict)

    @property
    def name(self) -> str:
        """``case.name``, else the file's stem."""
        return self.data.get("case", {}).get("name") or Path(self.path).stem

    def get(self, table: str, key: str, default: Any = None) -> Any:
        """``data[table][key]``, or ``default``."""
        return self.data.get(table, {}).get(key, default)

    def replace(self, table: str, **values: Any) -> Case:
        """A copy with ``data[table]`` updated by ``values`` (already SI)."""
        data: dict[str, Any] = {k: (dict(v) if isinstance(v, dict) else list(v))
                                for k, v in self.data.items()}
        data.setdefault(table, {}).update(values)
        return Case(self.path, data)


def _finite(value: float) -> bool:
    """Whether a TOML number is a finite float (an integer beyond the float range is not)."""
    try:
        return math.isfinite(value)
    except OverflowError:
        return False


def _err(path: str, key: str, msg: str) -> CaseFileError:
    return CaseFileError(f"case file {path}: key `{key}`: {msg}", argument=key, key=key,
                         path=path)


def _quantity(path: str, key: str, value: Any, dim: str) -> float:
    example = next(iter(DIMENSIONS[dim].split(", ")))
    if isinstance(value, bool) or not isinstance(value, (str, int, float)):
        raise _err(path, key, f"expected a quantity string such as \"1 {example}\", got "
                              f"{type(value).__name__}")
    if not isinstance(value, str):
        raise _err(path, key, f"unit missing: write it with its unit, e.g. "
                              f"\"{value} {example}\" (units: {DIMENSIONS[dim]})")
    parts = split_quantity(value)
    if parts is None:
        raise _err(path, key, f"{value!r} is not \"<number> <unit>\"")
    number, unit = parts
    if unit is None:
        raise _err(path, key, f"unit missing in {value!r}: write e.g. \"{value} {example}\" "
                              f"(units: {DIMENSIONS[dim]})")
    factor = unit_factor(unit, dim)
    if factor is None:
        raise _err(path, key, f"unit {unit!r} is not a unit of {dim} ({DIMENSIONS[dim]})")
    if not math.isfinite(number * factor):
        raise _err(path, key, f"{value!r} is not finite (in SI)")
    return number * factor


def _array(path: str, key: str, value: Any, dim: str) -> list[Any]:
    if not isinstance(value, dict):
        raise _err(path, key, f"an array with units is written {{value = [...], unit = "
                              f"\"...\"}} (units: {DIMENSIONS[dim]})")
    extra = set(value) - {"value", "unit"}
    if extra:
        raise _err(path, f"{key}.{sorted(extra)[0]}", "unknown key (expected value, unit)")
    if "unit" not in value:
        raise _err(path, key, f"unit missing: add unit = \"...\" ({DIMENSIONS[dim]})")
    if "value" not in value:
        raise _err(path, f"{key}.value", "missing")
    if not isinstance(value["unit"], str) or unit_factor(value["unit"], dim) is None:
        raise _err(path, f"{key}.unit", f"{value['unit']!r} is not a unit of {dim} "
                                        f"({DIMENSIONS[dim]})")
    try:
        arr = np.asarray(value["value"], dtype=float)
    except (TypeError, ValueError):
        raise _err(path, f"{key}.value", "must be a (nested) list of numbers") from None
    if arr.ndim not in (1, 2) or not np.all(np.isfinite(arr)):
        raise _err(path, f"{key}.value", "must be a finite vector or matrix")
    return (arr * unit_factor(value["unit"], dim)).tolist()


def _value(path: str, key: str, f: Field, value: Any) -> Any:
    kind = f.kind
    if kind == "quantity":
        return _quantity(path, key, value, f.dimension or "")
    if kind == "array":
        return _array(path, key, value, f.dimension or "")
    if kind == "str":
        if not isinstance(value, str):
            raise _err(path, key, f"expected a string, got {type(value).__name__}")
        if f.choices and value not in f.choices:
            raise _err(path, key, f"{value!r}: expected one of {', '.join(f.choices)}")
        return value
    if kind == "int":
        if isinstance(value, bool) or not isinstance(value, int):
            raise _err(path, key, f"expected an integer, got {type(value).__name__}")
        if value < 0:
            raise _err(path, key, f"{value} must be >= 0")
        return value
    if kind == "float":
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise _err(path, key, f"expected a number, got {type(value).__name__}")
        if not _finite(value):
            raise _err(path, key, f"{show(value)} is not finite")
        return float(value)
    if kind == "bool":
        if not isinstance(value, bool):
            raise _err(path, key, f"expected true or false, got {type(value).__name__}")
        return value
    if kind in ("str-list", "str-or-list"):
        if kind == "str-or-list" and isinstance(value, str):
            return value
        if not (isinstance(value, list) and value and all(isinstance(v, str) for v in value)):
            raise _err(path, key, "expected a non-empty list of strings"
                       + (" or a string" if kind == "str-or-list" else ""))
        return list(value)
    if kind == "pairs":
        ok = isinstance(value, list) and all(
            isinstance(p, list) and len(p) == 2 and all(isinstance(i, int)
                                                        and not isinstance(i, bool) for i in p)
            for p in value)
        if not ok:
            raise _err(path, key, "expected a list of [a, b] integer floor pairs")
        return [list(p) for p in value]
    if kind == "table":
        if not isinstance(value, dict):
            raise _err(path, key, f"expected a table, got {type(value).__name__}")
        return dict(value)
    if kind == "parameters":
        if not isinstance(value, dict):
            raise _err(path, key, f"expected a table of keyword = value, got "
                                  f"{type(value).__name__}")
        params: dict[str, float] = {}
        for name, v in value.items():
            k = f"{key}.{name}"
            if isinstance(v, bool) or not isinstance(v, (int, float, str)):
                raise _err(path, k, f"expected a number (SI) or a quantity string such as "
                                    f"\"7.5 N s/cm\", got {type(v).__name__}")
            if isinstance(v, str):
                parts = split_quantity(v)
                if parts is None or parts[1] is None:
                    raise _err(path, k, f"{v!r} is not \"<number> <unit>\" (a bare number "
                                        "is written without quotes, in SI)")
                factor = any_unit_factor(parts[1])
                if factor is None:
                    raise _err(path, k, f"unknown unit {parts[1]!r} (units: "
                               + "; ".join(DIMENSIONS.values()) + ")")
                v = parts[0] * factor
            if not _finite(v):
                raise _err(path, k, f"{show(v)} is not finite")
            params[name] = float(v)
        return params
    if kind == "channels":
        if not isinstance(value, dict):
            raise _err(path, key, "expected a table of channel group -> quantity")
        out = {}
        for ch, v in value.items():
            if ch not in CHANNEL_DIMENSIONS:
                raise _err(path, f"{key}.{ch}", f"unknown channel group (expected one of "
                                                f"{', '.join(CHANNEL_DIMENSIONS)})")
            out[ch] = _quantity(path, f"{key}.{ch}", v, CHANNEL_DIMENSIONS[ch])
        return out
    raise AssertionError(kind)  # pragma: no cover - SCHEMA holds only the kinds above


def _table(path: str, name: str, raw: Any, schema: Mapping[str, Field],
           where: str | None = None) -> dict[str, Any]:
    where = where or name
    if not isinstance(raw, dict):
        raise _err(path, where, f"expected a table [{name}], got {type(raw).__name__}")
    out = {}
    for key, value in raw.items():
        if key not in schema:
            raise _err(path, f"{where}.{key}", f"unknown key (keys of [{name}]: "
                                               f"{', '.join(schema)})")
        out[key] = _value(path, f"{where}.{key}", schema[key], value)
    for key, f in schema.items():
        if f.required and key not in out:
            raise _err(path, f"{where}.{key}", "required key missing")
    return out


def _check(path: str, data: dict[str, Any]) -> None:
    """Rules between keys."""
    s = data["structure"]
    if "preset" in s:
        for k in ("M", "C", "K", "floor_names"):
            if k in s:
                raise _err(path, f"structure.{k}", "give either structure.preset or the "
                                                   "matrices M, C, K, not both")
        if "dampers" in s and s["preset"] == "three-story":
            raise _err(path, "structure.dampers", "the three-story preset has its damper at "
                                                  "the first floor (4.19); give the matrices "
                                                  "to move it")
    else:
        for k in ("M", "C", "K", "dampers"):
            if k not in s:
                raise _err(path, f"structure.{k}", "required without structure.preset")
        if not {"preset", "model"} & set(data.get("dampers", {})):
            raise _err(path, "dampers.preset", "required with a structure given by matrices "
                                               "(or dampers.model with dampers.parameters)")
    dm = data.get("dampers", {})
    if "model" in dm and "preset" in dm:
        raise _err(path, "dampers.model", "give either dampers.preset or dampers.model "
                                          "(with dampers.parameters), not both")
    if "model" in dm and "parameters" not in dm:
        raise _err(path, "dampers.parameters", "required with dampers.model (the class's "
                                               "keyword arguments)")
    if "parameters" in dm and "model" not in dm:
        raise _err(path, "dampers.model", "required with dampers.parameters")
    integ = data.get("integration", {})
    method = integ.get("method", Settings.method)
    if "substeps" in integ:
        if integ["substeps"] < 1:
            raise _err(path, "integration.substeps", "must be >= 1")
        if method not in ("rk4", "rosenbrock-fixed"):
            raise _err(path, "integration.substeps", f"applies to method = \"rk4\" or "
                                                     f"\"rosenbrock-fixed\", not {method!r}")
    for k in ("rtol", "atol", "h_max"):
        if k in integ:
            if not integ[k] > 0:
                raise _err(path, f"integration.{k}", "must be > 0")
            if method not in ("dopri5", "rosenbrock"):
                raise _err(path, f"integration.{k}", f"applies to method = \"dopri5\" or "
                                                     f"\"rosenbrock\", not {method!r}")
    e = data["excitation"]
    if ("record" in e) == ("file" in e):
        raise _err(path, "excitation.record", "give exactly one of excitation.record "
                                              "(bundled) and excitation.file")
    if "record" in e:
        for k in ("units", "dt"):
            if k in e:
                raise _err(path, f"excitation.{k}", "applies to excitation.file only; a "
                                                    "bundled record states its units and step")
    for k in ("period",):
        v = data["controller"].get(k)
        if v is not None and v <= 0:
            raise _err(path, f"controller.{k}", "must be > 0")
    for t, k in (("integration", "dt"), ("excitation", "dt"), ("excitation", "duration")):
        v = data.get(t, {}).get(k)
        if v is not None and v <= 0:
            raise _err(path, f"{t}.{k}", "must be > 0")
    sens = data.get("sensors", {})
    if "delay_samples" in sens and "delay_steps" in sens:
        raise _err(path, "sensors.delay_steps", "give delay_samples or delay_steps, not both")
    for i, f in enumerate(data.get("failures", [])):
        if f["mode"] == "stuck" and "v" not in f:
            raise _err(path, f"failures[{i}].v", "required with mode = \"stuck\"")
        if f["mode"] == "lost" and "v" in f:
            raise _err(path, f"failures[{i}].v", "only with mode = \"stuck\"")


def parse_case(raw: Mapping[str, Any], path: str | os.PathLike[str] = "<string>", *,
               allow_paths: Iterable[str | os.PathLike[str]] | None = None) -> Case:
    """Validate the tables of a parsed case file (a dict as `tomllib` returns it).

    ``path`` is the file the tables come from (``"<string>"`` for none): a relative
    ``excitation.file`` is resolved against its folder, and must lie inside the allowed
    folders (module docstring), ``allow_paths`` among them.

    Raises
    ------
    mrctl.exceptions.CaseFileError
        Naming the offending ``key`` and the ``path`` (for a record path outside the
        allowed folders, ``reason`` and ``roots`` say so).
    """
    if not isinstance(raw, Mapping):
        raise CaseFileError(f"case file {path}: expected a table of tables, got "
                            f"{type(raw).__name__}", argument="path", key=None, path=str(path))
    p = str(path)
    data: dict[str, Any] = {}
    for name, value in raw.items():
        if name not in SCHEMA:
            raise _err(p, name, f"unknown table (tables: {', '.join(SCHEMA)})")
        if name in ARRAY_TABLES:
            if not isinstance(value, list):
                raise _err(p, name, f"write it as an array of tables [[{name}]]")
            data[name] = [_table(p, name, v, SCHEMA[name], f"{name}[{i}]")
                          for i, v in enumerate(value)]
        else:
            data[name] = _table(p, name, value, SCHEMA[name])
    for name in REQUIRED_TABLES:
        if name not in data:
            raise _err(p, name, f"required table [{name}] missing")
    _check(p, data)
    file = data["excitation"].get("file")
    if file is not None:
        data["excitation"]["file"] = str(_record_path(p, file, allow_paths))
    ida = data.get("ida", {})
    if "records" in ida and not _is_record_set(ida["records"]):
        ida["records"] = str(_record_path(p, ida["records"], allow_paths, "ida.records"))
    if "store" in ida:
        ida["store"] = str(_record_path(p, ida["store"], allow_paths, "ida.store"))
    return Case(p, data)


def _is_record_set(name: str) -> bool:
    """Whether ``ida.records`` names a bundled record set rather than a folder."""
    from ..records.sets import record_sets

    return name in record_sets()


def _is_file_path(p: str) -> bool:
    return not (p.startswith("<") and p.endswith(">"))


def allowed_folders(path: str | os.PathLike[str] = "<string>",
                    allow_paths: Iterable[str | os.PathLike[str]] | None = None) -> list[str]:
    """The folders the case file at ``path`` may read records from (module docstring):
    its folder (the working directory for ``"<string>"``), the bundled records, then
    ``allow_paths``, ``--allow-path`` and ``MRCTL_ALLOW_PATH``."""
    p = str(path)
    own = Path(p).parent if _is_file_path(p) else Path.cwd()
    bundled = Path(str(resources.files("mrctl.records").joinpath("data")))
    env = [e for e in os.environ.get("MRCTL_ALLOW_PATH", "").split(os.pathsep) if e.strip()]
    extra = [os.fspath(a) for a in (allow_paths or ())]
    return [str(own), str(bundled), *extra, *ALLOW_PATHS.get(), *env]


def _record_path(p: str, file: str, allow_paths: Iterable[str | os.PathLike[str]] | None,
                 key: str = "excitation.file") -> Path:
    """A path of the case (``excitation.file``, ``ida.records``, ``ida.store``) resolved
    against the case's folder and checked against the allowed folders."""
    base = Path(p).parent if _is_file_path(p) else Path.cwd()
    target = Path(file) if os.path.isabs(file) else base / file
    try:
        return check_within(target, allowed_folders(p, allow_paths), argument=key,
                            what="case file")
    except FileAccessError as e:
        raise CaseFileError(f"case file {p}: key `{key}`: {e}", argument=key, key=key,
                            path=p, roots=getattr(e, "roots", None),
                            reason=e.reason) from None


def load_case(path: str | os.PathLike[str], *,
              allow_paths: Iterable[str | os.PathLike[str]] | None = None) -> Case:
    """Read and validate the TOML case file at ``path`` (units and keys of
    `mrctl.cases.schema`).

    Parameters
    ----------
    path : str or path-like
        The case file (UTF-8 TOML, a regular file of at most
        `mrctl.limits.max_file_bytes`); a shipped case can be named by
        `mrctl.cases.shipped` instead.
    allow_paths : iterable of str or path-like, optional
        More folders its ``excitation.file`` may lie in, besides the case file's own
        folder and the bundled records (see the module docstring).

    Returns
    -------
    Case
        Values in SI.

    Raises
    ------
    mrctl.exceptions.CaseFileError
        File not found, not a regular file, too large, not UTF-8, not TOML or nested
        deeper than 64 levels; unknown table or key, wrong type, unit missing or of the
        wrong dimension, inconsistent keys; a record path outside the allowed folders.
        The message is one line naming the key and the file (never its content), and the
        error carries ``key`` and ``path``.

    Examples
    --------
    >>> from mrctl.cases import load_case, shipped
    >>> case = load_case(shipped("three-story-passive-on-el-centro"))
    >>> case.get("integration", "dt"), case.get("excitation", "scale")
    (0.0005, 0.4)
    """
    p = os.fsdecode(os.fspath(path)) if isinstance(path, (str, bytes, os.PathLike)) \
        else str(path)
    try:
        data = read_file(path, argument="path", what="case file")
    except FileMissingError:
        raise CaseFileError(f"case file {p}: file not found", argument="path", key=None,
                            path=p) from None
    except NotARegularFileError as e:
        raise CaseFileError(f"case file {p}: a {e.kind}, not a regular file",
                            argument="path", key=None, path=p) from None
    except MrctlError as e:
        raise CaseFileError(f"case file {p}: {e}".replace(f": case file {p}", ":"),
                            argument="path", key=None, path=p) from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise CaseFileError(f"case file {p}: not a UTF-8 text file (byte {e.start} cannot be "
                            "decoded): is it a case file?", argument="path", key=None,
                            path=p) from None
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise CaseFileError(f"case file {p}: not valid TOML: {e}", argument="path", key=None,
                            path=p) from None
    except RecursionError:
        raise CaseFileError(f"case file {p}: tables or arrays nested too deeply to parse",
                            argument="path", key=None, path=p) from None
    if _depth(raw) > MAX_DEPTH:
        raise CaseFileError(f"case file {p}: tables or arrays nested more than {MAX_DEPTH} "
                            "levels deep", argument="path", key=None, path=p) from None
    return parse_case(raw, p, allow_paths=allow_paths)


def _depth(value: Any, limit: int = MAX_DEPTH + 1) -> int:
    """Nesting depth of dicts and lists, counted up to ``limit`` (iteratively)."""
    deepest = 0
    stack = [(value, 0)]
    while stack:
        v, d = stack.pop()
        if d > deepest:
            deepest = d
            if deepest >= limit:
                return deepest
        if isinstance(v, dict):
            stack.extend((x, d + 1) for x in v.values())
        elif isinstance(v, list):
            stack.extend((x, d + 1) for x in v)
    return deepest
