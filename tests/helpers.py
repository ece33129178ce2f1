"""Shared test helpers. The claims' runs and measures live in :mod:`bioloco_gym.claims`, the gait criteria in
:mod:`bioloco_gym.analysis.criteria`, where scripts and users find them too."""

from __future__ import annotations

import ast
import math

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
