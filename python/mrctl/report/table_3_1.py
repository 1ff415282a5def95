"""Report section of Table 3.1: the chapter-3 damper models fitted by `mrctl.identify`
and their error norms 3.3-3.7, on data simulated from the seed's prototype preset (the
shear-mode Bouc-Wen fit 3.1 at 4 Hz, 0.8 cm, 3 V: bundled and deterministic) and, when
the data folder is given (``mrctl reproduce --data DIR`` or ``MRCTL_DATA``), on the real
utfsm2022 test nearest the seed's 4 Hz. Every norm is printed in the seed's cm-s units
(E_x, E_xdot depend on them; docs/seed-readings.md #22)."""

from __future__ import annotations

import time
import warnings
from pathlib import Path

import numpy as np

from . import seed_values as seed
from .cache import cached_arrays, input_hash
from .registry import Block, Context, Missing, Table, Text, register

__all__ = ["UTFSM", "REAL_TEST", "utfsm_folder", "synthetic_test"]

#: The utfsm2022 sinusoidal damper tests, inside the data folder (not bundled).
UTFSM = Path("mr_damper") / "utfsm2022_sinusoidal"

#: The real test fitted: 5 mm, 3 Hz, 0.75 A, the nearest to the seed's 4 Hz, 0.8 cm test.
REAL_TEST = "5mm3Hz0x75A.txt"

#: Seed row -> (model form of `mrctl.identify.FORMS`, fit options); the Neural Network
#: row is the NARX of 3.2.4 (`mrctl.identify.narx_train`).
_MODELS = {"Bingham": ("bingham", dict(starts=2)),
           "Bouc-Wen": ("bouc-wen", dict(starts=2)),
           "Hyperbolic Tangent": ("gavin", dict(starts=1))}

#: Training settings of the NARX row.
_NARX = dict(max_nfev=30, feedback_noise=0.05, refine_nfev=3)

#: Decimation of the 1e-4 s simulated test (fits at 2e-4 s: 1250 samples per cycle).
_DECIMATE = 2


def utfsm_folder(data: Path | None) -> Path | None:
    """The utfsm2022 folder `UTFSM` of the data folder ``data``, or None."""
    if data is None:
        return None
    p = Path(data) / UTFSM
    return p if (p / REAL_TEST).is_file() else None


def synthetic_test():
    """The shear-mode prototype's Bouc-Wen fit (3.1, preset
    ``shear-mode-prototype-bouc-wen``) under 3 cycles of 4 Hz, 0.8 cm at 3 V, RK4 at
    1e-4 s, decimated to 2e-4 s, as a `mrctl.identify.DamperTest`."""
    from .. import loops
    from ..dampers import presets
    from ..identify import DamperTest

    cond = loops.CONDITIONS["shear-mode-prototype-bouc-wen"]
    t, x, xd = loops._sine(cond)
    f = presets.get("shear-mode-prototype-bouc-wen").simulate(t, x, xd, 3.0)
    return DamperTest(t, x, xd, f, 3.0, name="shear-mode prototype (3.1), 4 Hz, 0.8 cm, "
                      "3 V").decimate(_DECIMATE)


def _fit(form: str, test, options: dict):
    from ..identify import FitWarning, fit_model

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", FitWarning)
        r = fit_model(form, test, seed=0, **options)
    return r, any(issubclass(w.category, FitWarning) for w in caught)


