"""Parameter recovery for every damper model: data simulated with known parameters
(Rust, then checked against nothing but the truth) plus 2 % noise, fitted back.

Each model is driven by a 10 mm, 2 Hz sine at three command levels (0, 0.5, 1), 500
Hz, with Gaussian noise of 2 % of the force's standard deviation, so the noise level
of E_t is 0.020. The fit starts from the truth scaled by 0.75 / 1.3 (alternating), one
start: a recovery test, not a global search (that is tested on real data).

Tolerances. Every coordinate must be within 4 of its standard errors (from the
Jacobian, `identifiability`) of the truth: the errors are Gaussian and white here, so
this fails by chance with probability < 1e-4 per coordinate. Coordinates the data
determine well (relative standard error < 2.5 %) must also be within 5 % (all of them
in every model, except those listed in LOOSE with the reason). E_t must fall to the
noise level: 0.018 <= E_t <= 0.021.
"""

import numpy as np
import pytest

from mrctl.identify.data import DamperTest
from mrctl.identify.fit import fit, predict
from mrctl.identify.forms import FORMS, get_form

TRUTH = {
    "bingham": dict(f_ca=300., f_cb=400., c_0a=2000., c_0b=1500., f_0=20.),
    "extended-bingham": dict(f_ca=300., f_cb=400., c_0a=2000., c_0b=1500., k1=2000., c1=2e4,
                             k2=2e5, f_0=10.),
    "bouc-wen": dict(Fh_a=200., Fh_b=300., rho=800., sigma=0.7, n=1.5, c_a=2000., c_b=1500.,
                     k_a=3000., k_b=1000., f_off=20.),
    "spencer": dict(Fh_a=200., Fh_b=300., rho=800., sigma=0.7, n=2.0, c0_a=2000., c0_b=1500.,
                    c1_a=3e4, c1_b=2e4, k0=3000., k1=500., f_off=20.),
    "gavin": dict(k0_b=2000., k0_a=1000., k1_b=2e5, k1_a=1e5, c1_b=200., c1_a=100., f0_b=200.,
                  f0_a=300., c0=2000., m0=0.05, v_ref=0.005),
    "guo": dict(a1_a=300., a1_b=400., a2_a=2000., a2_b=1500., a3=60., v0=5.0),
    "dahl": dict(k_xa=2000., k_xb=1500., k_wa=300., k_wb=400., rho=600.),
    "lugre": dict(Fz_a=300., Fz_b=200., s0a0=700., sigma_1=300., sigma_2=2000., sigma_b=1500.),
    "suspension-tanh": dict(f_c2=300., f_c1=400., c_mr2=2000., c_mr1=1500., mu=60., p=5.0),
}

#: Coordinates exempt from the 5 % check (the 4-standard-error check still applies):
#: their force contribution is of the order of the noise (k x = 2000 N/m * 10 mm =
#: 20 N against forces of 1000 N and noise of 2 % of the force), or, for Gavin's m0
#: (an inertia of 0.05 kg at 160 m/s2 gives 8 N), a stiff internal mode the force
#: barely shows.
LOOSE = {
    "extended-bingham": {"k1", "f_0"},
    "bouc-wen": {"k_a", "k_b", "f_off"},
    "spencer": {"k0", "k1", "f_off"},
    "gavin": {"m0", "c1_a", "c1_b", "k0_a", "k0_b"},
    "bingham": {"f_0"},
}


def _tests(form, truth, duration):
    rng = np.random.default_rng(0)
    model = form.model(truth)
    out = []
    for v in (0.0, 0.5, 1.0):
        t = np.arange(0.0, duration, 0.002)
        w = 2 * np.pi * 2.0
        x, xd = 0.01 * np.sin(w * t), 0.01 * w * np.cos(w * t)
        f = predict(model, DamperTest(t=t, x=x, xdot=xd, f=np.sin(t), v=v),
                    **form.sim_options())
        f = f + 0.02 * np.std(f) * rng.normal(size=f.size)
        out.append(DamperTest(t=t, x=x, xdot=xd, f=f, v=v, name=f"{v} V"))
    return out


def test_every_model_is_covered():
    assert set(TRUTH) == set(FORMS)


@pytest.mark.parametrize("name", list(TRUTH))
def test_recovery(name):
    form, truth = get_form(name), TRUTH[name]
    duration = 0.75 if name == "gavin" else 1.0  # Gavin is stiff: Rosenbrock steps
    tests = _tests(form, truth, duration)
    init = {k: v * (1.3 if i % 2 else 0.75) for i, (k, v) in enumerate(truth.items())}
    r = fit(name, tests, initial=init, starts=1, transient=0.25)
    assert r.converged, r.message
    assert set(r.coordinates) == set(truth)
    assert 0.018 <= r.E_t <= 0.021, r.E_t
    for k, v in truth.items():
        err = abs(r.coordinates[k] - v)
        se = r.coordinate_stderr[k]
        assert err <= 4 * se, (k, r.coordinates[k], v, se)
        if k not in LOOSE.get(name, ()) and se / abs(v) < 0.025:
            assert err <= 0.05 * abs(v), (k, r.coordinates[k], v)
    # the fitted damper is a real model instance with constructor keywords
    assert type(r.model).__name__ == form.cls.__name__
    assert r.model.params == form.cls(**r.params).params
