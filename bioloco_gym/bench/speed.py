"""``bioloco bench speed``: env throughput against raw ``mj_step`` on the same model, in one process run.

The ratio that matters (ARCHITECTURE.md section 5) is physics steps per second inside the env divided by
physics steps per second of a bare ``mj_step`` loop on the same compiled model, both timed in turn within each
repeat; every figure is a median over ``repeats``. The bare loop replays the env's own trajectory (its start
state and the controls it held), because the cost of a MuJoCo step depends on the state: a standing robot has
other contacts than a walking one. The model is the env's own: where the env samples inside ``mj_step``
(:mod:`bioloco_gym.envs.sample_history`), it carries the recording sensors, which make a bare step a few per cent
dearer (Lilibot: ~4 %), so the ratio there is that much kinder than against the model without them.
"""

from __future__ import annotations

import json
import statistics
import time
from pathlib import Path
from typing import Any

import gymnasium as gym
import mujoco
import numpy as np

from bioloco_gym.envs.base import body_of
from bioloco_gym.policies import default_policy


def median_rate(fn: Any, n: int, repeats: int) -> float:
    """Median over ``repeats`` of ``n`` divided by the wall time of ``fn(n)`` (calls per second)."""
    rates = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn(n)
        rates.append(n / (time.perf_counter() - start))
    return statistics.median(rates)


def _controller_cost_us(env: gym.Env[Any, Any], run_env: Any, steps: int) -> float | None:
    """Microseconds per env step spent in the neural controller's ticks (None for a body env).

    Times ``control_tick`` (CPGs, reflexes, their feedback and output mapping) over ``steps`` env steps.
    """
    from bioloco_gym.controllers.base import controller_of

    layer = controller_of(env)
    if layer is None:
        return None
    tick = layer.control_tick
    spent = [0.0]

    def timed(values: np.ndarray) -> np.ndarray:
        start = time.perf_counter()
        out = tick(values)
        spent[0] += time.perf_counter() - start
        return out

    patched: Any = layer  # an instance attribute shadows the method for this run only
    patched.control_tick = timed
    try:
        run_env(steps)
    finally:
        del patched.control_tick  # back to the class method
    return 1e6 * spent[0] / steps


def env_speed(
    env_id: str,
    *,
    steps: int = 200,
    repeats: int = 3,
    vec_sizes: tuple[int, ...] = (1, 4, 16),
    vec_steps: int = 50,
) -> dict[str, Any]:
    """Speed figures of one env id (see the module docstring)."""
    env = gym.make(env_id)
    body = body_of(env)
    obs, _ = env.reset(seed=0)
    action = default_policy(env).action
    substeps = body.clock.substeps_per_step

    model, data = body.model, body.data
    spec = mujoco.mjtState.mjSTATE_INTEGRATION
    start_state = np.empty(mujoco.mj_stateSize(model, spec))
    raw_data = mujoco.MjData(model)
    controls = np.zeros((steps, model.nu))

    def run_env(n: int) -> None:
        for k in range(n):
            _, _, terminated, truncated, _ = env.step(action)
            controls[k % steps] = data.ctrl
            if terminated or truncated:
                env.reset()

    def run_raw(n: int) -> None:
        # The same physics work as the env's: from the env's state at the start of the repeat, with the
        # controls the env held (one per env step), so contacts and gait match those of the timed env loop.
        mujoco.mj_setState(model, raw_data, start_state, spec)
        for k in range(n):
            raw_data.ctrl[:] = controls[k % steps]
            mujoco.mj_step(model, raw_data, nstep=substeps)

    run_env(min(steps, 40))
    # Env and raw loops alternate within each repeat, so both see the same machine load; the ratio is the median
    # of the per-repeat ratios.
    env_rates, raw_rates = [], []
    for _ in range(repeats):
        mujoco.mj_getState(model, data, start_state, spec)
        env_rates.append(median_rate(run_env, steps, 1))
        raw_rates.append(median_rate(run_raw, steps, 1))
    env_rate, raw_rate = statistics.median(env_rates), statistics.median(raw_rates)
    controller_us = _controller_cost_us(env, run_env, steps)
    # Where an env step's time goes: the physics (at the bare loop's rate), the neural controller's ticks, and the
    # rest (the body's tick loop and sampling, observation, reward and info, the wrapper stack).
    step_us = 1e6 / env_rate
    physics_us = 1e6 / raw_rate  # raw_rate counts env steps' worth of substeps per second
    result: dict[str, Any] = {
        "env_id": env_id,
        "physics_substeps_per_env_step": substeps,
        "env_steps_per_s": env_rate,
        "env_physics_steps_per_s": env_rate * substeps,
        "raw_mj_step_per_s": raw_rate * substeps,
        "ratio": statistics.median(e / r for e, r in zip(env_rates, raw_rates, strict=True)),
        "controller_us_per_env_step": controller_us,
        "step_us": step_us,
        "physics_us_per_env_step": physics_us,
        "rest_us_per_env_step": step_us - physics_us - (controller_us or 0.0),
        "vector": {},
    }
    env.close()
    for n_envs in vec_sizes:
        vec = gym.make_vec(env_id, num_envs=n_envs, vectorization_mode="sync")
        vec.reset(seed=0)
        batch = np.tile(action, (n_envs, 1))

        def run_vec(n: int, vec: Any = vec, batch: np.ndarray = batch) -> None:
            for _ in range(n):
                vec.step(batch)

        result["vector"][str(n_envs)] = median_rate(run_vec, vec_steps, repeats) * n_envs
        vec.close()
    return result


