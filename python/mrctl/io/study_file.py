"""A study (`mrctl.batch.StudyResult`) as an xarray Dataset (and a netCDF file), and back.

Layout (format version 1): dimension ``run``; the `RunSpec` fields (``sample``,
``record``, ``controller``, ``stiffness_factor``, ``damping_factor``) and ``steps``
over ``run``; the indices ``J1`` .. ``J6`` over ``run`` (NaN where a run has no such
index); the peaks ``peak_<name>`` over ``(run, floor)`` or ``(run, damper)``. Global
attributes: the header of `mrctl.io.format`, ``backend``, ``wall_s`` and the study's
``metadata`` (its case tables and sweep, plain values) as JSON.
"""

from __future__ import annotations

import dataclasses
import os
from typing import TYPE_CHECKING, Any, cast

import numpy as np

from ..exceptions import ResultFileError
from ._values import from_json, to_json
from .format import _xarray, file_info, header, read_dataset, write_dataset
from .result_file import HISTORIES, INDICES

if TYPE_CHECKING:
    import xarray as xr

    from ..batch.run import StudyResult

__all__ = ["KIND", "study_to_xarray", "study_from_xarray", "save_study", "load_study"]

KIND = "mrctl.StudyResult"


def study_to_xarray(s: StudyResult) -> xr.Dataset:
    """The study as an `xarray.Dataset` (layout in the module docstring)."""
    from ..batch.sweep import RunSpec

    xr = _xarray()
    n_run = len(s.specs)
    if len(s.results) != n_run:
        raise ResultFileError(f"study has {n_run} runs but {len(s.results)} results",
                              argument="study")
    data: dict[str, Any] = {}
    for f in dataclasses.fields(RunSpec):
        if f.name == "run":
            continue
        vals = [getattr(sp, f.name) for sp in s.specs]
        arr = np.array(vals, dtype=object if f.type in ("str", str) else None)
        if arr.dtype == object:
            arr = arr.astype(str)
        data[f.name] = (("run",), arr, {"long_name": f"run spec: {f.name}"})
    data["steps"] = (("run",), np.array([int(r["steps"]) for r in s.results], dtype=np.int64),
                     {"units": "1", "long_name": "integration steps"})
    index_names: list[str] = []
    peak_names: list[str] = []
    for r in s.results:
        index_names += [k for k in r["indices"] if k not in index_names]
        peak_names += [k for k in r["peaks"] if k not in peak_names]
    for k in index_names:
        units, long = INDICES.get(k, ("1", k))
        vals = [float(r["indices"].get(k, np.nan)) for r in s.results]
        data[k] = (("run",), np.array(vals, dtype=np.float64), {"units": units,
                                                                 "long_name": long})
    for k in peak_names:
        dim, units, long = HISTORIES.get(k, (f"peak_{k}_dim1", "1", k))
        rows = [np.asarray(r["peaks"][k], dtype=np.float64).ravel() for r in s.results]
        if len({row.shape for row in rows}) != 1:
            raise ResultFileError(f"peak {k!r} has different lengths across the runs",
                                  argument="study")
        data[f"peak_{k}"] = (("run", dim), np.stack(rows) if rows else np.zeros((0, 0)),
                             {"units": units, "long_name": f"peak |{long}|"})
    coords = {"run": ("run", np.array([sp.run for sp in s.specs], dtype=np.int64),
                      {"long_name": "run index"})}
    attrs = header(KIND)
    attrs.update({"backend": str(s.backend), "wall_s": float(s.wall_s),
                  "metadata": to_json(getattr(s, "metadata", {}) or {}),
                  "indices": to_json(index_names), "peaks": to_json(peak_names),
                  "title": "mrctl study: one row per run"})
    return xr.Dataset(data, coords=coords, attrs=attrs)


def study_from_xarray(ds: xr.Dataset, format_version: int = 1) -> StudyResult:
    """The `StudyResult` of a Dataset made by `study_to_xarray`."""
    from ..batch.run import StudyResult
    from ..batch.sweep import RunSpec

    where = ds.encoding.get("source", "dataset")
    if format_version != 1:
        raise ResultFileError(f"{where}: no reader of format version {format_version}",
                              argument="path", path=where, format_version=format_version)
    a = ds.attrs
    try:
        runs = ds["run"].values
        cols = {f.name: ds[f.name].values for f in dataclasses.fields(RunSpec)
                if f.name != "run"}
        specs = [RunSpec(int(runs[i]), **cast("dict[str, Any]", {
                     k: (str(v[i]) if v.dtype.kind in "OUS" else v[i].item())
                     for k, v in cols.items()}))
                 for i in range(runs.shape[0])]
        index_names = from_json(a["indices"])
        peak_names = from_json(a["peaks"])
        results = []
        for i in range(runs.shape[0]):
            ind = {k: float(ds[k].values[i]) for k in index_names}
            ind = {k: v for k, v in ind.items() if not np.isnan(v)}
            peaks = {k: np.asarray(ds[f"peak_{k}"].values[i]) for k in peak_names}
            results.append({"indices": ind, "peaks": peaks,
                            "steps": int(ds["steps"].values[i])})
        return StudyResult(specs, results, str(a["backend"]), float(a["wall_s"]),
                           metadata=from_json(a["metadata"]))
    except KeyError as exc:
        raise ResultFileError(f"{where}: {exc.args[0]!r} is missing", argument="path",
                              path=where) from None
    except (ValueError, TypeError, IndexError, AttributeError, OverflowError) as exc:
        raise ResultFileError(f"{where}: damaged or not written by mrctl "
                              f"({type(exc).__name__}: {exc})", argument="path",
                              path=where) from exc


def save_study(s: StudyResult, path: str | os.PathLike[str]) -> None:
    """Write ``s`` to ``path`` (netCDF-4, see `mrctl.io`)."""
    write_dataset(study_to_xarray(s), path)


def load_study(path: str | os.PathLike[str]) -> StudyResult:
    """Read a file written by `save_study`."""
    ds = read_dataset(path)
    info = file_info(ds)
    if info["kind"] != KIND:
        raise ResultFileError(f"{path}: holds a {info['kind']}, not a {KIND}",
                              argument="path", path=str(path))
    return study_from_xarray(ds, info["format_version"])
