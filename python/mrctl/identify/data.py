"""Damper test data: time, displacement, velocity, force and command, in SI units.

A `DamperTest` holds one test (seed 3.1: a damper driven by a displacement history at
a command level); `load` reads CSV or whitespace text with a column mapping and units;
`load_utfsm` and `load_dyke` read the two real data sets of the project. When the
velocity is not measured, `central_difference_velocity` computes it as the seed does
(3.1: "calculated using a central differences algorithm" after an 80 Hz low-pass).
"""

from __future__ import annotations

import io
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._files import read_file
from .._validate import finite_array, is_integer, real, show
from ..dampers._base import as_history
from ..exceptions import NonFiniteError, ParameterError, ShapeError, TimeVectorError, UnitsError

__all__ = ["DamperTest", "UNITS", "ROLES", "central_difference_velocity", "load", "load_utfsm",
           "load_utfsm_set", "load_dyke", "split_cases"]

#: What each column role is and the units it may be given in (factor to SI).
UNITS: dict[str, dict[str, float]] = {
    "t": {"s": 1.0, "ms": 1e-3},
    "x": {"m": 1.0, "cm": 1e-2, "mm": 1e-3, "in": 0.0254},
    "xdot": {"m/s": 1.0, "cm/s": 1e-2, "mm/s": 1e-3, "in/s": 0.0254},
    "f": {"N": 1.0, "kN": 1e3, "lbf": 4.4482216152605},
    "v": {"V": 1.0, "mV": 1e-3},
    "i": {"A": 1.0, "mA": 1e-3},
}
#: Column roles: time, displacement, velocity, force, command voltage, command current.
ROLES = tuple(UNITS)
_SKIP = ("_", "-", "skip")


def _unit_factor(role: str, unit: str | None) -> float:
    if unit is None or str(unit).strip() == "":
        raise UnitsError(f"argument `units`: no unit given for column `{role}`; one of "
                         f"{', '.join(UNITS[role])}", argument="units")
    table = UNITS[role]
    key = str(unit).strip()
    for name, factor in table.items():
        if key == name or key.lower() == name.lower():
            return factor
    raise UnitsError(f"argument `units`: {key!r} is not a unit of `{role}`; use one of "
                     f"{', '.join(table)}", argument="units")


#: Smallest low-pass cut-off of `central_difference_velocity`, as a fraction of the
#: Nyquist frequency (a 4th-order Butterworth below it has poles at 1 to rounding).
MIN_CUTOFF = 1e-6


def central_difference_velocity(t: ArrayLike, x: ArrayLike,
                                cutoff: float | None = 80.0) -> NDArray[np.float64]:
    """Velocity by central differences of a low-pass filtered displacement (seed 3.1).

    ``x`` is filtered by a 4th-order Butterworth low-pass at ``cutoff`` Hz run forward
    and backward (no phase lag; the cut-off is clipped to 0.8 times the Nyquist
    frequency; ``None`` skips the filter), then ``xdot_k = (x_{k+1} - x_{k-1}) /
    (t_{k+1} - t_{k-1})`` (second-order one-sided differences at the ends).

    Parameters
    ----------
    t : array_like, shape (N,)
        Strictly increasing times (s).
    x : array_like, shape (N,)
        Displacement (m).
    cutoff : float or None
        Low-pass cut-off (Hz); the seed's 80 Hz by default.

    Returns
    -------
    ndarray, shape (N,)
        Velocity (m/s).

    Raises
    ------
    ShapeError, NonFiniteError, TimeVectorError
        ``t`` and ``x`` of different lengths, not finite, ``t`` not increasing.
    ParameterError
        ``cutoff`` not a number > 0, or below `MIN_CUTOFF` of the Nyquist frequency; a
        velocity that overflows.
    """
    from scipy.signal import butter, sosfiltfilt

    tt, xx = as_history("t", t), as_history("x", x)
    if xx.size != tt.size:
        raise ShapeError(f"argument `x` has length {xx.size}, expected {tt.size}", argument="x")
    finite_array("t", tt), finite_array("x", xx)
    if tt.size < 3 or np.any(np.diff(tt) <= 0):
        raise TimeVectorError("argument `t` must be strictly increasing with >= 3 samples",
                              argument="t")
    if cutoff is not None:
        fc = real("cutoff", cutoff, positive=True)
        fs = 1.0 / float(np.median(np.diff(tt)))
        wn = min(fc, 0.4 * fs) / (0.5 * fs)
        if not wn >= MIN_CUTOFF:
            raise ParameterError(f"argument `cutoff` = {cutoff!r} Hz: below {MIN_CUTOFF:g} of "
                                 f"the Nyquist frequency ({0.5 * fs:.6g} Hz), no filter can be "
                                 "designed; give None for no filter", argument="cutoff")
        if tt.size > 30:
            try:
                xx = sosfiltfilt(butter(4, wn, output="sos"), xx)
            except (ValueError, np.linalg.LinAlgError) as exc:
                raise ParameterError(f"argument `cutoff` = {cutoff!r} Hz: the low-pass filter "
                                     f"fails on this record ({exc})", argument="cutoff") from None
    with np.errstate(all="ignore"):
        xdot = np.gradient(xx, tt, edge_order=2)
    if not np.all(np.isfinite(xdot)):
        raise ParameterError("arguments `t`, `x`: the velocity overflows (steps or values "
                             "beyond double precision); check the units", argument="x")
    return xdot


