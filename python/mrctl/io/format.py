"""The file format of saved results: netCDF-4 (HDF5) written and read through xarray
with the h5netcdf engine, and its version.

Why netCDF rather than Parquet + JSON: a run's histories are arrays over named
dimensions (time x floor, time x damper), which netCDF keeps as such, each variable
with its ``units`` and ``long_name`` (CF conventions), in one self-describing file that
``ncdump``, MATLAB, R or the netCDF libraries of any language read without mrctl;
``float64`` values are stored bit for bit. Parquet holds tables of columns: the
histories would be flattened into ``q_1, q_2 ...`` and the metadata kept as a side
string. A study (one row per run) is a table and is also written, with its units,
by `mrctl.batch.write_parquet`; its netCDF form here keeps the per-floor peaks as
``run x floor`` arrays and loads back into a `mrctl.batch.StudyResult`.

Every file carries global attributes ``mrctl_kind`` (what was saved),
``mrctl_format_version`` (`FORMAT_VERSION` when written) and ``mrctl_version``.
A reader exists for every version ever written (`mrctl.io.load` dispatches on it);
a file of a newer version than this mrctl knows raises `ResultFileError`.

A file from elsewhere is data to check, not to trust: `read_dataset` refuses what is
not a regular file (a directory, a FIFO, a device) and a variable of more than
`mrctl.limits.max_samples` values (a compressed file can declare terabytes) before it
reads, and `decoding` turns whatever a damaged or hostile file makes the readers trip
on (a missing attribute, text where a number belongs, an array of the wrong shape)
into a `ResultFileError` naming the file.

Version history
---------------
1
    First version: `SimulationResult` (histories, indices, peaks, extra, settings)
    and `StudyResult` (runs, indices, peaks, metadata).
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Any, Final

from .. import limits
from .._files import regular_file
from ..exceptions import MrctlError, ResultFileError

if TYPE_CHECKING:
    import xarray as xr

__all__ = ["FORMAT_VERSION", "ENGINE", "header", "write_dataset", "read_dataset",
           "file_info", "decoding"]

#: Version of the file layout written by this mrctl (see the version history above).
FORMAT_VERSION = 1
#: The xarray engine used to write and read (netCDF-4 / HDF5 through h5py).
ENGINE: Final = "h5netcdf"


def _xarray() -> Any:  # the xarray module
    try:
        import xarray as xr
    except ImportError:  # pragma: no cover - a declared dependency
        raise ResultFileError("saving results needs xarray and h5netcdf: "
                              "pip install xarray h5netcdf") from None
    return xr


def header(kind: str) -> dict[str, Any]:
    """The global attributes every file starts with."""
    from .. import __version__

    return {"mrctl_kind": kind, "mrctl_format_version": FORMAT_VERSION,
            "mrctl_version": str(__version__), "Conventions": "CF-1.8"}


def write_dataset(ds: xr.Dataset, path: str | os.PathLike[str]) -> Path:
    """Write ``ds`` to ``path`` (netCDF-4); missing folders are created."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    ds.to_netcdf(p, engine=ENGINE, format="NETCDF4")
    return p


def read_dataset(path: str | os.PathLike[str]) -> xr.Dataset:
    """Read a whole file into memory (values as stored: no masking or time decoding)."""
    xr = _xarray()
    p = Path(regular_file(path, argument="path", what="result file", size_limit=False))
    try:
        with xr.open_dataset(p, engine=ENGINE, mask_and_scale=False, decode_times=False,
                             decode_timedelta=False) as ds:
            for name, var in ds.variables.items():
                limits.check_samples(var.size, f"result file {p}: variable {name!r} of "
                                               f"shape {var.shape}",
                                     "check that the file is one mrctl wrote",
                                     argument="path")
            return ds.load()
    except MrctlError:
        raise
    except (OSError, ValueError, TypeError, KeyError, IndexError, RuntimeError,
            AttributeError) as exc:
        raise ResultFileError(f"{p}: not a netCDF-4 file mrctl can read ({exc})",
                              argument="path", path=str(p)) from exc


@contextlib.contextmanager
def decoding(where: object) -> Iterator[None]:
    """Inside the block, what a damaged file makes a reader raise (``KeyError`` of a
    missing attribute, ``ValueError``/``TypeError`` of text where a number belongs,
    ``IndexError`` of a short array ...) becomes a `ResultFileError` naming ``where``
    (the original chained, for ``--traceback``).

    Examples
    --------
    >>> with decoding("run.nc"):  # doctest: +ELLIPSIS
    ...     int("seven")
    Traceback (most recent call last):
    ...
    mrctl.exceptions.ResultFileError: run.nc: damaged or not written by mrctl (ValueError: ...)
    """
    try:
        yield
    except ResultFileError:
        raise
    except KeyError as exc:
        raise ResultFileError(f"{where}: damaged or not written by mrctl ({exc.args[0]!r} "
                              "is missing)", argument="path", path=str(where)) from exc
    except (ValueError, TypeError, IndexError, AttributeError, OverflowError) as exc:
        raise ResultFileError(f"{where}: damaged or not written by mrctl "
                              f"({type(exc).__name__}: {exc})", argument="path",
                              path=str(where)) from exc


def file_info(ds_or_path: xr.Dataset | str | os.PathLike[str]) -> dict[str, Any]:
    """``kind``, ``format_version`` and ``mrctl_version`` of a saved file (or dataset).

    Raises
    ------
    ResultFileError
        If the file has no mrctl header, or a format version newer than `FORMAT_VERSION`.
    """
    ds = (read_dataset(ds_or_path) if isinstance(ds_or_path, (str, os.PathLike))
          else ds_or_path)
    where = ds.encoding.get("source", "dataset")
    attrs = ds.attrs
    if "mrctl_kind" not in attrs or "mrctl_format_version" not in attrs:
        raise ResultFileError(f"{where}: not a file written by mrctl (no mrctl_kind / "
                              "mrctl_format_version attributes)", argument="path", path=where)
    with decoding(where):
        raw = attrs["mrctl_format_version"]
        if isinstance(raw, (str, bytes, float)) or getattr(raw, "ndim", 0) != 0:
            raise ValueError(f"mrctl_format_version = {raw!r} is not an integer")
        version = int(raw)
    if version > FORMAT_VERSION:
        raise ResultFileError(
            f"{where}: format version {version} (written by mrctl "
            f"{attrs.get('mrctl_version', '?')}) is newer than this mrctl reads "
            f"(up to {FORMAT_VERSION}): upgrade mrctl", argument="path", path=where,
            format_version=version)
    if version < 1:
        raise ResultFileError(f"{where}: format version {version} is not valid",
                              argument="path", path=where, format_version=version)
    return {"kind": str(attrs["mrctl_kind"]), "format_version": version,
            "mrctl_version": str(attrs.get("mrctl_version", ""))}
