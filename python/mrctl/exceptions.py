"""All exceptions of mrctl, each subclassing a builtin so ``except ValueError`` works.

Every exception carries the offending ``argument`` (a name of the public API) when
there is one; simulation errors carry the time ``t`` at which they happened.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

__all__ = [
    "MrctlError",
    "ParameterError",
    "ShapeError",
    "NonFiniteError",
    "TimeVectorError",
    "SettingError",
    "UnitsError",
    "RecordFormatError",
    "SimulationError",
    "DivergenceError",
    "IntegrationError",
    "ControllerError",
    "InfeasibleDesign",
    "DesignVerificationError",
    "ConvergenceError",
    "CaseFileError",
    "FileAccessError",
    "FileMissingError",
    "NotARegularFileError",
    "PathNotAllowedError",
    "SizeLimitError",
    "RecordWarning",
    "ResultFileError",
]


class MrctlError(Exception):
    """Base of every mrctl exception; attributes are given as keywords."""

    argument: object

    def __init__(self, message: str, **attrs: object) -> None:
        super().__init__(message)
        self.argument = attrs.pop("argument", None)
        for key, value in attrs.items():
            setattr(self, key, value)

    if TYPE_CHECKING:
        # The keyword attributes (``t``, ``state``, ``status``, ``case``, ...) are set at
        # run time: tell the type checker that they exist.
        def __getattr__(self, name: str) -> Any: ...

        def __setattr__(self, name: str, value: Any) -> None: ...


class ParameterError(MrctlError, ValueError):
    """A model or design parameter is outside its admissible range."""


class ShapeError(MrctlError, ValueError):
    """An array argument has the wrong shape or length."""


class NonFiniteError(MrctlError, ValueError):
    """An argument holds NaN or infinity."""


class TimeVectorError(MrctlError, ValueError):
    """A time vector is not strictly increasing."""


class SettingError(MrctlError, ValueError):
    """An integrator or solver setting is invalid (unknown method, step <= 0, ...)."""


class UnitsError(MrctlError, ValueError):
    """Units are missing where a file does not state them, or are unknown."""


class RecordFormatError(MrctlError, ValueError):
    """A record file cannot be read: unknown layout, bad number, missing NPTS/DT, wrong count."""


class SimulationError(MrctlError, RuntimeError):
    """A simulation could not be completed."""


class DivergenceError(SimulationError):
    """The state became non-finite: ``t`` says when, ``component`` which state."""


class IntegrationError(SimulationError):
    """An integrator failed (step size too small, singular matrix, step budget)."""


class ControllerError(SimulationError):
    """A controller stopped the run: a user's controller (`mrctl.controllers.Callback`)
    raised (the exception is chained as ``__cause__``) or returned a command of the
    wrong shape or not finite; ``t`` says when."""


class InfeasibleDesign(MrctlError, RuntimeError):
    """A controller design problem (LMI, QFT loop shaping) has no solution; ``status``
    holds the solver's status."""


class DesignVerificationError(MrctlError, RuntimeError):
    """A design returned by a solver failed its independent verification (LMI
    eigenvalues, closed-loop stability, norm bound); ``checks`` says which."""


class ConvergenceError(MrctlError, RuntimeError):
    """An iterative fit or solver stopped without converging; ``best`` holds its best
    point and ``status`` its status."""


class CaseFileError(MrctlError, ValueError):
    """A case file is invalid: ``key`` names the offending key, ``path`` the file."""


class SizeLimitError(SettingError):
    """A request would exceed a documented size limit of `mrctl.limits` (samples of a
    record or generator, runs of a sweep, bytes of a file); ``limit`` names the limit,
    ``requested`` and ``maximum`` give the sizes."""


class FileAccessError(MrctlError, OSError):
    """A file argument cannot be read: ``path`` is the file, ``reason`` says why (missing,
    not a regular file, too large, permission denied, outside the allowed folders).

    The message never quotes the file's content."""

    def __str__(self) -> str:  # the message, not OSError's "[Errno ...] ...: filename"
        return str(self.args[0]) if self.args else ""


class FileMissingError(FileAccessError, FileNotFoundError):
    """There is no file at ``path``."""


class NotARegularFileError(FileAccessError):
    """``path`` is a directory, a named pipe, a device or a socket (``kind`` says which),
    not a regular file."""


class PathNotAllowedError(FileAccessError, PermissionError):
    """A path written in a file (a case file's ``excitation.file``) leaves the folders it
    may read (``roots``); the caller can allow more (``allow_paths``, ``--allow-path``)."""


class RecordWarning(UserWarning):
    """A record file was read with a repair the caller should know of (values beyond an
    AT2 file's NPTS dropped)."""


class ResultFileError(MrctlError, ValueError):
    """A saved result file is not one mrctl wrote, is damaged, or has a newer format
    version than this mrctl reads; ``path`` names the file, ``format_version`` its
    version when known."""
