"""Argument checks shared by envs, controllers and tools: a bad choice is a ``ValueError`` naming the valid ones."""

from __future__ import annotations

from collections.abc import Iterable


def require_choice(name: str, value: object, choices: Iterable[str]) -> None:
    """Raise ``ValueError`` naming ``choices`` unless ``value`` is one of them.

    Args:
        name: The argument's name, as the user typed it.
        value: What the user passed.
        choices: The valid names, in the order the docs list them.
    """
    valid = list(choices)
    if value not in valid:
        raise ValueError(f"{name} must be one of {valid}, got {value!r}")
