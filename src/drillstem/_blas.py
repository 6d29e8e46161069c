"""BLAS threads pinned to one, so that a result does not depend on where it is computed.

Multi-threaded BLAS splits a product differently with the thread count, so the last bits of
an eigenvalue change between a serial run (all cores) and a Dask worker (one thread, Dask's
default). Sweeps pin every loaded OpenBLAS (numpy's and scipy's wheels each bundle one) to one
thread through its C interface, as threadpoolctl does. Where no OpenBLAS is found (another BLAS,
no ``/proc``), nothing is changed and the environment variables stay the only control.
"""

from __future__ import annotations

import ctypes
from collections.abc import Iterator
from contextlib import contextmanager

_PREFIXES = ("openblas", "scipy_openblas")
_SUFFIXES = ("", "64_", "_64_")


def _openblas_libraries() -> list[ctypes.CDLL]:
    try:
        with open("/proc/self/maps", encoding="utf-8", errors="replace") as maps:
            lines = maps.read().splitlines()
    except OSError:
        return []
    paths = sorted({line.split()[-1] for line in lines if "openblas" in line.lower()})
    libraries = []
    for path in paths:
        if ".so" not in path:
            continue
        try:
            libraries.append(ctypes.CDLL(path))
        except OSError:
            continue
    return libraries


def _function(library: ctypes.CDLL, verb: str):
    for prefix in _PREFIXES:
        for suffix in _SUFFIXES:
            function = getattr(library, f"{prefix}_{verb}_num_threads{suffix}", None)
            if function is not None:
                return function
    return None


def set_blas_threads(count: int) -> list[tuple[ctypes.CDLL, int]]:
    """Set every loaded OpenBLAS to ``count`` threads; returns the previous counts."""
    previous = []
    for library in _openblas_libraries():
        getter, setter = _function(library, "get"), _function(library, "set")
        if getter is None or setter is None:
            continue
        previous.append((library, int(getter())))
        setter(int(count))
    return previous


@contextmanager
def single_threaded_blas() -> Iterator[None]:
    """Run the block with one BLAS thread, then restore the previous counts."""
    previous = set_blas_threads(1)
    try:
        yield
    finally:
        for library, count in previous:
            setter = _function(library, "set")
            if setter is not None:
                setter(count)
