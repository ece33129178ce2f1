"""Shared test helpers. The claims' runs and measures live in :mod:`bioloco_gym.claims`, the gait criteria in
:mod:`bioloco_gym.analysis.criteria`, where scripts and users find them too."""

from __future__ import annotations

import ast
import math
import os
import subprocess
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np


def keywords_of(env_id: str) -> list[str]:
    """The keywords ``gym.make(env_id, ...)`` accepts, as its error for an unknown one lists them."""
    try:
        gym.make(env_id, no_such_keyword=1)
    except ValueError as err:
        return ast.literal_eval(str(err).split("valid: ")[1])
    raise AssertionError(f"{env_id} accepted an unknown keyword")


def compiled_code_matches_numpy_bit_for_bit() -> bool:
    """Whether numba-compiled code can give NumPy's numbers bit for bit here: NumPy's exp and cosh are the C library's
    (they are not where NumPy uses its AVX-512 loops) and numba calls the C library too (not Intel's SVML)."""
    import numba

    x = np.random.default_rng(0).uniform(-40.0, 40.0, 20_000)
    libm = np.array([[math.exp(a), math.cosh(a)] for a in x])
    return np.array_equal(np.stack([np.exp(x), np.cosh(x)], axis=1), libm) and not numba.config.USING_SVML


def numpy_avx512_levels() -> list[str]:
    """The AVX-512 levels NumPy dispatches its loops to on this CPU, named as ``NPY_DISABLE_CPU_FEATURES`` takes them
    (empty on a CPU without AVX-512)."""
    try:
        from numpy._core import _multiarray_umath as umath  # NumPy 2
    except ImportError:  # NumPy 1
        from numpy.core import _multiarray_umath as umath  # type: ignore[no-redef]
    found = umath.__cpu_features__
    return [f for f in umath.__cpu_dispatch__ if (f.startswith("AVX512") or f == "X86_V4") and found.get(f)]


def passes_without_numpy_avx512(test_id: str) -> None:
    """Run one test (``path::name``) in a fresh interpreter whose NumPy leaves out its AVX-512 loops, and require it
    to pass there, not skip: on an AVX-512 CPU, a claim that holds where NumPy's ``exp`` is the C library's."""
    env = {**os.environ, "NPY_DISABLE_CPU_FEATURES": " ".join(numpy_avx512_levels())}
    command = [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-p", "no:xdist", test_id]
    result = subprocess.run(
        command, env=env, cwd=Path(__file__).parents[1], capture_output=True, text=True, timeout=600, check=False
    )
    assert result.returncode == 0 and "1 passed" in result.stdout, result.stdout[-4000:] + result.stderr[-2000:]
