"""The shared argument checks: a bad value is a ValueError that tells the user what would have been valid."""

from dataclasses import dataclass

import pytest

from bioloco_gym.validation import instance_or_default, non_negative, require_choice


def test_require_choice_names_every_valid_choice():
    require_choice("terrain", "flat", ("flat", "tilt_plane"))
    with pytest.raises(ValueError, match=r"terrain must be one of \['flat', 'tilt_plane'\], got 'ice'"):
        require_choice("terrain", "ice", ("flat", "tilt_plane"))


@dataclass(frozen=True)
class _Design:
    mass: float = 1.0


def test_instance_or_default_returns_the_value_a_default_or_raises():
    given = _Design(mass=2.0)
    assert instance_or_default("design", given, _Design) is given
    assert instance_or_default("design", None, _Design) == _Design()
    with pytest.raises(ValueError, match="_Design or None"):
        instance_or_default("design", {"mass": 2.0}, _Design)


def test_non_negative_takes_finite_numbers_from_zero_up_and_names_the_argument():
    assert non_negative("scale", 0) == 0.0 and non_negative("scale", 0.25) == 0.25
    for bad in (-1e-9, float("nan"), float("inf"), "0.1x", None):
        with pytest.raises(ValueError, match="scale must be a finite number >= 0"):
            non_negative("scale", bad)
