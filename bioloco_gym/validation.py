"""Argument checks shared by envs, controllers and tools: a bad choice is a ``ValueError`` naming the valid ones."""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import TypeVar

T = TypeVar("T")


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


def non_negative(name: str, value: object) -> float:
    """``value`` as a float, or a ``ValueError`` unless it is a finite number >= 0.

    Args:
        name: The argument's name, as the user typed it.
        value: What the user passed.
    """
    try:
        number = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        number = float("nan")
    if not (math.isfinite(number) and number >= 0):
        raise ValueError(f"{name} must be a finite number >= 0, got {value!r}")
    return number


def instance_or_default(name: str, value: object, cls: type[T]) -> T:
    """``value`` if it is a ``cls``, a default ``cls()`` for None; otherwise a ``ValueError`` naming the class.

    Args:
        name: The argument's name, as the user typed it.
        value: What the user passed.
        cls: The expected class (a frozen dataclass whose defaults are the model card's, e.g. a robot design).
    """
    if value is None:
        return cls()
    if not isinstance(value, cls):
        raise ValueError(f"{name} must be a {cls.__module__}.{cls.__qualname__} or None, got {value!r}")
    return value
