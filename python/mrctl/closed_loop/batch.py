"""`simulate_batch`: many independent closed-loop runs on all cores, in Rust with the
GIL released, keeping only indices and peaks per run (memory flat in the run count)."""

from __future__ import annotations

import os
from collections.abc import Sequence
from typing import Any

from .. import _core
from ..exceptions import MrctlError, ParameterError, SettingError
from .settings import Settings
from .simulate import resolve, run_args, settings_of, summary

__all__ = ["simulate_batch"]

_POSITIONAL = ("structure", "dampers", "controller", "excitation")


def _with_case(e: MrctlError, i: int) -> MrctlError:
    """The same exception class, its message prefixed by the case index."""
    attrs = {k: v for k, v in vars(e).items() if k != "case"}
    new = type(e)(f"case {i}: {e}", **attrs)
    new.case = i
    return new


def simulate_batch(cases: Sequence[dict[str, Any]], threads: int | None = None,
                   histories: bool = False) -> list[dict[str, Any]]:
    """Run many independent closed-loop cases, in parallel, deterministically.

    Parameters
    ----------
    cases : sequence of dict
        Each case is a dict of the arguments of `mrctl.simulate`: ``structure``,
        ``dampers``, ``controller``, ``excitation``, optionally ``settings`` (a
        `mrctl.Settings`), and any setting by name (``dt``, ``v_max``, ``s_l``,
        ``s_f``, ``actuator``, ``with_uncontrolled``, ``noise``, ``failures``, ...;
        ``decimate`` applies with ``histories``).
    threads : int, optional
        Worker threads (default: the machine's cores). Case ``i`` runs on thread
        ``i mod threads``; the results are the same bits for any thread count.
    histories : bool
        Also return every case's histories (``t``, ``q``, ``qd``, ``acc``, ``force``,
        ``force_physical``, ``v``); by default only indices and peaks are kept.

    Returns
    -------
    list of dict
        In case order, each with ``indices`` (``J1`` .. ``J6`` as in `mrctl.simulate`;
        J1, J2 when ``with_uncontrolled``, the default), ``peaks`` (per-floor ``drift``,
        ``q``, ``qd``, ``acc``; per-damper ``force``, ``force_physical``), ``steps``,
        and the histories when asked.

    Raises
    ------
    mrctl.exceptions.MrctlError
        The error of the first failing case, its message starting ``case i:`` and its
        attribute ``case`` the index ``i``.

    Examples
    --------
    >>> from mrctl import records, structures
    >>> from mrctl.closed_loop import simulate_batch
    >>> from mrctl.dampers import presets
    >>> rec = records.bundled("el-centro").scaled(0.4)
    >>> cases = [dict(structure=structures.presets.three_story(),
    ...               dampers=[presets.rd1005()], controller=c, excitation=rec,
    ...               s_l=7.25, s_f=60.0) for c in ("passive-off", "passive-on")]
    >>> off, on = simulate_batch(cases, threads=2)
    >>> bool(on["indices"]["J3"] < off["indices"]["J3"])
    True
    """
    if threads is not None and (isinstance(threads, bool) or int(threads) != threads
                                or threads < 1):
        raise SettingError(f"argument `threads` = {threads!r}: must be an integer >= 1",
                           argument="threads")
    threads = int(threads) if threads is not None else (os.cpu_count() or 1)
    runs = []
    for i, case in enumerate(cases):
        try:
            if not isinstance(case, dict):
                raise ParameterError("a case must be a dict of mrctl.simulate arguments",
                                     argument="cases")
            missing = [k for k in _POSITIONAL if k not in case]
            if missing:
                raise ParameterError(f"case lacks {', '.join(missing)}", argument=missing[0])
            kw = {k: v for k, v in case.items() if k not in _POSITIONAL + ("settings",)}
            s: Settings = settings_of(case.get("settings"), kw)
            if not histories:
                s = s.replace(decimate=0)
            s.validate()
            structure, dampers, controller, excitation = (case[k] for k in _POSITIONAL)
            controller = resolve(controller, structure, dampers, s)
            runs.append(run_args(structure, dampers, controller, excitation, s))
        except MrctlError as e:
            raise _with_case(e, i) from e
        except TypeError as e:
            raise _with_case(ParameterError(str(e), argument="cases"), i) from e
    try:
        raw = _core.simulate_batch(runs, threads=threads, histories=histories)
    except MrctlError as e:
        if getattr(e, "case", None) is None:
            raise
        raise _with_case(e, e.case) from e
    out = []
    for r in raw:
        indices, peaks = summary(r)
        res: dict[str, Any] = {"indices": indices, "peaks": peaks, "steps": int(r["steps"])}
        if histories:
            res.update({k: r[k] for k in ("t", "q", "qd", "acc", "force", "force_physical",
                                          "v", "x_d", "x_c", "x_p", "shear") if k in r})
        out.append(res)
    return out
