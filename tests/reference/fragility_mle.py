"""Lognormal fragility by maximum likelihood, plain scipy, written from Baker (2015),
Earthq. Spectra 31(1), 579-599, eq. 11, in the probit form

    P(y = 1 | x) = Phi(c0 + c1 ln x),   theta = exp(-c0 / c1),   beta = 1 / c1,

maximized by Nelder-Mead on (c0, c1) (a different parametrization and optimizer from
mrctl's L-BFGS-B on (ln theta, ln beta) with gradients).
"""

from __future__ import annotations

import numpy as np
from scipy import optimize, stats


def fit(levels, exceeded):
    x = np.log(np.asarray(levels, float))
    y = np.asarray(exceeded, bool)

    def nll(c):
        z = c[0] + c[1] * x
        return -np.sum(np.where(y, stats.norm.logcdf(z), stats.norm.logsf(z)))

    c1 = 1 / 0.5
    c0 = -c1 * np.median(x)
    r = optimize.minimize(nll, [c0, c1], method="Nelder-Mead",
                          options={"xatol": 1e-10, "fatol": 1e-12, "maxiter": 20000,
                                   "maxfev": 40000})
    c0, c1 = r.x
    return float(np.exp(-c0 / c1)), float(1 / c1)
