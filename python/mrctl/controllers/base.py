"""The base of every controller object handed to the closed loop.

A controller object is a design (its gains, filters, voltage law) and the compiled
law built from it at construction (``_law``, a controller class of ``mrctl._core``
holding its ``mr_core`` law): bad gains or shapes fail when the object is made, with
the argument named. The closed loop extracts ``_law`` by its type; the run binds it
(the structure's sizes, the command bounds, the RTHT scales) and resets it.
"""

from __future__ import annotations

from typing import Any

__all__ = ["Controller"]


class Controller:
    """Base class of the controllers of `mrctl.controllers`.

    Subclasses set ``name`` (the ``--controller`` name), ``period`` (s; None: every
    integration step), ``requires`` (the measured channel groups the law reads, among
    ``q, qd, acc, ag, vg, xg, force, force_physical``) and ``_law`` (the compiled law;
    None only for `Uncontrolled`, the structure without device force).
    """

    name: str = ""
    period: float | None = None
    requires: tuple[str, ...] = ()
    #: The compiled law, set by each subclass at construction (no default: a subclass
    #: that forgets it is refused by the closed loop, not run uncontrolled).
    _law: Any

    def __repr__(self) -> str:
        return f"{type(self).__name__}(name={self.name!r}, period={self.period!r})"
