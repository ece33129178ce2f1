"""The body-env base class: MuJoCo loading, the tick loop, sensing at a fixed rate, safety and rendering.

A body env knows its robot only. Time is organised in three nested clocks, all fixed per env and stated on
each env card:

* physics substep: ``model.opt.timestep`` (divided by every body's ``timestep_divisor`` keyword, default 1, with
  the substeps per sample multiplied by it, so that every other clock stays: a check of timestep convergence);
* sensor sample: ``substeps_per_sample`` substeps; power and foot contact are sampled at this rate, as the
  real robots' sensor buses do (Lilibot: 180 Hz), and handed to analysis in ``info``. Where the model records
  them (:mod:`bioloco_gym.envs.sample_history`) and nothing in the scene moves between samples, MuJoCo takes the
  samples inside ``mj_step`` and a tick is one call; otherwise the tick steps sample by sample. Both give the same
  samples bit for bit;
* control tick: ``samples_per_tick`` samples; actuator commands change only at ticks. Controller wrappers
  drive the body through :meth:`MujocoBodyEnv.tick` so that a neural controller runs at its paper's rate;
* env step: ``ticks_per_step`` ticks (``dt``); :meth:`MujocoBodyEnv.step` holds one command for all of them.
"""

from __future__ import annotations

import inspect
import math
from abc import abstractmethod
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Any, ClassVar, TypeVar

import gymnasium as gym
import mujoco
import numpy as np
from gymnasium import spaces

from bioloco_gym.assets import asset_path
from bioloco_gym.envs.push import PushSpec, push_from_keyword
from bioloco_gym.envs.sample_history import PREFIX as HISTORY_PREFIX
from bioloco_gym.envs.sample_history import HistoryRequest, SampleHistory, add_history_sensors
from bioloco_gym.validation import finite_number, non_negative, positive_int


def require_display() -> None:
    """Raise ``ValueError`` where ``render_mode="human"`` cannot open MuJoCo's viewer window.

    Without a display MuJoCo's viewer does not raise: its C code prints "could not initialize GLFW" and ends the
    process, so a training run started with the wrong mode would die at its first frame. GLFW's own ``init``
    reports the same failure as a return value, so the env asks it first, at construction.
    """
    import warnings

    headless = 'on a headless machine use render_mode="rgb_array" (with MUJOCO_GL=egl or osmesa), or `bioloco render`'
    try:
        import glfw  # what mujoco's viewer opens its window with
    except ImportError as err:  # pyglfw raises this where the GLFW library itself is missing
        raise ValueError(f'render_mode="human" needs GLFW for MuJoCo\'s viewer ({err}); {headless}') from err
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # glfw reports the failure as a warning as well as the return value
        if glfw.init():
            return
    raise ValueError(
        f'render_mode="human" needs a display for MuJoCo\'s viewer window and GLFW found none (DISPLAY or '
        f"WAYLAND_DISPLAY); {headless}"
    )


@dataclass(frozen=True, kw_only=True)
class Clock:
    """The nested clocks of a body env (see the module docstring).

    Attributes:
        substeps_per_sample: Physics substeps per sensor sample.
        samples_per_tick: Sensor samples per control tick.
        ticks_per_step: Control ticks per env step.
    """

    substeps_per_sample: int
    samples_per_tick: int
    ticks_per_step: int

    @property
    def substeps_per_step(self) -> int:
        """Physics substeps in one env step."""
        return self.substeps_per_sample * self.samples_per_tick * self.ticks_per_step

    def __post_init__(self) -> None:
        for name in ("substeps_per_sample", "samples_per_tick", "ticks_per_step"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} must be a positive integer")


def refined_clock(clock: Clock, timestep_divisor: int) -> Clock:
    """The clock of a body whose physics timestep is divided by ``timestep_divisor``.

    Its substeps per sample are multiplied by ``timestep_divisor``: every sample, tick and env step lasts as long.
    """
    return replace(
        clock, substeps_per_sample=clock.substeps_per_sample * positive_int("timestep_divisor", timestep_divisor)
    )


