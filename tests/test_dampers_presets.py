"""Presets hold the seed's values converted to SI (seed units in the comments)."""

import pytest

from mrctl.dampers import presets
from mrctl.exceptions import ParameterError

CM = 0.01


@pytest.mark.parametrize(
    "name, expected",
    [
        ("rd1005", dict(alpha_a=33.27, alpha_b=182.65, c_a=754.41, c_b=712.73, k_a=1137.57,
                        k_b=1443.50, x0=0.0, phi=4209.8, beta=4205.2, kappa=10246.0, n=2.0,
                        eta=57.0)),
        ("shear-mode-prototype-bouc-wen",
         dict(alpha_a=1.8079 / CM, alpha_b=8.0802 / CM, c_a=0.0055 / CM, c_b=0.0055 / CM,
              phi=84.0253 / CM, beta=46.0 / CM, kappa=80.7337, n=1.0, k_a=0.0)),
        ("six-story", dict(alpha_a=866.0, alpha_b=866.0, c_a=0.64, c_b=0.52, phi=3e6,
                           beta=3e6, kappa=120.0, n=2.0)),
        ("base-isolated", dict(alpha_a=4.5e4, alpha_b=3.6e4, c_a=3e5, c_b=1.8e5, phi=3e4,
                               beta=3e4, kappa=120.0, n=1.0)),
    ],
)
def test_bouc_wen_presets_in_si(name, expected):
    p = presets.get(name).params
    for k, v in expected.items():
        assert p[k] == pytest.approx(v, rel=1e-12), k


def test_every_preset_builds_and_round_trips():
    for name, factory in presets.PRESETS.items():
        m = factory()
        assert type(m)(**m.params) == m, name


def test_unknown_preset():
    with pytest.raises(ParameterError) as e:
        presets.get("rd-9999")
    assert e.value.argument == "name"
