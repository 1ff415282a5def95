"""Identification on the real dampers (../shared/data/mr_damper) and identifiability.

Short windows and few starts keep this file fast; examples/identify_utfsm.py does the
full job (all models, all cases).
"""

import numpy as np
import pytest
from reference import identify_bouc_wen as ref

from mrctl.dampers import BoucWen
from mrctl.identify import data as idd
from mrctl.identify import table, voltage
from mrctl.identify.fit import fit
from mrctl.identify.identifiability import check_parametrization


@pytest.fixture(scope="module")
def utfsm(shared_file):
    """The UTFSM 2022 sinusoidal tests (folder)."""
    return shared_file("mr_damper", "utfsm2022_sinusoidal")


@pytest.fixture(scope="module")
def dyke(shared_file):
    """Dyke's 1996 prototype under white noise (CSV)."""
    return shared_file("mr_damper", "dyke1996_prototype_white_noise", "ranran_50_converted.csv")


def test_bouc_wen_beats_bingham_on_25mm_0p5hz_1a(utfsm):
    """The issue's target: Bouc-Wen (n free) E_t <= 0.096, Bingham about 0.185.

    Reached with the normalized coordinates (kappa = 1, sigma = phi/(phi+beta) up to
    100, i.e. beta < 0: a fast unloading branch), n free in [1, 4], two starts.
    """
    d = idd.load_utfsm(utfsm / "25mm0x5Hz1A.txt")
    bing = fit("bingham", d, starts=2)
    bw = fit("bouc-wen", d, starts=2)
    assert bing.E_t == pytest.approx(0.185, abs=0.002)
    assert bw.E_t <= 0.096
    assert 1.0 < bw.coordinates["n"] < 4.0
    assert bw.converged and bing.converged
    # The same E_t from an independent pure-scipy simulation of the fitted model
    # (first 4 s; Radau at rtol 1e-8, implicit for the fast unloading branch; scipy 1.17's
    # LSODA overflows there): the objective is the equations, not an artefact.
    c = bw.coordinates
    p = ref.physical({"Fh": c["Fh_a"], "rho": c["rho"], "sigma": c["sigma"], "n": c["n"],
                      "c": c["c_a"], "k": c["k_a"]})
    w = d.window(0.0, 4.0)
    f_ref = ref.force(p, w.t, w.x, w.xdot, rtol=1e-8, atol=1e-12, method="Radau")
    f_ref += bw.params["k_a"] * (-bw.params["x0"])
    f_rust = bw.predict(w)
    # 1e-3 of the force scale (found: 3e-7): Radau at rtol 1e-8 through the fast branch
    assert np.max(np.abs(f_rust - f_ref)) <= 1e-3 * np.max(np.abs(w.f))
    assert ref.e_t(w.t, w.f, f_rust) == pytest.approx(ref.e_t(w.t, w.f, f_ref), rel=1e-3)


def test_table_3_1_style_comparison_validates_on_another_case(utfsm):
    tests = [idd.load_utfsm(utfsm / n) for n in ("25mm0x5Hz1A.txt", "25mm0x25Hz1A.txt")]
    train, val = tests[:1], tests[1:]
    fits = {m: fit(m, train, starts=2) for m in ("bingham", "bouc-wen", "suspension-tanh")}
    rows = table.compare({m: r.predict for m, r in fits.items()}, train, val)
    by = {r.model: r for r in rows}
    e_val = {m: by[m].mean("validation", "E_t") for m in by}
    # hysteretic models beat Bingham clearly on the held-out case too
    assert e_val["bouc-wen"] < 0.75 * e_val["bingham"]
    assert e_val["suspension-tanh"] < 0.85 * e_val["bingham"]
    text = table.format_table(rows)
    assert "bouc-wen" in text and "validation" in text


def test_voltage_study_linear_laws_and_saturation(utfsm):
    tests = [idd.load_utfsm(p) for p in sorted(utfsm.glob("25mm0x25Hz*A.txt"))]
    s = voltage.study("suspension-tanh", tests, starts_each=1, starts_joint=1)
    assert list(s.levels) == [0.0, 0.25, 0.5, 0.75, 1.0]
    # the friction force f_c grows with the current, nearly linearly (3.1 / 4.53)
    tr = s.trends["f_c2"]
    assert tr.kind == "linear" and tr.slope > 0 and tr.r2 > 0.95
    assert "f_c2" in s.varying
    assert s.saturation["linear_up_to"] is not None
    # the joint fit with the linear laws stays near the per-level fits
    per_level = np.mean([r.E_t for r in s.per_test])
    assert s.joint.E_t < per_level + 0.05


def test_dyke_white_noise_spencer_and_bouc_wen_with_filter(dyke):
    d = idd.load_dyke(dyke, decimate=10)  # 300.48 Hz
    train, val = d.window(0.0, 3.0), d.window(3.0, 6.0)
    out = {}
    for m in ("spencer", "bouc-wen"):
        r = fit(m, train, filtered=True, starts=1, transient=0.3)
        out[m] = (r.E_t, r.evaluate(val, transient=0.3).E_t, r.coordinates["eta"])
    # one start on 3 s: Spencer about 0.176 / 0.173 (train / validation), Bouc-Wen with
    # filter about 0.194 / 0.193; the full record in examples/identify_utfsm.py.
    for m, (e_tr, e_val, eta) in out.items():
        assert e_tr < 0.22 and e_val < 0.22, (m, out)
        assert 30.0 < eta < 500.0, (m, out)  # Spencer et al. (1997): 190 1/s
    assert out["spencer"][1] < out["bouc-wen"][1] + 0.01


def test_bouc_wen_raw_parameters_are_flagged_over_parametrized():
    """z -> a z leaves the force unchanged with (alpha/a, a kappa, a^(1-n) phi,
    a^(1-n) beta): the null direction of the scaled Jacobian is exactly that."""
    t = np.arange(0.0, 1.0, 1e-3)
    w = 2 * np.pi * 2
    x, xd = 0.01 * np.sin(w * t), 0.01 * w * np.cos(w * t)
    names = ["alpha_a", "kappa", "phi", "beta"]
    for n, phi, beta, null in [(1.0, 3e3, 1e3, {"alpha_a": -1, "kappa": 1}),
                               (2.0, 7e5, 3e5, {"alpha_a": 1, "kappa": -1, "phi": 1,
                                                "beta": 1})]:
        p = dict(alpha_a=1e6, alpha_b=0.0, c_a=2000.0, c_b=0.0, k_a=0.0, k_b=0.0, x0=0.0,
                 phi=phi, beta=beta, kappa=1.0, n=n)
        raw = check_parametrization(BoucWen, p, names, t, x, xd, 0.0)
        assert raw.over_parametrized and len(raw.null_directions) == 1
        assert any("over-parametrized" in f for f in raw.flags)
        d = raw.null_directions[0]
        assert set(d) == set(null)
        ref_dir = np.array([null[k] for k in d]) / np.sqrt(len(null))
        got = np.array(list(d.values()))
        assert min(np.abs(got - ref_dir).max(), np.abs(got + ref_dir).max()) < 1e-4
        ok = check_parametrization(BoucWen, p, ["alpha_a", "phi", "beta", "c_a"], t, x, xd,
                                   0.0)
        assert not ok.over_parametrized
