"""Argument checks shared by the controller classes."""

from __future__ import annotations

from typing import Any

import numpy as np

from ..exceptions import ParameterError, SettingError

__all__ = ["positive", "period_or_none"]


def positive(name: str, value: Any, allow_zero: bool = False) -> float:
    """``value`` as a finite float ``> 0`` (``>= 0`` with ``allow_zero``), else a
    `ParameterError` naming ``name``."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ParameterError(f"argument `{name}` = {value!r}: must be a number",
                             argument=name) from None
    if not np.isfinite(v) or v < 0 or (v == 0 and not allow_zero):
        raise ParameterError(f"argument `{name}` = {value!r}: must be finite and "
                             f"{'>= 0' if allow_zero else '> 0'}", argument=name)
    return v


def period_or_none(period: Any) -> float | None:
    """A controller period: None (every integration step) or a finite float > 0, else
    a `SettingError` naming ``period``."""
    if period is None:
        return None
    try:
        p = float(period)
    except (TypeError, ValueError):
        raise SettingError(f"argument `period` = {period!r}: must be a number",
                           argument="period") from None
    if not (np.isfinite(p) and p > 0):
        raise SettingError(f"argument `period` = {period!r}: must be finite and > 0",
                           argument="period")
    return p