class MujocoBodyEnv(gym.Env[np.ndarray, np.ndarray]):
    """Shared machinery of every body env; subclasses add the robot.

    Subclasses provide the model XML, sensors, observation, reward terms and termination. Actions are
    normalised actuator commands in [-1, 1] mapped linearly onto the actuators' ``ctrlrange``.

    ``reset_noise_scale`` (every body env's keyword, default 0): at each reset, every hinge angle moves by up to
    that many rad and every hinge and free-joint velocity by up to that many rad/s or m/s (uniform, drawn from the
    env's seeded generator, so ``reset(seed)`` repeats it). 0 keeps the exact standing start of the env card.

    ``timestep_divisor`` (every body env's keyword, default 1): the physics timestep divided by it and each sensor
    sample that many times more substeps, every other clock (samples, ticks, env steps) unchanged; to check that a
    result is the robot's and not the integrator's (README, "Timestep convergence"). It multiplies the physics cost.

    ``push`` (every body env's keyword, default None): ``(start_s, duration_s, (fx, fy, fz))``, a constant force in
    newtons (world frame) on the trunk's centre of mass (the body named by :attr:`trunk_body`) over that window, in
    whole control ticks (:mod:`bioloco_gym.envs.push`): a hand push, or a push-recovery test.
    """

    metadata: dict[str, Any] = {  # noqa: RUF012  (gymnasium declares it as an instance attribute)
        "render_modes": ["human", "rgb_array", "depth_array"],
        "render_fps": 20,
    }
    #: Robot weight m g (N), including any payload; set by the subclass.
    weight: float
    #: Leg names in the order of ``info["foot_contact"]``.
    leg_names: tuple[str, ...] = ()
    #: Scene names the ``terrain`` keyword takes (``envs_assets/<robot>/scene_<name>.xml``), default first.
    terrains: ClassVar[tuple[str, ...]] = ()
    #: Debounce of the foot contact switches for gait analysis: (longest swing gap filled, shortest stance
    #: kept), seconds. A robot whose feet bounce at touchdown sets longer ones (see its env card).
    contact_debounce: ClassVar[tuple[float, float]] = (0.06, 0.04)
    #: Analysis window (s) at the end of a run for the gait metrics: several strides of this robot's gait.
    gait_window_s: ClassVar[float] = 5.0
    #: Observation indices of event sensors that read only what the default scene lacks (a switch that only an obstacle
    #: presses, a range sensor with nothing in range on open ground); each robot tests them in the scene made for them.
    event_observations: ClassVar[tuple[int, ...]] = ()
    #: Whether :meth:`_before_substeps` moves something in the scene; when False the sample loop skips the call.
    drives_scene: bool = False
    #: The body a ``push`` acts on (the robot's trunk or torso).
    trunk_body: ClassVar[str] = "torso"
    _WARN_BADQACC = int(mujoco.mjtWarning.mjWARN_BADQACC)
    _WARN_BADQPOS = int(mujoco.mjtWarning.mjWARN_BADQPOS)
    _WARN_BADQVEL = int(mujoco.mjtWarning.mjWARN_BADQVEL)
    #: Every observation element is clipped to +-OBS_LIMIT (only unstable physics gets near it).
    OBS_LIMIT = 1000.0
    #: Reward weights: the one place where the terms of :meth:`reward_terms` are weighted. With a
    #: ``target_speed`` the tracking term (weight 2) outweighs the forward term above the target, so the
    #: optimum is the commanded speed.
    reward_weights: ClassVar[dict[str, float]] = {
        "forward_velocity": 1.0,
        "power": -0.01,
        "fall": -1.0,
        "speed_tracking": 2.0,
    }

    def __init__(
        self,
        *,
        model: mujoco.MjModel,
        clock: Clock,
        render_mode: str | None = None,
        target_speed: float | None = None,
        camera: str = "track",
        render_size: tuple[int, int] = (480, 640),
        robot_actuators: int | None = None,
        reset_noise_scale: float = 0.0,
        timestep_divisor: int = 1,
        push: PushSpec | None = None,
    ) -> None:
        self.reset_noise_scale = non_negative("reset_noise_scale", reset_noise_scale)
        self.push = push_from_keyword(push)
        self.timestep_divisor = positive_int("timestep_divisor", timestep_divisor)
        if self.timestep_divisor > 1:
            model.opt.timestep = float(model.opt.timestep) / self.timestep_divisor
            clock = refined_clock(clock, self.timestep_divisor)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be None or one of {self.metadata['render_modes']}, got {render_mode!r}")
        if render_mode == "human":
            require_display()
        self.target_speed = None if target_speed is None else finite_number("target_speed (m/s, or None)", target_speed)
        self.model = model
        self.data = mujoco.MjData(model)
        self.clock = clock
        self.sample_dt = float(model.opt.timestep) * clock.substeps_per_sample
        self.tick_dt = self.sample_dt * clock.samples_per_tick
        self.dt = self.tick_dt * clock.ticks_per_step
        self._time_tolerance = 0.5 * float(model.opt.timestep)
        self.render_mode = render_mode
        self._camera = camera
        self._render_size = render_size
        self._renderer: mujoco.Renderer | None = None
        self._viewer: Any = None
        self.metadata = {**self.metadata, "render_fps": int(round(1.0 / self.dt))}

        # The robot's actuators come first; a scene may add its own after them (e.g. a treadmill belt).
        self.nu = model.nu if robot_actuators is None else int(robot_actuators)
        lo, hi = model.actuator_ctrlrange[: self.nu].T.copy()
        self._ctrl_lo, self._ctrl_hi = lo, hi
        self._ctrl_mid = 0.5 * (lo + hi)
        self._ctrl_half = 0.5 * (hi - lo)
        self.action_space = spaces.Box(-1.0, 1.0, (self.nu,), dtype=np.float32)
        self._init_qpos = self.data.qpos.copy()
        self._init_qvel = self.data.qvel.copy()
        self._disturbed_qpos, self._disturbed_qvel = _hinge_and_free_coordinates(model)
        self._warning_counters = self._watch_warnings()
        self._push_body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, self.trunk_body)
        if self.push is not None and self._push_body < 0:
            raise ValueError(
                f"push needs a body named {self.trunk_body!r} (the class's trunk_body); the model lacks it"
            )

        n_samples = clock.samples_per_tick * clock.ticks_per_step
        self._sampled_adr = np.zeros(0, dtype=int)
        self._sensor_noise = 0.0
        self._sensor_buf = np.zeros((n_samples, 0))
        self._noise_buf = np.zeros((n_samples, 0))
        self._latest_sample = np.zeros(0)
        self._history: SampleHistory | None = None
        self._substeps_per_tick = clock.substeps_per_sample * clock.samples_per_tick
        self._force_buf = np.zeros((n_samples, self.nu))
        self._velocity_buf = np.zeros((n_samples, self.nu))
        self._sample_index = 0
        self._unstable = False
        self._last_obs: np.ndarray | None = None

    # ----------------------------------------------------------------------------------------- clocks
    # The clock lengths are fixed at construction (``model.opt.timestep`` does not change), so they are plain
    # attributes set in ``__init__``: the step loop reads them many times and a property call costs more.
    #: Seconds between sensor samples.
    sample_dt: float
    #: Seconds per control tick.
    tick_dt: float
    #: Seconds per env step.
    dt: float

    # ---------------------------------------------------------------------------------- robot hooks
    @abstractmethod
    def _observation(self) -> np.ndarray:
        """The observation from simulated sensors."""

    @abstractmethod
    def _on_tick(self, latest_sample: np.ndarray) -> None:
        """Update the sensor values a controller reads at a tick from the tick's last (noisy) sample."""

    @abstractmethod
    def foot_contact(self) -> np.ndarray:
        """Current foot contact flags from the simulated foot sensors, one per leg."""

    @abstractmethod
    def _contacts_from_samples(self, samples: np.ndarray) -> np.ndarray:
        """(n, legs) contact flags from (n, sampled sensors) noisy samples, vectorised."""

    @abstractmethod
    def _power_from_samples(self, forces: np.ndarray, velocities: np.ndarray) -> np.ndarray:
        """(n,) electrical power (W) from (n, nu) actuator forces and velocities (the actuator model's)."""

    def reward_terms(self, x_velocity: float, energy: float, fallen: bool) -> dict[str, float]:
        """Unweighted reward terms of one env step, shared by every robot.

        ``forward_velocity`` (m/s over ground or belt), ``power`` (mean electrical power per weight, P / (m g),
        in m/s, so that its ratio to speed is the cost of transport), ``fall`` (1 on the step of a fall), and,
        only with a ``target_speed``, ``speed_tracking`` = -|v - v_target|.
        """
        terms = {
            "forward_velocity": x_velocity,
            "power": energy / self.dt / self.weight,
            "fall": float(fallen),
        }
        if self.target_speed is not None:
            terms["speed_tracking"] = -abs(x_velocity - self.target_speed)
        return terms

    @abstractmethod
    def has_fallen(self) -> bool:
        """Whether the robot has fallen (the episode ends)."""

    def _reset_robot(self) -> None:
        """Hook for robot-specific reset (sensor filters, noise); called after qpos is reset."""

    def _before_substeps(self) -> None:
        """Hook run once per sample before the physics substeps (e.g. moving a tilting plane)."""

    def _extra_info(self) -> dict[str, Any]:
        """Robot-specific entries of ``info``."""
        return {}

    # --------------------------------------------------------------------------------- command path
    def command_from_action(self, action: np.ndarray) -> np.ndarray:
        """Map a normalised action in [-1, 1] to actuator controls.

        Raises:
            ValueError: if the action has the wrong shape or holds NaN or infinity.
        """
        return self._ctrl_mid + self._ctrl_half * np.clip(self.validated_action(action), -1.0, 1.0)

    def validated_action(self, action: np.ndarray) -> np.ndarray:
        """``action`` as float64 after checking its shape and that it is finite.

        Raises:
            ValueError: if the action has the wrong shape or holds NaN or infinity.
        """
        action = np.asarray(action, dtype=np.float64)
        if action.shape != self.action_space.shape:
            raise ValueError(f"action must have shape {self.action_space.shape}, got {action.shape}")
        if not np.isfinite(action).all():  # the method: np.all's dispatch costs more than the check
            raise ValueError("action holds NaN or infinite values")
        return action

    def tick(self, ctrl: np.ndarray) -> None:
        """Hold actuator controls ``ctrl`` for one control tick, sampling sensors and power on the way.

        Controller wrappers call this once per neural tick; :meth:`step` calls it ``ticks_per_step`` times.
        """
        if self._unstable:
            return
        self._apply_command(ctrl)
        data = self.data
        tick_start = float(data.time)
        if self.push is not None:
            push = self.push
            data.xfrc_applied[self._push_body, :3] = (
                push.force_n if push.active(tick_start, self._time_tolerance) else (0.0, 0.0, 0.0)
            )
        if self._history is not None:
            # MuJoCo records the samples (sample_history): the whole tick is one call, and the sampled sensors'
            # sensordata after it is the tick's last sample.
            mujoco.mj_step(self.model, data, nstep=self._substeps_per_tick)
            i = self._sample_index + self.clock.samples_per_tick
            latest = data.sensordata.take(self._sampled_adr, out=self._latest_sample)
        else:
            i = self._sample_loop()
            latest = self._sensor_buf[i - 1]
        self._sample_index = i
        self._on_tick(np.add(latest, self._noise_buf[i - 1], out=self._latest_sample))
        # A reset by MuJoCo (bad accelerations) restarts the clock: a tick that did not advance it by its full
        # length is the cheap sign, checked every tick so that a controller stops driving a broken state.
        if abs(float(data.time) - tick_start - self.tick_dt) > self._time_tolerance:
            self._unstable = True

    def _sample_loop(self) -> int:
        """Step one tick sample by sample, copying each sample into the buffers; returns the new sample index.

        The path of envs whose scene moves between samples (:meth:`_before_substeps`) or that record no history.
        """
        model, data = self.model, self.data
        substeps = self.clock.substeps_per_sample
        hook = self._before_substeps if self.drives_scene else None
        sensordata, adr = data.sensordata, self._sampled_adr
        forces, velocities = data.actuator_force[: self.nu], data.actuator_velocity[: self.nu]
        sensor_buf, force_buf, velocity_buf = self._sensor_buf, self._force_buf, self._velocity_buf
        i = self._sample_index
        for _ in range(self.clock.samples_per_tick):
            if hook is not None:
                hook()
            mujoco.mj_step(model, data, nstep=substeps)
            # Only copies here; everything derived from the samples is computed once per step, vectorised.
            sensordata.take(adr, out=sensor_buf[i])
            force_buf[i] = forces
            velocity_buf[i] = velocities
            i += 1
        return i

    def _apply_command(self, ctrl: np.ndarray) -> None:
        """Turn a tick's command into MuJoCo controls (default: the actuator controls themselves, clipped).

        A body whose actuators have dynamics MuJoCo does not model (e.g. valves and muscle pressures) overrides
        this; it runs once per control tick, before the tick's physics substeps.
        """
        # np.minimum(np.maximum()) is np.clip without its Python-level dispatch, which costs more than the
        # arithmetic on arrays this small; the same holds in the other per-tick and per-step clips.
        held = self.data.ctrl[: self.nu]
        np.minimum(np.maximum(ctrl, self._ctrl_lo, out=held), self._ctrl_hi, out=held)

    def configure_sampling(self, sensor_adr: np.ndarray, noise_std: float) -> None:
        """Declare the ``sensordata`` entries sampled at the sensor rate and their Gaussian noise (std)."""
        n_samples = self._force_buf.shape[0]
        self._sampled_adr = np.asarray(sensor_adr, dtype=int)
        self._sensor_noise = float(noise_std)
        self._sensor_buf = np.zeros((n_samples, len(self._sampled_adr)))
        self._noise_buf = np.zeros_like(self._sensor_buf)
        self._latest_sample = np.zeros(len(self._sampled_adr))
        # Sampling inside mj_step where the model records the samples and nothing in the scene moves between them.
        records = any(self.model.sensor(i).name.startswith(HISTORY_PREFIX) for i in range(self.model.nsensor))
        self._history = (
            SampleHistory(self.model, self._sampled_adr, self.nu, self.clock.substeps_per_sample)
            if records and not self.drives_scene
            else None
        )

    def observation_box(self, size: int) -> spaces.Box:
        """The observation space of ``size`` elements within the clip limit."""
        return spaces.Box(-self.OBS_LIMIT, self.OBS_LIMIT, (size,), dtype=np.float32)

    def _clipped_observation(self) -> np.ndarray:
        obs = np.minimum(np.maximum(self._observation(), -self.OBS_LIMIT), self.OBS_LIMIT)
        if not np.isfinite(obs).all():  # only NaN survives the clip
            obs = np.nan_to_num(obs, nan=0.0)
        return obs.astype(np.float32)

    def _watch_warnings(self) -> tuple[Any, ...]:
        """Live views of MuJoCo's bad-acceleration, -position and -velocity warning counters of ``self.data``.

        Held rather than looked up each step (the lookup costs more than the check); they do not pickle, so
        :meth:`__setstate__` makes them anew for the copy's own ``data``.
        """
        warnings = self.data.warning
        return tuple(warnings[k] for k in (self._WARN_BADQACC, self._WARN_BADQPOS, self._WARN_BADQVEL))

    def __getstate__(self) -> dict[str, Any]:
        state = self.__dict__.copy()
        del state["_warning_counters"]
        return state

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__dict__.update(state)
        self._warning_counters = self._watch_warnings()

    def _physics_failed(self) -> bool:
        # MuJoCo's warning counters only grow until the next reset, so one read per step sees any bad
        # acceleration, position or velocity since the episode began (also one in an episode's first substep,
        # which the per-tick clock check cannot tell from a start).
        bad_qacc, bad_qpos, bad_qvel = self._warning_counters
        return bad_qacc.number + bad_qpos.number + bad_qvel.number > 0

    def begin_step(self) -> None:
        """Start the sample buffers of a new env step (called by :meth:`step` and controller wrappers)."""
        self._sample_index = 0
        self._x_start = float(self.data.qpos[0])
        if self._sensor_noise > 0:  # one draw per step, in the order the samples are taken
            # In place, and the same numbers as normal(0, std, shape), which is std times these draws.
            self.np_random.standard_normal(out=self._noise_buf)
            self._noise_buf *= self._sensor_noise

    def finish_step(self) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        """Observation, reward, termination and info at the end of an env step."""
        n = max(self._sample_index, 1)
        if not self._unstable and self._physics_failed():
            self._unstable = True
        if self._history is not None and not self._unstable and self._sample_index > 0:
            self._history.read(self.data, self._sample_index, self._sensor_buf, self._force_buf, self._velocity_buf)
        if self._unstable:
            obs = self._last_obs if self._last_obs is not None else self._clipped_observation() * 0
            info = self._base_info(n)
            info["physics_unstable"] = True
            return obs.astype(np.float32), 0.0, True, False, info
        obs = self._clipped_observation()
        self._last_obs = obs
        fallen = self.has_fallen()
        info = self._base_info(n)
        energy = self._step_power_sum * self.sample_dt
        terms = self.reward_terms(info["x_velocity"], energy, fallen)
        reward = float(sum(self.reward_weights[k] * v for k, v in terms.items()))
        info.update({f"reward_{k}": v for k, v in terms.items()})
        info["fallen"] = fallen
        info["physics_unstable"] = False
        if self.render_mode == "human":
            self.render()
        return obs, reward, fallen, False, info

    def _base_info(self, n: int) -> dict[str, Any]:
        distance = float(self.data.qpos[0]) - self._x_start
        samples = self._sensor_buf[:n] + self._noise_buf[:n]
        self._step_power = self._power_from_samples(self._force_buf[:n], self._velocity_buf[:n])
        self._step_power_sum = float(self._step_power.sum())
        return {
            "foot_contact": self.foot_contact(),
            "foot_contact_samples": self._contacts_from_samples(samples),
            "x_velocity": distance / (n * self.sample_dt),
            "power": self._step_power_sum / n,
            "fallen": False,
            "time": float(self.data.time),
            **self._extra_info(),
        }

    # ------------------------------------------------------------------------------------- gym API
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        mujoco.mj_resetData(self.model, self.data)
        self.data.qpos[:] = self._init_qpos
        self.data.qvel[:] = self._init_qvel
        if self.reset_noise_scale > 0:
            self._disturb_start()
        self._unstable = False
        self._reset_robot()
        mujoco.mj_forward(self.model, self.data)
        self._noise_buf[:] = 0.0
        self._sample_index = 0
        np.take(self.data.sensordata, self._sampled_adr, out=self._sensor_buf[0])
        self._force_buf[0] = self.data.actuator_force[: self.nu]
        self._velocity_buf[0] = self.data.actuator_velocity[: self.nu]
        self._on_tick(self._sensor_buf[0])
        self.begin_step()
        obs = self._clipped_observation()
        self._last_obs = obs
        info = self._base_info(1)
        self._sample_index = 0
        info["x_velocity"] = 0.0
        info["power"] = 0.0
        info["physics_unstable"] = False
        return obs, info

    def _disturb_start(self) -> None:
        """Add the seeded start disturbance of ``reset_noise_scale`` (see :func:`_hinge_and_free_coordinates`).

        A robot built left-right symmetric stays exactly symmetric in simulation, which no real robot is: a gait
        whose symmetric state is unstable would then hold only until rounding errors grow. A small random start
        (uniform in +-scale on the hinge angles, rad, and on the velocities of the hinge and free joints, rad/s
        and m/s) is the imperfect robot; the draw comes from the env's generator, so ``reset(seed)`` repeats it.
        """
        scale, rng = self.reset_noise_scale, self.np_random
        self.data.qpos[self._disturbed_qpos] += rng.uniform(-scale, scale, len(self._disturbed_qpos))
        self.data.qvel[self._disturbed_qvel] += rng.uniform(-scale, scale, len(self._disturbed_qvel))

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        ctrl = self.command_from_action(action)
        self.begin_step()
        for _ in range(self.clock.ticks_per_step):
            self.tick(ctrl)
        return self.finish_step()

    def render(self) -> np.ndarray | None:
        if self.render_mode is None:
            gym.logger.warn("render() called without a render_mode")
            return None
        if self.render_mode == "human":
            if self._viewer is None:
                from mujoco import viewer  # needs a display; imported only for "human"

                self._viewer = viewer.launch_passive(self.model, self.data)
            self._viewer.sync()
            return None
        if self._renderer is None:
            height, width = self._render_size
            self._renderer = mujoco.Renderer(self.model, height, width)
        self._renderer.update_scene(self.data, camera=self._camera)
        if self.render_mode == "depth_array":
            self._renderer.enable_depth_rendering()
            frame = self._renderer.render()
            self._renderer.disable_depth_rendering()
            return frame
        return self._renderer.render()

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        if self._viewer is not None:
            self._viewer.close()
            self._viewer = None


