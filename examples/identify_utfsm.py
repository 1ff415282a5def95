"""Identify every damper model on the utfsm sinusoidal tests: Table 3.1 recomputed.

The seed's chapter 3 on a real damper (../shared/data/mr_damper/utfsm2022_sinusoidal,
5 currents x 6 amplitude/frequency cases): each model's command-dependent form (3.1,
3.2; slopes per ampere) is fitted over all currents of the training cases and
validated on the other cases; the NARX network (3.2.4) is trained series-parallel and
validated in parallel mode; the table lists the mean E_t, E_x, E_xdot (3.3-3.7) in the
seed's units, cm and s: E_x and E_xdot weight the error by |xdot| and |xddot| without
normalization, so they depend on the length unit (docs/seed-readings.md #22).
Then: every model on 5mm3Hz0x75A.txt alone (5 mm, 3 Hz, 0.75 A: the test nearest the
seed's 4 Hz, 0.8 cm one), the current dependence of Bouc-Wen (per-level fits, trends,
saturation), the inverse NARX driving the fitted Bouc-Wen damper, and the Dyke (1996)
white-noise test (Spencer vs Bouc-Wen with the voltage filter). The 1 kHz tests are
decimated by 5 to the 200 Hz of the others.

Run: ``python examples/identify_utfsm.py [--data DIR] [--out DIR] [--quick]
[--models M,M,...] [--narx-nfev N]`` (several minutes; ``--quick`` uses fewer starts and
skips Gavin's stiff model; ``--models`` fits only the models listed (the three of the loop
plots are always fitted); ``--narx-nfev`` caps the training of both NARX networks, 60
evaluations by default). ``--data`` is the data folder (default ``$MRCTL_DATA``, else
``../shared/data`` beside the repository).
"""

from __future__ import annotations

import argparse
import os
import time
import warnings
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from mrctl.identify import data as idd  # noqa: E402
from mrctl.identify import narx_train, table, voltage  # noqa: E402
from mrctl.identify.fit import FitWarning, fit  # noqa: E402
from mrctl.identify.forms import FORMS, get_form  # noqa: E402
from mrctl.identify.table import norms_in  # noqa: E402

DATA = Path(os.environ.get("MRCTL_DATA")
            or Path(__file__).resolve().parents[1].parent / "shared" / "data")
TRAIN_CASES = ("25mm0x5Hz", "5mm3Hz")
VALIDATION_CASES = ("25mm0x25Hz", "10mm1Hz", "2mm5Hz", "25mm0x1Hz")
PLOTTED = ("bingham", "bouc-wen", "suspension-tanh")  # the models of the loop plots


