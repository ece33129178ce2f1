"""One rollout of an env under a policy, recorded as the time series that gait analysis reads."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, ClassVar, Protocol

import gymnasium as gym
import numpy as np

from bioloco_gym.analysis.gait import GaitReport, gait_report
from bioloco_gym.envs.base import body_of


class Policy(Protocol):
    """SB3's ``predict`` interface, which hand-tuned and learned policies share."""

    def predict(
        self,
        observation: np.ndarray,
        state: Any = None,
        episode_start: Any = None,
        deterministic: bool = True,
    ) -> tuple[np.ndarray, Any]: ...


@dataclass
class Rollout:
    """Recorded series of one episode.

    Attributes:
        contacts: (T_samples, legs) foot contact at the sensor sample rate.
        sample_dt: Seconds per contact row.
        step_dt: Seconds per env step.
        x_velocity: (steps,) forward speed per step, m/s.
        power: (steps,) mean actuator power per step, W.
        cpg: (steps, ...) oscillator outputs per step (empty for body envs).
        fallen: Whether the episode ended in a fall.
        unstable: Whether the physics went unstable.
        weight: Robot weight m g, N.
        debounce: The body's contact debounce (fill gap, min stance), s, for :meth:`gait`.
        gait_window_s: The body's analysis window, s, the default of :meth:`gait`.
        infos: Extra per-step series requested by ``record``.
        leg_names: The body's legs, in the order of the contact columns.
    """

    #: Strides in the zoomed panel of :meth:`gait_diagram`: a few, as the papers draw their diagrams.
    DIAGRAM_STRIDES: ClassVar[int] = 5

    contacts: np.ndarray
    sample_dt: float
    step_dt: float
    x_velocity: np.ndarray
    power: np.ndarray
    cpg: np.ndarray
    fallen: bool
    unstable: bool
    weight: float
    debounce: tuple[float, float] = (0.06, 0.04)
    gait_window_s: float = 5.0
    infos: dict[str, np.ndarray] = field(default_factory=dict)
    leg_names: tuple[str, ...] = ()

    @property
    def duration(self) -> float:
        """Simulated seconds."""
        return len(self.x_velocity) * self.step_dt

    @property
    def distance(self) -> float:
        """Forward distance, m."""
        return float(np.sum(self.x_velocity) * self.step_dt)

    def gait(self, window_s: float | None = None) -> GaitReport:
        """:func:`~bioloco_gym.analysis.gait.gait_report` of the contacts with the robot's own debounce.

        ``window_s``: analysis window at the end; default the robot's ``gait_window_s`` (at most half the run).
        """
        if window_s is None:
            window_s = min(self.gait_window_s, 0.5 * len(self.contacts) * self.sample_dt)
        return self._report(self.contacts, window_s)

    def gait_between(self, t0: float, t1: float) -> GaitReport:
        """Gait report of the contacts between ``t0`` and ``t1`` (s) only."""
        rows = slice(int(t0 / self.sample_dt), int(t1 / self.sample_dt))
        return self._report(self.contacts[rows], None)

    def gait_diagram(self, path: str | Path, title: str = "") -> Path:
        """The run's gait diagram with the robot's debounce, and below it its last :data:`DIAGRAM_STRIDES` strides.

        The zoomed panel is drawn where the robot steps: over a whole run of short strides the bars merge.
        """
        from bioloco_gym.analysis.plots import gait_diagram  # matplotlib only where a figure is drawn

        period = self.gait().period
        zoom = self.DIAGRAM_STRIDES * period if math.isfinite(period) else None
        return gait_diagram(
            self.contacts, self.sample_dt, self.leg_names, path, title=title, debounce_s=self.debounce, zoom_s=zoom
        )

    def _report(self, contacts: np.ndarray, window_s: float | None) -> GaitReport:
        fill_gap_s, min_stance_s = self.debounce
        return gait_report(
            contacts, self.sample_dt, window_s=window_s, fill_gap_s=fill_gap_s, min_stance_s=min_stance_s
        )


def rollout(
    env: gym.Env[Any, Any],
    policy: Policy,
    seconds: float,
    *,
    seed: int | None = 0,
    record: tuple[str, ...] = (),
    action_override: Any = None,
) -> Rollout:
    """Run ``policy`` on ``env`` for ``seconds`` of simulated time (or until the episode ends).

    Args:
        env: A bioloco env (made with ``gym.make``).
        policy: Anything with SB3's ``predict``.
        seconds: Simulated duration.
        seed: Reset seed.
        record: Extra ``info`` keys to keep per step.
        action_override: Optional callable ``(step, action) -> action`` (e.g. to pause the CPGs).
    """
    body = body_of(env)
    obs, info = env.reset(seed=seed)
    n_steps = int(round(seconds / body.dt))
    contacts, xv, power, cpg = [], [], [], []
    extra: dict[str, list[Any]] = {k: [] for k in record}
    fallen = unstable = False
    state = None
    for i in range(n_steps):
        action, state = policy.predict(obs, state=state, deterministic=True)
        if action_override is not None:
            action = action_override(i, action)
        obs, _, terminated, truncated, info = env.step(action)
        contacts.append(info["foot_contact_samples"])
        xv.append(info["x_velocity"])
        power.append(info["power"])
        if "cpg" in info:
            cpg.append(info["cpg"])
        for k in record:
            extra[k].append(info[k])
        if terminated or truncated:
            fallen = bool(info.get("fallen", False))
            unstable = bool(info.get("physics_unstable", False))
            break
    return Rollout(
        contacts=np.concatenate(contacts) if contacts else np.zeros((0, len(body.leg_names)), dtype=bool),
        sample_dt=body.sample_dt,
        step_dt=body.dt,
        x_velocity=np.asarray(xv),
        power=np.asarray(power),
        cpg=np.asarray(cpg),
        fallen=fallen,
        unstable=unstable,
        weight=body.weight,
        debounce=body.contact_debounce,
        gait_window_s=body.gait_window_s,
        infos={k: np.asarray(v) for k, v in extra.items()},
        leg_names=tuple(body.leg_names),
    )
