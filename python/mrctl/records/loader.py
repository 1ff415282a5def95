"""`load`: read a record file of any supported format, chosen from its content."""

from __future__ import annotations

import os
from pathlib import Path

from .._files import read_file
from ..exceptions import ParameterError, RecordFormatError, SettingError
from .at2 import is_at2, parse_at2
from .record import Record
from .text import parse_text

__all__ = ["FORMATS", "load", "read_lines"]

FORMATS = ("auto", "at2", "text")


def read_lines(path: str | os.PathLike[str]) -> tuple[list[str], str]:
    """The lines of a text file and its name; UTF-8, else Latin-1 (old headers).

    Raises
    ------
    FileMissingError
        If there is no such file (a `FileNotFoundError` too).
    NotARegularFileError
        If ``path`` is a directory, a named pipe, a device or a socket.
    SizeLimitError
        If the file is larger than `mrctl.limits.max_file_bytes`.
    RecordFormatError
        If the file is empty or binary.
    """
    raw = read_file(path, argument="path", what="record file")
    p = Path(os.fsdecode(os.fspath(path)))
    if b"\x00" in raw[:65536]:
        raise RecordFormatError(f"{p}: a binary file, not a text record", argument="path")
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError:
        text = raw.decode("latin-1")
    lines = text.splitlines()
    if not any(ln.strip() for ln in lines):
        raise RecordFormatError(f"{p}: empty file", argument="path")
    return lines, p.name


def load(
    path: str | os.PathLike[str],
    units: str | None = None,
    dt: float | None = None,
    *,
    column: int | str | None = None,
    time_column: bool | None = None,
    name: str | None = None,
    format: str = "auto",
    values_per_line: int | None = None,
) -> Record:
    """Read a ground-acceleration record: PEER AT2 (NGA or older), column text, or CSV.

    The format is recognized from the content: an NPTS/DT line among the first lines makes
    it AT2 (`mrctl.records.at2`), anything else is read as columns (`mrctl.records.text`:
    one column, time + acceleration, several columns, with or without a header row).

    Parameters
    ----------
    path : str or path-like
        The file.
    units : {"g", "m/s2", "cm/s2"}, optional
        Units of the values (aliases such as ``"gal"``, ``"m/s^2"`` accepted). Required
        when the file does not state them (AT2 ``UNITS OF ...`` header, or a CSV header
        ``acc (g)``); when it does, they must agree.
    dt : float, optional
        Sampling step (s). Required when the file has no time column and is not AT2;
        otherwise, if given, it must agree with the file.
    column : int or str, optional
        Which acceleration column, when the file has several (e.g. FN/FP pairs).
    time_column : bool, optional
        Whether the first column is time (default: decided from the header or the data).
    name : str, optional
        Record name; default from the AT2 header, else the file name.
    format : {"auto", "at2", "text"}
        Force a reader.
    values_per_line : int, optional
        Read one series wrapped over lines of this many values, row by row (older PEER
        files without an NPTS/DT header, OpenSees ``Path`` files; `mrctl.records.text`);
        needs ``units`` and ``dt``. Not with ``column``/``time_column``, nor for AT2 files
        (their header gives the layout). The CLI's ``--values-per-line``.

    Returns
    -------
    Record
        Acceleration in m/s^2, with ``units`` the file's, and the file and its header in
        ``provenance``.

    Raises
    ------
    FileMissingError
        No such file (also a `FileNotFoundError`).
    NotARegularFileError
        ``path`` is a directory, a named pipe, a device or a socket.
    SizeLimitError
        The file is larger than `mrctl.limits.max_file_bytes` (256 MiB by default).
    UnitsError
        Units missing where the file does not state them, unknown, or contradicting it.
    NonFiniteError
        NaN or infinity in the values (``index`` and ``line`` say where).
    TimeVectorError
        Time column not strictly increasing or not uniform; ``dt`` contradicting the file.
    RecordFormatError
        Unreadable layout: wrong AT2 count, non-numbers, ragged rows, empty or binary file.
    ParameterError
        ``dt`` missing without a time column; ``column`` missing or out of range;
        ``values_per_line`` not an integer >= 1, or given for an AT2 file.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "acc.txt"
    >>> _ = p.write_text("0.0\\n12.5\\n-30.0\\n4.0\\n")
    >>> rec = load(p, units="gal", dt=0.01)
    >>> rec.npts, rec.dt, round(rec.pga, 6), rec.units
    (4, 0.01, 0.3, 'cm/s2')
    >>> load(p, dt=0.01)
    Traceback (most recent call last):
    ...
    mrctl.exceptions.UnitsError: acc.txt: the file does not state its units; argument `units` ...

    An OpenSees ``Path`` file, five values per line:

    >>> _ = p.write_text("0.0 1.0 2.0 1.0 0.0\\n-1.0 -2.0 -1.0\\n")
    >>> load(p, units="m/s2", dt=0.02, values_per_line=5).npts
    8
    """
    if not isinstance(format, str) or format not in FORMATS:
        raise SettingError(f"argument `format` = {format!r}: must be one of {FORMATS}",
                           argument="format", value=format)
    lines, where = read_lines(path)
    if format == "at2" or (format == "auto" and is_at2(lines)):
        for arg, val in (("column", column), ("time_column", time_column),
                         ("values_per_line", values_per_line)):
            if val is not None:
                raise ParameterError(f"{where}: argument `{arg}` does not apply to an AT2 file",
                                     argument=arg, value=val)
        return parse_at2(lines, where, units=units, dt=dt, name=name)
    return parse_text(lines, where, units=units, dt=dt, column=column, time_column=time_column,
                      name=name, values_per_line=values_per_line)
