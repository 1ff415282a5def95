"""`mrctl.dampers.NARX`'s ``input_ymin`` and ``output_ymin`` are numbers (default -1):
``None`` is a ParameterError naming the argument, not a TypeError from the core (found
by mypy)."""

from __future__ import annotations

import numpy as np
import pytest

from mrctl.dampers import NARX
from mrctl.exceptions import ParameterError


def _weights():
    rng = np.random.default_rng(0)
    return dict(W1=rng.normal(size=(2, 3)), b1=np.zeros(2), W2=rng.normal(size=(2, 2)),
                b2=np.zeros(2), W3=rng.normal(size=(1, 2)), b3=np.zeros(1),
                input_delays=(0,), feedback_delays=(), hidden_sizes=(2, 2))


@pytest.mark.parametrize("name", ["input_ymin", "output_ymin"])
def test_none_ymin_names_the_argument(name):
    with pytest.raises(ParameterError) as e:
        NARX(**_weights(), **{name: None})
    assert e.value.argument == name


def test_default_ymin_builds():
    NARX(**_weights())
