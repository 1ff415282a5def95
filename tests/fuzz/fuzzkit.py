"""What every fuzz test shares: profiles, the hang watchdog, junk, and the checks.

The promise under test (issue 16): whatever a caller passes to a public entry point,
it returns a result with no NaN or infinity in it, or raises an ``mrctl.exceptions``
error (a ``TypeError`` is tolerated for a value of the wrong type); never another
exception, never a pyo3 ``PanicException``, never a hang.

Profiles, chosen by ``MRCTL_FUZZ_PROFILE``:

* ``bounded`` (default, part of the test command): 10 examples per test (fewer for the
  costly ones, `fuzz`'s ``cost``), with a **fixed seed** (derandomized: every run sees
  the same stream), the whole suite in well under a minute of CPU on an idle machine;
* ``soak``: 1,000 examples per test (60 tests: about 59,000 in all), **random**
  (a new stream each run, to keep finding new cases), for a run before a release, one
  command::

      MRCTL_FUZZ_PROFILE=soak python -m pytest tests/fuzz -q

  (add ``--hypothesis-show-statistics > fuzz.log`` and run
  ``python tests/fuzz/count_examples.py fuzz.log`` to count the examples run; the
  results of past soak runs are in ``tests/fuzz/README.md``).

``MRCTL_FUZZ_EXAMPLES=N`` overrides the per-test count of either (e.g. 250 for a
shorter soak: about 15,000 examples); ``MRCTL_FUZZ_SEED=N`` fixes the
seed of a soak run (``CI`` set, as CI=true, fixes it too); ``MRCTL_FUZZ_SHRINK=0``
reports the first failing example as found, without shrinking it. A failure prints its
reproducing example (``@reproduce_failure`` blob).

Hangs: hypothesis' ``deadline`` only judges a call that returns, so it cannot see one
that never does. Every example runs under `watchdog` instead: ``SIGALRM`` after
``MRCTL_FUZZ_HANG_S`` seconds (60 by default: a hang detector, not a speed test) raises
`Hang` in the example, and ``faulthandler`` kills the process with every thread's
traceback at twice that, for code that never returns to Python.

Adding an entry point (simulate, controllers in the next pass): write a strategy for
its arguments (valid values mixed with `JUNK`), call it through `clean`, and pass what
it returns to `assert_finite`; decorate the test with `fuzz` (``cost=k`` runs 1/k of
the examples, for an entry point that takes seconds a call).
"""

from __future__ import annotations

import contextlib
import dataclasses
import faulthandler
import functools
import math
import os
import signal
import sys
import threading
from collections.abc import Callable, Iterator
from typing import Any

import hypothesis
import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

from mrctl.exceptions import MrctlError

__all__ = ["fuzz", "clean", "assert_finite", "watchdog", "Hang", "JUNK", "BAD_NUMBERS",
           "NONFINITE", "numbers", "arrays", "PROFILE"]

_EXAMPLES = {"bounded": 10, "soak": 1000}
PROFILE = os.environ.get("MRCTL_FUZZ_PROFILE", "bounded")
if PROFILE not in _EXAMPLES:
    raise ValueError(f"MRCTL_FUZZ_PROFILE={PROFILE!r}: use one of {sorted(_EXAMPLES)}")
EXAMPLES = int(os.environ.get("MRCTL_FUZZ_EXAMPLES", _EXAMPLES[PROFILE]))
HANG_S = float(os.environ.get("MRCTL_FUZZ_HANG_S", "60"))
SEED = os.environ.get("MRCTL_FUZZ_SEED")
#: Fixed stream: the bounded profile always, a soak run under CI.
DERANDOMIZE = PROFILE == "bounded" or (bool(os.environ.get("CI")) and SEED is None)

_PHASES = [Phase.explicit, Phase.reuse, Phase.generate, Phase.target]
if os.environ.get("MRCTL_FUZZ_SHRINK", "1") != "0":
    _PHASES.append(Phase.shrink)

