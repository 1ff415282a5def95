"""A `SimulationResult` as an xarray Dataset (and a netCDF file), and back.

Layout (format version 1): coordinates ``t`` (s), ``floor`` and ``damper`` (1-based);
histories ``q, qd, acc, drift (t, floor)`` and ``force, force_physical, v (t, damper)``;
the indices ``J1`` .. ``J6`` of Table 5.1 as scalars; the peaks ``peak_<name>`` over
``floor`` or ``damper``; the arrays of ``extra`` as ``extra.<key>[.<key>]``; every
variable with ``units`` and ``long_name``. Global attributes: the header of
`mrctl.io.format`, ``steps``, ``wall_s``, ``settings`` and the non-array part of
``extra`` as JSON.
"""

from __future__ import annotations

import os
from typing import TYPE_CHECKING, Any

import numpy as np

from ..exceptions import ResultFileError
from ._values import from_json, join_arrays, split_arrays, to_json
from .format import _xarray, decoding, header, read_dataset, write_dataset

if TYPE_CHECKING:
    import xarray as xr

    from ..closed_loop.result import SimulationResult

__all__ = ["KIND", "HISTORIES", "INDICES", "result_to_xarray", "result_from_xarray",
           "save_result"]

KIND = "mrctl.SimulationResult"

#: name -> (dimension, units, long name) of the histories.
HISTORIES = {
    "q": ("floor", "m", "relative displacement"),
    "qd": ("floor", "m/s", "relative velocity"),
    "acc": ("floor", "m/s2", "absolute acceleration"),
    "drift": ("floor", "m", "interstory drift"),
    "force": ("damper", "N", "damper force applied to the structure (after S_F)"),
    "force_physical": ("damper", "N", "physical damper force"),
    "v": ("damper", "V", "command after saturation (A for current-driven dampers)"),
}

#: The seed's indices (Table 5.1; not the J1-J17 of the benchmark problems):
#: name -> (units, long name).
INDICES = {
    "J1": ("1", "peak floor acceleration over the uncontrolled peak (seed Table 5.1)"),
    "J2": ("1", "normed (RMS) floor acceleration over the uncontrolled one (seed Table 5.1)"),
    "J3": ("m", "peak first-floor drift, i.e. relative displacement (seed Table 5.1)"),
    "J4": ("m/s2", "peak first-floor absolute acceleration (seed Table 5.1)"),
    "J5": ("1", "peak applied damper force over the weight (seed Table 5.1)"),
    "J6": ("N", "RMS physical damper force (seed Table 5.1)"),
}


#: Dimensions of the arrays `mrctl.simulate` puts in ``extra`` (RTHT actuator
#: histories, the uncontrolled run's per-floor peaks).
EXTRA_DIMS = {"extra.x_d": ("t", "damper"), "extra.x_c": ("t", "damper"),
              "extra.x_p": ("t", "damper"), "extra.uncontrolled.peak_drift": ("floor",),
              "extra.uncontrolled.peak_acc": ("floor",), "extra.uncontrolled.acc_rms": ("floor",)}


def _dims(name: str, arr: np.ndarray, sizes: dict[str, int]) -> tuple[str, ...]:
    """Dimension names of an array of ``extra``: the known ones of `EXTRA_DIMS` when
    the shape agrees, else ``t`` for a leading axis of the histories' length and
    ``<name>_dim<i>`` for the others."""
    known = EXTRA_DIMS.get(name)
    if known is not None and arr.shape == tuple(sizes[d] for d in known):
        return known
    return tuple("t" if i == 0 and m == sizes["t"] else f"{name}_dim{i}"
                 for i, m in enumerate(arr.shape))


