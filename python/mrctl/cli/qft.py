"""``mrctl qft``: the seed's QFT designs (ch. 6) checked against their bounds, with a
Nichols chart (`mrctl.qft`)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import click
import numpy as np

from ._common import RuntimeFailure, one_line, user_errors

__all__ = ["qft"]


def _floats(a) -> list[float]:
    """A float list for JSON (every entry finite)."""
    return [float(x) for x in np.asarray(a, float)]


def _margins(a) -> list[float | str]:
    """Margins for JSON: a number (dB), or ``"free"`` where no bound lies at L0's phase
    (the text output's word), never null."""
    return [float(x) if np.isfinite(x) else FREE for x in np.asarray(a, float)]


#: The margin's value where no bound lies at L0's phase.
FREE = "free"


def _names() -> list[str]:
    from ..qft import presets

    return sorted(presets.PRESETS)


@click.group()
def qft() -> None:
    """Quantitative feedback theory (seed chapter 6): the seed's designs against bounds.

    A design is the seed's controller G with its uncertain plant set and specs: robust
    stability |L/(1+L)| <= W_s1 and input disturbance |P/(1+L)| <= W_s3 at the design
    frequencies (the structure's natural frequencies). See mrctl.qft for building your own.
    """


@qft.command("list")
@click.option("--json", "as_json", is_flag=True, help="Print a JSON array on stdout.")
def list_(as_json: bool) -> None:
    """List the seed's QFT designs: name, equation, design frequencies (Hz), specs."""
    from ..qft import presets

    rows = []
    for name in _names():
        d = presets.design(name)
        rows.append({"name": name, "equation": d.equation, "plants": len(d.plant),
                     "frequencies_hz": (d.omegas / (2 * np.pi)).round(4).tolist(),
                     "specs": [repr(s) for s in d.specs]})
    if as_json:
        click.echo(json.dumps(rows))
        return
    for r in rows:
        hz = ", ".join(f"{f:g}" for f in r["frequencies_hz"])
        click.echo(f"{r['name']:<16} {r['equation']:<6} {r['plants']:>4} plants  at {hz} Hz")


@qft.command("check")
@click.argument("name", type=click.Choice(_names()), metavar="NAME")
@click.option("--positive-z0", is_flag=True,
              help="Keep only z_0 > 0 in plant sets that carry z_0 (the seed's sets hold "
                   "both signs).")
@click.option("--plot", "plot_path", type=click.Path(dir_okay=False, path_type=Path),
              default=None, metavar="PNG", help="Write the Nichols chart of the bounds and "
                                                "the nominal loop L0 = G P0 to this file.")
@click.option("--json", "as_json", is_flag=True,
              help="Print one JSON object: per design frequency L0's gain (dB), phase "
                   "(deg) and margin to the bounds (dB, negative inside; the string "
                   "\"free\" where no bound lies at L0's phase, and \"bound_at_L0\" "
                   "false there), each spec's worst ratio |closed loop| / W and whether it "
                   "is met, and the linear closed loop's stability over the plant grid "
                   "and over the parameter intervals (edge theorem).")
def check(name: str, positive_z0: bool, plot_path: Path | None, as_json: bool) -> None:
    """Check the seed's QFT design NAME (see 'mrctl qft list') against its bounds.

    \b
    Example (the seed's 3-story clipped design 6.29):
      mrctl qft check three-story-g1 --plot g1.png
    """
    from .. import qft as _qft
    from ..qft import presets

    with user_errors():
        d = presets.design(name, z0_signs=(1,) if positive_z0 else (-1, 1))
        tpl = _qft.templates(d.plant, d.omegas)
        bl = [_qft.combine([_qft.bounds(t, spec=s) for s in d.specs]) for t in tpl]
        loop = _qft.check_loop(d.loop_controller, bl)
        specs = d.check()
        stab = _qft.closed_loop_stability(d.loop_controller, d.plant)
        edge = _qft.robust_stability(d.loop_controller, d.plant)
    out: dict[str, Any] = {
        "name": name, "equation": d.equation, "plants": len(d.plant),
        "frequencies_hz": (d.omegas / (2 * np.pi)).tolist(),
        "L0_gain_db": _floats(loop.gain_db),
        "L0_phase_deg": _floats(loop.phase_deg),
        "margin_db": _margins(loop.margin_db),
        "bound_at_L0": [bool(np.isfinite(m)) for m in loop.margin_db],
        "specs": {k: {"met": bool(r.ok), "worst_ratio": float(np.max(r.ratio)),
                      "ratio": _floats(r.ratio)}
                  for k, r in specs.items()},
        "unstable_plants": len(stab.unstable), "stable": len(stab.unstable) == 0,
        "intervals": {"method": edge.method, "stable": edge.stable, "edges": edge.edges,
                      "unstable_edges": len(edge.unstable)}}
    if plot_path is not None:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.figure import Figure

        try:
            ax = _qft.nichols_plot(bl, d.loop_controller, d.plant, gain_limits_db=(-60.0, 80.0))
            ax.set_title(f"{name} ({d.equation}): QFT bounds and L0")
            fig = ax.figure if isinstance(ax.figure, Figure) else ax.figure.figure
            fig.savefig(plot_path, dpi=110)
            plt.close(fig)
        except OSError as e:
            raise RuntimeFailure(f"cannot write --plot {plot_path}: {one_line(e)}") from None
        out["plot"] = str(plot_path)
    if as_json:
        click.echo(json.dumps(out, allow_nan=False))
        return
    click.echo(f"{name} ({d.equation}), {len(d.plant)} plants")
    click.echo(f"{'f (Hz)':>8} {'L0 dB':>8} {'phase':>8} {'margin dB':>10}")
    for f, g, p, m in zip(out["frequencies_hz"], out["L0_gain_db"], out["L0_phase_deg"],
                          out["margin_db"]):
        margin = FREE if m == FREE else f"{m:.2f}"  # no bound at L0's phase
        click.echo(f"{f:8.3f} {g:8.2f} {p:8.1f} {margin:>10}")
    for k, r in out["specs"].items():
        click.echo(f"{k}: {'met' if r['met'] else 'FAILS'} (worst |closed loop|/W "
                   f"{r['worst_ratio']:.3f})")
    click.echo("linear closed loop: " + ("stable over the plant set" if out["stable"] else
                                          f"unstable for {out['unstable_plants']} plants"))
    iv = out["intervals"]
    click.echo(f"over the parameter intervals ({iv['method']}, {iv['edges']} edges): "
               + ("stable" if iv["stable"] else f"unstable on {iv['unstable_edges']} edges"))
