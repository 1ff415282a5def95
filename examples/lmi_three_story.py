"""Mixed H2/Hinf static output feedback for the seed's 3-story building (7.30).

Designs the gain of 7.28 from the LMIs 7.22 and 7.27 (``mode="mixed"``) and from 7.22
alone (``mode="hinf"``), prints each design's verification figures, and sets the
seed's 7.31 (``gamma = 131``, ``K = [493.90, -4.20, -95.95]``) beside them: its
closed loop, and the static-gain bound ``||Lambda_2 L_s|| = 1128`` that no static gain
can beat (docs/seed-readings.md #12). Run: ``python examples/lmi_three_story.py``.
"""

from __future__ import annotations

import numpy as np

from mrctl.lmi import gain_signals, hinf_norm, mixed_h2_hinf_sof, presets
from mrctl.lmi.verify import closed_loop


def main() -> None:
    prob = presets.three_story_problem()
    p = prob.plant
    sig = gain_signals()
    print("u = K y_o: y_o =", ", ".join(sig["inputs"]), "->", sig["output"])
    print(f"open loop: ||T_yc,ag||_inf = {hinf_norm(p.A, p.B2, p.C1, p.D12)[0]:.4g}")
    for mode in ("mixed", "hinf"):
        d = mixed_h2_hinf_sof(*prob.matrices(), mode=mode, x0=prob.x0)
        v = d.verification
        print(f"\n[{mode}] K = {np.array2string(d.K.ravel(), precision=1)} (N per m/s^2)")
        print(f"  gamma (verified LMI bound) = {d.gamma:.4g}, {100 * d.backoff:.2f} % above "
              f"the solver's optimum {d.optimum_gamma:.4g} ({d.optimum_status}), which did "
              "not verify" if d.backoff > 0 else
              f"  gamma = {d.gamma:.4g} (solver optimum, verified)")
        print(f"  closed loop: Hinf = {v.hinf_norm:.4g} at {v.hinf_peak_rad_s:.3f} rad/s, "
              f"max Re(eig) = {v.closed_loop_max_real:.3g}")
        print(f"  LMI 7.22 max eig (relative) = {v.lmi_hinf_max_eig:.2e}"
              + (f", 7.27: {v.lmi_h2_max_eig:.2e}" if v.lmi_h2_max_eig is not None else ""))
        if d.J0 is not None:
            print(f"  J0 = x0^T X1^-1 x0 = {d.J0:.4g} >= J_H2 = {v.h2_cost:.4g} "
                  f"(x0 of 7.3 in m, m/s)")
    Acl, B, C, D, _ = closed_loop(p, presets.SEED_K)
    print(f"\nseed 7.31: K = {presets.SEED_K.ravel()}, printed bound gamma = "
          f"{presets.SEED_GAMMA:g} (not attainable): its closed loop has Hinf = "
          f"{hinf_norm(Acl, B, C, D)[0]:.4g}; every stabilizing static gain has |T(0)| = "
          f"{np.linalg.norm(np.diag(presets.LAMBDA_2)):.0f}")


if __name__ == "__main__":
    main()
