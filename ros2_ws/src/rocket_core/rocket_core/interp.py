"""Piecewise-linear tables on increasing axes: the lookups every model shares (kernels).

Written for both tuples (plain Python, one flight) and arrays (compiled, the batch
runner): see rocket_core.jit. ``search`` is ``bisect.bisect_right(xs, x) - 1``.
"""
from __future__ import annotations

from .jit import kernel


@kernel
def search(xs, x) -> int:
    """Index i of the last axis value <= x (bisect_right - 1; -1 when x < xs[0])."""
    lo, hi = 0, len(xs)
    while lo < hi:
        mid = (lo + hi) // 2
        if x < xs[mid]:
            hi = mid
        else:
            lo = mid + 1
    return lo - 1


@kernel
def interp_or_zero(xs, ys, x) -> float:
    """Linear interpolation on increasing xs; 0 outside [xs[0], xs[-1]] (a thrust curve)."""
    n = len(xs)
    if x < xs[0] or x > xs[n - 1]:
        return 0.0
    i = search(xs, x)
    if i >= n - 1:
        return ys[n - 1]
    x0, x1 = xs[i], xs[i + 1]
    return ys[i] + (ys[i + 1] - ys[i]) * (x - x0) / (x1 - x0)


@kernel
def interp_hold(xs, ys, x) -> float:
    """Linear interpolation on increasing xs, held at the end values outside the axis."""
    n = len(xs)
    if x <= xs[0]:
        return ys[0]
    if x >= xs[n - 1]:
        return ys[n - 1]
    return interp_or_zero(xs, ys, x)


@kernel
def bracket(axis, x):
    """(i, f, clamped): interval index and fraction of x on an increasing axis, clamped at its ends."""
    return bracket_in(axis, 0, len(axis), x)


@kernel
def search_in(v, off, n, x) -> int:
    """``search`` on the axis v[off:off + n] without slicing it (index relative to off)."""
    lo, hi = 0, n
    while lo < hi:
        mid = (lo + hi) // 2
        if x < v[off + mid]:
            hi = mid
        else:
            lo = mid + 1
    return lo - 1


@kernel
def bracket_in(v, off, n, x):
    """``bracket`` on the axis v[off:off + n] without slicing it (NaN: the first interval, so that compiled
    code never indexes past the axis)."""
    if not x > v[off]:
        return 0, 0.0, x < v[off]
    if x >= v[off + n - 1]:
        return n - 2, 1.0, x > v[off + n - 1]
    i = search_in(v, off, n, x)
    return i, (x - v[off + i]) / (v[off + i + 1] - v[off + i]), False
