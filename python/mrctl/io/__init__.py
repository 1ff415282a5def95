"""Saving and loading results: a closed-loop run (`SimulationResult`) or a study
(`mrctl.batch.StudyResult`) to one netCDF-4 file with its units, settings and the
mrctl version, loaded back by `load` in this and later versions of mrctl.

The format and why it is netCDF are in `mrctl.io.format`; each kind's layout in
`mrctl.io.result_file` and `mrctl.io.study_file`.

Examples
--------
>>> import tempfile, pathlib, numpy as np
>>> import mrctl
>>> from mrctl import records, structures
>>> from mrctl.dampers import presets
>>> rec = records.bundled("el-centro").scaled(0.4)
>>> r = mrctl.simulate(structures.presets.three_story(), [presets.rd1005()], "passive-on",
...                    (rec.t[:200], rec.acc[:200]), s_l=7.25, s_f=60.0, decimate=20)
>>> path = pathlib.Path(tempfile.mkdtemp()) / "run.nc"
>>> r.save(path)
>>> back = mrctl.load(path)
>>> bool(np.array_equal(back.q, r.q)), back.indices == r.indices
(True, True)
>>> mrctl.io.file_info(path)["kind"]
'mrctl.SimulationResult'
"""

from __future__ import annotations

import os
from typing import Any

from ..exceptions import ResultFileError
from .format import FORMAT_VERSION, decoding, file_info, read_dataset
from .result_file import result_from_xarray, result_to_xarray, save_result
from .study_file import save_study, study_from_xarray, study_to_xarray

__all__ = ["save", "load", "file_info", "FORMAT_VERSION", "result_to_xarray",
           "result_from_xarray", "study_to_xarray", "study_from_xarray"]


def save(obj: Any, path: str | os.PathLike[str]) -> None:
    """Save a `SimulationResult` or a `StudyResult` to ``path`` (netCDF-4, ``.nc``).

    Raises
    ------
    ResultFileError
        If ``obj`` is neither.
    """
    from ..batch.run import StudyResult
    from ..closed_loop.result import SimulationResult

    if isinstance(obj, SimulationResult):
        save_result(obj, path)
    elif isinstance(obj, StudyResult):
        save_study(obj, path)
    else:
        raise ResultFileError(f"cannot save a {type(obj).__name__}: expected a "
                              "SimulationResult or a StudyResult", argument="obj")


def load(path: str | os.PathLike[str]) -> Any:
    """Load a file written by `save` (any format version up to `FORMAT_VERSION`).

    Returns
    -------
    SimulationResult or StudyResult
        Arrays bit for bit as saved, with the indices, peaks, ``settings`` (a dict of
        plain values) or the study's ``metadata``.

    Raises
    ------
    FileMissingError
        No such file (a `FileNotFoundError`); `NotARegularFileError` for a directory,
        FIFO or device.
    ResultFileError
        Not a file mrctl wrote, damaged (truncated, an attribute or variable missing or
        of the wrong type or shape), or of a newer format version.
    SizeLimitError
        A variable larger than `mrctl.limits.max_samples` values.
    """
    ds = read_dataset(path)
    info = file_info(ds)
    with decoding(path):
        if info["kind"] == "mrctl.SimulationResult":
            return result_from_xarray(ds, info["format_version"])
        if info["kind"] == "mrctl.StudyResult":
            return study_from_xarray(ds, info["format_version"])
    raise ResultFileError(f"{path}: unknown kind {info['kind']!r}", argument="path",
                          path=str(path))
