"""The card of a registered env as text (``bioloco info ENV_ID``): facts read off a live env, then its env cards.

The env cards themselves are the docstrings of the body and controller modules (ARCHITECTURE: one place for each
fact); this module adds what is easier to read off a built env than to keep in prose: spaces, clocks, every action
component with its physical range and the paper's preset value, every keyword with its default, the reward weights
and the ``info`` keys of a step.
"""

from __future__ import annotations

import inspect
import sys
from typing import Any

import gymnasium as gym
import numpy as np

from bioloco_gym.controllers.base import ControllerWrapper, controller_of
from bioloco_gym.envs.base import body_of, keyword_defaults
from bioloco_gym.policies import hand_tuned
from bioloco_gym.registration import BODY_ENVS, CONTROLLER_ENVS


def env_card(env_id: str) -> str:
    """Markdown card of ``env_id``.

    Raises:
        ValueError: for an id that is not registered; the message lists the registered ones.
    """
    valid = [*CONTROLLER_ENVS, *BODY_ENVS]
    if env_id not in valid:
        raise ValueError(f"unknown env id {env_id!r}; registered: {valid}")
    env = gym.make(env_id)
    try:
        return "\n".join(_card_lines(env_id, env))
    finally:
        env.close()


def _card_lines(env_id: str, env: gym.Env[Any, Any]) -> list[str]:
    body, controller = body_of(env), controller_of(env)
    spec = env.spec
    lines = [f"# {env_id}", "", f"entry point `{spec.entry_point if spec else '?'}`", ""]
    lines += [
        f"- action: {env.action_space}",
        f"- observation: {env.observation_space}",
        f"- clocks: physics {1e3 * float(body.model.opt.timestep):g} ms, sensor sample {1e3 * body.sample_dt:g} ms, "
        f"control tick {1e3 * body.tick_dt:g} ms, env step {1e3 * body.dt:g} ms",
        f"- episode: {spec.max_episode_steps if spec else '?'} steps; legs {', '.join(body.leg_names)}",
        "",
    ]
    lines += _action_lines(env, body, controller)
    lines += ["", "## Keywords (gym.make)", ""]
    lines += [f"- `{name}` = {default!r}" for name, default in _keywords(type(body), controller).items()]
    lines += ["", f"`design` by name (None: the model card's body): {', '.join(repr(n) for n in _design_names(body))}"]
    lines += ["", "## Reward weights", ""]
    lines += [f"- `{term}` x {weight:g}" for term, weight in body.reward_weights.items()]
    env.reset(seed=0)
    info = env.step(np.zeros(env.action_space.shape, dtype=np.float32))[-1]
    lines += ["", "## info keys of a step", "", ", ".join(f"`{key}`" for key in sorted(info)), ""]
    for module in (type(controller).__module__ if controller else None, type(body).__module__):
        if module:
            lines += ["## Env card (`" + module + "`)", "", inspect.cleandoc(sys.modules[module].__doc__ or ""), ""]
    return lines


def _action_lines(env: gym.Env[Any, Any], body: Any, controller: ControllerWrapper | None) -> list[str]:
    if controller is None:
        lines = ["## Action: normalised actuator commands, -1..1 onto each control range", ""]
        lines += ["| # | actuator | control range |", "|---|---|---|"]
        for i in range(body.nu):
            lo, hi = body.model.actuator_ctrlrange[i]
            lines.append(f"| {i} | `{body.model.actuator(i).name}` | {lo:g} .. {hi:g} |")
        return lines
    preset = hand_tuned(env).preset
    lines = [
        f"## Action: controller parameters, -1..1 onto each range (preset `{preset.name}`: `bioloco_gym.hand_tuned`)",
        "",
        "| # | parameter | range | unit | preset | what it is |",
        "|---|---|---|---|---|---|",
    ]
    for i, spec in enumerate(controller.param_specs):
        value = preset.values.get(spec.name)
        shown = "-" if value is None else f"{value:g}"
        lines.append(f"| {i} | `{spec.name}` | {spec.low:g} .. {spec.high:g} | {spec.unit} | {shown} | {spec.doc} |")
    lines += ["", "Preset sources:", ""]
    lines += [f"- `{name}`: {source}" for name, source in preset.sources.items()]
    return lines


def _design_names(body: Any) -> list[str]:
    """The names the body's ``design`` keyword takes: its model module's ``DESIGNS``."""
    return list(sys.modules[type(body.design).__module__].DESIGNS)


def _keywords(body_cls: type, controller: ControllerWrapper | None) -> dict[str, Any]:
    """Every keyword of the id with its default, the body's and the controller's (as ``make_stack`` routes them)."""
    keywords = keyword_defaults(body_cls)
    if controller is not None:
        keywords.update(keyword_defaults(type(controller), "env"))
    return dict(sorted(keywords.items()))
