"""Reader of PEER AT2 acceleration files, NGA and older formats.

Layout: a few header lines (the third names the units, e.g. ``ACCELERATION TIME SERIES IN
UNITS OF G``), then a line with the number of points and the step, then the values, five a
line (Fortran ``5E15.7``). The NPTS/DT line is found by regular expression, as its spacing
and trailing comma vary: ``NPTS=   5372, DT=   .0100 SEC,`` (NGA), ``NPTS=  4000, DT= .01000
SEC`` (old PEER), or ``4000   0.01000   NPTS, DT`` (older). Units are taken from the header
when it states them (``UNITS OF G``, ``CM/SEC/SEC``, ...).

NPTS rules the count: fewer values than NPTS is a `RecordFormatError`; more values (a
padded last line, trailing data) are read up to NPTS with a `RecordWarning` saying how
many were dropped.
"""

from __future__ import annotations

import re
import warnings

import numpy as np

from .._validate import real
from ..exceptions import RecordFormatError, RecordWarning, TimeVectorError, UnitsError
from ._numbers import NUMBER, check_finite, token_hint
from .record import Record
from .units import canonical_units

__all__ = ["is_at2", "parse_at2"]

_NPTS = re.compile(r"\bNPTS\s*[=:]\s*(\d+)", re.IGNORECASE)
_DT = re.compile(r"\bDT\s*[=:]\s*(" + NUMBER.pattern + r")", re.IGNORECASE)
_OLD = re.compile(r"^\s*(\d+)[\s,]+(" + NUMBER.pattern + r")\s+NPTS\s*,?\s*DT\b", re.IGNORECASE)
_UNITS = re.compile(r"\bUNITS\s+OF\s+([A-Za-z0-9/^*]+)", re.IGNORECASE)
HEADER_SEARCH = 12


def _npts_dt(line: str) -> tuple[int, float] | None:
    if line.lstrip().startswith(("#", "%", "!", "//")):
        return None  # a comment of a column file that happens to state NPTS and DT
    m, d = _NPTS.search(line), _DT.search(line)
    if m and d:
        return int(m.group(1)), float(d.group(1).replace("D", "E").replace("d", "e"))
    o = _OLD.search(line)
    if o:
        return int(o.group(1)), float(o.group(2).replace("D", "E").replace("d", "e"))
    return None


def is_at2(lines: list[str]) -> bool:
    """Whether one of the first lines holds an AT2 NPTS/DT statement."""
    return any(_npts_dt(ln) for ln in lines[:HEADER_SEARCH])


def parse_at2(lines: list[str], where: str, units: str | None = None,
              dt: float | None = None, name: str | None = None) -> Record:
    """Parse the lines of an AT2 file into a `Record`.

    Parameters
    ----------
    lines : list of str
        The file's lines.
    where : str
        The file's name, for messages and provenance.
    units : str, optional
        Units, required when the header does not state them; when it does, they must agree.
    dt : float, optional
        If given, must agree with the file's DT (relative 1e-6).
    name : str, optional
        Record name; by default the second header line (event, station, component).

    Raises
    ------
    RecordFormatError
        No NPTS/DT line, a non-number among the values, fewer values than NPTS, or a
        velocity/displacement file (more values than NPTS: the first NPTS are read, with
        a `RecordWarning`).
    UnitsError
        Units neither stated nor given, unknown, or in conflict with the header.
    NonFiniteError
        NaN/inf among the values.

    Examples
    --------
    >>> lines = ["PEER NGA STRONG MOTION DATABASE RECORD", "Toy, 1/1/2000, Somewhere, 0",
    ...          "ACCELERATION TIME SERIES IN UNITS OF G", "NPTS=    3, DT=   .0100 SEC,",
    ...          "  .1000000E+00  -.2000000E+00   .0000000E+00"]
    >>> rec = parse_at2(lines, "toy.AT2")
    >>> rec.name, rec.npts, rec.dt, rec.units, rec.pga_g
    ('Toy, 1/1/2000, Somewhere, 0', 3, 0.01, 'g', 0.2)
    """
    k = next((i for i, ln in enumerate(lines[:HEADER_SEARCH]) if _npts_dt(ln)), None)
    if k is None:
        raise RecordFormatError(f"{where}: no NPTS/DT line in the first {HEADER_SEARCH} lines "
                                "(not a PEER AT2 file)", argument="path")
    npts, file_dt = _npts_dt(lines[k])  # type: ignore[misc]
    header = [ln.rstrip() for ln in lines[: k + 1]]
    text = " ".join(header[:k]).upper()
    if ("VELOCITY" in text or "DISPLACEMENT" in text) and "ACCELERATION" not in text:
        raise RecordFormatError(f"{where}: the header describes a velocity or displacement "
                                "time series, not an acceleration", argument="path")
    stated = None
    m = _UNITS.search(" ".join(header[:k]))
    if m:
        token = m.group(1).rstrip(".,;:")
        try:
            stated = canonical_units(token)
        except UnitsError:
            if units is None:
                raise UnitsError(f"{where}: the header states units {token!r}, which are not "
                                 "known; pass units='g'|'m/s2'|'cm/s2'", argument="units") from None
    if units is not None:
        given = canonical_units(units)
        if stated is not None and given != stated:
            raise UnitsError(f"{where}: argument `units` = {units!r} contradicts the header's "
                             f"units {stated!r}", argument="units", value=units)
        stated = given
    if stated is None:
        raise UnitsError(f"{where}: the header does not state the units; argument `units` is "
                         "required ('g', 'm/s2' or 'cm/s2')", argument="units")
    if dt is not None and abs(real("dt", dt, positive=True) - file_dt) > 1e-6 * file_dt:
        raise TimeVectorError(f"{where}: argument `dt` = {dt!r} contradicts the file's "
                              f"DT = {file_dt:g} s", argument="dt", value=dt)
    values: list[float] = []
    line_of: list[int] = []
    for i, ln in enumerate(lines[k + 1:], start=k + 2):
        tokens = NUMBER.findall(ln)
        if NUMBER.sub("", ln).strip():
            bad = next((tok for tok in re.split(r"[\s,]+", ln.strip())
                        if NUMBER.sub("", tok)), "")
            raise RecordFormatError(f"{where}, line {i}: not a list of numbers"
                                    f"{token_hint(bad)}", argument="path", line=i)
        values.extend(float(tok.replace("D", "E").replace("d", "e")) for tok in tokens)
        line_of.extend([i] * len(tokens))
    if len(values) < npts:
        raise RecordFormatError(f"{where}: NPTS = {npts} but {len(values)} values follow",
                                argument="path")
    if len(values) > npts:
        warnings.warn(f"{where}: NPTS = {npts} but {len(values)} values follow; the first "
                      f"{npts} are read and {len(values) - npts} after them dropped (the "
                      "header's count rules, as in PEER's readers)", RecordWarning,
                      stacklevel=3)
        values, line_of = values[:npts], line_of[:npts]
    acc = np.array(values, dtype=np.float64)
    check_finite(acc, where, np.array(line_of))
    if file_dt <= 0 or not np.isfinite(file_dt):
        raise RecordFormatError(f"{where}: DT = {file_dt} is not a positive step", argument="path")
    label = name if name is not None else (header[1].strip() if k >= 2 else where)
    prov = "\n".join([f"file: {where} (PEER AT2)", *header])
    return Record(acc, dt=file_dt, units=stated, name=label, provenance=prov)
