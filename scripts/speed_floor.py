"""How fast a Python env on Lilibot's model can be: python scripts/speed_floor.py (a few seconds).

Issue 2 set a target of 0.9 for ``bioloco bench speed``'s ratio (env physics steps per second against a bare
``mj_step`` loop on the same model); ``BioLoco/Lilibot-v0`` reads ~0.5. This script measures the ceiling of that
ratio for *any* env written in Python on this model and clock, by timing a floor env that does less than the issue
asks and nothing that is not needed:

* per control tick (2 per env step, as Lilibot-v0's): one SO(2) update of the four CPGs with the GRF term on the
  current foot sensors (:func:`bioloco_gym.neural.so2.so2_step` at the preset's MI and gamma; no low-pass, no
  vestibular reflex), two slices of the held command, and one
  ``mj_step(nstep=10)`` (no 200 Hz sensor samples);
* per env step: the observation as one concatenation and an ``info`` dict with the contract's five keys (no power
  model, reward terms, fall or instability checks, no action mapping or NaN check), behind the ``OrderEnforcing``
  and ``TimeLimit`` wrappers that ``gym.make`` adds.

The bare loop replays the floor env's own controls from its own start state (a walking robot's ``mj_step`` costs more
than a standing one's), and the two alternate within each of seven repeats, as in ``bioloco bench speed``. What the
floor env leaves out, Lilibot-v0 needs, so its ratio bounds Lilibot-v0's from above.
"""

from __future__ import annotations

import statistics
from typing import Any

import gymnasium as gym
import mujoco
import numpy as np

import bioloco_gym
from bioloco_gym.bench.speed import median_rate
from bioloco_gym.envs.base import body_of
from bioloco_gym.neural.so2 import SO2Params, so2_initial_outputs, so2_step
from bioloco_gym.presets.lilibot import LILIBOT_SUN_2020

STEPS = 200
LEGS = ("LF", "RF", "LH", "RH")
REPEATS = 7


class FloorEnv(gym.Env[np.ndarray, np.ndarray]):
    """The least an env on Lilibot's model does per step while keeping the contract's keys (module docstring)."""

    def __init__(self, model: mujoco.MjModel, start: mujoco.MjData, ticks: int, substeps_per_tick: int) -> None:
        self.model, self.start = model, start
        self.data = mujoco.MjData(model)
        self.ticks, self.substeps_per_tick = ticks, substeps_per_tick
        feet = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, f"{leg}_foot_force") for leg in LEGS]
        self.foot_adr = model.sensor_adr[feet]
        values = LILIBOT_SUN_2020.values
        self.so2, self.mi, self.gamma = SO2Params(), values["mi"], values["feedback_gain"]
        self.hip_amplitude, self.knee_amplitude = values["hip_amplitude"], values["knee_amplitude"]
        self.outputs = so2_initial_outputs(len(LEGS))
        self.ctrl = np.zeros(model.nu)
        self.controls = np.zeros((STEPS * ticks, model.nu))  # what the bare loop replays
        self.k = 0
        self.n_obs = model.nq - 7 + model.nv - 6 + 8  # joint positions and velocities, then the CPG outputs
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, (self.n_obs,))
        self.action_space = gym.spaces.Box(-1.0, 1.0, (5,), np.float32)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict]:
        mujoco.mj_copyData(self.data, self.model, self.start)
        self.outputs = so2_initial_outputs(len(LEGS))
        self.k = 0
        return np.zeros(self.n_obs), {}

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        d = self.data
        for _ in range(self.ticks):
            force = d.sensordata.take(self.foot_adr)
            grf = force / 25.0  # F / (m g) as the lab's code writes it
            self.outputs = so2_step(self.outputs, self.so2, grf, mi=self.mi, feedback_gain=self.gamma)
            self.ctrl[1::3] = self.hip_amplitude * self.outputs[:, 0]
            self.ctrl[2::3] = self.knee_amplitude * self.outputs[:, 1]
            d.ctrl[:] = self.ctrl
            self.controls[self.k % len(self.controls)] = self.ctrl
            self.k += 1
            mujoco.mj_step(self.model, d, nstep=self.substeps_per_tick)
        obs = np.concatenate((d.qpos[7:], d.qvel[6:], self.outputs.ravel()))
        info = {
            "foot_contact": force > 1.0,
            "x_velocity": float(d.qvel[0]),
            "power": 0.0,
            "fallen": False,
            "cpg": self.outputs.copy(),
        }
        return obs, float(d.qvel[0]), False, False, info


def main() -> None:
    env = gym.make("BioLoco/Lilibot-v0")
    body = body_of(env)
    env.reset(seed=0)
    action = bioloco_gym.hand_tuned(env).action
    for _ in range(100):  # walking, as in bioloco bench speed
        env.step(action)
    model, clock = body.model, body.clock
    start = mujoco.MjData(model)
    mujoco.mj_copyData(start, model, body.data)
    substeps_per_tick = clock.substeps_per_step // clock.ticks_per_step
    floor_core = FloorEnv(model, start, clock.ticks_per_step, substeps_per_tick)
    floor = gym.wrappers.TimeLimit(gym.wrappers.OrderEnforcing(floor_core), max_episode_steps=10**9)
    raw = mujoco.MjData(model)

    def run_floor(n: int) -> None:
        floor.reset()
        for _ in range(n):
            floor.step(action)

    def run_raw(n: int) -> None:
        mujoco.mj_copyData(raw, model, start)
        for k in range(n * clock.ticks_per_step):
            raw.ctrl[:] = floor_core.controls[k]
            mujoco.mj_step(model, raw, nstep=substeps_per_tick)

    def run_lilibot(n: int) -> None:
        for _ in range(n):
            env.step(action)

    floor_rates, raw_rates, lilibot_rates = [], [], []
    for _ in range(REPEATS):
        floor_rates.append(median_rate(run_floor, STEPS, 1))
        raw_rates.append(median_rate(run_raw, STEPS, 1))
        lilibot_rates.append(median_rate(run_lilibot, STEPS, 1))
    floor_ratio = [f / r for f, r in zip(floor_rates, raw_rates, strict=True)]
    raw_us = 1e6 / statistics.median(raw_rates)
    print(f"bare mj_step loop: {statistics.median(raw_rates):.0f} env steps' worth per s ({raw_us:.0f} us a step)")
    print(
        f"floor env: {statistics.median(floor_rates):.0f} env steps/s, ratio {statistics.median(floor_ratio):.2f} "
        f"(repeats {min(floor_ratio):.2f}-{max(floor_ratio):.2f}), "
        f"{1e6 / statistics.median(floor_rates) - raw_us:.0f} us a step around the physics"
    )
    print(
        f"BioLoco/Lilibot-v0: {statistics.median(lilibot_rates):.0f} env steps/s "
        f"({1e6 / statistics.median(lilibot_rates) - raw_us:.0f} us a step around the physics; its own ratio, against "
        "its own trajectory: bioloco bench speed)"
    )


if __name__ == "__main__":
    main()