class ForceSensingBodyEnv(MujocoBodyEnv):
    """A body whose foot switches are force sensors: the sensors :meth:`configure_sampling` samples, one per leg.

    Lilibot, DACBOT and the ML-CPG and pneumatic quadrupeds sense ground contact this way (UBot's feet are
    micro-switches). The subclass's ``__init__`` allocates :attr:`foot_force` and sets :attr:`contact_threshold_n`.
    """

    #: (legs,) the last tick's force readings (N), clipped at 0: a noisy sample of an unloaded foot reads below it.
    foot_force: np.ndarray
    #: The foot switch's threshold (N).
    contact_threshold_n: float
    #: Whether a force equal to the threshold counts as contact (the pneumatic seed's stance "at >= 5 N");
    #: otherwise only a force above it does.
    contact_at_threshold: bool = False

    def _on_tick(self, latest_sample: np.ndarray) -> None:
        np.maximum(latest_sample, 0.0, out=self.foot_force)

    def foot_contact(self) -> np.ndarray:
        return self._contacts_from_samples(self.foot_force)

    def _contacts_from_samples(self, samples: np.ndarray) -> np.ndarray:
        if self.contact_at_threshold:
            return samples >= self.contact_threshold_n
        return samples > self.contact_threshold_n


def roll_pitch(quat: np.ndarray) -> tuple[float, float]:
    """Roll (right side down positive) and pitch (nose down positive) of a body quaternion (w, x, y, z), rad."""
    w, x, y, z = quat.tolist()  # scalar maths: numpy is slower on four numbers
    roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
    return roll, pitch


