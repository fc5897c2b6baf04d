"""numba's ``njit`` when numba is installed; otherwise the plain Python function, with a warning.

The hot kernels (plant integration) are written as scalar loops over a leading batch axis so
the same definition runs jitted for one vehicle or a thousand. Without numba they still run,
exactly, about two orders of magnitude slower.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable

try:
    from numba import njit as _njit

    HAVE_NUMBA = True
except ImportError:  # pragma: no cover - numba is a declared dependency
    HAVE_NUMBA = False


_warned = False


def njit(fn: Callable) -> Callable:
    """Compile ``fn`` with numba (cached on disk, no fast-math: IEEE results), or return it as is."""
    global _warned
    if HAVE_NUMBA:
        return _njit(cache=True, fastmath=False, nogil=True)(fn)
    if not _warned:
        warnings.warn("numba is not installed: the plant and the laws run as plain Python, about 100x slower (pip install numba)", RuntimeWarning, stacklevel=2)
        _warned = True
    fn.py_func = fn
    return fn
