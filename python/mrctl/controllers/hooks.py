"""The ``--controller`` names of the suspension rig's hook laws, ``skyhook`` (Karnopp et
al. 1974) and ``groundhook`` (Valasek et al. 1997); the laws are
`mrctl.suspension.Skyhook` and `mrctl.suspension.Groundhook`."""

from __future__ import annotations

from typing import Any

from ..exceptions import ParameterError
from ._registry import register

__all__: list[str] = []


def _hook(name: str, structure: Any, c: float | None, period: float | None) -> Any:
    from ..suspension import hooks
    from ..suspension.rig import SuspensionRig

    if not isinstance(structure, SuspensionRig):
        raise ParameterError(f"controller {name!r} is designed for the suspension rig "
                             "(mrctl.suspension.SuspensionRig), not a building",
                             argument="structure")
    cls = hooks.Skyhook if name == "skyhook" else hooks.Groundhook
    return cls(c=c, period=hooks.PERIOD if period is None else period)


@register("skyhook")
def _skyhook(structure: Any, dampers: Any = None, *, v_max: float = 1.0,
             period: float | None = None, c: Any = None) -> Any:
    """Skyhook on the rig's body (``structure`` a `mrctl.suspension.SuspensionRig`):
    on-off by default, continuous with ``c`` (N s/m; `mrctl.suspension.hooks.C_SKY` is
    mrctl's suggested value); period default 1 ms."""
    return _hook("skyhook", structure, c, period)


@register("groundhook")
def _groundhook(structure: Any, dampers: Any = None, *, v_max: float = 1.0,
                period: float | None = None, c: Any = None) -> Any:
    """Groundhook on the rig's wheel (``structure`` a `mrctl.suspension.SuspensionRig`):
    on-off by default, continuous with ``c`` (N s/m); period default 1 ms."""
    return _hook("groundhook", structure, c, period)
