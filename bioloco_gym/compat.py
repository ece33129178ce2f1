"""What the installed dependencies must offer, checked once at import so that a mismatch is one clear error."""

from __future__ import annotations

#: The oldest MuJoCo the models compile on: Lilibot's servos and DACBOT's motors are ``dcmotor`` actuators, which
#: MuJoCo 3.11 and older reject ("unrecognized element"); it also keeps the sensor histories the envs sample from
#: (``envs.sample_history``). ``pyproject.toml`` asks for the same (a test checks).
MIN_MUJOCO = (3, 12)


def require_mujoco(version: str) -> None:
    """Raise ``ImportError`` naming :data:`MIN_MUJOCO` if MuJoCo ``version`` is older.

    pip enforces the requirement; this is for installs that skip dependency resolution (``--no-deps``, a
    MuJoCo built from source, another package manager).
    """
    found = tuple(int(part) for part in version.split(".")[:2])
    if found < MIN_MUJOCO:
        need = ".".join(map(str, MIN_MUJOCO))
        raise ImportError(f"bioloco_gym needs mujoco >= {need} (its models use dcmotor actuators); found {version}")
