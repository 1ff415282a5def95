"""Cost per step as the work grows: shear buildings of 3 ... 76 floors, with one damper
or one every third story, in mrctl and in numba (the same equations for matrices).

Each building: floors of 20 253 kg joined by stories of 5.661e6 N/m (the 3-story
building's upper stories, 4.16-4.18), 2 % modal damping, RD-1005 Bouc-Wen dampers
(S_L = 7.25, S_F = 60) passive-on at 5 V, under the classic El Centro NS x 0.4 at
dt = 5e-4 s; peaks and indices only (``decimate=0``). The peer is
``closed_loop_models.simulate_general`` (numba, dense ``M^-1 K``, ``M^-1 C``); the
two are checked to agree on the peak drifts first. Prints ns per step, ns per step
and floor, and the ratio numba / mrctl (> 1: mrctl faster); writes
``docs/benchmarks/scaling.json``. Not a test: nothing here asserts a time.

Below the shear buildings, the other systems of the seed in the same table, each as its
shipped case runs it (indices only): the base-isolated building of Figs. 5.3-5.4 (10
stories on the friction isolator 4.3, relative coordinates, RK4 at 1e-4 s), against
``closed_loop_models.simulate_isolated`` (numba, the same equations; agreement checked);
the 3-story RTHT loop with the hydraulic actuator and compensator (4.23-4.35), against
``closed_loop_models.simulate_rtht`` (likewise); the suspension rig (4.36-4.54, 0 A
under the 0.75-2 Hz chirp), mrctl alone, the reason printed beside it.

Run: ``python benches/bench_scaling.py [--repeat 3] [--seconds 53.76] [--data DIR]``.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse
import sys
import time
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent / "docs" / "_ext"))

import closed_loop_models as nbm  # noqa: E402

import mrctl  # noqa: E402
from mrctl.dampers import presets  # noqa: E402
from mrctl.structures import ModalDamping, shear_building  # noqa: E402

#: The classic El Centro NS record, in the data folder (``--data``, else MRCTL_DATA,
#: else ../shared/data beside the repository).
RECORD = Path("ground_motions") / "reference" / "elcentro1940_NS_classic_dt0.02_mps2.txt"
DT_RECORD, SCALE, DT, V_ON, S_L, S_F = 0.02, 0.4, 5e-4, 5.0, 7.25, 60.0
FLOORS = (3, 6, 10, 20, 40, 76)
M_FLOOR, K_STORY = 20253.0, 5.661e6


def building(n: int, layout: str):
    stories = [1] if layout == "1" else list(range(1, n + 1, 3))
    return shear_building([M_FLOOR] * n, [K_STORY] * n, damping=ModalDamping(0.02),
                          dampers=[(s - 1, s) for s in stories])


def best(fn, repeat):
    t = np.inf
    out = None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        t = min(t, time.perf_counter() - t0)
    return t, out


#: Why the suspension row has no peer.
NO_PEER = {
    "rig": "no peer: the rig's lever geometry (4.38-4.51) is the model, a second port of "
           "it only to time it is not reasonable; tests/reference/suspension_rig.py "
           "checks it (scipy)",
}


def _row(name: str, n: int | str, nd: int | str, ns_mr: float, ns_nb: float | None,
         note: str = "") -> dict:
    nb = "" if ns_nb is None else f"{ns_nb:10.0f}"
    ratio = "" if ns_nb is None else f"{ns_nb / ns_mr:9.2f}"
    per = f"{ns_mr / n:13.1f}" if isinstance(n, int) else ""
    print(f"{name:>14}{nd!s:>8}{ns_mr:10.0f}{nb:>10}{ratio:>9}{per:>13}  {note}")
    return {"floors": name, "dampers": nd, "mrctl (ns/step)": f"{ns_mr:.0f}",
            "numba (ns/step)": "" if ns_nb is None else f"{ns_nb:.0f}",
            "ratio (numba/mrctl)": "" if ns_nb is None else f"{ns_nb / ns_mr:.2f}",
            "mrctl ns/step/floor": per.strip(), "note": note}


def other_systems(repeat: int) -> list[dict]:
    """The base-isolated building (with its numba peer), the RTHT loop and the
    suspension rig, as their shipped cases / the report run them."""
    from mrctl.cases import build, load_shipped
    from mrctl.suspension import chirp_speed, preset

    print("other systems of the seed (their own records and steps):")
    rows = []
    # Base-isolated building, passive configuration (the isolator alone).
    a = build(load_shipped("base-isolated-passive-el-centro"))
    s, rec, kw = a.structure, a.excitation, {**a.kwargs, "decimate": 0}
    n, nd = s.n_dof, s.D_s.shape[0]
    minv = np.linalg.inv(np.asarray(s.M))
    iso = a.dampers[0].params
    ag = np.asarray(rec.acc, dtype=float)
    nb_args = (ag, rec.dt, kw["dt"], minv @ s.K, minv @ s.C,
               minv @ np.asarray(s.G_s).reshape(n, nd), np.asarray(s.D_s).reshape(nd, n),
               np.asarray(s.L_s, dtype=float), iso["mu_max"], iso["delta_mu"], iso["nu"],
               iso["Q"], iso["v_s"])

    def mr_iso():
        return mrctl.simulate(s, a.dampers, a.controller, rec, **kw)
    r = mr_iso()
    pd_nb = nbm.simulate_isolated(*nb_args)
    agree = float(np.max(np.abs(pd_nb - r.peaks["drift"])) / np.max(pd_nb))
    if agree > 1e-8:
        raise SystemExit(f"base-isolated: mrctl and numba disagree ({agree:.1e})")
    t_mr = t_nb = np.inf
    for _ in range(repeat):
        t_mr = min(t_mr, best(mr_iso, 1)[0])
        t_nb = min(t_nb, best(lambda: nbm.simulate_isolated(*nb_args), 1)[0])
    rows.append(_row("base-isolated", n, "1 iso", 1e9 * t_mr / r.steps, 1e9 * t_nb / r.steps,
                     f"10 stories + base, friction isolator 4.3, dt 1e-4 s; agree {agree:.0e}"))
    # The 3-story RTHT loop (actuator, bumpless transfer, compensator), passive-on.
    a = build(load_shipped("three-story-passive-on-el-centro-rtht"))
    kw = {**a.kwargs, "decimate": 0, "with_uncontrolled": False}
    rec = a.excitation
    nb_args = (np.asarray(rec.acc, dtype=float), rec.dt, kw["dt"], kw["v_max"], nbm.pack(),
               *nbm.rtht_blocks(), nbm.RTHT_K_T, nbm.RTHT_TAU_T)

    def mr_rtht():
        return mrctl.simulate(a.structure, a.dampers, a.controller, rec, **kw)
    r = mr_rtht()
    pd_nb = nbm.simulate_rtht(*nb_args)
    agree = float(np.max(np.abs(pd_nb - r.peaks["drift"])) / np.max(pd_nb))
    if agree > 1e-8:
        raise SystemExit(f"RTHT: mrctl and numba disagree ({agree:.1e})")
    t_mr = t_nb = np.inf
    for _ in range(repeat):
        t_mr = min(t_mr, best(mr_rtht, 1)[0])
        t_nb = min(t_nb, best(lambda: nbm.simulate_rtht(*nb_args), 1)[0])
    rows.append(_row("3-story RTHT", 3, 1, 1e9 * t_mr / r.steps, 1e9 * t_nb / r.steps,
                     "actuator, bumpless transfer and compensator (4.23-4.35), passive-on; "
                     f"agree {agree:.0e}"))
    # The suspension rig at 0 A under the chirp of Fig. 5.12 (the report's run).
    rig = preset()
    t = np.arange(0.0, 20.0 + 5e-4, 1e-3)
    w = chirp_speed(t, 0.75, 2.0)
    t_mr = min(best(lambda: rig.simulate_wheel(t, w, 0.0), 1)[0] for _ in range(repeat))
    rows.append(_row("suspension rig", "2 levers", 1, 1e9 * t_mr / (t.size - 1), None,
                     NO_PEER["rig"]))
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--seconds", type=float, default=53.76, help="span of the record used")
    ap.add_argument("--no-fragment", action="store_true")
    ap.add_argument("--docs", action="store_true",
                    help="write the docs file (the default; kept for the --docs convention)")
    ap.add_argument("--data", default=os.environ.get("MRCTL_DATA")
                    or str(HERE.parent / ".." / "shared" / "data"),
                    help="the data folder (default $MRCTL_DATA, else ../shared/data)")
    args = ap.parse_args()
    ag = SCALE * np.loadtxt(Path(args.data) / RECORD)
    ag = ag[: int(round(args.seconds / DT_RECORD)) + 1]
    t = DT_RECORD * np.arange(ag.size)
    damper = presets.rd1005()
    p = nbm.pack()
    print(f"passive-on shear buildings, El Centro x {SCALE:g} ({t[-1]:g} s), dt = {DT:g} s; "
          f"best of {args.repeat}; ns per step")
    hdr = (f"{'floors':>6}{'dampers':>8}{'mrctl':>10}{'numba':>10}{'x numba':>9}"
           f"{'mrctl/floor':>13}  {'agree':>7}")
    print(hdr)
    print("-" * len(hdr))
    rows = []
    for n in FLOORS:
        for layout in ("1", "every 3rd story"):
            s = building(n, layout)
            nd = s.D_s.shape[0]
            M = np.asarray(s.M)
            minv = np.linalg.inv(M)
            args_nb = (ag, DT_RECORD, DT, V_ON, p, minv @ s.K, minv @ s.C,
                       minv @ np.asarray(s.G_s).reshape(n, nd),
                       np.asarray(s.D_s).reshape(nd, n), S_L, S_F)
            nbm.simulate_general(ag[:3], *args_nb[1:])  # compile (once per signature)

            def mr():
                return mrctl.simulate(s, [damper] * nd, "passive-on", (t, ag), dt=DT,
                                      v_max=V_ON, s_l=S_L, s_f=S_F, decimate=0,
                                      with_uncontrolled=False)
            r = mr()
            steps = r.steps
            pd_nb = nbm.simulate_general(*args_nb)
            agree = float(np.max(np.abs(pd_nb - r.peaks["drift"])) / np.max(pd_nb))
            if agree > 1e-8:
                raise SystemExit(f"{n} floors: mrctl and numba disagree ({agree:.1e})")
            t_mr = t_nb = np.inf
            for _ in range(args.repeat):  # interleaved
                t_mr = min(t_mr, best(mr, 1)[0])
                t_nb = min(t_nb, best(lambda: nbm.simulate_general(*args_nb), 1)[0])
            ns_mr, ns_nb = 1e9 * t_mr / steps, 1e9 * t_nb / steps
            print(f"{n:6d}{nd:8d}{ns_mr:10.0f}{ns_nb:10.0f}{ns_nb / ns_mr:9.2f}"
                  f"{ns_mr / n:13.1f}  {agree:7.0e}")
            rows.append({"floors": n, "dampers": nd, "mrctl (ns/step)": f"{ns_mr:.0f}",
                         "numba (ns/step)": f"{ns_nb:.0f}",
                         "ratio (numba/mrctl)": f"{ns_nb / ns_mr:.2f}",
                         "mrctl ns/step/floor": f"{ns_mr / n:.1f}"})
    rows += other_systems(args.repeat)
    if not args.no_fragment:
        from benchmarks_page import write_fragment

        path = write_fragment(
            "scaling", "Cost per step against the number of floors and dampers", rows,
            columns=[*rows[0], "note"],
            note=("benches/bench_scaling.py: passive-on shear buildings with RD-1005 "
                  "dampers, El Centro x 0.4, dt 5e-4 s, indices only; numba is the same "
                  "equations with dense matrices; then the base-isolated building and the "
                  "RTHT loop (numba peers of the same equations) and the suspension rig "
                  "(mrctl alone: the note says why), each as its shipped case or the "
                  f"report runs it; load average {os.getloadavg()[0]:.1f}."),
            machine=f"{os.cpu_count()} cores",
            date=datetime.now(timezone.utc).strftime("%Y-%m-%d"))
        print(f"wrote {path.relative_to(HERE.parent)}")


if __name__ == "__main__":
    main()
