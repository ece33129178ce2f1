"""One evaluation for every kind of policy: speed, cost of transport, gait label, convergence, falls.

``speed`` is the torso's speed over ground (or belt); ``walking_speed`` the speed the reward's
``forward_velocity`` term credits, the same for most robots, and for DACBOT, whose frame holds the torso over the
belt, the speed at which the stance feet carry it (belt speed minus their slip).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

import gymnasium as gym
import numpy as np

from bioloco_gym.analysis.energy import specific_resistance
from bioloco_gym.bench.rollout import Policy, Rollout, rollout


@dataclass(frozen=True)
class EpisodeMetrics:
    """What one evaluation episode measured."""

    seed: int
    speed: float
    walking_speed: float
    cost_of_transport: float
    label: str
    relative_phase: tuple[float, ...]
    period: float
    converged_at: float | None
    fallen: bool


def episode_metrics(run: Rollout, seed: int) -> EpisodeMetrics:
    """Gait and energetics of a recorded episode (gait over the robot's analysis window at the end)."""
    report = run.gait()
    speed = run.distance / run.duration if run.duration else float("nan")
    credited = run.infos.get("reward_forward_velocity")
    return EpisodeMetrics(
        seed=seed,
        speed=speed,
        walking_speed=float(np.mean(credited)) if credited is not None and len(credited) else float("nan"),
        cost_of_transport=specific_resistance(run.power, run.step_dt, run.distance, run.weight),
        label=report.label,
        relative_phase=report.relative_phase,
        period=report.period,
        converged_at=report.converged_at,
        fallen=run.fallen,
    )


def evaluate_policy(
    env_id: str, policy: Policy, *, seeds: Iterable[int] = range(5), seconds: float = 20.0, **env_kwargs: Any
) -> list[EpisodeMetrics]:
    """Run ``policy`` for one episode per seed and measure each."""
    results = []
    for seed in seeds:
        env = gym.make(env_id, max_episode_steps=10**7, **env_kwargs)
        try:
            run = rollout(env, policy, seconds, seed=seed, record=("reward_forward_velocity",))
            results.append(episode_metrics(run, seed))
        finally:
            env.close()
    return results


def _finite_mean(values: list[float]) -> float:
    finite = [v for v in values if v is not None and np.isfinite(v)]
    return float(np.mean(finite)) if finite else float("nan")


def summarise(metrics: list[EpisodeMetrics]) -> dict[str, Any]:
    """Means over episodes (of the finite values), the most common gait label, and the fall rate."""
    labels = [m.label for m in metrics]
    conv = [m.converged_at for m in metrics if m.converged_at is not None]
    return {
        "episodes": len(metrics),
        "speed": _finite_mean([m.speed for m in metrics]),
        "walking_speed": _finite_mean([m.walking_speed for m in metrics]),
        "cost_of_transport": _finite_mean([m.cost_of_transport for m in metrics]),
        "label": max(set(labels), key=labels.count),
        "period": _finite_mean([m.period for m in metrics]),
        "converged_at": float(np.mean(conv)) if conv else None,
        "fall_rate": float(np.mean([m.fallen for m in metrics])),
    }


def format_table(rows: dict[str, dict[str, Any]]) -> str:
    """Markdown table of named summaries (one row per policy)."""
    cols = ["speed", "walking_speed", "cost_of_transport", "label", "period", "converged_at", "fall_rate"]
    out = ["| policy | " + " | ".join(cols) + " |", "|---" * (len(cols) + 1) + "|"]
    for name, s in rows.items():
        cells = [f"{s[c]:.3f}" if isinstance(s[c], float) else str(s[c]) for c in cols]
        out.append(f"| {name} | " + " | ".join(cells) + " |")
    return "\n".join(out)
