"""Setting a robot down: a harness that holds it in the air and is lowered at a given time.

The pneumatic quadruped's paper (seed 000, section 3.2) runs its experiments in two parts: the robot is first
"suspended in the air at the beginning", where its CPGs swing the legs with no load to feed back, and is then
"placed on the treadmill". A harness is a set of tension-only spring tendons (MJCF ``<spatial>`` with a
``springlength`` dead band) that hang the robot clear of the ground; lowering it lengthens their slack
linearly over ``duration_s`` from ``start_s`` on, so the robot comes down as fast as a person would set it down
and its feet take its weight from the strings. Past the lowering the harness hangs slack and pulls on nothing.

The slack is a function of the simulation time alone: a reset restores it, and a pickled env continues as it would
have (the model, with the current slack, travels in the pickle).
"""

from __future__ import annotations

from collections.abc import Sequence

import mujoco
import numpy as np

from bioloco_gym.validation import non_negative, number_in


class Harness:
    """Lowers the harness tendons of a compiled model (named ``tendon_names``) from ``start_s`` on.

    Args:
        model: The compiled model; its ``tendon_lengthspring`` upper ends are the harness's slack lengths.
        tendon_names: The harness's tendons.
        start_s: When the lowering starts, s of simulation time.
        duration_s: How long it takes, s.
        drop_m: How much longer each tendon's slack is at its end, m (more than the lift, so that the harness is
            slack on a robot that stands, and stays slack while the robot heaves).

    Raises:
        ValueError: on a tendon the model lacks, a negative or non-finite time, or a non-positive duration or drop.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        tendon_names: Sequence[str],
        start_s: float,
        duration_s: float = 1.0,
        drop_m: float = 0.25,
    ) -> None:
        ids = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_TENDON, name) for name in tendon_names]
        if not ids or min(ids) < 0:
            raise ValueError(f"the model lacks harness tendons {list(tendon_names)!r}")
        self.model = model
        self.start_s = non_negative("harness start_s", start_s)
        self.duration_s = number_in("harness duration_s", duration_s, 0.0, low_open=True)
        self.drop_m = number_in("harness drop_m", drop_m, 0.0, low_open=True)
        self._ids = np.array(ids)
        self._slack = model.tendon_lengthspring[self._ids, 1].copy()
        self._lowered = False

    def reset(self) -> None:
        """Pull the harness back up to its starting slack (an episode's start)."""
        self.model.tendon_lengthspring[self._ids, 1] = self._slack
        self._lowered = False

    def lower(self, t: float) -> None:
        """Set the harness's slack for simulation time ``t`` (s); a no-op once it is down."""
        if self._lowered or t < self.start_s:
            return
        share = min((t - self.start_s) / self.duration_s, 1.0)
        self.model.tendon_lengthspring[self._ids, 1] = self._slack + share * self.drop_m
        self._lowered = share >= 1.0

    @property
    def lowered(self) -> bool:
        """Whether the lowering is over (the robot stands on its own feet and the strings)."""
        return self._lowered