SETTINGS = settings(
    max_examples=EXAMPLES, deadline=None, database=None, phases=_PHASES,
    derandomize=DERANDOMIZE and SEED is None, print_blob=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                           HealthCheck.filter_too_much, HealthCheck.function_scoped_fixture])


class Hang(Exception):
    """An example ran longer than the hang bound."""


@contextlib.contextmanager
def watchdog(seconds: float = HANG_S) -> Iterator[None]:
    """Raise `Hang` if the block runs longer than ``seconds`` (main thread, POSIX), and
    dump every thread's traceback and exit at twice that."""
    use_alarm = hasattr(signal, "setitimer") and threading.current_thread() is \
        threading.main_thread()
    faulthandler.dump_traceback_later(2 * seconds, exit=True)
    if use_alarm:
        def _on_alarm(signum, frame):
            raise Hang(f"the example ran over {seconds:g} s: a hang")

        old = signal.signal(signal.SIGALRM, _on_alarm)
        signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        if use_alarm:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, old)
        faulthandler.cancel_dump_traceback_later()


def fuzz(*given_args: Any, cost: int = 1, **given_kwargs: Any) -> Callable:
    """``@given(...)`` with the profile's settings, each example under `watchdog`;
    ``cost=k`` runs ``1/k`` of the profile's examples (at least 3)."""
    def deco(fn: Callable) -> Callable:
        @functools.wraps(fn)
        def example(*args: Any, **kwargs: Any) -> Any:
            with watchdog():
                return fn(*args, **kwargs)

        test = given(*given_args, **given_kwargs)(example)
        if SEED is not None:
            test = hypothesis.seed(int(SEED))(test)
        return settings(SETTINGS, max_examples=max(3, EXAMPLES // cost))(test)

    return deco


def clean(fn: Callable, *args: Any, **kwargs: Any) -> Any:
    """Call ``fn``: its result, or None if it raised an ``mrctl.exceptions`` error or a
    ``TypeError``; anything else (a builtin ``ValueError``, ``OverflowError``, a pyo3
    ``PanicException``, ...) fails the test."""
    try:
        return fn(*args, **kwargs)
    except (MrctlError, TypeError):
        return None
    except Hang:
        raise
    except BaseException as exc:  # noqa: BLE001 - the point of the suite
        pytest.fail(f"{type(exc).__module__}.{type(exc).__qualname__} escaped "
                    f"{getattr(fn, '__qualname__', fn)}: {exc!r}")


def _walk(obj: Any, path: str, seen: set[int], depth: int = 0) -> Iterator[tuple[str, float]]:
    if depth > 6 or id(obj) in seen:
        return
    if isinstance(obj, (bool, str, bytes, type(None))):
        return
    if isinstance(obj, (int, float, np.floating, np.integer)):
        yield path, float(obj) if not isinstance(obj, int) or abs(obj) < 2**1023 else 0.0
        return
    if isinstance(obj, complex):
        yield path, abs(obj)
        return
    seen.add(id(obj))
    if isinstance(obj, np.ndarray):
        if obj.dtype.kind in "fc":
            bad = np.flatnonzero(~np.isfinite(obj))
            if bad.size:
                yield f"{path}[{int(bad[0])}]", float("nan")
        elif obj.dtype.kind == "O":
            for i, v in enumerate(obj.flat):
                yield from _walk(v, f"{path}[{i}]", seen, depth + 1)
        return
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield from _walk(v, f"{path}[{k!r}]", seen, depth + 1)
        return
    if isinstance(obj, (list, tuple)):
        for i, v in enumerate(obj):
            yield from _walk(v, f"{path}[{i}]", seen, depth + 1)
        return
    if dataclasses.is_dataclass(obj):
        for f in dataclasses.fields(obj):
            yield from _walk(getattr(obj, f.name), f"{path}.{f.name}", seen, depth + 1)
        return
    for attr in ("acc", "dt", "t0", "pga", "M", "C", "K", "frequencies", "damping_ratios"):
        if hasattr(type(obj), attr) or attr in getattr(obj, "__dict__", {}):
            try:
                v = getattr(obj, attr)
            except Exception:  # noqa: BLE001 - a property that refuses is not a result
                continue
            yield from _walk(v, f"{path}.{attr}", seen, depth + 1)


def assert_finite(obj: Any, what: str = "result") -> None:
    """Fail if ``obj`` (a number, array, container, dataclass, `Record`, `Structure`)
    holds NaN or infinity."""
    for path, v in _walk(obj, what, set()):
        if not math.isfinite(v):
            pytest.fail(f"non-finite value returned at {path}")


# --- junk ------------------------------------------------------------------------------
NONFINITE = st.sampled_from([math.nan, math.inf, -math.inf])
BAD_NUMBERS = st.sampled_from([math.nan, math.inf, -math.inf, -1.0, 0.0, -0.0, -1e300, 1e300,
                               1e308, 5e-324, -5e-324, 1e-300, 0.5, 2**64, -(2**63),
                               10**400, True, False, np.float32(1e38), np.int64(-1),
                               np.bool_(True), 1 + 0j, 1 + 2j, np.complex128(3)])
JUNK = st.one_of(
    BAD_NUMBERS,
    st.sampled_from(["abc", "", "1.5", None, [], [1.0, 2.0], [[1.0], [2.0, 3.0]], {"a": 1},
                     (0.5, 1.5), np.zeros((2, 2)), np.zeros((0,)), np.array([1 + 1j, 2]),
                     np.array([True, False]), np.array(["1", "2"]), b"\x00\xff",
                     np.array([object()] * 2, dtype=object), object(), float, print]),
    st.integers(min_value=-(2**70), max_value=2**70),
    st.floats(allow_nan=True, allow_infinity=True),
)


def numbers(lo: float = -1e3, hi: float = 1e3) -> st.SearchStrategy:
    """Mostly plausible floats, sometimes `BAD_NUMBERS` or `JUNK`."""
    return st.one_of(st.floats(lo, hi, allow_nan=False), st.floats(lo, hi, allow_nan=False),
                     st.floats(lo, hi, allow_nan=False), BAD_NUMBERS, JUNK)


@st.composite
def arrays(draw, n: int | None = None, good: Callable[[np.random.Generator, int], Any] | None
           = None) -> Any:
    """An array of length ``n`` (drawn if None) from ``good(rng, n)``, or a bad variant:
    short, empty, 2-D, NaN/inf inside, complex, boolean, strings, objects, huge."""
    if n is None:
        n = draw(st.integers(0, 40))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    a = np.asarray(good(rng, n) if good else rng.standard_normal(n), dtype=np.float64)
    kind = draw(st.sampled_from(["good"] * 6 + ["short", "empty", "2d", "nonfinite",
                                                "complex", "bool", "strings", "object", "list",
                                                "huge", "tiny", "junk"]))
    if kind == "good":
        return a
    if kind == "short":
        return a[: max(n // 2, 0)]
    if kind == "empty":
        return np.array([])
    if kind == "2d":
        return np.column_stack([a, a])
    if kind == "nonfinite" and n:
        a = a.copy()
        a[draw(st.integers(0, n - 1))] = draw(NONFINITE)
        return a
    if kind == "complex":
        return a + 1j * draw(st.sampled_from([0.0, 1.0]))
    if kind == "bool":
        return a > 0
    if kind == "strings":
        return a.astype(str)
    if kind == "object":
        return np.array(list(a) + [object()], dtype=object)
    if kind == "list":
        return a.tolist()
    if kind == "huge":
        return a * 1e300
    if kind == "tiny":
        return a * 1e-320
    return draw(JUNK)


def on_posix() -> bool:
    return sys.platform != "win32"
