"""Fit coordinates of every damper model: which parameters a fit moves, their bounds
from the data's scales, and the map back to the model's constructor keywords.

Constant-command tests (seed 3.2.2, 3.2.3) identify a model's value at that command:
only the intercepts are free. The voltage-dependent form (3.1, 3.2) adds the slopes
of the pairs ``(intercept, slope)``. Redundant parametrizations are removed where the
literature shows them (Ikhouane & Rodellar 2005, Nonlinear Dyn. 42:63-95; Ikhouane,
Manosa & Rodellar 2007, Syst. Control Lett. 56:197-205): the Bouc-Wen forms are fitted
in the normalized coordinates ``F_h = alpha z_max`` (N), ``rho = kappa / z_max``
(1/m), ``sigma = phi / (phi + beta)`` and ``n`` with ``kappa = 1``; Dahl has
``sigma = 1`` (Ikhouane & Dyke 2007); Guo's ``V_0, X_0`` enter only as ``V_0/X_0`` so
``X_0 = 1 m``; LuGre is fitted in ``sigma_0 a_0`` (the inverse bristle bound). The
accumulator offset of the Bouc-Wen forms is fitted as ``f_off = -k x0`` (N; ``x0``
alone is not identifiable when ``k`` is small) with ``k`` (``k_a``, Spencer's ``k1``)
kept above 1e-4 of the data's force per displacement.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from .. import dampers
from ..exceptions import ParameterError
from .data import DamperTest

__all__ = ["Coord", "Form", "FORMS", "get_form", "scales_of"]


@dataclass(frozen=True)
class Coord:
    """A fit coordinate: bounds and first guess in SI units; ``log`` fits ``ln p``."""

    name: str
    lower: float
    guess: float
    upper: float
    log: bool = False
    slope_of: str | None = None


# (scale, lower, guess, upper, log) in units of the scale; scales: F force, X
# displacement, V velocity, A = V^2 / X acceleration amplitude, 1 no scale.
_Entry = tuple[str, float, float, float, bool]


@dataclass(frozen=True)
class Form:
    """How to fit one damper model (see the module docstring)."""

    name: str
    cls: type
    intercepts: dict[str, _Entry]
    slopes: dict[str, str]  # slope coordinate -> intercept coordinate
    build: Callable[[dict[str, float]], dict[str, Any]]
    defaults: dict[str, Any]
    method: str = "dopri5"
    description: str = ""

    def coords(self, scales: Mapping[str, float], voltage_dependent: bool,
               filtered: bool = False) -> list[Coord]:
        """The coordinates with bounds scaled to the data."""
        out = []
        for name, (sc, lo, g, hi, log) in self.intercepts.items():
            s = scales[sc]
            out.append(Coord(name, lo * s, g * s, hi * s, log))
        if voltage_dependent:
            cmax = max(scales["C"], 1e-12)
            for slope, base in self.slopes.items():
                sc, lo, g, hi, log = self.intercepts[base]
                s = scales[sc] / cmax
                out.append(Coord(slope, 0.0, 0.5 * g * s, 2.0 * hi * s, False, base))
        if filtered:
            out.append(Coord("eta", 1.0, 60.0, 2000.0, True))
        return out

    def params(self, values: Mapping[str, float]) -> dict[str, Any]:
        """Constructor keywords of the model at coordinate ``values`` (missing slopes 0)."""
        full = {**self.defaults, **{s: 0.0 for s in self.slopes}, **values}
        return self.build(full)

    def model(self, values: Mapping[str, float]) -> Any:
        """The damper at coordinate ``values``."""
        return self.cls(**self.params(values))

    def sim_options(self) -> dict[str, Any]:
        """Integrator of the fits: adaptive Dormand-Prince (Rosenbrock for the stiff
        Gavin model) at tight tolerances, so that finite-difference Jacobians are smooth
        and no step size has to be chosen per parameter set."""
        return {"method": self.method, "rtol": 1e-9 if self.method == "dopri5" else 1e-7,
                "atol": 1e-12}


def scales_of(tests: list[DamperTest]) -> dict[str, float]:
    """Force, displacement, velocity, acceleration and command scales of the tests."""
    F = max(float(np.max(np.abs(d.f - d.f.mean()))) for d in tests)
    X = max(float(np.max(np.abs(d.x - d.x.mean()))) for d in tests)
    V = max(float(np.max(np.abs(d.xdot))) for d in tests)
    X = max(X, 1e-12)
    V = max(V, 1e-12)
    C = max(float(np.max(np.abs(d.v))) for d in tests)
    return {"F": F, "X": X, "V": V, "A": V * V / X, "C": C, "1": 1.0,
            "F/V": F / V, "F/X": F / X, "1/X": 1.0 / X, "1/V": 1.0 / V, "V/X": V / X,
            "F/A": F / (V * V / X)}


def _eta(p: Mapping[str, Any]) -> dict[str, Any]:
    return {"eta": p.get("eta")}


def _bw_shape(p: Mapping[str, Any]) -> tuple[float, float, float]:
    """(phi, beta, kappa) of the normalized Bouc-Wen coordinates (kappa = 1)."""
    rn = p["rho"] ** p["n"]
    return p["sigma"] * rn, (1.0 - p["sigma"]) * rn, 1.0


def _x0(p: Mapping[str, Any], k: float) -> float:
    """Spring deflection ``x0`` of the force offset ``f_off = -k x0`` (0 if ``k = 0``)."""
    if "f_off" not in p:
        return p.get("x0", 0.0)
    return -p["f_off"] / k if k > 0 else 0.0


def _bouc_wen(p: Mapping[str, Any]) -> dict[str, Any]:
    phi, beta, kappa = _bw_shape(p)
    return dict(alpha_a=p["Fh_a"] * p["rho"], alpha_b=p["Fh_b"] * p["rho"], c_a=p["c_a"],
                c_b=p["c_b"], k_a=p["k_a"], k_b=p["k_b"], x0=_x0(p, p["k_a"]), phi=phi,
                beta=beta, kappa=kappa, n=p["n"], **_eta(p))


def _spencer(p: Mapping[str, Any]) -> dict[str, Any]:
    phi, beta, kappa = _bw_shape(p)
    return dict(alpha_a=p["Fh_a"] * p["rho"], alpha_b=p["Fh_b"] * p["rho"], c0_a=p["c0_a"],
                c0_b=p["c0_b"], c1_a=p["c1_a"], c1_b=p["c1_b"], k0=p["k0"], k1=p["k1"],
                x0=_x0(p, p["k1"]), phi=phi, beta=beta, kappa=kappa, n=p["n"], **_eta(p))


def _lugre(p: Mapping[str, Any]) -> dict[str, Any]:
    s0a0 = p["s0a0"]
    sigma_0 = max(p["Fz_b"], 1e-9 * max(p["Fz_a"], 1.0)) * s0a0
    return dict(sigma_a=p["Fz_a"] * s0a0, sigma_0=sigma_0, sigma_1=p["sigma_1"],
                sigma_2=p["sigma_2"], sigma_b=p["sigma_b"], a_0=s0a0 / sigma_0, **_eta(p))


def _same(keys: tuple[str, ...]) -> Callable[[Mapping[str, Any]], dict[str, Any]]:
    return lambda p: {**{k: p[k] for k in keys}, **_eta(p)}


FORMS: dict[str, Form] = {}


def _register(form: Form) -> None:
    FORMS[form.name] = form


_register(Form(
    "bingham", dampers.Bingham,
    {"f_ca": ("F", 0.0, 0.4, 3.0, False), "c_0a": ("F/V", 0.0, 0.5, 5.0, False),
     "f_0": ("F", -1.0, 0.0, 1.0, False)},
    {"f_cb": "f_ca", "c_0b": "c_0a"},
    _same(("f_ca", "f_cb", "c_0a", "c_0b", "f_0")), {"eta": None},
    description="Bingham (2.1, corrected)"))

_register(Form(
    "extended-bingham", dampers.ExtendedBingham,
    {"f_ca": ("F", 0.0, 0.4, 3.0, False), "c_0a": ("F/V", 1e-3, 0.5, 10.0, True),
     "k1": ("F/X", 0.0, 0.02, 5.0, False), "c1": ("F/V", 1e-2, 3.0, 1e3, True),
     "k2": ("F/X", 1.0, 50.0, 5e3, True), "f_0": ("F", -1.0, 0.0, 1.0, False)},
    {"f_cb": "f_ca", "c_0b": "c_0a"},
    _same(("f_ca", "f_cb", "c_0a", "c_0b", "k1", "c1", "k2", "f_0")), {"eta": None},
    description="extended Bingham (Gamota & Filisko 1991, 2.2)"))

_register(Form(
    "bouc-wen", dampers.BoucWen,
    {"Fh_a": ("F", 1e-3, 0.3, 10.0, True), "rho": ("1/X", 2.0, 30.0, 2000.0, True),
     "sigma": ("1", 0.1, 0.6, 100.0, True), "n": ("1", 1.0, 1.5, 4.0, False),
     "c_a": ("F/V", 0.0, 0.5, 5.0, False), "k_a": ("F/X", 1e-4, 0.02, 5.0, True),
     "f_off": ("F", -0.5, 0.0, 0.5, False)},
    {"Fh_b": "Fh_a", "c_b": "c_a", "k_b": "k_a"},
    _bouc_wen, {"eta": None},
    description="Bouc-Wen (2.3-2.4, 3.1, 4.20-4.22), normalized: kappa = 1"))

_register(Form(
    "spencer", dampers.SpencerBoucWen,
    {"Fh_a": ("F", 1e-3, 0.3, 10.0, True), "rho": ("1/X", 2.0, 30.0, 2000.0, True),
     "sigma": ("1", 0.1, 0.6, 100.0, True), "n": ("1", 1.0, 2.0, 4.0, False),
     "c0_a": ("F/V", 0.0, 0.5, 5.0, False), "c1_a": ("F/V", 0.05, 5.0, 500.0, True),
     "k0": ("F/X", 0.0, 0.05, 10.0, False), "k1": ("F/X", 1e-4, 0.01, 5.0, True),
     "f_off": ("F", -0.5, 0.0, 0.5, False)},
    {"Fh_b": "Fh_a", "c0_b": "c0_a", "c1_b": "c1_a"},
    _spencer, {"eta": None},
    description="Spencer's modified Bouc-Wen (2.5-2.7), normalized: kappa = 1"))

_register(Form(
    "gavin", dampers.Gavin,
    {"k0_b": ("F/X", 0.0, 0.05, 10.0, False), "k1_b": ("F/X", 0.1, 20.0, 1e4, True),
     "c1_b": ("F/V", 0.0, 0.05, 5.0, False), "f0_b": ("F", 0.0, 0.4, 3.0, False),
     "c0": ("F/V", 0.0, 0.5, 5.0, False), "m0": ("F/A", 1e-5, 1e-3, 1.0, True),
     "v_ref": ("V", 1e-4, 0.02, 1.0, True)},
    {"k0_a": "k0_b", "k1_a": "k1_b", "c1_a": "c1_b", "f0_a": "f0_b"},
    _same(("k0_a", "k0_b", "k1_a", "k1_b", "c1_a", "c1_b", "f0_a", "f0_b", "c0", "m0",
           "v_ref")), {"eta": None}, method="rosenbrock",
    description="Gavin hyperbolic tangent (2.8-2.11, 3.2; _a slopes, _b intercepts)"))

_register(Form(
    "guo", dampers.Guo,
    {"a1_a": ("F", 0.0, 0.4, 3.0, False), "a2_a": ("F/V", 0.0, 0.5, 5.0, False),
     "a3": ("1/V", 0.1, 10.0, 1e3, True), "v0": ("V/X", 0.0, 0.1, 10.0, False)},
    {"a1_b": "a1_a", "a2_b": "a2_a"},
    _same(("a1_a", "a1_b", "a2_a", "a2_b", "a3", "v0", "x0")), {"x0": 1.0, "eta": None},
    description="Guo hyperbolic tangent (2.12); X_0 = 1 m, so V_0 is V_0/X_0 (1/s)"))

_register(Form(
    "dahl", dampers.Dahl,
    {"k_xa": ("F/V", 0.0, 0.5, 5.0, False), "k_wa": ("F", 0.0, 0.4, 3.0, False),
     "rho": ("1/X", 0.5, 30.0, 2000.0, True)},
    {"k_xb": "k_xa", "k_wb": "k_wa"},
    _same(("k_xa", "k_xb", "k_wa", "k_wb", "rho", "sigma")), {"sigma": 1.0, "eta": None},
    description="viscous + Dahl (2.13-2.14), sigma = 1"))

_register(Form(
    "lugre", dampers.LuGre,
    {"Fz_a": ("F", 1e-3, 0.3, 10.0, True), "s0a0": ("1/X", 0.5, 30.0, 2000.0, True),
     "sigma_1": ("F/V", 0.0, 0.02, 5.0, False), "sigma_2": ("F/V", 0.0, 0.5, 5.0, False)},
    {"Fz_b": "Fz_a", "sigma_b": "sigma_2"},
    _lugre, {"eta": None, "Fz_b": 0.0},
    description="LuGre (Jimenez & Alvarez-Icaza 2005), in Fz = sigma/(sigma_0 a_0)"))

_register(Form(
    "suspension-tanh", dampers.SuspensionTanh,
    {"f_c2": ("F", 0.0, 0.4, 3.0, False), "c_mr2": ("F/V", 0.0, 0.5, 5.0, False),
     "mu": ("1/V", 0.1, 10.0, 1e3, True), "p": ("V/X", 0.0, 0.1, 10.0, False)},
    {"f_c1": "f_c2", "c_mr1": "c_mr2"},
    _same(("f_c1", "f_c2", "c_mr1", "c_mr2", "mu", "p")), {"eta": None},
    description="suspension tanh (4.52-4.54; _1 slopes per A, _2 intercepts)"))

_ALIASES = {"bouc_wen": "bouc-wen", "boucwen": "bouc-wen", "spencer-bouc-wen": "spencer",
            "spencerboucwen": "spencer", "extended_bingham": "extended-bingham",
            "extendedbingham": "extended-bingham", "suspension_tanh": "suspension-tanh",
            "suspensiontanh": "suspension-tanh", "tanh": "gavin",
            "hyperbolic-tangent": "gavin"}


def get_form(name: str | Form) -> Form:
    """The `Form` of a model name (``bouc-wen``, ``spencer``, ...; see `FORMS`)."""
    if isinstance(name, Form):
        return name
    key = str(name).strip().lower()
    key = _ALIASES.get(key, key)
    if key not in FORMS:
        raise ParameterError(f"argument `model` = {name!r}: unknown model; known: "
                             f"{', '.join(FORMS)}", argument="model")
    return FORMS[key]
