"""Shared test helpers. The claims' runs and measures live in :mod:`bioloco_gym.claims`, the gait criteria in
:mod:`bioloco_gym.analysis.criteria`, where scripts and users find them too."""

from __future__ import annotations

import ast

import gymnasium as gym


def keywords_of(env_id: str) -> list[str]:
    """The keywords ``gym.make(env_id, ...)`` accepts, as its error for an unknown one lists them."""
    try:
        gym.make(env_id, no_such_keyword=1)
    except ValueError as err:
        return ast.literal_eval(str(err).split("valid: ")[1])
    raise AssertionError(f"{env_id} accepted an unknown keyword")
