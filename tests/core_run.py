"""One closed-loop run through the extension's single entry point, from plain matrices
(the engine tests that bypass `mrctl.simulate`): the run dict `mrctl.closed_loop`
builds, with the settings' canonical form from `mrctl.Settings`."""

from __future__ import annotations

import numpy as np

from mrctl import Settings, _core


def core_run(m, c, k, g_s, l_s, d_s, dampers, t, ag, *, controller=None, vg=None, xg=None,
             with_uncontrolled=False, **settings):
    """`_core.simulate` of the structure ``(M, C, K, G_s, L_s, D_s)`` with ``dampers``
    (models or `mrctl.dampers` objects) under ``(t, ag)``; ``controller`` a typed
    controller (a `mrctl._core` class or a `mrctl.controllers` object) or None;
    ``settings`` any `mrctl.Settings` by name."""
    n_d = np.atleast_2d(np.asarray(d_s, float)).shape[0] if np.size(d_s) else 0
    run = dict(m=m, c=c, k=k, g_s=g_s, l_s=l_s, d_s=d_s,
               devices=[getattr(d, "_model", d) for d in dampers], t_record=t, ag=ag, vg=vg,
               xg=xg, controller=controller, settings=Settings(**settings)._core(n_d),
               with_uncontrolled=with_uncontrolled)
    return _core.simulate(run)
