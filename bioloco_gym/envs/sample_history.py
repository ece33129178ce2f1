"""Sensor-rate samples recorded by MuJoCo inside the physics step, read back once per env step.

A body env samples its foot sensors and every robot actuator's force and velocity at the sensor rate, every
``substeps_per_sample`` substeps (:class:`~bioloco_gym.envs.base.Clock`). Sampling from Python means returning from
``mj_step`` for every sample. MuJoCo can keep the samples itself: a sensor with ``nsample`` set keeps a ring of its
last values, one written by each ``mj_step`` from that step's forward pass (``mj_forward`` alone writes none). The
sampled sensors get such a ring and each robot actuator's force and velocity a recording sensor with one, recording
at every substep, as long as an env step; the sample
taken after a sample's last substep (the ``sensordata`` that ``mj_step`` leaves, from the forward pass at the start
of that substep) is every ``substeps_per_sample``-th entry counted back from the newest. The samples are the same
numbers, bit for bit, as the Python loop's (tests/test_sample_history.py).

The ring records every substep rather than using MuJoCo's ``interval`` sampling, because that decides when to sample
by comparing the accumulated ``data.time`` with multiples of the interval, and the rounding of the accumulated time
shifts a sample by a substep now and then (measured: in most env steps of a 150 s Lilibot run).

The decoding below relies on the layout of a history block in ``mjData.history`` (as of MuJoCo 4.1): two header
values, the second the index of the newest entry, then ``nsample`` times, then ``nsample`` values (scalar sensors).
:meth:`SampleHistory.read` checks the newest entry's time against ``data.time`` every call, so a change of layout
raises instead of handing on wrong samples. Every MuJoCo the package supports keeps sensor histories
(:data:`bioloco_gym.compat.MIN_MUJOCO`, 3.12, has ``nsample``; the tests of this module pass on it).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

#: Name prefix of the recording sensors of the actuators: ``sampled/force/<i>``, ``sampled/velocity/<i>``.
PREFIX = "sampled/"


@dataclass(frozen=True, kw_only=True)
class HistoryRequest:
    """What a body env asks :func:`add_history_sensors` to record for it.

    Attributes:
        sensors: Names of the (scalar) sensors sampled at the sensor rate, in the order of ``configure_sampling``.
        actuators: Number of robot actuators (the first ones in the model) whose force and velocity are sampled.
        substeps_per_step: Physics substeps in one env step: the ring length.
    """

    sensors: tuple[str, ...]
    actuators: int
    substeps_per_step: int


def add_history_sensors(spec: mujoco.MjSpec, request: HistoryRequest) -> None:
    """Make ``spec`` record the sampled sensors and every robot actuator's force and velocity at each substep.

    The sampled sensors keep a ring themselves (``nsample``; their ``sensordata`` stays the current value); the
    actuator forces and velocities, which no sensor reports yet, get one recording sensor each.
    """
    ring = request.substeps_per_step
    for name in request.sensors:
        sensor = spec.sensor(name)
        if sensor is None:
            raise ValueError(f"the model has no sensor {name!r} to sample")
        sensor.nsample = ring
    kinds = (("force", mujoco.mjtSensor.mjSENS_ACTUATORFRC), ("velocity", mujoco.mjtSensor.mjSENS_ACTUATORVEL))
    for i, actuator in enumerate(spec.actuators[: request.actuators]):
        for kind, sensor_type in kinds:
            spec.add_sensor(
                name=f"{PREFIX}{kind}/{i}",
                type=sensor_type,
                objtype=mujoco.mjtObj.mjOBJ_ACTUATOR,
                objname=actuator.name,
                nsample=ring,
            )


class SampleHistory:
    """Reads an env step's sensor-rate samples out of the recording sensors of :func:`add_history_sensors`.

    Args:
        model: The compiled model.
        sampled_adr: ``sensordata`` addresses of the sampled sensors (``configure_sampling``'s).
        n_actuators: Robot actuators sampled.
        substeps_per_sample: Substeps between samples.

    Raises:
        ValueError: if the model lacks one of the recording sensors or their rings differ from one env step.
    """

    def __init__(
        self, model: mujoco.MjModel, sampled_adr: np.ndarray, n_actuators: int, substeps_per_sample: int
    ) -> None:
        adr_to_id = {int(model.sensor_adr[i]): i for i in range(model.nsensor)}
        names = [f"{PREFIX}{kind}/{i}" for kind in ("force", "velocity") for i in range(n_actuators)]
        ids = [adr_to_id[int(a)] for a in sampled_adr]
        ids += [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, n) for n in names]
        if min(ids, default=0) < 0 or min(model.sensor_history[ids, 0], default=0) < 1:
            raise ValueError("the model does not record the sampled quantities (add_history_sensors)")
        rings = {int(model.sensor_history[i, 0]) for i in ids}
        if len(rings) != 1:
            raise ValueError(f"the recording sensors keep rings of different lengths: {sorted(rings)}")
        self.ring = rings.pop()
        self.stride = int(substeps_per_sample)
        self.n_sensors = len(sampled_adr)
        self.n_actuators = int(n_actuators)
        self.timestep = float(model.opt.timestep)
        blocks = model.sensor_historyadr[ids].astype(int)
        self._cursor = int(blocks[0]) + 1  # all rings advance together: one cursor stands for every block
        self._newest_time = int(blocks[0]) + 2
        self._values = (blocks + 2 + self.ring)[:, None]
        # Entry offsets back from the newest, oldest sample first: ..., 2 stride, stride, 0.
        self._back = self.stride * np.arange(self.ring // self.stride - 1, -1, -1)

    def read(
        self, data: mujoco.MjData, n: int, sensors: np.ndarray, forces: np.ndarray, velocities: np.ndarray
    ) -> None:
        """Write the last ``n`` samples, oldest first, into the first ``n`` rows of the three buffers.

        Raises:
            RuntimeError: if the newest entry is not from the last substep's forward pass (a layout MuJoCo changed).
        """
        history = data.history
        cursor = int(history[self._cursor])
        if abs(history[self._newest_time + cursor] + self.timestep - data.time) > 0.5 * self.timestep:
            raise RuntimeError(
                "MuJoCo's sensor history does not hold the last substep; see bioloco_gym.envs.sample_history"
            )
        samples = history[self._values + (cursor - self._back[-n:]) % self.ring].T
        k, nu = self.n_sensors, self.n_actuators
        sensors[:n] = samples[:, :k]
        forces[:n] = samples[:, k : k + nu]
        velocities[:n] = samples[:, k + nu :]
