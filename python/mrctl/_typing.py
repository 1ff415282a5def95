"""Type aliases of the package's annotations (arrays of float64, of complex128)."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

__all__ = ["FloatArray", "ComplexArray"]

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]
