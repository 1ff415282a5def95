"""QFT design for the 3-story building (seed 6.3): templates, bounds, the seed's 6.29,
automatic loop shaping, validation, Nichols chart and the discretized controller.

Run: ``python examples/qft_three_story.py [--out nichols.png] [--maxiter 60]``.
"""

from __future__ import annotations

import argparse

import numpy as np

from mrctl import qft
from mrctl.qft import presets


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", default=None, help="save the Nichols chart here (PNG)")
    ap.add_argument("--maxiter", type=int, default=60)
    args = ap.parse_args()

    d = presets.design("three-story-g1")  # plant 6.26, W_s1 = 2, W_s3 = 3e-2, 6.29
    tpl = qft.templates(d.plant, d.omegas)
    print(f"plant {d.plant.name}: {len(d.plant)} plants; design frequencies "
          f"{np.round(d.omegas / (2 * np.pi), 2)} Hz")
    for t in tpl:
        print(f"  template at {t.omega:6.2f} rad/s: gain spread {t.spread_db():.2f} dB")

    # 1. The seed's specs as printed.
    printed = [qft.combine([qft.bounds(t, spec=s) for s in d.specs]) for t in tpl]
    res = d.check()
    for name, r in res.items():
        print(f"6.29 {name:18s}: worst / bound = {np.round(r.ratio, 3)} -> "
              f"{'met' if r.ok else 'FAILS'}")
    st = qft.closed_loop_stability(d.loop_controller, d.plant)
    print(f"6.29 linear closed loop: {len(st.unstable)} of {len(d.plant)} plants unstable "
          f"(largest real part {st.max_real.max():.2f} 1/s)")
    r0 = qft.auto_shape(printed, d.plant, real_zeros=1, real_poles=1, maxiter=5, popsize=5)
    print(f"printed specs, automatic shaping: trivial = {r0.trivial} (W_s3 inactive), "
          f"DC gain {r0.controller.dc_gain():.3g}")

    # 2. The attenuation 6.29 would give, as the disturbance spec.
    P = d.plant.freqresp(d.omegas)
    att = np.abs(P / (1 + d.loop_controller.freqresp(d.omegas) * P)).max(axis=0)
    W3 = dict(zip(d.omegas, att))
    spec3 = qft.InputDisturbance(lambda w: W3[w])
    bl = [qft.combine([qft.bounds(t, spec="stability", W=2.0), qft.bounds(t, spec=spec3)])
          for t in tpl]
    # W_s1 also between and above the natural frequencies (the seed checks only these three;
    # without it L_0 may pass close to -1 at the resonance or above): a dense validation.
    dense = np.logspace(-1, 3, 400)
    r = qft.auto_shape(bl, d.plant, real_zeros=3, real_poles=3, maxiter=args.maxiter,
                       omega_range=(0.1, 3000.0), validate_specs=[qft.RobustStability(2.0)],
                       validate_omegas=dense)
    G = r.controller
    g129 = d.loop_controller
    print(f"automatic 3-zero/3-pole design: margins {np.round(r.check.margin_db, 3)} dB, "
          f"stable over the set: {r.stability.stable}")
    print(f"  zeros {np.round(np.sort(G.zeros().real), 2)}, "
          f"poles {np.round(np.sort(G.poles().real), 2)}")
    print(f"  DC gain {G.dc_gain():.4g} N/m (6.29: {g129.dc_gain():.4g})")
    print(f"  HF gain (asymptotic) {G.hf_gain():.4g} N/m (6.29: {g129.hf_gain():.4g}); "
          f"|G(j{r.omega_hf:.0f})| = {abs(G.freqresp(r.omega_hf)):.4g} "
          f"(6.29: {abs(g129.freqresp(r.omega_hf)):.4g})")
    val = qft.validate(G, d.plant, [qft.RobustStability(2.0), spec3], d.omegas)
    for name, v in val.items():
        print(f"  {name:18s}: worst / bound = {np.round(v.ratio, 3)}")
    dense = np.logspace(-1, 3, 4000)
    T = qft.validate(G, d.plant, [qft.RobustStability(2.0)], dense)["robust stability"]
    i = int(np.argmax(T.worst))
    print(f"  dense grid 0.1-1000 rad/s: worst |T| = {T.worst[i]:.3f} at {dense[i]:.1f} rad/s "
          f"(W_s1 = 2)")

    Ad, Bd, Cd, Dd = G.discretize(5e-4, "tustin")
    rho = max(abs(np.linalg.eigvals(Ad)))
    print(f"Tustin at 5e-4 s: A_d {Ad.shape}, spectral radius {rho:.6f}")
    if args.out:
        qft.nichols_plot(bl, G, d.plant, omega=np.logspace(-0.5, 3, 2000), path=args.out,
                         gain_limits_db=(-30, 60))
        print(f"Nichols chart written to {args.out}")


if __name__ == "__main__":
    main()
