"""Number tokens of record files (Fortran E format, glued negatives, nan/inf) and checks."""

from __future__ import annotations

import re

import numpy as np
from numpy.typing import NDArray

from ..exceptions import NonFiniteError

__all__ = ["NUMBER", "check_finite", "token_hint"]

#: One number: ``-.1234E-02``, ``1.5``, ``7``, ``1e3``, and ``nan``/``inf`` (to report them).
NUMBER = re.compile(
    r"[-+]?(?:nan|inf(?:inity)?|(?:\d+\.?\d*|\.\d+)(?:[EeDd][-+]?\d+)?)", re.IGNORECASE
)


_NUMBERISH = re.compile(r"^[-+0-9.eEdD]{1,24}$")


def token_hint(token: str) -> str:
    """`` ('1.2.3')`` for a short token made of number characters, else ``""``.

    The readers name the line and field of a bad value but quote it only when it looks
    like a mistyped number: a file that is not a record (``/etc/passwd``) is never
    echoed into a message.
    """
    tok = token.strip()
    return f" ({tok!r})" if _NUMBERISH.match(tok) else ""


def check_finite(values: NDArray[np.float64], where: str, lines: NDArray[np.int64]) -> None:
    """Raise `NonFiniteError` naming the file line of the first NaN/inf in ``values``."""
    bad = np.flatnonzero(~np.isfinite(values))
    if bad.size:
        i = int(bad[0])
        raise NonFiniteError(
            f"{where}: {bad.size} non-finite value(s) in the record, the first ({values[i]}) "
            f"is sample {i} on line {int(lines[i])}",
            argument="path", index=i, line=int(lines[i]),
        )
