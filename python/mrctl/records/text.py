"""Reader of column text files: one column, time and acceleration, several columns, CSV.

Rules, applied in order:

* Lines starting with ``#``, ``%``, ``!`` or ``//`` are comments (kept in the provenance);
  blank lines are skipped.
* The first other line is a header row if it holds a non-number (column names; a unit in
  parentheses or brackets, ``acc (g)``, ``a [m/s2]``, states that column's units; a name
  ``t``/``time``... marks the time column, in seconds).
* Fields are separated by commas if the first data line has one, else by semicolons if it
  has one, else by white space.
* A time column is the one the header names, else the first column when ``time_column`` is
  True, or when it is None (automatic) and its rise from first to last row is at least 90 %
  of its total variation (sum of absolute steps; an acceleration column ends about where it
  started, a time column with a glitch still rises almost monotonically). It must then
  increase strictly and uniformly (`TimeVectorError` otherwise). Without a time column
  ``dt`` is required.
* With more than one acceleration column, ``column`` (index among them, or header name)
  picks one.
* ``values_per_line=N`` reads instead the old layouts that wrap one series over lines
  of N values (older PEER files without an NPTS/DT header, OpenSees ``Path`` series
  files): the values are taken row by row into one acceleration column; every data
  line but the last must hold exactly N values, the last at most N; ``dt`` is required.
"""

from __future__ import annotations

import os
import re

import numpy as np

from .._validate import real
from ..exceptions import ParameterError, RecordFormatError, TimeVectorError, UnitsError
from ._numbers import check_finite, token_hint
from .record import Record, uniform_step
from .units import canonical_units

__all__ = ["parse_text", "parse_flat", "load_text"]

_COMMENT = ("#", "%", "!", "//")
_UNIT_IN_NAME = re.compile(r"[\(\[]\s*([^)\]]+?)\s*[\)\]]")
_TIME_NAME = re.compile(r"^\s*(t|time|times|time_s|t_s|tiempo|zeit)\b", re.IGNORECASE)
_SECONDS = {"s", "sec", "secs", "second", "seconds"}
TIME_FRACTION = 0.9


def _float(tok: str) -> float:
    return float(tok.strip().replace("D", "E").replace("d", "e"))


def _is_number(tok: str) -> bool:
    try:
        _float(tok)
    except ValueError:
        return False
    return True


