"""Which reading of eq. 16's signs gets the ML-CPG quadruped over the hill? python scripts/mlcpg_reflex_readings.py
(about 2 minutes).

Seed 001, section 4.2.1: uphill "a positive angular offset is added to the normal target positions of the foreleg
hips, while a negative angular offset is added to the normal target positions of the hips of the hind legs", and
"the foreleg knees rotate further, with a positive angular offset to reduce the lengths of the legs". The signs are
given in the paper's own joint frames, which are not public. The env's default, ``EQ16_POSTURAL_SIGNS``, reads them
on this model's joints (every hip's + swings the foot forward, every knee's + flexes). This script runs the hill
(90 s, seeds 0-3, preset ``mlcpg_liu2018``) under the other readings, each a ``postural_signs`` tuple (fore hip, hind
hip, fore knee, hind knee), at k_p 0.2 / 0.4 / 0.6 (the seed's working range), and once without the reflex. It
prints each run's furthest torso position (m; the ramp up starts at 1.0 m, the plateau at 2.47 m, the flat beyond
the hill at 4.93 m), F for a fall, * for a crossing. Numbers go on the model card (envs_assets/mlcpg_quadruped/
README.md, "Gap, the slope").
"""

from __future__ import annotations

from typing import Any

from bioloco_gym.claims.mlcpg import crossed_the_hill, hill_run
from bioloco_gym.claims.runs import furthest_x
from bioloco_gym.neural.mlcpg import EQ16_POSTURAL_SIGNS

#: Readings of eq. 16, as (fore hip, hind hip, fore knee, hind knee) multipliers of k_p phi_pitch.
READINGS: dict[str, tuple[float, float, float, float]] = {
    "eq. 16 on this model's joints (the default)": EQ16_POSTURAL_SIGNS,
    "hips alone": (1.0, -1.0, 0.0, 0.0),
    "knees alone": (0.0, 0.0, 1.0, -1.0),
    # With eq. 16's knee offsets (the fore knees flex, the hind ones extend; either moves its foot forward), every hip
    # turned by -k_p phi / 2 keeps each foot under its hip (equal links): the legs only change length, the seed's
    # demand (1).
    "leg length alone (hips -k/2 on every leg)": (-0.5, -0.5, 1.0, -1.0),
    "hip signs swapped (fore feet back, hind feet forward)": (-1.0, 1.0, 1.0, -1.0),
    # A hind leg built as the fore leg's mirror image (x -> -x; the usual way to turn an elbow into a knee) turns its
    # hip the other way for the same sign: eq. 16's "negative" hind offset then swings the hind foot forward too.
    "hind legs mirrored (every foot forward)": (1.0, 1.0, 1.0, -1.0),
}
GAINS = (0.2, 0.4, 0.6)
SEEDS = (0, 1, 2, 3)


def reach(seed: int, **kwargs: Any) -> str:
    """Furthest torso x of one hill run, with F for a fall and * for a crossing."""
    run = hill_run(seed, **kwargs)
    marks = ("F" if run.fallen else "") + ("*" if crossed_the_hill(run) else "")
    return f"{furthest_x(run):.2f}{marks}"


def main() -> None:
    print("without the reflex:", ", ".join(reach(seed, postural_reflex=False) for seed in SEEDS), flush=True)
    for name, signs in READINGS.items():
        for gain in GAINS:
            reaches = ", ".join(reach(seed, postural_signs=signs, values=(("postural_gain", gain),)) for seed in SEEDS)
            print(f"{name}, k_p {gain}: {reaches}", flush=True)


if __name__ == "__main__":
    main()