def _hinge_and_free_coordinates(model: mujoco.MjModel) -> tuple[np.ndarray, np.ndarray]:
    """The coordinates a start disturbance moves: hinge angles (qpos), and hinge and free-joint velocities (qvel).

    Slide joints are left alone: in these scenes they are the planar robot's frame guides (DACBOT) and treadmill
    belts, whose start the scene sets.
    """
    hinge = np.flatnonzero(model.jnt_type == mujoco.mjtJoint.mjJNT_HINGE)
    free = np.flatnonzero(model.jnt_type == mujoco.mjtJoint.mjJNT_FREE)
    qpos = model.jnt_qposadr[hinge]
    qvel = np.concatenate([model.jnt_dofadr[hinge], *(model.jnt_dofadr[j] + np.arange(6) for j in free)])
    return qpos.astype(int), np.sort(qvel).astype(int)


def object_ids(model: mujoco.MjModel, kind: mujoco.mjtObj, names: Sequence[str]) -> np.ndarray:
    """MuJoCo ids of the named objects of one kind (joints, sensors, geoms, ...), in the order of ``names``."""
    return np.array([mujoco.mj_name2id(model, kind, n) for n in names])


BodyT = TypeVar("BodyT", bound=MujocoBodyEnv)


def keyword_names(cls: type, *skip: str) -> set[str]:
    """Keyword argument names of a class's constructor (minus ``self`` and ``skip``)."""
    return set(keyword_defaults(cls, *skip))


