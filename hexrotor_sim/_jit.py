"""numba's ``njit`` when numba is installed; otherwise the plain Python function, with a warning.

The hot kernels (plant integration) are written as scalar loops over a leading batch axis so
the same definition runs jitted for one vehicle or a thousand. Without numba they still run,
exactly, about two orders of magnitude slower.
"""

from __future__ import annotations

import hashlib
import warnings
from collections.abc import Callable, Iterable
from pathlib import Path
from types import ModuleType

try:
    from numba import njit as _njit

    HAVE_NUMBA = True
except ImportError:  # pragma: no cover - numba is a declared dependency
    HAVE_NUMBA = False


_warned = False


def njit(fn: Callable | None = None, *, inline: bool = False) -> Callable:
    """Compile ``fn`` with numba (cached on disk, no fast-math: IEEE results), or return it as is.

    ``@njit(inline=True)``: numba inlines it into every kernel that calls it (a phase of a
    kernel that is called on its own too, at no cost of a call inside the kernel).
    """
    global _warned
    if fn is None:
        return lambda f: njit(f, inline=inline)
    if HAVE_NUMBA:
        return _njit(cache=True, fastmath=False, nogil=True, inline="always" if inline else "never")(fn)
    if not _warned:
        warnings.warn("numba is not installed: the plant and the laws run as plain Python, about 100x slower (pip install numba)", RuntimeWarning, stacklevel=2)
        _warned = True
    fn.py_func = fn
    return fn


def cache_depends_on(kernels: Iterable[Callable], modules: Iterable[ModuleType]) -> None:
    """Key the disk cache of ``kernels`` on the source of ``modules`` too.

    numba keys a cached kernel on its own source file only, but the kernels it calls from
    other files are compiled into it: after an edit there, it would load a stale version
    (numba's tracker, github.com/numba/numba/issues/6845). A kernel that calls across files (the compiled closed loop) names the
    modules it calls into here; their source joins its stamp, so an edit recompiles it.
    """
    if not HAVE_NUMBA:
        return
    digest = hashlib.sha256(b"".join(Path(m.__file__).read_bytes() for m in modules)).hexdigest()
    for k in kernels:
        index = getattr(getattr(k, "_cache", None), "_cache_file", None)  # numba's IndexDataCacheFile
        if index is None or not hasattr(index, "_source_stamp"):  # another numba: its cache keyed as numba does, with a warning
            warnings.warn(f"cannot key the disk cache of {k} on its dependencies: after an edit to them, clear __pycache__", RuntimeWarning, stacklevel=2)
            continue
        index._source_stamp = (index._source_stamp, digest)