@dataclass(frozen=True, eq=False)
class DamperTest:
    """One damper test in SI units: ``t`` (s), ``x`` (m), ``xdot`` (m/s), ``f`` (N), ``v``.

    ``v`` is the command, a voltage (V) or a current (A) as ``command`` says. The
    constructor checks lengths (`ShapeError`), finiteness (`NonFiniteError`), time
    (`TimeVectorError`) and that the damper moves and the force varies
    (`ParameterError`).

    Parameters
    ----------
    t, x, xdot, f : array_like, shape (N,)
        Time, displacement, velocity, force.
    v : array_like, shape (N,), or float
        Command history or constant command.
    command : {"voltage", "current"}
        What ``v`` is.
    name : str
        A label (file name).
    meta : dict
        Anything else known about the test (amplitude, frequency, source).
    """

    __test__ = False  # not a pytest class

    t: NDArray[np.float64]
    x: NDArray[np.float64]
    xdot: NDArray[np.float64]
    f: NDArray[np.float64]
    v: NDArray[np.float64]
    command: str = "voltage"
    name: str = ""
    meta: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        t = as_history("t", self.t)
        n = t.size
        arrays = {"t": t}
        for key in ("x", "xdot", "f"):
            arrays[key] = as_history(key, getattr(self, key))
        arrays["v"] = as_history("v", self.v, n)
        for key, a in arrays.items():
            if a.size != n:
                raise ShapeError(f"argument `{key}` has length {a.size}, but `t` has {n}: "
                                 "the columns must have equal lengths", argument=key)
            if not np.all(np.isfinite(a)):
                k = int(np.argmin(np.isfinite(a)))
                raise NonFiniteError(f"argument `{key}` holds NaN or infinity (sample {k})",
                                     argument=key)
        if n < 10:
            raise ShapeError(f"argument `t`: a test needs at least 10 samples, got {n}",
                             argument="t")
        dt = np.diff(t)
        if np.any(dt <= 0):
            k = int(np.argmax(dt <= 0))
            raise TimeVectorError(f"argument `t` is not strictly increasing: t[{k + 1}] = "
                                  f"{t[k + 1]!r} <= t[{k}] = {t[k]!r}", argument="t")
        if np.ptp(arrays["x"]) == 0.0 and np.max(np.abs(arrays["xdot"])) == 0.0:
            raise ParameterError("argument `x`: the test has zero motion (constant "
                                 "displacement and zero velocity): nothing to identify",
                                 argument="x")
        if np.ptp(arrays["f"]) == 0.0:
            raise ParameterError("argument `f`: the force is constant: nothing to identify",
                                 argument="f")
        if not isinstance(self.command, str) or self.command not in ("voltage", "current"):
            raise ParameterError(f"argument `command` = {self.command!r}: 'voltage' or "
                                 "'current'", argument="command")
        for key, a in arrays.items():
            a.setflags(write=False)
            object.__setattr__(self, key, a)
        object.__setattr__(self, "meta", dict(self.meta))

    @property
    def n(self) -> int:
        """Number of samples."""
        return int(self.t.size)

    @property
    def dt(self) -> float:
        """Median sample period (s)."""
        return float(np.median(np.diff(self.t)))

    @property
    def is_uniform(self) -> bool:
        """Whether the sampling is uniform (relative 1e-6)."""
        d = np.diff(self.t)
        return bool(np.all(np.abs(d - d[0]) <= 1e-6 * d[0]))

    @property
    def command_level(self) -> float | None:
        """The command if it is constant over the test, else ``None``."""
        return float(self.v[0]) if np.ptp(self.v) <= 1e-9 * max(1.0, abs(self.v[0])) else None

    @property
    def command_unit(self) -> str:
        """``"V"`` or ``"A"``."""
        return "V" if self.command == "voltage" else "A"

    def window(self, t_start: float | None = None, t_end: float | None = None) -> DamperTest:
        """The samples with ``t_start <= t <= t_end`` (time not shifted)."""
        lo = -np.inf if t_start is None else real("t_start", t_start, finite=False)
        hi = np.inf if t_end is None else real("t_end", t_end, finite=False)
        keep = (self.t >= lo) & (self.t <= hi)
        return self._take(keep, f"{self.name}[{lo:g}:{hi:g}]")

    def decimate(self, q: int) -> DamperTest:
        """Every ``q``-th sample: displacement, velocity and force after a zero-phase
        anti-alias filter (scipy's FIR `decimate`), the command without one (a command
        is held between updates; filtering would make its steps ring). A 3004.8 Hz
        test at ``q = 10`` becomes 300.48 Hz."""
        from scipy.signal import decimate as _decimate

        if not is_integer(q) or q < 1:
            raise ParameterError(f"argument `q` = {q!r}: must be an integer >= 1", argument="q")
        if q == 1:
            return self
        if q > self.n // 10:
            raise ParameterError(f"argument `q` = {show(q)}: keeps fewer than the 10 samples a "
                                 f"test needs of {self.n}", argument="q")
        if not self.is_uniform:
            raise TimeVectorError("decimate needs uniform sampling", argument="t")
        chans = {"v": self.v[::q].copy()}
        for key in ("x", "xdot", "f"):
            a = getattr(self, key)
            chans[key] = (np.full(a[::q].size, a[0]) if np.ptp(a) == 0
                          else _decimate(a, int(q), ftype="fir", zero_phase=True))
        meta = {**self.meta, "decimated_by": int(q) * int(self.meta.get("decimated_by", 1))}
        return replace(self, t=self.t[::q], meta=meta, **chans)

    def split(self, fraction: float) -> tuple[DamperTest, DamperTest]:
        """The first ``fraction`` of the samples (training) and the rest (validation)."""
        if not 0.0 < fraction < 1.0:
            raise ParameterError(f"argument `fraction` = {fraction!r}: must be in (0, 1)",
                                 argument="fraction")
        k = int(round(fraction * self.n))
        keep = np.arange(self.n) < k
        return self._take(keep, f"{self.name}[train]"), self._take(~keep, f"{self.name}[val]")

    def _take(self, keep: NDArray[np.bool_], name: str) -> DamperTest:
        return replace(self, t=self.t[keep], x=self.x[keep], xdot=self.xdot[keep],
                       f=self.f[keep], v=self.v[keep], name=name)

    def __repr__(self) -> str:
        lvl = self.command_level
        cmd = f"{lvl:g} {self.command_unit}" if lvl is not None else f"varying {self.command}"
        return (f"DamperTest({self.name!r}, {self.n} samples at {1 / self.dt:.6g} Hz, "
                f"{self.t[-1] - self.t[0]:.4g} s, {cmd})")


