"""What the body-search scripts share: random bodies drawn from parameter ranges.

``scripts/dacbot_body_search.py``, ``scripts/pneumatic_body_search.py`` and ``scripts/pneumatic_synergy_search.py``
draw the free values of a robot's ``design`` (``DacbotDesign``, ``PneumaticDesign``) uniformly, or log-uniformly
for stiffnesses and similar scale parameters, with a seeded generator, so that every search is reproducible.
"""

from __future__ import annotations

import numpy as np

#: Per parameter: (low, high, drawn log-uniformly).
Ranges = dict[str, tuple[float, float, bool]]


def random_bodies(ranges: Ranges, count: int, rng: np.random.Generator) -> list[dict[str, float]]:
    """``count`` parameter sets drawn from ``ranges`` with ``rng`` (body by body, parameters in ``ranges`` order)."""
    bodies = []
    for _ in range(count):
        body = {}
        for name, (lo, hi, log) in ranges.items():
            body[name] = float(10 ** rng.uniform(np.log10(lo), np.log10(hi)) if log else rng.uniform(lo, hi))
        bodies.append(body)
    return bodies


def within(values: dict[str, float], fraction: float) -> Ranges:
    """Uniform ranges within +-``fraction`` of each of ``values``."""
    return {k: ((1.0 - fraction) * v, (1.0 + fraction) * v, False) for k, v in values.items()}
