"""Argument checks shared by envs, controllers and tools: a bad choice is a ``ValueError`` naming the valid ones."""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from typing import TypeVar

import numpy as np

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


def flag(name: str, value: object) -> bool:
    """``value`` if it is a bool, otherwise a ``ValueError``.

    A switch such as ``feedback`` takes True or False only: a string "False" (from a config file or a command
    line) would otherwise be truthy and switch the mechanism on.

    Args:
        name: The argument's name, as the user typed it.
        value: What the user passed.
    """
    if not isinstance(value, bool | np.bool_):
        raise ValueError(f"{name} must be True or False, got {value!r}")
    return bool(value)


def finite_number(name: str, value: object, requirement: str = "") -> float:
    """``value`` as a float, or a ``ValueError`` unless it is a finite real number (not a bool or a string).

    Args:
        name: The argument's name, as the user typed it.
        value: What the user passed.
        requirement: The range the caller checks next (e.g. ">= 0"), named in the message.
    """
    number = (
        float(value)
        if isinstance(value, int | float | np.integer | np.floating) and not isinstance(value, bool)
        else math.nan
    )
    if not math.isfinite(number):
        raise ValueError(f"{name} must be a finite number{' ' + requirement if requirement else ''}, got {value!r}")
    return number


def _range_text(low: float, high: float, low_open: bool = False, high_open: bool = False) -> str:
    """The range of :func:`number_in` as its messages write it: ">= 0", "< 1", "in [-1, 1]"."""
    if math.isinf(high):
        return f"{'>' if low_open else '>='} {low:g}"
    if math.isinf(low):
        return f"{'<' if high_open else '<='} {high:g}"
    return f"in {'(' if low_open else '['}{low:g}, {high:g}{')' if high_open else ']'}"


def number_in(
    name: str,
    value: object,
    low: float = -math.inf,
    high: float = math.inf,
    *,
    low_open: bool = False,
    high_open: bool = False,
) -> float:
    """``value`` as a float, or a ``ValueError`` unless it is a finite number in the range, which the message names.

    Args:
        name: The argument's name, as the user typed it.
        value: What the user passed.
        low: Lower bound (included unless ``low_open``); -inf for none.
        high: Upper bound (included unless ``high_open``); inf for none.
        low_open: Exclude ``low`` itself.
        high_open: Exclude ``high`` itself.
    """
    requirement = _range_text(low, high, low_open, high_open)
    number = finite_number(name, value, requirement)
    above = number > low if low_open else number >= low
    below = number < high if high_open else number <= high
    if not (above and below):
        raise ValueError(f"{name} must be a finite number {requirement}, got {value!r}")
    return number


def positive_int(name: str, value: object) -> int:
    """``value`` as an int, or a ``ValueError`` unless it is a whole number >= 1 (not a bool, not a float).

    Args:
        name: The argument's name, as the user typed it.
        value: What the user passed.
    """
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < 1:
        raise ValueError(f"{name} must be a whole number >= 1, got {value!r}")
    return int(value)


def non_negative(name: str, value: object) -> float:
    """``value`` as a float, or a ``ValueError`` unless it is a finite number >= 0.

    Args:
        name: The argument's name, as the user typed it.
        value: What the user passed.
    """
    return number_in(name, value, 0.0)


def numbers_in(
    name: str, value: object, parts: Sequence[str], low: float = -math.inf, high: float = math.inf
) -> tuple[float, ...]:
    """``value`` as one float in [low, high] per name in ``parts``, or a ``ValueError`` naming what is wrong.

    A wrong count names the parts in order; a number out of range names its part.

    Args:
        name: The argument's name, as the user typed it.
        value: What the user passed.
        parts: What each number is, in order (named in the messages).
        low: Lower bound (included); -inf for none.
        high: Upper bound (included); inf for none.
    """
    if isinstance(value, str) or not isinstance(value, Iterable) or len(numbers := list(value)) != len(parts):
        raise ValueError(
            f"{name} must be a sequence of {len(parts)} finite numbers {_range_text(low, high)} ({', '.join(parts)}), "
            f"got {value!r}"
        )
    return tuple(number_in(f"{name} ({part})", v, low, high) for part, v in zip(parts, numbers, strict=True))


def non_negative_pair(name: str, value: object) -> tuple[float, float]:
    """``value`` as a (left, right) pair of floats, or a ``ValueError`` unless it is two finite numbers >= 0.

    Args:
        name: The argument's name, as the user typed it.
        value: What the user passed.
    """
    left, right = numbers_in(name, value, ("left", "right"), 0.0)
    return left, right


def keyframes(name: str, value: object, columns: Sequence[str], *, strictly_rising: bool) -> np.ndarray:
    """``value`` as a float table of rows ``(time_s, ...)``, or a ``ValueError`` naming the expected layout.

    Args:
        name: The argument's name, as the user typed it.
        value: What the user passed: a sequence of rows.
        columns: The name of each column, the first being the time (shown in the message).
        strictly_rising: Times must increase from row to row (otherwise they may repeat, for a step change).
    """
    try:
        table = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        table = np.empty((0, 0))
    if table.ndim != 2 or table.shape[1] != len(columns) or len(table) == 0 or not np.isfinite(table).all():
        raise ValueError(f"{name} must be rows ({', '.join(columns)}) of finite numbers, got {value!r}")
    steps = np.diff(table[:, 0])
    if np.any(steps <= 0) if strictly_rising else np.any(steps < 0):
        raise ValueError(f"{name} must have {'strictly ' if strictly_rising else ''}rising times, got {value!r}")
    return table


def instance_or_default(name: str, value: object, cls: type[T], named: Mapping[str, T] | None = None) -> T:
    """``value`` if it is a ``cls``, the one of that name in ``named`` for a string, a default ``cls()`` for None.

    Names let a value that is a dataclass (a robot design) be chosen from a config file, a command line's JSON or
    a benchmark condition, which can hold strings but not Python objects.

    Args:
        name: The argument's name, as the user typed it.
        value: What the user passed.
        cls: The expected class (a frozen dataclass whose defaults are the model card's, e.g. a robot design).
        named: Instances by name (e.g. ``{"default": ..., "belt_adaptive": ...}``).

    Raises:
        ValueError: for anything else, or an unknown name, naming the class and the valid names.
    """
    named = named or {}
    if value is None:
        return cls()
    if isinstance(value, str) and value in named:
        return named[value]
    if not isinstance(value, cls):
        names = f", one of {list(named)}" if named else ""
        raise ValueError(f"{name} must be a {cls.__module__}.{cls.__qualname__}{names} or None, got {value!r}")
    return value
