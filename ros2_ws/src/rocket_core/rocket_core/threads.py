"""The twin's arithmetic on one BLAS thread.

Its matrices are small (the navigation filter's 24 x 24 at most), where a BLAS's threads cost more than
they give, and six node processes already share the cores. And a multi-threaded BLAS (numpy's OpenBLAS
takes one thread per core) rounds differently from a single-threaded one: a flight in a process with two
BLAS threads differs in the last bits from the same flight on one (tried: the navigation, magnetometer
and ground-truth messages of a dataset flight differed between a Dask worker and the main process).
Pinned to one thread, a flight gives the same bytes in the graph's nodes, in process and on any worker.
"""
from __future__ import annotations

_pinned = False


def pin_blas_threads():
    """Limit every BLAS this process has loaded (and will use) to one thread; idempotent."""
    global _pinned
    if _pinned:
        return
    import numpy  # noqa: F401 - loads numpy's BLAS, so that the limit reaches it
    from threadpoolctl import threadpool_limits
    threadpool_limits(limits=1, user_api="blas")
    _pinned = True
