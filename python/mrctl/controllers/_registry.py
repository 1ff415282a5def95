"""The controller registry: the ``--controller`` names of ``mrctl simulate`` and of case
files, each mapped to a factory that designs the controller for a structure.

A factory is called as ``factory(structure, dampers, v_max=..., period=..., **options)``
and returns a controller object (one holding its compiled law, see
`mrctl.controllers.base.Controller`).
"""

from __future__ import annotations

import inspect
from collections.abc import Callable
from typing import Any

from ..closed_loop.settings import Settings
from ..exceptions import ParameterError

__all__ = ["register", "make", "names"]

_FACTORIES: dict[str, Callable[..., Any]] = {}


def register(name: str) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
    """Decorator: register ``factory`` under ``name`` (a ``--controller`` name)."""

    def wrap(factory: Callable[..., Any]) -> Callable[..., Any]:
        if name in _FACTORIES and _FACTORIES[name] is not factory:
            raise ValueError(f"controller name {name!r} registered twice")
        _FACTORIES[name] = factory
        return factory

    return wrap


def names() -> tuple[str, ...]:
    """The registered controller names, sorted."""
    return tuple(sorted(_FACTORIES))


def _accepts(factory: Callable[..., Any], key: str) -> bool:
    params = inspect.signature(factory).parameters
    return key in params or any(p.kind is p.VAR_KEYWORD for p in params.values())


def make(name: str, structure: Any, dampers: Any, *, v_max: float | None = None,
         period: float | None = None, context: dict[str, Any] | None = None,
         **options: Any) -> Any:
    """The controller called ``name``, designed for ``structure`` and ``dampers``.

    Parameters
    ----------
    name : str
        One of `names()` (e.g. ``"passive-on"``, ``"clipped-optimal"``).
    structure : mrctl.structures.Structure
        The structure the controller is designed for.
    dampers : sequence of mrctl.dampers.Damper
        The damper models (one per damper location).
    v_max : float, optional
        Command bound (V, or A for current-driven dampers); default `mrctl.Settings`'s.
    period : float, optional
        Controller sampling period (s); the factory's default when omitted.
    context : dict, optional
        Settings of the run the controller is designed for (``s_l``, ``s_f``, ``dt``,
        ...), passed to the factory only where it takes them and ``options`` does not
        already give them (`mrctl.simulate` passes its RTHT scales this way).
    **options
        Design options of that controller (see its factory's docstring).

    Raises
    ------
    mrctl.exceptions.ParameterError
        Unknown name, or an option the factory does not take.
    """
    try:
        factory = _FACTORIES[name]
    except KeyError:
        raise ParameterError(
            f"argument `controller` = {name!r}: expected one of {', '.join(names())}",
            argument="controller") from None
    for key, value in (context or {}).items():
        if key not in options and _accepts(factory, key):
            options[key] = value
    if v_max is None:
        v_max = float(Settings().v_max)  # type: ignore[arg-type]
    try:
        return factory(structure, dampers, v_max=v_max, period=period, **options)
    except TypeError as e:
        if "unexpected keyword" in str(e):
            raise ParameterError(f"controller {name!r}: {e}", argument="options") from None
        raise
