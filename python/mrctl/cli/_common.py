"""What the subcommands share: one-line errors, checked numbers, record look-up.

Exit status: 0 success; 1 the work itself failed (a diverging simulation, a file that
cannot be written); 2 the command line or what it points to is wrong (unknown name, bad
number, missing units, record file not found or unreadable); 130 interrupted (Ctrl-C,
128 + SIGINT as shells report it).
"""

from __future__ import annotations

import math
import os
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING

import click

from ..exceptions import MrctlError, SimulationError, UnitsError

if TYPE_CHECKING:
    from ..records import Record

__all__ = ["EXIT_INTERRUPTED", "EXIT_RUNTIME", "EXIT_USAGE", "FiniteFloat", "RuntimeFailure",
           "one_line", "user_errors", "load_record", "UNITS_CHOICE"]

EXIT_RUNTIME = 1
EXIT_USAGE = 2
EXIT_INTERRUPTED = 130



class Units(click.ParamType):
    """An acceleration unit, any spelling `mrctl.records.canonical_units` knows."""

    name = "UNITS"

    def convert(self, value, param, ctx):
        from ..records import canonical_units  # records import numpy: on first use

        try:
            return canonical_units(value)
        except UnitsError:
            self.fail(f"{value!r} is not an acceleration unit: use g, m/s2 or cm/s2 (= gal)",
                      param, ctx)


#: The acceleration units a record file may be in (`mrctl.records.units`).
UNITS_CHOICE = Units()


def one_line(message: object) -> str:
    """``message`` with every run of white space (newlines too) made one space."""
    return " ".join(str(message).split())


class RuntimeFailure(click.ClickException):
    """The work failed after its inputs were accepted (exit status 1)."""

    exit_code = EXIT_RUNTIME


class FiniteFloat(click.ParamType):
    """A finite float, optionally > 0 (``positive``) or != 0 (``nonzero``)."""

    name = "FLOAT"

    def __init__(self, positive: bool = False, nonzero: bool = False) -> None:
        self.positive = positive
        self.nonzero = nonzero

    def convert(self, value, param, ctx):
        if isinstance(value, float):
            x = value
        else:
            try:
                x = float(value)
            except (TypeError, ValueError):
                self.fail(f"{value!r} is not a number", param, ctx)
        if not math.isfinite(x):
            self.fail(f"{value!r} is not a finite number", param, ctx)
        if self.positive and x <= 0:
            self.fail(f"{value!r} must be > 0", param, ctx)
        if self.nonzero and x == 0:
            self.fail(f"{value!r} must not be 0", param, ctx)
        return x


def _cli_words(message: str, options: Mapping[str, str]) -> str:
    for arg, opt in options.items():
        for kind in ("integrator setting", "setting", "argument"):
            message = message.replace(f"{kind} `{arg}`", f"option {opt}")
    return one_line(message)


@contextmanager
def user_errors(options: Mapping[str, str] | None = None) -> Iterator[None]:
    """Turn mrctl's input errors into usage errors (exit 2) and simulation failures into
    runtime failures (exit 1), each a one-line message; ``options`` maps an API argument
    name to the option that set it (``{"units": "--units"}``) for the message."""
    options = options or {}
    try:
        yield
    except SimulationError as exc:
        raise RuntimeFailure(_cli_words(str(exc), options)) from None
    except MrctlError as exc:
        raise click.UsageError(_cli_words(str(exc), options)) from None
    except FileNotFoundError as exc:
        raise click.UsageError(f"file not found: {exc.filename}") from None
    except IsADirectoryError as exc:
        raise click.UsageError(f"a directory, not a file: {exc.filename}") from None
    except PermissionError as exc:
        raise click.UsageError(f"permission denied: {exc.filename}") from None
    except MemoryError:
        raise RuntimeFailure("out of memory: the request is too large for this machine; "
                             "use a coarser step, a shorter record or fewer runs") from None


def _bundled_names() -> list[str]:
    from .. import records

    names: list[str] = []
    for meta in records.list_bundled():
        names += [*meta["aliases"], meta["name"]]
    return names


def load_record(spec: str, units: str | None, dt: float | None,
                options: Mapping[str, str]) -> tuple[Record, str]:
    """The record ``spec`` names: a file (read with ``units`` and ``dt``, which it needs
    when it does not state them) or else a bundled record; and where it came from
    (``"file PATH"`` or ``"bundled"``). ``options`` names the options of ``units``, ``dt``."""
    from .. import records

    path = Path(spec)
    if path.exists():  # a file, or a directory, FIFO, device: records.load says which
        with user_errors(options):
            return records.load(path, units=units, dt=dt), f"file {path}"
    try:
        rec = records.bundled(spec)
    except MrctlError:
        if os.sep in spec or "/" in spec or path.suffix:
            raise click.UsageError(f"record file not found: {spec}") from None
        raise click.UsageError(
            f"record {spec!r}: no such file and no bundled record of that name; bundled: "
            f"{', '.join(_bundled_names())}") from None
    values = {"units": units, "dt": dt}
    given = [opt for arg, opt in options.items() if values.get(arg) is not None]
    if given:
        raise click.UsageError(
            f"{' and '.join(given)} {'apply' if len(given) > 1 else 'applies'} to record "
            f"files; the bundled record {rec.name!r} states its own units and step")
    return rec, "bundled"