def _parse_list(value: str | Sequence[str], what: str) -> list[str]:
    if isinstance(value, str):
        items = [s.strip() for s in value.split(",")]
    else:
        items = [str(s).strip() for s in value]
    if not items or any(s == "" for s in items):
        raise ParameterError(f"argument `{what}` = {value!r}: empty entry", argument=what)
    return items


def _read_table(path: Path) -> tuple[list[str] | None, NDArray[np.float64]]:
    """Header names (if the first line has any) and the numeric table of a text file
    (missing cells are NaN)."""
    import pandas as pd

    raw = read_file(path, argument="path", what="damper test file")
    if b"\x00" in raw[:65536]:
        raise ShapeError(f"file {path}: a binary file, not a text table", argument="path")
    text = raw.decode("utf-8", errors="replace")
    first = ""
    skip = 0
    for line in io.StringIO(text):
        if line.strip() and not line.lstrip().startswith(("#", "%")):
            first = line
            break
        skip += 1
    if not first:
        raise ShapeError(f"file {path}: no data", argument="path")
    delim = "," if "," in first else (";" if ";" in first else None)
    cells = [c.strip().strip('"').strip("'") for c in
             (first.strip().split(delim) if delim else first.split())]
    header = None
    try:
        [float(c) for c in cells if c != ""]
    except ValueError:
        header = cells
    try:
        df = pd.read_csv(io.StringIO(text), sep=delim if delim else r"\s+", header=None,
                         comment=None, skiprows=skip + (header is not None),
                         engine="c" if delim else "python", skip_blank_lines=True, dtype=float)
    except (ValueError, pd.errors.ParserError, pd.errors.EmptyDataError):
        # pandas' message quotes the offending cell: never echo a file's content
        raise ShapeError(f"file {path}: not a numeric table (a row below the header holds a "
                         "non-number or the rows have different numbers of fields)",
                         argument="path") from None
    table = df.to_numpy(dtype=float)
    if table.size == 0:
        raise ShapeError(f"file {path}: no data", argument="path")
    return header, table