@register("3.1", "Table 3.1: error norms of the damper models", order=31, process=True)
def _table_3_1(ctx: Context) -> list[Block]:
    from ..identify import narx_train
    from ..metrics import error_norms

    d = synthetic_test()
    last = d.t >= d.t[-1] - 1.0 / 4.0 - 1e-12  # the last cycle, as the seed's one cycle
    rows = []
    for label, s in seed.TABLE_3_1.items():
        def compute(label=label):
            t0 = time.perf_counter()
            if label == "Neural Network":
                nx = narx_train.train_narx([d], **_NARX)
                f = narx_train.simulate_parallel(nx.net, d, nx.memory)
                how = "NARX 3.2.4 (10, 4 hidden; series-parallel training, parallel run)"
            else:
                form, opts = _MODELS[label]
                r, warned = _fit(form, d, opts)
                f = r.predict(d)
                how = f"`{form}`, {opts['starts']} start(s), status {r.status}" + \
                    (" (not converged: best kept)" if warned or r.status <= 0 else "")
            return {"f": np.asarray(f, dtype=float)}, {"how": how,
                                                       "wall": time.perf_counter() - t0}

        key = input_hash(d.t, d.x, d.xdot, d.f, float(d.v[0]), label,
                         _MODELS.get(label, _NARX), "seed 0")
        arrays, meta, hit = cached_arrays(ctx.out, "fit31", key, compute)
        f = arrays["f"]
        # Norms in the seed's units (cm, s), so they compare with Table 3.1.
        n = error_norms(d.t[last], d.f[last], f[last], 100 * d.x[last], 100 * d.xdot[last])
        rows.append([label, meta["how"],
                     *(f"{getattr(n, k):.4f}" for k in ("E_t", "E_x", "E_xdot")),
                     *(f"{s[k]:.4f}" for k in ("E_t", "E_x", "E_xdot")),
                     f"{meta['wall']:.1f}" + (" (cached)" if hit else "")])
    blocks: list[Block] = [
        Text("Error norms 3.3-3.7 (cm, s units) over one cycle at 4 Hz, 0.8 cm, 3 V. The "
             "seed fits each model to its measured force, which is not available; here "
             "the 'measurement' is simulated from the seed's prototype fit 3.1 (preset "
             "`shear-mode-prototype-bouc-wen`, 3 cycles, RK4 at 1e-4 s, fitted at "
             f"{d.dt:.0e} s: bundled and deterministic), each model is fitted to it by "
             "`mrctl.identify` (bounded least squares on force, seed 0) and compared on the "
             "last cycle. The Bouc-Wen row is fitted to its own model's data: its norm is "
             "the fit's and the sampling's error (data from RK4 at 1e-4 s, the fit run at "
             "the fitted step), a check rather than a model comparison; the others show "
             "how far each form is from the Bouc-Wen loop. The seed's columns are against "
             "the real damper."),
        Table(["model", "fit", "E_t", "E_x (cm-s)", "E_xdot (cm-s)", "seed E_t", "seed E_x",
               "seed E_xdot", "fit time (s)"], rows,
              caption="Fitted on data simulated from the prototype preset (cm, s units)"),
    ]
    folder = utfsm_folder(ctx.data)
    if folder is None:
        blocks.append(Missing(
            "the fits on a real damper test",
            f"the utfsm2022 sinusoidal tests are not bundled (licence of the data set's "
            f"copy): give the data folder holding `{UTFSM.as_posix()}/{REAL_TEST}`, "
            "`mrctl reproduce --out DIR --data ../shared/data` (or MRCTL_DATA=DIR), or run "
            "`python examples/identify_utfsm.py` for the full table on every test"))
        return blocks
    from ..identify import load_utfsm
    from ..identify.table import norms_in

    real = load_utfsm(folder / REAL_TEST)
    if real.dt < 0.004:
        real = real.decimate(5)
    rrows = []
    for label in ("Bingham", "Bouc-Wen"):
        form, opts = _MODELS[label]

        def compute_real(form=form, opts=opts):
            t0 = time.perf_counter()
            r, warned = _fit(form, real, opts)
            how = f"`{form}`, status {r.status}" + \
                (" (not converged: best kept)" if warned or r.status <= 0 else "")
            return ({"f": np.asarray(r.predict(real), dtype=float)},
                    {"how": how, "wall": time.perf_counter() - t0})

        key = input_hash(real.t, real.x, real.xdot, real.f, float(real.v[0]), form, opts,
                         "seed 0")
        arrays, meta, hit = cached_arrays(ctx.out, "fit31-real", key, compute_real)
        n = norms_in(real, arrays["f"], "cm-s")
        rrows.append([label, meta["how"], f"{n.E_t:.4f}", f"{n.E_x:.4f}", f"{n.E_xdot:.4f}",
                      *(f"{seed.TABLE_3_1[label][k]:.4f}" for k in ("E_t", "E_x", "E_xdot")),
                      f"{meta['wall']:.1f}" + (" (cached)" if hit else "")])
    blocks += [
        Text(f"On a real test: `{UTFSM.as_posix()}/{REAL_TEST}` of the data folder (not "
             f"bundled; {real.meta.get('amplitude', float('nan')) * 1e3:g} mm, "
             f"{real.meta.get('frequency', float('nan')):g} Hz, constant "
             f"{float(real.v[0]):g} A, {real.n} samples at {real.dt:g} s: the test nearest "
             "the seed's 4 Hz, 0.8 cm), Bingham and Bouc-Wen fitted to the whole record; "
             "norms over it in the seed's cm-s units (E_x weighs the error by |xdot| in "
             "cm/s, E_xdot by |xddot| in cm/s2; docs/seed-readings.md #22). The seed's "
             "damper is another device at 3 V: the same order is expected, not the same "
             "digits. The full Table 3.1 on all 30 tests (every model and the NARX, "
             "training and validation cases) takes minutes: "
             "`python examples/identify_utfsm.py`."),
        Table(["model", "fit", "E_t", "E_x (cm-s)", "E_xdot (cm-s)", "seed E_t", "seed E_x",
               "seed E_xdot", "fit time (s)"], rrows,
              caption=f"Fitted on the real test {REAL_TEST} (cm, s units)"),
    ]
    return blocks