def _at_200hz(d):
    return d.decimate(5) if d.dt < 0.004 else d


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", type=Path, default=DATA,
                    help="the data folder holding mr_damper/ (default $MRCTL_DATA or "
                         "../shared/data)")
    ap.add_argument("--out", type=Path, default=None, help="folder for loop plots")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--models", default=None, metavar="M,M,...",
                    help=f"models to fit (default: all of {', '.join(FORMS)}; bingham, "
                         f"bouc-wen and suspension-tanh are always fitted, for the plots)")
    ap.add_argument("--narx-nfev", type=int, default=60, metavar="N",
                    help="evaluations of each NARX training (default 60)")
    a = ap.parse_args(argv)
    chosen = list(FORMS) if a.models is None else [m.strip() for m in a.models.split(",")]
    unknown = sorted(set(chosen) - set(FORMS))
    if unknown:
        ap.error(f"--models: unknown {', '.join(unknown)} (known: {', '.join(FORMS)})")
    chosen += [m for m in PLOTTED if m not in chosen]
    warnings.simplefilter("always", FitWarning)
    starts = 1 if a.quick else 2
    damper = a.data / "mr_damper"
    tests = [_at_200hz(d) for d in idd.load_utfsm_set(damper / "utfsm2022_sinusoidal")]
    train = [d for d in tests if d.meta["case"] in TRAIN_CASES]
    val = [d for d in tests if d.meta["case"] in VALIDATION_CASES]
    print(f"training: {', '.join(TRAIN_CASES)} x 5 currents ({len(train)} tests); "
          f"validation: {', '.join(VALIDATION_CASES)} ({len(val)} tests)\n")

    models = [m for m in FORMS if m in chosen and not (a.quick and m == "gavin")]
    predictors, fits = {}, {}
    for m in models:
        t0 = time.perf_counter()
        r = fit(m, train, voltage_dependent=True, starts=starts)
        fits[m] = r
        predictors[m] = r.predict
        print(f"  {m:<16} fitted in {time.perf_counter() - t0:6.1f} s, training E_t "
              f"{r.E_t:.4f}, status {r.status}")
    t0 = time.perf_counter()
    nx = narx_train.train_narx(train, max_nfev=a.narx_nfev, feedback_noise=0.05,
                               refine_nfev=5)
    predictors["narx (parallel)"] = lambda d: narx_train.simulate_parallel(nx.net, d, nx.memory)
    print(f"  {'narx':<16} trained in {time.perf_counter() - t0:6.1f} s, series-parallel "
          f"E_t {nx.series_parallel_E_t:.4f}, parallel {nx.parallel_E_t:.4f}\n")
    rows = table.compare(predictors, train, val)
    print(table.format_table(rows, "Table 3.1 recomputed on utfsm2022 (means over tests; "
                                   "E_x, E_xdot in cm-s, the seed's units)"))

    print("\nEvery model on 5mm3Hz0x75A.txt alone (the test nearest the seed's 4 Hz, "
          "0.8 cm; constant 0.75 A; E_x, E_xdot in cm-s):")
    single = [d for d in tests if d.name == "5mm3Hz0x75A.txt"][0]
    for m in models:
        r = fit(m, single, starts=2 if a.quick else 4)
        n = norms_in(single, r.predict(single), "cm-s")
        print(f"  {m:<16} E_t {n.E_t:.4f}  E_x {n.E_x:.4g}  E_xdot {n.E_xdot:.4g}"
              + (f"  (n = {r.coordinates['n']:.3f}, sigma = {r.coordinates['sigma']:.3g})"
                 if m == "bouc-wen" else ""))

    print("\nBouc-Wen against the current, case 25mm0x5Hz (3.1):")
    s = voltage.study("bouc-wen", [d for d in tests if d.meta["case"] == "25mm0x5Hz"],
                      starts_each=starts, starts_joint=starts)
    for n, tr in s.trends.items():
        print(f"  {n:<6} {' '.join(f'{v:10.4g}' for v in tr.values)}   {tr.kind:<9} "
              f"(slope {tr.slope:.4g} per A, R2 {tr.r2:.3f})")
    print(f"  varying: {', '.join(s.varying)}; joint fit E_t {s.joint.E_t:.4f} "
          f"(per level {np.mean([r.E_t for r in s.per_test]):.4f})")
    print(f"  {s.saturation['statement']}")

    print("\nInverse NARX (x, xdot, f -> current) driving the fitted Bouc-Wen damper "
          "(desired force: the measured one of a validation test):")
    inv = narx_train.train_inverse(train, max_nfev=a.narx_nfev)
    bw = fits["bouc-wen"].model
    form = get_form("bouc-wen")
    for d in [d for d in val if d.command_level in (0.5, 1.0)][::2]:
        tr = narx_train.track(inv, bw, d.t, d.x, d.xdot, d.f, **form.sim_options())
        own = fits["bouc-wen"].evaluate(d).E_t
        print(f"  {d.name:<22} tracking E_t {tr.norms.E_t:.4f} (the model at the test's "
              f"own {d.command_level:g} A: {own:.4f}), current {tr.v.min():.2f}-"
              f"{tr.v.max():.2f} A")

    print("\nDyke (1996) white-noise test, decimated by 10 to 300.48 Hz "
          "(train 0-8 s, validate 8-24.6 s):")
    dk = idd.load_dyke(damper / "dyke1996_prototype_white_noise" / "ranran_50_converted.csv",
                       10)
    dtr, dva = dk.window(0.0, 8.0), dk.window(8.0, None)
    for m in ("spencer", "bouc-wen"):
        t0 = time.perf_counter()
        r = fit(m, dtr, filtered=True, starts=starts, transient=0.3)
        print(f"  {m:<9} with filter: training E_t {r.E_t:.4f}, validation E_t "
              f"{r.evaluate(dva).E_t:.4f}, eta = {r.coordinates['eta']:.1f} 1/s "
              f"({time.perf_counter() - t0:.0f} s)")

    if a.out is not None:
        a.out.mkdir(parents=True, exist_ok=True)
        for d in (single, val[0]):
            preds = {m: fits[m].predict(d) for m in PLOTTED}
            table.plot_loops(d, preds, a.out / f"loops_{Path(d.name).stem}.png")
        print(f"\nloop plots in {a.out}")


if __name__ == "__main__":
    main()
