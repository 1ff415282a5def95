"""Same inputs, same bits: serially, repeatedly and from several threads at once
(the core releases the GIL, so the threads really run in parallel)."""

from concurrent.futures import ThreadPoolExecutor

import numpy as np
from reference.common import random_histories

from mrctl.dampers import presets


def _all_models():
    return [factory() for factory in presets.PRESETS.values()]


def test_bitwise_repeatable_and_thread_safe():
    t, x, xdot, v = random_histories(seed=3, duration=1.0)
    for model in _all_models():
        cmd = v / 5.0 if model.command == "current" else v
        method = "rosenbrock" if type(model).__name__ == "Gavin" else "rk4"
        first = model.simulate(t, x, xdot, cmd, method=method)
        with ThreadPoolExecutor(max_workers=4) as pool:
            runs = list(pool.map(lambda _: model.simulate(t, x, xdot, cmd, method=method),
                                 range(8)))
        for r in runs:
            assert np.array_equal(r.view(np.uint64), first.view(np.uint64)), type(model)
