"""Size limits: a mistyped argument fails with a `SizeLimitError` before it allocates.

A step of ``1e-12`` s, a duration of ``1e9`` s or ``samples=10**13`` asks for terabytes;
without a limit numpy fails with a bare ``MemoryError`` (or the machine swaps). Each
limit below is checked before the allocation, and the error says how much was asked
and how to reduce it.

``max_samples``
    Most samples of one record or generated signal (`mrctl.records.Record.resampled`,
    `~mrctl.records.sine`, `~mrctl.records.white_noise`, `~mrctl.records.kanai_tajimi`,
    ...): default ``10**8`` (800 MB a float64 array; 28 h at 1 kHz).
``max_file_bytes``
    Most bytes read from one record, damper-test or case file: default 256 MiB (the
    largest PEER AT2 file is about 1 MB).
``max_runs``
    Most runs of one batch study (draws x records x controllers): default ``10**7``.

Each is a module attribute read at every call, so it can be raised for a session
(``mrctl.limits.max_samples = 10**9``), for a block (`override`), or from the
environment at import (``MRCTL_MAX_SAMPLES``, ``MRCTL_MAX_FILE_BYTES``,
``MRCTL_MAX_RUNS``).

Examples
--------
>>> from mrctl import limits, records
>>> records.sine(duration=1e9, dt=1e-3)
Traceback (most recent call last):
...
mrctl.exceptions.SizeLimitError: sine: duration 1e+09 s at dt = 0.001 s is 1e+12 samples ...
>>> with limits.override(max_samples=10):
...     records.sine(duration=1.0, dt=0.01)
Traceback (most recent call last):
...
mrctl.exceptions.SizeLimitError: sine: duration 1 s at dt = 0.01 s is 101 samples ...
"""

from __future__ import annotations

import math
import os
import sys
from collections.abc import Iterator
from contextlib import contextmanager

from .exceptions import SettingError, SizeLimitError

__all__ = ["max_samples", "max_file_bytes", "max_runs", "override", "check_samples",
           "check_runs", "nbytes"]

_ENV = {"max_samples": "MRCTL_MAX_SAMPLES", "max_file_bytes": "MRCTL_MAX_FILE_BYTES",
        "max_runs": "MRCTL_MAX_RUNS"}
_DEFAULTS = {"max_samples": 10**8, "max_file_bytes": 256 * 2**20, "max_runs": 10**7}


def _positive_int(name: str, value: object) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < 1:
        raise SettingError(f"limit `{name}` = {value!r}: must be an integer >= 1",
                           argument=name, value=value)
    return value


def _from_env(name: str) -> int:
    raw = os.environ.get(_ENV[name])
    if raw is None or not raw.strip():
        return _DEFAULTS[name]
    try:
        return _positive_int(name, int(float(raw)))
    except (ValueError, OverflowError, SettingError):
        raise SettingError(f"environment variable {_ENV[name]} = {raw!r}: must be an "
                           "integer >= 1", argument=name, value=raw) from None


#: Most samples of one record or generated signal.
max_samples: int = _from_env("max_samples")
#: Most bytes read from one file.
max_file_bytes: int = _from_env("max_file_bytes")
#: Most runs of one batch study.
max_runs: int = _from_env("max_runs")


@contextmanager
def override(**limits: int) -> Iterator[None]:
    """Change some limits inside a ``with`` block (restored after it, even on error).

    Raises
    ------
    SettingError
        An unknown limit name, or a value that is not an integer >= 1.
    """
    module = sys.modules[__name__]
    for name, value in limits.items():
        if name not in _DEFAULTS:
            raise SettingError(f"unknown limit `{name}` (limits: {', '.join(_DEFAULTS)})",
                               argument=name)
        _positive_int(name, value)
    old = {name: getattr(module, name) for name in limits}
    try:
        for name, value in limits.items():
            setattr(module, name, value)
        yield
    finally:
        for name, value in old.items():
            setattr(module, name, value)


def nbytes(n: float) -> str:
    """``n`` bytes in words (``"8 TB"``)."""
    for unit, size in (("EB", 1e18), ("PB", 1e15), ("TB", 1e12), ("GB", 1e9), ("MB", 1e6),
                       ("kB", 1e3)):
        if n >= size:
            return f"{n / size:.3g} {unit}"
    return f"{n:.0f} bytes"


def _current(name: str) -> int:
    return _positive_int(name, getattr(sys.modules[__name__], name))


def _as_float(n: float) -> float:
    """``n`` as a float for a message (an int beyond the float range: infinity)."""
    try:
        return float(n)
    except OverflowError:
        return math.inf


def check_samples(n: float, what: str, how: str, argument: str = "dt",
                  noun: str = "samples") -> int:
    """``n`` as an int if at most `max_samples`, else a `SizeLimitError`.

    ``what`` describes the request (``"sine: duration 1e9 s at dt = 1e-3 s"``), ``how``
    how to reduce it (``"use a larger dt or a shorter duration"``); ``argument`` names
    the argument to change; ``noun`` what is counted (``"levels"`` of an IDA range).
    """
    limit = _current("max_samples")
    if not n <= limit:  # also catches NaN
        n = _as_float(n)
        raise SizeLimitError(
            f"{what} is {n:.4g} {noun} ({nbytes(8.0 * n)} a float64 array), above the limit "
            f"of {limit:.4g} {noun} (mrctl.limits.max_samples); {how}, or raise the limit "
            "(mrctl.limits.override(max_samples=...), MRCTL_MAX_SAMPLES)",
            argument=argument, limit="max_samples", requested=n, maximum=limit)
    return int(n)


def check_runs(n: float, what: str, argument: str = "samples") -> int:
    """``n`` runs as an int if at most `max_runs`, else a `SizeLimitError`."""
    limit = _current("max_runs")
    if not n <= limit:
        n = _as_float(n)
        raise SizeLimitError(
            f"{what} is {n:.4g} runs, above the limit of {limit:.4g} runs "
            f"(mrctl.limits.max_runs); use fewer samples, records or controllers, split the "
            "study, or raise the limit (mrctl.limits.override(max_runs=...), MRCTL_MAX_RUNS)",
            argument=argument, limit="max_runs", requested=n, maximum=limit)
    return int(n)