def result_to_xarray(r: SimulationResult) -> xr.Dataset:
    """The result as an `xarray.Dataset` (layout in the module docstring)."""
    xr = _xarray()
    t = np.asarray(r.t, dtype=np.float64)
    n_t = t.shape[0]
    n = np.asarray(r.q).shape[1]
    n_d = np.asarray(r.force).shape[1]
    coords = {"t": ("t", t, {"units": "s", "long_name": "time"}),
              "floor": ("floor", np.arange(1, n + 1), {"long_name": "floor (1-based)"}),
              "damper": ("damper", np.arange(1, n_d + 1), {"long_name": "damper (1-based)"})}
    data: dict[str, Any] = {}
    for name, (dim, units, long) in HISTORIES.items():
        data[name] = (("t", dim), np.asarray(getattr(r, name)), {"units": units,
                                                                  "long_name": long})
    for name, value in r.indices.items():
        units, long = INDICES.get(name, ("1", name))
        data[name] = ((), np.float64(value), {"units": units, "long_name": long})
    for name, peak in r.peaks.items():
        dim, units, long = HISTORIES.get(name, (f"peak_{name}_dim0", "1", name))
        arr = np.asarray(peak)
        if arr.ndim != 1 or arr.shape[0] != {"floor": n, "damper": n_d}.get(dim, arr.shape[0]):
            dim = f"peak_{name}_dim0"
        data[f"peak_{name}"] = ((dim,), arr, {"units": units, "long_name": f"peak |{long}|"})
    arrays: dict[str, np.ndarray] = {}
    extra_tree = split_arrays(dict(r.extra), "extra", arrays)
    for name, arr in arrays.items():
        data[name] = (_dims(name, arr, {"t": n_t, "floor": n, "damper": n_d}), arr,
                      {"long_name": f"result.{name}"})
    attrs = header(KIND)
    attrs.update({"steps": int(r.steps), "wall_s": float(r.wall_s),
                  "settings": to_json(getattr(r, "settings", {}) or {}),
                  "extra": to_json(extra_tree),
                  "indices": to_json(list(r.indices)), "peaks": to_json(list(r.peaks)),
                  "title": "mrctl closed-loop simulation result"})
    return xr.Dataset(data, coords=coords, attrs=attrs)


def _array(ds: xr.Dataset, name: str, where: str) -> np.ndarray:
    if name not in ds.variables:
        raise ResultFileError(f"{where}: variable {name!r} is missing", argument="path",
                              path=where)
    return np.asarray(ds[name].values)


def result_from_xarray(ds: xr.Dataset, format_version: int = 1) -> SimulationResult:
    """The `SimulationResult` of a Dataset made by `result_to_xarray` (any version)."""
    from ..closed_loop.result import SimulationResult

    where = ds.encoding.get("source", "dataset")
    readers = {1: _v1}
    if format_version not in readers:
        raise ResultFileError(f"{where}: no reader of format version {format_version}",
                              argument="path", path=where, format_version=format_version)
    with decoding(where):
        kw = readers[format_version](ds, where)
        _check_shapes(kw, where)
    return SimulationResult(**kw)


def _check_shapes(kw: dict[str, Any], where: str) -> None:
    """The histories of a read result: real numbers, ``t`` 1-D and each history
    ``(len(t), n)`` with the floors and dampers agreeing."""
    sizes: dict[str, int] = {"t": -1}
    for name in ("t", *HISTORIES):
        arr = kw[name]
        dim = "t" if name == "t" else HISTORIES[name][0]
        ok = arr.dtype.kind in "fiu" and arr.ndim == (1 if name == "t" else 2)
        if ok and name == "t":
            sizes["t"] = arr.shape[0]
        elif ok:
            ok = arr.shape[0] == sizes["t"] and sizes.setdefault(dim, arr.shape[1]) == \
                arr.shape[1]
        if not ok:
            raise ResultFileError(f"{where}: variable {name!r} has shape {arr.shape} and "
                                  f"dtype {arr.dtype}, not the layout mrctl writes",
                                  argument="path", path=where)


def _v1(ds: xr.Dataset, where: str) -> dict[str, Any]:
    """Format version 1."""
    a = ds.attrs
    kw: dict[str, Any] = {"t": _array(ds, "t", where)}
    for name in HISTORIES:
        kw[name] = _array(ds, name, where)
    kw["indices"] = {k: float(_array(ds, k, where)) for k in from_json(a["indices"])}
    kw["peaks"] = {k: _array(ds, f"peak_{k}", where) for k in from_json(a["peaks"])}
    kw["steps"] = int(a["steps"])
    kw["wall_s"] = float(a["wall_s"])
    kw["extra"] = join_arrays(from_json(a["extra"]), lambda n: _array(ds, n, where))
    kw["settings"] = from_json(a["settings"])
    return kw


def save_result(r: SimulationResult, path: str | os.PathLike[str]) -> None:
    """Write ``r`` to ``path`` (netCDF-4, see `mrctl.io`)."""
    write_dataset(result_to_xarray(r), path)


def load_result(path: str | os.PathLike[str]) -> SimulationResult:
    """Read a file written by `save_result`."""
    from .format import file_info

    ds = read_dataset(path)
    info = file_info(ds)
    if info["kind"] != KIND:
        raise ResultFileError(f"{path}: holds a {info['kind']}, not a {KIND}",
                              argument="path", path=str(path))
    return result_from_xarray(ds, info["format_version"])
