"""The shared argument checks: a bad value is a ValueError that tells the user what would have been valid."""

from dataclasses import dataclass

import numpy as np
import pytest

from bioloco_gym.validation import (
    finite_number,
    flag,
    instance_or_default,
    keyframes,
    non_negative,
    non_negative_pair,
    numbers_in,
    require_choice,
)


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
    # By name, from the mapping given; an unknown name (or any name where none are given) lists the valid ones.
    heavy = _Design(mass=5.0)
    assert instance_or_default("design", "heavy", _Design, {"heavy": heavy}) is heavy
    with pytest.raises(ValueError, match=r"_Design, one of \['heavy'\] or None, got 'light'"):
        instance_or_default("design", "light", _Design, {"heavy": heavy})
    with pytest.raises(ValueError, match="_Design or None, got 'heavy'"):
        instance_or_default("design", "heavy", _Design)


def test_non_negative_takes_finite_numbers_from_zero_up_and_names_the_argument():
    assert non_negative("scale", 0) == 0.0 and non_negative("scale", 0.25) == 0.25
    for bad in (-1e-9, float("nan"), float("inf"), "0.1x", None):
        with pytest.raises(ValueError, match="scale must be a finite number >= 0"):
            non_negative("scale", bad)


def test_flag_takes_booleans_only():
    assert flag("feedback", True) is True and flag("feedback", np.bool_(False)) is False
    for bad in ("False", 0, 1, None, 0.0):
        with pytest.raises(ValueError, match="feedback must be True or False"):
            flag("feedback", bad)


def test_finite_number_refuses_bools_strings_and_non_finite_values():
    assert finite_number("speed", -0.5) == -0.5 and finite_number("speed", np.float32(2.0)) == 2.0
    for bad in (True, "0.1", None, float("nan"), float("-inf"), [1.0]):
        with pytest.raises(ValueError, match="speed must be a finite number in"):
            finite_number("speed", bad, "in [0, 1]")


def test_non_negative_pair_names_the_side_at_fault():
    assert non_negative_pair("added_mass", (0, 0.197)) == (0.0, 0.197)
    assert non_negative_pair("added_mass", np.array([0.1, 0.0])) == (0.1, 0.0)
    for bad in (0.2, "ab", (0.1,), (0.1, 0.2, 0.3)):
        with pytest.raises(ValueError, match="added_mass must be a"):
            non_negative_pair("added_mass", bad)
    with pytest.raises(ValueError, match=r"added_mass \(right\) must be a finite number >= 0"):
        non_negative_pair("added_mass", (0.0, -0.1))


def test_numbers_in_names_the_parts_and_the_part_at_fault():
    assert numbers_in("signs", (1, -0.5), ("hip", "knee"), -1.0, 1.0) == (1.0, -0.5)
    with pytest.raises(ValueError, match=r"signs must be a sequence of 2 finite numbers in \[-1, 1\] \(hip, knee\)"):
        numbers_in("signs", (1.0,), ("hip", "knee"), -1.0, 1.0)
    with pytest.raises(ValueError, match=r"signs \(knee\) must be a finite number in \[-1, 1\]"):
        numbers_in("signs", (1.0, 1.5), ("hip", "knee"), -1.0, 1.0)


def test_keyframes_checks_layout_finiteness_and_time_order():
    table = keyframes("tilt", [(0, 0, 0), (4, 10, 0), (4, 0, 10)], ("t", "pitch", "roll"), strictly_rising=False)
    assert table.shape == (3, 3) and table.dtype == np.float64
    for bad in ("junk", [[1.0, 2.0]], [], [(0, 0, float("nan"))], {"a": 1}):
        with pytest.raises(ValueError, match=r"tilt must be rows \(t, pitch, roll\)"):
            keyframes("tilt", bad, ("t", "pitch", "roll"), strictly_rising=False)
    with pytest.raises(ValueError, match="tilt must have rising times"):
        keyframes("tilt", [(1, 0, 0), (0, 0, 0)], ("t", "pitch", "roll"), strictly_rising=False)
    with pytest.raises(ValueError, match="belt must have strictly rising times"):
        keyframes("belt", [(0, 0.2), (0, 0.3)], ("t", "v"), strictly_rising=True)


def test_the_mujoco_requirement_is_the_one_the_package_checks():
    from pathlib import Path

    from bioloco_gym.compat import MIN_MUJOCO, require_mujoco

    pyproject = (Path(__file__).parents[1] / "pyproject.toml").read_text()  # text: tomllib is 3.11+
    need = ".".join(map(str, MIN_MUJOCO))
    assert f'"mujoco>={need}",' in pyproject
    require_mujoco(need + ".0")
    require_mujoco("4.1.0")
    with pytest.raises(ImportError, match=f"mujoco >= {need}"):
        require_mujoco("3.11.0")


def test_number_in_names_the_range_with_its_open_and_closed_ends():
    from bioloco_gym.validation import number_in

    assert (
        number_in("w_r", 0.0, 0.0, 1.0, high_open=True) == 0.0 and number_in("g", 1.0, 0.0, 1.0, low_open=True) == 1.0
    )
    with pytest.raises(ValueError, match=r"w_r must be a finite number in \[0, 1\), got 1.0"):
        number_in("w_r", 1.0, 0.0, 1.0, high_open=True)
    with pytest.raises(ValueError, match=r"g must be a finite number in \(0, 1\], got 0"):
        number_in("g", 0, 0.0, 1.0, low_open=True)
    with pytest.raises(ValueError, match="f must be a finite number > 0, got 'a'"):
        number_in("f", "a", 0.0, low_open=True)


@pytest.mark.parametrize("bad", [0, -1, 1.5, 2.0, True, "2", None])
def test_positive_int_takes_whole_numbers_from_one(bad):
    from bioloco_gym.validation import positive_int

    with pytest.raises(ValueError, match="timestep_divisor must be a whole number >= 1"):
        positive_int("timestep_divisor", bad)
    assert positive_int("timestep_divisor", 3) == 3 and positive_int("timestep_divisor", np.int64(2)) == 2
