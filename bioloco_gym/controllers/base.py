"""What every controller wrapper shares: named parameters behind a normalised action, and the tick loop.

A controller env's action is Box(-1, 1, (n,)); component i is the controller parameter
``param_names[i]``, mapped linearly onto its documented physical range. A controller runs its neural model
once per control tick of the body env (``body.tick``), as many ticks as one env step spans, so the
neural model keeps its paper's rate whatever the RL step.
"""

from __future__ import annotations

from abc import abstractmethod
from dataclasses import dataclass
from typing import Any, TypeVar

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.utils import RecordConstructorArgs

from bioloco_gym.envs.base import MujocoBodyEnv, check_keywords, keyword_names
from bioloco_gym.validation import finite_number


@dataclass(frozen=True, kw_only=True)
class ParamSpec:
    """One controller parameter exposed as an action component.

    Attributes:
        name: Identifier used in presets and ``param_names``.
        low: Physical value at action -1.
        high: Physical value at action +1.
        unit: Unit of the physical value.
        doc: What it is, with the paper symbol.
    """

    name: str
    low: float
    high: float
    unit: str
    doc: str

    def __post_init__(self) -> None:
        if not self.high > self.low:
            raise ValueError(f"{self.name}: high must exceed low")


class ParamMap:
    """Linear map between normalised actions and named physical parameters."""

    def __init__(self, specs: tuple[ParamSpec, ...]) -> None:
        self.specs = specs
        self.names = tuple(s.name for s in specs)
        self._low = np.array([s.low for s in specs])
        self._span = np.array([s.high - s.low for s in specs])

    def to_physical(self, action: np.ndarray) -> np.ndarray:
        """Physical parameter values of a (clipped) normalised action.

        Raises:
            ValueError: on a wrong shape, NaN or infinity.
        """
        action = np.asarray(action, dtype=np.float64)
        if action.shape != (len(self.specs),):
            raise ValueError(f"action must have shape ({len(self.specs)},), got {action.shape}")
        if not np.isfinite(action).all():
            raise ValueError("action holds NaN or infinite values")
        return self._low + self._span * 0.5 * (np.minimum(np.maximum(action, -1.0), 1.0) + 1.0)

    def to_action(self, values: dict[str, float]) -> np.ndarray:
        """Normalised action for named physical values (every parameter must be given).

        Raises:
            ValueError: if a name is missing or unknown, or a value is not a finite number or lies outside its range.
        """
        missing = set(self.names) - set(values)
        unknown = set(values) - set(self.names)
        if missing or unknown:
            raise ValueError(f"parameters must be exactly {list(self.names)}; missing {missing}, unknown {unknown}")
        phys = np.array([finite_number(n, values[n]) for n in self.names])
        action = 2.0 * (phys - self._low) / self._span - 1.0
        if np.any(np.abs(action) > 1.0 + 1e-9):
            raise ValueError(f"values {values} lie outside the parameter ranges")
        return action.astype(np.float32)


class ControllerWrapper(gym.Wrapper[np.ndarray, np.ndarray, np.ndarray, np.ndarray], RecordConstructorArgs):
    """Base of the controller envs: parameter actions, neural state, per-tick control of a body env.

    Subclasses define :attr:`param_specs`, reset their neural state in :meth:`reset_controller`, compute
    actuator controls each tick in :meth:`control_tick`, and report oscillator state in :meth:`cpg_info`.
    The observation is the body observation followed by :meth:`controller_observation`.
    """

    param_specs: tuple[ParamSpec, ...] = ()

    def __init__(self, env: gym.Env[np.ndarray, np.ndarray], **kwargs: Any) -> None:
        RecordConstructorArgs.__init__(self, **kwargs)
        gym.Wrapper.__init__(self, env)
        body = env.unwrapped
        if not isinstance(body, MujocoBodyEnv):
            raise TypeError("a controller wraps a MujocoBodyEnv")
        self.body: MujocoBodyEnv = body
        self.params = ParamMap(self.param_specs)
        self.param_names = self.params.names
        self.action_space = spaces.Box(-1.0, 1.0, (len(self.param_specs),), dtype=np.float32)
        n_extra = self.controller_observation().shape[0]
        n_body = int(np.prod(env.observation_space.shape or (0,)))
        self.observation_space = body.observation_box(n_body + n_extra)

    @abstractmethod
    def reset_controller(self, rng: np.random.Generator) -> None:
        """Reset the neural state, drawing any randomness from ``rng`` (the env's seeded generator)."""

    @abstractmethod
    def control_tick(self, values: np.ndarray) -> np.ndarray:
        """One neural tick with physical parameter ``values``; returns the body's actuator controls."""

    @abstractmethod
    def controller_observation(self) -> np.ndarray:
        """Neural state appended to the body observation (e.g. oscillator outputs)."""

    @abstractmethod
    def cpg_info(self) -> Any:
        """The oscillator outputs or phases for ``info["cpg"]``."""

    def controller_info(self) -> dict[str, Any]:
        """Controller-specific entries of ``info`` (none by default)."""
        return {}

    def neural_stance(self, cpg: np.ndarray) -> np.ndarray | None:
        """(steps, legs) the neural rhythm's stance of each leg from recorded ``info["cpg"]``, or None.

        For controllers whose paper reads a gait off the CPGs themselves (the gait benchmark reports it beside the
        feet's); None where the controller defines no neural stance.
        """
        return None

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        obs, info = self.env.reset(seed=seed, options=options)
        self.reset_controller(self.body.np_random)
        info["cpg"] = self.cpg_info()
        info.update(self.controller_info())  # the same controller keys as every step's info
        return self._observe(obs), info

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        values = self.params.to_physical(action)
        self.body.begin_step()
        for _ in range(self.body.clock.ticks_per_step):
            self.body.tick(self.control_tick(values))
        obs, reward, terminated, truncated, info = self.body.finish_step()
        info["cpg"] = self.cpg_info()
        info["controller_params"] = dict(zip(self.param_names, values.tolist(), strict=True))
        info.update(self.controller_info())
        return self._observe(obs), reward, terminated, truncated, info

    def _observe(self, body_obs: np.ndarray) -> np.ndarray:
        return np.concatenate([body_obs, self.controller_observation()]).astype(np.float32)


ControllerT = TypeVar("ControllerT", bound=ControllerWrapper)


def controller_of(env: gym.Env[Any, Any]) -> ControllerWrapper | None:
    """The controller wrapper inside a stack of wrappers (gym.make's and a user's), or None for a body env."""
    layer: Any = env
    while isinstance(layer, gym.Wrapper):
        if isinstance(layer, ControllerWrapper):
            return layer
        layer = layer.env
    return None


def make_stack(body_cls: type[MujocoBodyEnv], controller_cls: type[ControllerT], **kwargs: Any) -> ControllerT:
    """Build a controller env: each keyword goes to the body or the controller, whichever takes it.

    Raises:
        ValueError: for a keyword neither takes; the message lists the valid ones.
    """
    body_names = keyword_names(body_cls)
    ctrl_names = keyword_names(controller_cls, "env")
    check_keywords(kwargs, body_names | ctrl_names)
    body = body_cls(**{k: v for k, v in kwargs.items() if k in body_names})
    return controller_cls(body, **{k: v for k, v in kwargs.items() if k in ctrl_names})