def one_line(message: object) -> str:
    """``message`` on one line."""
    return " ".join(str(message).split())


def load(path: str | Path, columns: str | Sequence[str],
         units: str | Sequence[str] | Mapping[str, str], *, voltage: float | None = None,
         current: float | None = None,
         velocity_cutoff: float | None = 80.0, name: str | None = None,
         meta: Mapping[str, Any] | None = None) -> DamperTest:
    """Read a damper test from CSV or whitespace-separated text.

    Parameters
    ----------
    path : str or Path
        The file. A first line that is not numeric is a header; ``#`` and ``%`` lines
        are comments; the delimiter is a comma (or ``;``) if the first line has one,
        else white space.
    columns : str or sequence of str
        What the columns are, as a comma list of roles in file order (``"t,x,xdot,f"``;
        ``_`` skips a column), or of ``role=column`` items naming a header name or a
        0-based index (``"t=t,x=D,v=Y,xdot=V,f=F"``). Roles: ``t`` time, ``x``
        displacement, ``xdot`` velocity, ``f`` force, ``v`` command voltage, ``i``
        command current; ``t``, ``x`` and ``f`` are required.
    units : str, sequence of str or mapping
        Units of the roles, in the order of ``columns`` (``"s,mm,mm/s,N"``) or as a
        mapping role -> unit; see `UNITS`. Every role needs one (`UnitsError`).
    voltage, current : float, optional
        A constant command when the file has no ``v`` or ``i`` column.
    velocity_cutoff : float or None
        Cut-off (Hz) of the filter of `central_difference_velocity`, used when there is
        no ``xdot`` column.
    name : str, optional
        Label (default: the file name).
    meta : mapping, optional
        Extra facts stored in ``DamperTest.meta``.

    Returns
    -------
    DamperTest

    Raises
    ------
    UnitsError
        A role without a unit, or an unknown unit.
    ShapeError, TimeVectorError, NonFiniteError, ParameterError
        Bad columns, time, values, or a test with zero motion (see `DamperTest`).
    """
    path = Path(path)
    roles: list[str] = []
    where: list[str | int] = []
    for k, item in enumerate(_parse_list(columns, "columns")):
        role, _, col = item.partition("=")
        role = role.strip()
        if role in _SKIP:
            continue
        if role not in ROLES:
            raise ParameterError(f"argument `columns`: unknown role {role!r}; roles are "
                                 f"{', '.join(ROLES)} (and _ to skip)", argument="columns")
        if role in roles:
            raise ParameterError(f"argument `columns`: role {role!r} given twice",
                                 argument="columns")
        roles.append(role)
        where.append(col.strip() if col else k)
    for need in ("t", "x", "f"):
        if need not in roles:
            raise ParameterError(f"argument `columns` has no `{need}` column", argument="columns")
    if "v" in roles and "i" in roles:
        raise ParameterError("argument `columns`: give a `v` or an `i` column, not both",
                             argument="columns")
    if isinstance(units, Mapping):
        unit_of = {r: units.get(r) for r in roles}
    else:
        ulist = _parse_list(units, "units") if units is not None else []
        if len(ulist) != len(roles):
            raise UnitsError(f"argument `units`: {len(ulist)} units for {len(roles)} columns "
                             f"({', '.join(roles)}); give one unit per column", argument="units")
        unit_of = dict(zip(roles, ulist))
    factors = {r: _unit_factor(r, unit_of[r]) for r in roles}

    header, table = _read_table(path)
    data: dict[str, NDArray[np.float64]] = {}
    for role, at in zip(roles, where):
        if isinstance(at, str) and not at.lstrip("-").isdigit():
            if header is None or at not in header:
                raise ParameterError(f"argument `columns`: no column named {at!r} in {path}"
                                     + (f" (header: {', '.join(header)})" if header else
                                        " (the file has no header)"), argument="columns")
            j = header.index(at)
        else:
            j = int(at)
        if not 0 <= j < table.shape[1]:
            raise ShapeError(f"argument `columns`: column {j} of `{role}` is beyond the "
                             f"{table.shape[1]} columns of {path}", argument="columns")
        a = table[:, j]
        if np.all(np.isnan(a)):
            raise ShapeError(f"column `{role}` of {path} is empty", argument="columns")
        bad = np.isnan(a)
        if bad.any():  # a ragged file: the columns have different lengths
            raise ShapeError(f"column `{role}` of {path} has {int((~bad).sum())} values for "
                             f"{a.size} rows: mismatched column lengths", argument="columns")
        data[role] = a * factors[role]
    command = "voltage"
    v: NDArray[np.float64] | float | None = None
    if "v" in data:
        v = data["v"]
    elif "i" in data:
        command, v = "current", data["i"]
    if voltage is not None and current is not None:
        raise ParameterError("give a voltage or a current, not both", argument="voltage")
    if v is not None and (voltage is not None or current is not None):
        raise ParameterError("the file has a command column; do not also give a constant "
                             "voltage or current", argument="voltage")
    if v is None:
        if voltage is not None:
            v = real("voltage", voltage)
        elif current is not None:
            command, v = "current", real("current", current)
        else:
            raise ParameterError("no command: give a `v` or `i` column, or a constant "
                                 "voltage or current", argument="voltage")
    xdot = data.get("xdot")
    info = {"source": str(path), "units": unit_of}
    if xdot is None:
        xdot = central_difference_velocity(data["t"], data["x"], velocity_cutoff)
        info["velocity"] = (f"central differences after a {velocity_cutoff} Hz zero-phase "
                            "Butterworth low-pass" if velocity_cutoff else "central differences")
    if not isinstance(v, np.ndarray):  # a constant command all along the test
        v = np.full(data["t"].shape, float(v))
    return DamperTest(t=data["t"], x=data["x"], xdot=xdot, f=data["f"], v=v, command=command,
                      name=name or path.name, meta={**info, **(meta or {})})


