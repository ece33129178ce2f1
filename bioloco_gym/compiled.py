"""Optional numba compilation (the ``fast`` extra, ``pip install "bioloco_gym[fast]"``), in one place.

Three per-tick paths are compiled where numba is installed: the pneumatic quadruped's two-level CPG step
(:mod:`bioloco_gym.neural.two_level_kernel`) and its muscles' valve, pressure and force update
(:func:`bioloco_gym.envs.pneumatics.muscle_tick`), and the ML-CPG quadruped's Euler loop
(:mod:`bioloco_gym.neural.mlcpg_kernel`). Without numba, :func:`compiled` and :func:`jitable` return the function
unchanged and the same source runs as NumPy code. A network with a compiled step takes a ``backend`` out of
:data:`STEP_BACKENDS`, resolved by :func:`use_compiled`.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, TypeVar, cast

from bioloco_gym.validation import require_choice

try:
    import numba
    from numba.extending import register_jitable

    #: Whether numba is installed.
    AVAILABLE = True
except ImportError:  # the optional "fast" extra is not installed
    AVAILABLE = False

F = TypeVar("F", bound=Callable[..., Any])

#: How a network with a compiled step steps: ``"auto"`` (compiled where numba is installed, else NumPy),
#: ``"numpy"``, ``"numba"``.
STEP_BACKENDS = ("auto", "numpy", "numba")


def use_compiled(backend: str, available: bool | None = None) -> bool:
    """Whether a network asked for ``backend`` (a key of :data:`STEP_BACKENDS`) steps through its compiled step.

    Args:
        backend: What the caller asked for.
        available: Whether the compiled step exists (default :data:`AVAILABLE`; a kernel module passes its own).

    Raises:
        ValueError: on an unknown backend, or ``"numba"`` where numba is not installed.
    """
    require_choice("backend", backend, STEP_BACKENDS)
    available = AVAILABLE if available is None else available
    if backend == "numba" and not available:
        raise ValueError('backend="numba" needs numba: pip install "bioloco_gym[fast]" (or backend="numpy")')
    return backend == "numba" or (backend == "auto" and available)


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
