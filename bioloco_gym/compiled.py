"""Optional numba compilation (the ``fast`` extra, ``pip install "bioloco_gym[fast]"``), in one place.

Two per-tick paths of the pneumatic quadruped are compiled where numba is installed: its two-level CPG step
(:mod:`bioloco_gym.neural.two_level_kernel`) and its muscles' valve, pressure and force update
(:func:`bioloco_gym.envs.pneumatics.muscle_tick`). Without numba, :func:`compiled` and :func:`jitable` return the
function unchanged and the same source runs as NumPy code.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, TypeVar, cast

try:
    import numba
    from numba.extending import register_jitable

    #: Whether numba is installed.
    AVAILABLE = True
except ImportError:  # the optional "fast" extra is not installed
    AVAILABLE = False

F = TypeVar("F", bound=Callable[..., Any])


def compiled(function: F) -> F:
    """``numba.njit(nogil=True)`` where numba is installed (else ``function`` itself), cached on disk if it can be.

    numba caches next to the source file, in the user's cache folder or in ``NUMBA_CACHE_DIR``; in a read-only
    install without any of them it refuses ``cache=True`` at import (RuntimeError, numba issue 5566), so the function
    is then compiled afresh in each process instead (about a second).
    """
    if not AVAILABLE:
        return function
    try:
        dispatcher = numba.njit(cache=True, nogil=True)(function)
    except RuntimeError:
        dispatcher = numba.njit(nogil=True)(function)
    return cast(F, dispatcher)


def jitable(function: F) -> F:
    """``function`` as plain Python when called from Python, compiled inline into a :func:`compiled` caller.

    ``numba.extending.register_jitable``: one source for both, the formulas written once.
    """
    return cast(F, register_jitable(function)) if AVAILABLE else function