def compiled_steps() -> str:
    """Whether the compiled per-tick paths run here (:mod:`bioloco_gym.compiled`): numba's version, or NumPy.

    They are the pneumatic quadruped's CPG step and muscle tick and the ML-CPG quadruped's Euler loop; part of every
    speed result, since those controllers' cost differs two- to fivefold between the two.
    """
    from bioloco_gym import compiled

    if not compiled.AVAILABLE:
        return "numpy (pip install 'bioloco_gym[fast]' for the compiled steps)"
    import numba

    return f"numba {numba.__version__} (compiled)"


def bench_speed(
    env_ids: list[str] | None = None, *, out: str | Path | None = None, **kwargs: Any
) -> list[dict[str, Any]]:
    """Measure every env id (default: all registered), print a table, and write JSON to ``out``."""
    from bioloco_gym.registration import BODY_ENVS, CONTROLLER_ENVS

    env_ids = env_ids or [*CONTROLLER_ENVS, *BODY_ENVS]
    steps = compiled_steps()
    results = [{**env_speed(e, **kwargs), "compiled_steps": steps} for e in env_ids]
    header = (
        f"{'env':32s} {'env steps/s':>12s} {'physics/s':>11s} {'raw mj_step/s':>14s} {'ratio':>6s} "
        f"{'ctrl us/step':>12s} {'physics us':>10s} {'rest us':>9s}  vec (env steps/s)"
    )
    print(header)
    for r in results:
        vec = ", ".join(f"N={k}: {v:.0f}" for k, v in r["vector"].items())
        cost = r["controller_us_per_env_step"]
        ctrl = "-" if cost is None else f"{cost:.0f}"
        print(
            f"{r['env_id']:32s} {r['env_steps_per_s']:12.0f} {r['env_physics_steps_per_s']:11.0f} "
            f"{r['raw_mj_step_per_s']:14.0f} {r['ratio']:6.2f} {ctrl:>12s} {r['physics_us_per_env_step']:10.0f} "
            f"{r['rest_us_per_env_step']:9.0f}  {vec}"
        )
    print(f"compiled steps (the pneumatic and ML-CPG quadrupeds' controllers): {steps}")
    if out is not None:
        Path(out).parent.mkdir(parents=True, exist_ok=True)
        Path(out).write_text(json.dumps(results, indent=1))
    return results