_UTFSM = re.compile(r"^(\d+(?:x\d+)?)mm(\d+(?:x\d+)?)Hz(\d+(?:x\d+)?)A$")


def _num(s: str) -> float:
    return float(s.replace("x", "."))


def load_utfsm(path: str | Path) -> DamperTest:
    """One utfsm2022 sinusoidal test (``25mm0x5Hz1A.txt``: 25 mm, 0.5 Hz, 1 A).

    Columns time (s), displacement (mm), velocity (mm/s), force (N); the command is
    the coil current of the file name (A). ``meta`` holds ``amplitude`` (m),
    ``frequency`` (Hz) and ``case`` (``"25mm0x5Hz"``).
    """
    path = Path(path)
    m = _UTFSM.match(path.stem)
    if m is None:
        raise ParameterError(f"{path.name}: not a utfsm test name (like 25mm0x5Hz1A.txt)",
                             argument="path")
    amp, freq, cur = (_num(g) for g in m.groups())
    return load(path, "t,x,xdot,f", "s,mm,mm/s,N", current=cur,
                meta={"amplitude": amp * 1e-3, "frequency": freq,
                      "case": f"{m.group(1)}mm{m.group(2)}Hz"})


def load_utfsm_set(folder: str | Path) -> list[DamperTest]:
    """Every utfsm test in ``folder``, sorted by case then current."""
    tests = [load_utfsm(p) for p in Path(folder).glob("*.txt") if _UTFSM.match(p.stem)]
    return sorted(tests, key=lambda d: (d.meta["case"], float(d.v[0])))


def split_cases(tests: Sequence[DamperTest], validation: Sequence[str]
                ) -> tuple[list[DamperTest], list[DamperTest]]:
    """Split tests by ``meta["case"]``: those of the ``validation`` cases and the rest."""
    val = [d for d in tests if d.meta.get("case") in validation]
    return [d for d in tests if d not in val], val


def load_dyke(path: str | Path, decimate: int = 10) -> DamperTest:
    """A Dyke (1996) prototype test (``ranran_50_converted.csv``), decimated.

    Columns t (s), D (cm), Y (command voltage, V), V (cm/s), F (N) at 3004.8 Hz; the
    test is decimated by ``decimate`` (default 10: 300.48 Hz) with a zero-phase FIR
    anti-alias filter, enough for the damper's dynamics below about 50 Hz. The time
    column is rebuilt as ``t0 + k / 3004.8`` (the file rounds it to 0.1 us).
    """
    test = load(path, "t=t,x=D,v=Y,xdot=V,f=F", {"t": "s", "x": "cm", "v": "V",
                                                 "xdot": "cm/s", "f": "N"},
                meta={"sample_rate": 3004.8})
    # The file's times are rounded to 0.1 us; the record is sampled at 3004.8 Hz.
    test = replace(test, t=test.t[0] + np.arange(test.n) / 3004.8)
    return test.decimate(decimate) if decimate > 1 else test