def parse_text(lines: list[str], where: str, units: str | None = None, dt: float | None = None,
               column: int | str | None = None, time_column: bool | None = None,
               name: str | None = None, values_per_line: int | None = None) -> Record:
    """Parse the lines of a column text file into a `Record` (rules in the module docstring).

    Parameters
    ----------
    lines : list of str
        The file's lines.
    where : str
        The file's name, for messages and provenance.
    units : str, optional
        Units of the acceleration; required unless the header row states them.
    dt : float, optional
        Step (s); required without a time column, else must agree with it (relative 1e-6).
    column : int or str, optional
        Acceleration column to read when there are several.
    time_column : bool, optional
        Whether the first column is time; None decides from the header or the data.
    name : str, optional
        Record name (default: ``where`` without its extension).
    values_per_line : int, optional
        Read a series wrapped over lines of this many values (`parse_flat`); then
        ``column`` and ``time_column`` do not apply.

    Raises
    ------
    RecordFormatError, UnitsError, TimeVectorError, NonFiniteError, ParameterError

    Examples
    --------
    >>> rec = parse_text(["time,acc (g)", "0,0", "0.02,0.1", "0.04,-0.05"], "toy.csv")
    >>> rec.npts, rec.dt, rec.units, rec.pga_g
    (3, 0.02, 'g', 0.1)
    """
    if values_per_line is not None:
        for arg, val in (("column", column), ("time_column", time_column)):
            if val is not None:
                raise ParameterError(f"{where}: argument `{arg}` does not apply with "
                                     "`values_per_line`", argument=arg, value=val)
        return parse_flat(lines, where, values_per_line, units=units, dt=dt, name=name)
    comments: list[str] = []
    names: list[str] | None = None
    rows: list[list[float]] = []
    row_lines: list[int] = []
    sep: str | None = None
    first_data = True
    for i, raw in enumerate(lines, start=1):
        ln = raw.strip()
        if not ln:
            continue
        if ln.startswith(_COMMENT):
            comments.append(ln)
            continue
        if first_data:
            sep = "," if "," in ln else (";" if ";" in ln else None)
        fields = ln.split(sep) if sep else ln.split()
        try:
            vals = [_float(f) for f in fields]
        except ValueError:
            if first_data and names is None:
                names = [f.strip() for f in fields]
                continue
            k = next(k for k, f in enumerate(fields) if not _is_number(f))
            raise RecordFormatError(f"{where}, line {i}: field {k + 1} is not a number"
                                    f"{token_hint(fields[k])}", argument="path", line=i,
                                    field=k + 1) from None
        first_data = False
        if rows and len(vals) != len(rows[0]):
            raise RecordFormatError(f"{where}, line {i}: {len(vals)} fields where the first data "
                                    f"row has {len(rows[0])}", argument="path", line=i)
        rows.append(vals)
        row_lines.append(i)
    if not rows:
        raise RecordFormatError(f"{where}: no data rows", argument="path")
    data = np.array(rows, dtype=np.float64)
    lines_arr = np.array(row_lines)
    ncol = data.shape[1]
    if names is not None and len(names) != ncol:
        raise RecordFormatError(f"{where}: the header row has {len(names)} names for {ncol} "
                                "columns", argument="path")

    # time column
    tcol: int | None = None
    if names is not None:
        named = [j for j, nm in enumerate(names) if _TIME_NAME.match(nm)]
        if named:
            tcol = named[0]
    if time_column is True:
        if ncol < 2:
            raise RecordFormatError(f"{where}: time_column=True but the file has one column",
                                    argument="time_column")
        tcol = 0 if tcol is None else tcol
    elif time_column is False:
        tcol = None
    elif tcol is None and ncol >= 2 and data.shape[0] >= 3:
        first = data[:, 0]
        variation = float(np.abs(np.diff(first)).sum())
        if variation > 0 and first[-1] - first[0] >= TIME_FRACTION * variation:
            tcol = 0
    if tcol is not None and names is not None:
        mu = _UNIT_IN_NAME.search(names[tcol])
        if mu and mu.group(1).strip().lower() not in _SECONDS:
            raise RecordFormatError(f"{where}: the time column is in {mu.group(1)!r}; only "
                                    "seconds are read", argument="path")
    acc_cols = [j for j in range(ncol) if j != tcol]
    if not acc_cols:
        raise RecordFormatError(f"{where}: no acceleration column", argument="path")

    # acceleration column
    if column is None:
        if len(acc_cols) > 1:
            choices = f"0..{len(acc_cols) - 1}"
            if names:
                choices += f" or one of {[names[j] for j in acc_cols]}"
            raise ParameterError(f"{where}: {len(acc_cols)} acceleration columns; pass "
                                 f"argument `column` ({choices})", argument="column")
        j = acc_cols[0]
    elif isinstance(column, str):
        if names is None or column not in names or names.index(column) == tcol:
            raise ParameterError(f"{where}: no acceleration column named {column!r}",
                                 argument="column", value=column)
        j = names.index(column)
    elif isinstance(column, (int, np.integer)) and not isinstance(column, bool) \
            and 0 <= column < len(acc_cols):
        j = acc_cols[int(column)]
    else:
        raise ParameterError(f"{where}: argument `column` = {column!r}: must be in "
                             f"0..{len(acc_cols) - 1}", argument="column", value=column)

    # units
    stated = None
    if names is not None:
        mu = _UNIT_IN_NAME.search(names[j])
        if mu:
            try:
                stated = canonical_units(mu.group(1))
            except UnitsError:
                stated = None
    if units is not None:
        given = canonical_units(units)
        if stated is not None and given != stated:
            raise UnitsError(f"{where}: argument `units` = {units!r} contradicts the header's "
                             f"{names[j]!r}", argument="units", value=units)  # type: ignore[index]
        stated = given
    if stated is None:
        raise UnitsError(f"{where}: the file does not state its units; argument `units` is "
                         "required ('g', 'm/s2' or 'cm/s2')", argument="units")

    acc = np.ascontiguousarray(data[:, j])
    check_finite(acc, where, lines_arr)
    label = name if name is not None else re.sub(r"\.[^.]*$", "", where)
    prov = [f"file: {where} (text, column {j + 1}" + (", time in column "
            f"{tcol + 1})" if tcol is not None else ")")]
    prov += comments
    if names is not None:
        prov.append("header: " + ", ".join(names))
    if tcol is not None:
        t = np.ascontiguousarray(data[:, tcol])
        check_finite(t, where, lines_arr)
        try:
            _, file_dt = uniform_step(t)
        except TimeVectorError as exc:
            i = exc.index
            raise TimeVectorError(f"{where}, line {int(lines_arr[i])}: {exc}", argument="t",
                                  index=i, line=int(lines_arr[i])) from None
        if dt is not None and abs(real("dt", dt, positive=True) - file_dt) > 1e-6 * file_dt:
            raise TimeVectorError(f"{where}: argument `dt` = {dt!r} contradicts the file's time "
                                  f"column (dt = {file_dt:.6g} s)", argument="dt", value=dt)
        return Record(acc, t=t, units=stated, name=label, provenance="\n".join(prov))
    if dt is None:
        raise ParameterError(f"{where}: the file has no time column; argument `dt` is required",
                             argument="dt")
    return Record(acc, dt=dt, units=stated, name=label, provenance="\n".join(prov))


