"""`Settings`: every setting of a closed-loop run, with its default, in one place.

The mirror of the core's ``mr_core::closed_loop::Settings`` (plus the run options
that live on the Python side: the RTHT scales of the devices, the uncontrolled
reference, the measured channels, the ground motion controllers see). `mrctl.simulate`,
`mrctl.simulate_batch`, `mrctl.ClosedLoop`, case files and the command line all take
their defaults from here.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, fields, replace
from typing import Any

import numpy as np

from ..exceptions import SettingError, ShapeError

__all__ = ["Settings", "METHODS", "ACTUATORS", "CHANNELS", "GROUND_MOTIONS"]

#: Integrators over each step ``dt``.
METHODS = ("rk4", "dopri5", "rosenbrock", "rosenbrock-fixed")

#: The actuator between the structure and the dampers.
ACTUATORS = ("ideal", "rtht")

#: Measured channel groups of the sensor models.
CHANNELS = ("q", "qd", "acc", "ag", "vg", "xg", "force", "force_physical")

#: The ground velocity and displacement controllers measure.
GROUND_MOTIONS = ("exact", "baseline")


def _bad(name: str, value: Any, want: str) -> SettingError:
    return SettingError(f"argument `{name}` = {value!r}: {want}", argument=name)


def _real(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise _bad(name, value, "must be a real number")
    return float(value)


def _integer(name: str, value: Any, lo: int, hi: int | None = None) -> int:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        if not (isinstance(value, numbers.Real) and float(value).is_integer()):
            raise _bad(name, value, f"must be an integer >= {lo}")
    v = int(value)
    if v < lo or (hi is not None and v > hi):
        raise _bad(name, value, f"must be an integer in [{lo}, {hi}]" if hi is not None
                   else f"must be an integer >= {lo}")
    return v


def _per_device(name: str, value: Any, positive: bool) -> float | list[float]:
    try:
        a = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise _bad(name, value, "must be a number or one number per device") from None
    if a.ndim > 1:
        raise ShapeError(f"argument `{name}` must be a number or a 1-D sequence, got shape "
                         f"{a.shape}", argument=name)
    ok = np.isfinite(a) & ((a > 0) if positive else (a >= 0))
    if not np.all(ok):
        raise _bad(name, value, f"must be finite and {'> 0' if positive else '>= 0'}")
    return float(a) if a.ndim == 0 else a.tolist()


def _sensor_values(name: str, spec: Any, allow_fraction: bool) -> dict[str, Any] | None:
    """Channel group -> list of per-channel values (a float is one for all channels)."""
    if spec is None:
        return None
    if not isinstance(spec, Mapping):
        raise SettingError(f"argument `{name}` must be a dict of channel group -> value",
                           argument=name)
    out = {}
    for key, value in spec.items():
        if key not in CHANNELS:
            raise SettingError(f"argument `{name}` has key {key!r}: expected one of "
                               f"{', '.join(CHANNELS)}", argument=name)
        if isinstance(value, Mapping):
            if not allow_fraction or set(value) != {"fraction", "rms"}:
                forms = "a float, a sequence" + (" or {'fraction': f, 'rms': r}"
                                                 if allow_fraction else "")
                raise SettingError(f"argument `{name}`[{key!r}] must be {forms}",
                                   argument=name)
            value = float(value["fraction"]) * np.atleast_1d(np.asarray(value["rms"], float))
        try:
            out[key] = np.atleast_1d(np.asarray(value, float)).tolist()
        except (TypeError, ValueError):
            raise SettingError(f"argument `{name}`[{key!r}] must be a float or a sequence of "
                               "floats", argument=name) from None
    return out


def _delay(delay: Any) -> tuple[int, int]:
    """``(delay_samples, delay_steps)``."""
    if delay is None:
        return 0, 0
    if not isinstance(delay, Mapping) or len(delay) != 1 or \
            not set(delay) <= {"samples", "steps"}:
        raise SettingError("argument `delay` must be {'samples': k} or {'steps': k}",
                           argument="delay")
    (unit, k), = delay.items()
    if isinstance(k, bool) or not isinstance(k, numbers.Real) or not float(k).is_integer() \
            or k < 0:
        raise SettingError(f"argument `delay` = {k!r}: must be an integer >= 0",
                           argument="delay")
    n = int(float(k))
    return (n, 0) if unit == "samples" else (0, n)


def _failures(failures: Any, n_devices: int | None) -> list[tuple[Any, ...] | None] | None:
    """One ``None``, ``("stuck", t_f, v)`` or ``("lost", t_f)`` per device."""
    if failures is None:
        return None
    if isinstance(failures, Mapping):
        if n_devices is None:
            return None  # checked again with the structure's size
        items: list[Any] = [None] * n_devices
        for i, f in failures.items():
            if not (isinstance(i, int) and 0 <= i < n_devices):
                raise ShapeError(f"argument `failures` has damper index {i!r}; the structure "
                                 f"has {n_devices} dampers", argument="failures")
            items[i] = f
        failures = items
    failures = list(failures)
    if n_devices is not None and len(failures) != n_devices:
        raise ShapeError(f"argument `failures` has {len(failures)} items, expected "
                         f"{n_devices} (one per damper)", argument="failures")
    out: list[tuple[Any, ...] | None] = []
    for i, f in enumerate(failures):
        if f is None:
            out.append(None)
            continue
        mode = f.get("mode") if isinstance(f, Mapping) else None
        if mode == "stuck" and set(f) == {"mode", "t_f", "v"}:
            out.append(("stuck", float(f["t_f"]), float(f["v"])))
        elif mode == "lost" and set(f) == {"mode", "t_f"}:
            out.append(("lost", float(f["t_f"])))
        else:
            raise SettingError(
                f"argument `failures`[{i}] = {f!r}: expected None, "
                "{'mode': 'stuck', 't_f': s, 'v': V} or {'mode': 'lost', 't_f': s}",
                argument="failures")
    return out


@dataclass(frozen=True)
class Settings:
    """The settings of a closed-loop run, each with its default.

    Parameters
    ----------
    dt : float
        Integration step (s), also the grid of outputs, histories and controller
        samples (a controller's period is a multiple of it). Default 5e-4 s, the
        seed's T_s (4.3.6).
    v_max : float or sequence
        Command bound per device (V; A for current-driven dampers): an MR damper's
        command is clipped to ``[0, v_max]``. A force-commanded device
        (`mrctl.devices.IdealActuator`) clips to its own ``[-f_max, f_max]``.
        Default 5.0 (the RD-1005's 5 V).
    s_l, s_f : float or sequence
        RTHT length and force scales per device (4.3.4): the device sees elongation /
        ``s_l`` and the structure receives ``s_f`` times its force. Default 1.0 (full
        scale; the seed's 3-story RTHT test uses 7.25 and 60).
    decimate : int
        Keep every ``decimate``-th step in the histories (peaks use every step); 0
        keeps no histories. Default 1.
    method : {"rk4", "dopri5", "rosenbrock", "rosenbrock-fixed"}
        Integrator over each step ``dt``: the loop's own RK4 (``"rk4"`` with
        ``substeps=1``, the seed's and the fastest), RK4 with substeps, adaptive
        Dormand-Prince 5(4), or the L-stable Rosenbrock method (adaptive, or with
        ``substeps`` fixed steps) for stiff dampers. Default ``"rk4"``.
    substeps : int
        Fixed steps per ``dt`` of ``"rk4"`` and ``"rosenbrock-fixed"`` (1 to 1e6).
        Default 1.
    rtol, atol : float
        Tolerances of the adaptive methods. Defaults 1e-6 and 1e-9.
    h_max : float
        Largest adaptive step (s). Default infinity (no limit).
    actuator : {"ideal", "rtht"}
        ``"ideal"``: the piston follows the structure, x_p = x_1 / S_L; ``"rtht"``: the
        RTHT hydraulic actuator with bumpless transfer (4.23-4.29). Default
        ``"ideal"``.
    compensator : bool
        With ``actuator="rtht"``, the feed-forward compensator 4.30-4.35. Default True.
    with_uncontrolled : bool
        Also run the bare structure on the same record, for J1 and J2. Default True.
    noise : dict, optional
        Additive Gaussian noise on what the controller measures, per channel group
        (`CHANNELS`): a standard deviation in SI (a float for every channel of the
        group, or one per channel) or ``{"fraction": f, "rms": r}``. Default None.
    quantization : dict, optional
        Quantization step per channel group (same keys). Default None.
    delay : dict, optional
        Pure delay of every measurement: ``{"samples": k}`` controller samples or
        ``{"steps": k}`` integration steps. Default None (no delay).
    seed : int
        Seed of the sensor noise (the same seed gives the same bits). Default 0.
    failures : sequence or dict, optional
        Per device (a sequence with one item per device, or ``{index: failure}``):
        ``None``, ``{"mode": "stuck", "t_f": s, "v": V}`` or ``{"mode": "lost",
        "t_f": s}``. Default None.
    measured : sequence of str, optional
        The channel groups the sensors provide; a controller that reads another is
        refused before the run. Default None (all of `CHANNELS`).
    ground_motion : {"exact", "baseline"}
        The ground velocity and displacement controllers measure: the exact integrals
        of the linear acceleration from rest, or the record's baseline-corrected ones.
        Default ``"exact"``.
    plausibility : float or None
        The physical plausibility bound on the structure's energy: a run stops with a
        `mrctl.exceptions.DivergenceError` once ``sqrt(E)`` exceeds this factor times
        ``sqrt(m_L / 2) (int |a_g| dt + g t)``, which bounds the energy the ground motion
        and device forces up to the structure's weight can give a dissipative
        structure; a numerical blow-up passes it while still finite. ``None``: no
        bound (a run with a caller's external device force has none). Default 10.0.
    lanes : bool
        In `mrctl.simulate_batch` (and the studies built on it), run the cases that
        share a topology several at a time in SIMD lanes, with the same results
        (linear structures with Bouc-Wen dampers, the ideal actuator, the loop's RK4,
        ideal sensors, no failures, without histories; every other case runs one by
        one anyway). ``False``: one by one. Default True.

    Examples
    --------
    >>> from mrctl import Settings
    >>> s = Settings(dt=2.5e-4, method="rosenbrock")
    >>> s.validate().dt, s.substeps
    (0.00025, 1)
    >>> Settings(dt=-1.0).validate()
    Traceback (most recent call last):
    ...
    mrctl.exceptions.SettingError: argument `dt` = -1.0: must be finite and > 0
    """

    dt: float = 5e-4
    v_max: float | Sequence[float] = 5.0
    s_l: float | Sequence[float] = 1.0
    s_f: float | Sequence[float] = 1.0
    decimate: int = 1
    method: str = "rk4"
    substeps: int = 1
    rtol: float = 1e-6
    atol: float = 1e-9
    h_max: float = math.inf
    actuator: str = "ideal"
    compensator: bool = True
    with_uncontrolled: bool = True
    noise: Mapping[str, Any] | None = None
    quantization: Mapping[str, Any] | None = None
    delay: Mapping[str, int] | None = None
    seed: int = 0
    failures: Sequence[Any] | Mapping[int, Any] | None = None
    measured: Sequence[str] | None = None
    ground_motion: str = "exact"
    plausibility: float | None = 10.0
    lanes: bool = True

    @classmethod
    def names(cls) -> tuple[str, ...]:
        """The setting names, in order."""
        return tuple(f.name for f in fields(cls))

    def replace(self, **changes: Any) -> Settings:
        """A copy with ``changes`` (unknown names are a `SettingError`)."""
        unknown = set(changes) - set(self.names())
        if unknown:
            raise SettingError(f"unknown setting {sorted(unknown)[0]!r}: settings are "
                               f"{', '.join(self.names())}", argument=sorted(unknown)[0])
        return replace(self, **changes)

    def validate(self, n_devices: int | None = None) -> Settings:
        """Check every setting (against ``n_devices`` devices when given); returns
        ``self``.

        Raises
        ------
        mrctl.exceptions.SettingError, mrctl.exceptions.ShapeError
            Naming the setting.
        """
        dt = _real("dt", self.dt)
        if not (math.isfinite(dt) and dt > 0):
            raise _bad("dt", self.dt, "must be finite and > 0")
        for name, positive in (("v_max", False), ("s_l", True), ("s_f", True)):
            v = _per_device(name, getattr(self, name), positive)
            if n_devices is not None and isinstance(v, list) and len(v) != n_devices:
                raise ShapeError(f"argument `{name}` has {len(v)} values, expected "
                                 f"{n_devices} (one per damper)", argument=name)
        _integer("decimate", self.decimate, 0)
        if self.method not in METHODS:
            raise _bad("method", self.method, f"expected one of {', '.join(METHODS)}")
        _integer("substeps", self.substeps, 1, 10**6)
        for name in ("rtol", "atol"):
            v = _real(name, getattr(self, name))
            if not (math.isfinite(v) and v > 0):
                raise _bad(name, getattr(self, name), "must be finite and > 0")
        if not _real("h_max", self.h_max) > 0:
            raise _bad("h_max", self.h_max, "must be > 0")
        if self.actuator not in ACTUATORS:
            raise _bad("actuator", self.actuator, "expected \"ideal\" or \"rtht\"")
        for name in ("compensator", "with_uncontrolled", "lanes"):
            if not isinstance(getattr(self, name), (bool, np.bool_)):
                raise _bad(name, getattr(self, name), "must be a bool")
        _sensor_values("noise", self.noise, True)
        _sensor_values("quantization", self.quantization, False)
        _delay(self.delay)
        _integer("seed", self.seed, 0, 2**64 - 1)
        _failures(self.failures, n_devices)
        if self.measured is not None:
            unknown = set(self.measured) - set(CHANNELS)
            if isinstance(self.measured, str) or unknown:
                bad = sorted(unknown) if unknown else [str(self.measured)]
                raise SettingError(f"argument `measured` has {bad}"
                                   f": expected channel groups among {', '.join(CHANNELS)}",
                                   argument="measured")
        if self.ground_motion not in GROUND_MOTIONS:
            raise _bad("ground_motion", self.ground_motion, "expected 'exact' or 'baseline'")
        if self.plausibility is not None:
            v = _real("plausibility", self.plausibility)
            if not (math.isfinite(v) and v > 0):
                raise _bad("plausibility", self.plausibility,
                           "must be finite and > 0 (or None: no bound)")
        return self

    def to_dict(self) -> dict[str, Any]:
        """The settings as a plain dict (case files, JSON)."""
        return asdict(self)

    def _core(self, n_devices: int) -> dict[str, Any]:
        """The canonical form the extension reads (every value given, checked)."""
        self.validate(n_devices)
        samples, steps = _delay(self.delay)
        return {"dt": float(self.dt),
                "v_max": _per_device("v_max", self.v_max, False),
                "s_l": _per_device("s_l", self.s_l, True),
                "s_f": _per_device("s_f", self.s_f, True),
                "decimate": int(self.decimate), "actuator": self.actuator,
                "compensator": bool(self.compensator),
                "noise": _sensor_values("noise", self.noise, True),
                "quantization": _sensor_values("quantization", self.quantization, False),
                "delay_samples": samples, "delay_steps": steps, "seed": int(self.seed),
                "failures": _failures(self.failures, n_devices), "method": self.method,
                "substeps": int(self.substeps), "rtol": float(self.rtol),
                "atol": float(self.atol), "h_max": float(self.h_max),
                "plausibility": (None if self.plausibility is None
                                 else float(self.plausibility)),
                "lanes": bool(self.lanes)}
