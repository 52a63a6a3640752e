"""One source, two ways to run it: plain Python for one flight, compiled for a batch.

The physics that the node graph, the in-process runner and the batch (Monte Carlo)
runner share is written once, as free functions in the subset of Python that numba
compiles (floats, tuples, flat arrays or sequences, ``math``; no objects). They are
marked ``@kernel`` and stay ordinary Python functions: the nodes and the in-process
runner call them as they are (for one flight on 3-vectors plain Python beats numpy's
per-call overhead, and a node starts without compiling anything).

``compiled(fn)`` returns the numba version of a kernel. The function's own code object is
reused with a globals mapping in which every kernel it calls is replaced by that
kernel's compiled version, recursively, so no second copy of any model exists. Compiled
code is cached on disk (``numba`` ``cache=True``) in a folder named by a hash of every
kernel's source file, so editing any of them (not only the file that defines the entry
point, which is all that numba's own cache checks) recompiles.
"""
from __future__ import annotations

import hashlib
import os
import sys
import types
from pathlib import Path

_KERNELS: dict = {}
_COMPILED: dict = {}


def kernel(fn):
    """Mark a function as shared physics that ``compiled`` may compile (returns it unchanged)."""
    fn.__rocket_kernel__ = True
    _KERNELS[f"{fn.__module__}.{fn.__qualname__}"] = fn
    return fn


def is_kernel(obj) -> bool:
    return callable(obj) and getattr(obj, "__rocket_kernel__", False)


def kernel_sources() -> list:
    """Source files of every registered kernel (their hash names the cache folder)."""
    return sorted({sys.modules[f.__module__].__file__ for f in _KERNELS.values()})


def cache_dir(extra_files=()) -> Path:
    """The on-disk cache folder for the current kernel sources (and any extra files)."""
    h = hashlib.sha256()
    for f in list(kernel_sources()) + [str(p) for p in extra_files]:
        h.update(Path(f).read_bytes())
    base = Path(os.environ.get("ROCKET_TWIN_CACHE", Path.home() / ".cache" / "rocket_twin"))
    return base / "numba" / h.hexdigest()[:16]


def _configure_cache(extra_files=()):
    import numba
    d = cache_dir(extra_files)
    d.mkdir(parents=True, exist_ok=True)
    numba.config.CACHE_DIR = str(d)


def compiled(fn, extra_files=()):
    """numba ``njit(cache=True, nogil=True)`` of a kernel, with every kernel it calls compiled alike (nogil:
    threads fly flights in parallel in one process)."""
    import numba
    key = id(fn)
    if key in _COMPILED:
        return _COMPILED[key]
    if not _COMPILED:
        _configure_cache(extra_files)
    g = dict(fn.__globals__)
    for name in fn.__code__.co_names:
        v = g.get(name)
        if is_kernel(v):
            g[name] = compiled(v)
    twin = types.FunctionType(fn.__code__, g, fn.__name__, fn.__defaults__, fn.__closure__)
    twin.__qualname__, twin.__module__, twin.__doc__ = fn.__qualname__, fn.__module__, fn.__doc__
    out = numba.njit(cache=True, fastmath=False, nogil=True)(twin)
    _COMPILED[key] = out
    return out