def parse_flat(lines: list[str], where: str, values_per_line: int, units: str | None = None,
               dt: float | None = None, name: str | None = None) -> Record:
    """Parse a series wrapped over lines of ``values_per_line`` values into a `Record`.

    Comment lines (``#``, ``%``, ``!``, ``//``) and blank lines are skipped; the values
    are read row by row. ``units`` and ``dt`` are required (such files state neither).

    Raises
    ------
    ParameterError
        ``values_per_line`` not an integer >= 1, or ``dt`` missing.
    RecordFormatError
        A non-number, a line with more than ``values_per_line`` values, or a short line
        before the last (the file's wrapping differs from ``values_per_line``).
    UnitsError, NonFiniteError

    Examples
    --------
    >>> rec = parse_flat(["0.0 0.1 0.2", "0.1 0.0 -0.1", "-0.2"], "old.txt", 3,
    ...                  units="g", dt=0.01)
    >>> rec.npts, rec.pga_g
    (7, 0.2)
    """
    n = values_per_line
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise ParameterError(f"{where}: argument `values_per_line` = {n!r}: must be an "
                             "integer >= 1", argument="values_per_line", value=n)
    comments: list[str] = []
    values: list[float] = []
    value_lines: list[int] = []
    short: int | None = None
    for i, raw in enumerate(lines, start=1):
        ln = raw.strip()
        if not ln:
            continue
        if ln.startswith(_COMMENT):
            comments.append(ln)
            continue
        fields = ln.replace(",", " ").split()
        try:
            vals = [_float(f) for f in fields]
        except ValueError:  # the token only if it looks like a number: never file content
            k = next(k for k, f in enumerate(fields) if not _is_number(f))
            raise RecordFormatError(f"{where}, line {i}: value {k + 1} is not a number"
                                    f"{token_hint(fields[k])}", argument="path", line=i,
                                    field=k + 1) from None
        if len(vals) > n:
            raise RecordFormatError(f"{where}, line {i}: {len(vals)} values where "
                                    f"values_per_line is {n}", argument="values_per_line",
                                    line=i)
        if short is not None:
            raise RecordFormatError(f"{where}, line {short}: {len(lines[short - 1].split())} "
                                    f"values before the last line, where values_per_line "
                                    f"is {n}", argument="values_per_line", line=short)
        if len(vals) < n:
            short = i
        values += vals
        value_lines += [i] * len(vals)
    if not values:
        raise RecordFormatError(f"{where}: no data rows", argument="path")
    if units is None:
        raise UnitsError(f"{where}: the file does not state its units; argument `units` is "
                         "required ('g', 'm/s2' or 'cm/s2')", argument="units")
    stated = canonical_units(units)
    if dt is None:
        raise ParameterError(f"{where}: a wrapped series has no time column; argument `dt` "
                             "is required", argument="dt")
    acc = np.array(values, dtype=np.float64)
    check_finite(acc, where, np.array(value_lines))
    label = name if name is not None else re.sub(r"\.[^.]*$", "", where)
    prov = [f"file: {where} (text, {n} values per line, read row by row)", *comments]
    return Record(acc, dt=dt, units=stated, name=label, provenance="\n".join(prov))


def load_text(path: str | os.PathLike[str], units: str | None = None, dt: float | None = None, *,
              values_per_line: int | None = None, column: int | str | None = None,
              time_column: bool | None = None, name: str | None = None) -> Record:
    """Read a column text file, or with ``values_per_line`` a wrapped series
    (`parse_text`, `parse_flat`).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "opensees.txt"
    >>> _ = p.write_text("0.0 1.0 2.0 1.0 0.0\\n-1.0 -2.0 -1.0\\n")
    >>> rec = load_text(p, units="m/s2", dt=0.02, values_per_line=5)
    >>> rec.npts, rec.duration
    (8, 0.14)
    """
    from .loader import read_lines

    lines, where = read_lines(path)
    return parse_text(lines, where, units=units, dt=dt, column=column,
                      time_column=time_column, name=name, values_per_line=values_per_line)
