"""The controller delay setting (``delay={"samples": k}`` or ``{"steps": k}``): an
integer >= 0; anything else, infinity and NaN included, is a SettingError naming it
(found by mypy: ``int(inf)`` raised OverflowError before)."""

from __future__ import annotations

import math

import pytest

import mrctl
from mrctl.exceptions import SettingError


@pytest.mark.parametrize("k", [math.inf, -math.inf, math.nan, 1.5, -1, "2", True])
def test_bad_delays_are_setting_errors(k):
    with pytest.raises(SettingError) as e:
        mrctl.Settings(delay={"samples": k}).validate()
    assert e.value.argument == "delay"


@pytest.mark.parametrize("delay", [{"samples": 2}, {"samples": 2.0}, {"steps": 0}])
def test_integral_delays_are_accepted(delay):
    mrctl.Settings(delay=delay).validate()