def keyword_defaults(cls: type, *skip: str) -> dict[str, Any]:
    """Keyword arguments of a class's constructor (minus ``self`` and ``skip``) with their defaults.

    A parameter without a default maps to ``inspect.Parameter.empty``.
    """
    parameters = inspect.signature(cls).parameters
    return {name: p.default for name, p in parameters.items() if name not in {"self", *skip}}


def check_keywords(given: dict[str, Any], valid: set[str]) -> None:
    """Raise a ``ValueError`` naming the valid keywords if ``given`` has others."""
    unknown = set(given) - valid
    if unknown:
        raise ValueError(f"unknown keyword arguments {sorted(unknown)}; valid: {sorted(valid)}")


def make_body(body_cls: type[BodyT], **kwargs: Any) -> BodyT:
    """Build a body env, turning unknown keywords into a ``ValueError`` that lists the valid ones."""
    check_keywords(kwargs, keyword_names(body_cls))
    return body_cls(**kwargs)


def body_of(env: gym.Env[Any, Any]) -> MujocoBodyEnv:
    """The bioloco body env underneath any stack of wrappers.

    Raises:
        TypeError: if ``env`` is not a bioloco env.
    """
    body = env.unwrapped
    if not isinstance(body, MujocoBodyEnv):
        raise TypeError(f"{env} is not a bioloco_gym env")
    return body


def load_scene(
    robot: str,
    scene: str,
    robot_xml: str,
    *,
    history: HistoryRequest | None = None,
    edit: Callable[[mujoco.MjSpec], None] | None = None,
) -> mujoco.MjModel:
    """Compile ``envs_assets/<robot>/scene_<scene>.xml`` with ``<robot>.xml`` supplied from memory.

    The scene includes the robot file by name; the generated robot MJCF is handed to MuJoCo from memory, so one
    scene file serves every generated variant of the robot. With ``history``, the model also gets the recording
    sensors of :mod:`bioloco_gym.envs.sample_history`, with which the env samples its sensors inside ``mj_step``
    (the physics is the same: sensors do not act on the simulation). ``edit`` changes the scene's spec before it is
    compiled (a keyword's variant of a scene, such as a step's height), so that the variant needs no file of its own.
    """
    path = asset_path(robot, f"scene_{scene}.xml")
    if history is None and edit is None:
        return mujoco.MjModel.from_xml_string(path.read_text(), assets={f"{robot}.xml": robot_xml.encode()})
    spec = mujoco.MjSpec.from_string(path.read_text(), include={f"{robot}.xml": robot_xml.encode()})
    if edit is not None:
        edit(spec)
    if history is not None:
        add_history_sensors(spec, history)
    return spec.compile()
