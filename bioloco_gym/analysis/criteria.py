"""The seed papers' gait criteria, as the issues state them, over a :class:`~bioloco_gym.analysis.gait.GaitReport`.

:func:`~bioloco_gym.analysis.gait.classify` names the nearest gait template (every leg against the reference leg);
these are the pass/fail criteria of the papers' claims, stated over leg *pairs*: a trot is "diagonal legs within
0.12 cycles, lateral pairs 0.5 +- 0.12 apart" (seed 004 as issue 2 states it), a pace the same with ipsilateral and
left-right pairs (seed 000, issue 6), a pronk "all four legs within 0.1 cycles of each other" (seed 000), a biped's
alternation its right leg 0.5 +- 0.1 cycles after its left (seed 002, issue 5). Tests, scripts and users check a
claim with one definition, and a script reports the same deviation a test compares with its tolerance.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from itertools import combinations

import numpy as np

from bioloco_gym.analysis.gait import GaitReport, circular_distance

#: Pairs of leg indices.
LegPairs = tuple[tuple[int, int], ...]

#: Quadruped leg indices, in the order of ``info["foot_contact"]`` (analysis.gait): LF, RF, LH, RH.
LF, RF, LH, RH = range(4)
#: Biped leg indices: left, right.
LEFT, RIGHT = range(2)


@dataclass(frozen=True)
class PhasePattern:
    """A gait as relations between leg pairs: some touch down together, others half a cycle apart.

    Attributes:
        together: Pairs whose touchdowns coincide.
        apart: Pairs whose touchdowns are half a cycle apart.
    """

    together: LegPairs
    apart: LegPairs

    def deviation(self, relative_phase: Sequence[float]) -> float:
        """The largest distance (cycles) of any pair from its relation; NaN when a leg does not step."""
        phases = np.asarray(relative_phase, dtype=float)
        if np.isnan(phases).any():
            return float("nan")
        same = [circular_distance(phases[i], phases[j]) for i, j in self.together]
        half = [abs(circular_distance(phases[i], phases[j]) - 0.5) for i, j in self.apart]
        return float(max(same + half))

    def holds(self, report: GaitReport, tol: float) -> bool:
        """Whether every pair of ``report`` keeps its relation within ``tol`` cycles (False if a leg does not step)."""
        return bool(self.deviation(report.relative_phase) <= tol)


#: Diagonal pairs (LF-RH, RF-LH) together, lateral pairs (LF-LH, RF-RH) half a cycle apart.
TROT = PhasePattern(together=((LF, RH), (RF, LH)), apart=((LF, LH), (RF, RH)))
#: Ipsilateral pairs (LF-LH, RF-RH) together, left and right (LF-RF, LH-RH) half a cycle apart.
PACE = PhasePattern(together=((LF, LH), (RF, RH)), apart=((LF, RF), (LH, RH)))
#: All four feet together: every pair.
PRONK = PhasePattern(together=tuple(combinations(range(4), 2)), apart=())
#: A biped's left and right half a cycle apart.
ALTERNATION = PhasePattern(together=(), apart=((LEFT, RIGHT),))


def is_trot(report: GaitReport, tol: float = 0.12) -> bool:
    """Issue 2's trot (seed 004): :data:`TROT` within ``tol`` cycles."""
    return TROT.holds(report, tol)


def is_pace(report: GaitReport, tol: float = 0.12) -> bool:
    """Issue 6's pace (seed 000, section 3.2): :data:`PACE` within ``tol`` cycles."""
    return PACE.holds(report, tol)


def is_pronk(report: GaitReport, tol: float = 0.1) -> bool:
    """Issue 6's pronk (seed 000, section 3.1): all four feet within ``tol`` cycles of each other."""
    return PRONK.holds(report, tol)


def alternates(report: GaitReport, tol: float = 0.1) -> bool:
    """Issue 5's alternating gait (seed 002): labelled so, and :data:`ALTERNATION` within ``tol`` cycles."""
    return report.label == "alternating" and ALTERNATION.holds(report, tol)


#: Each issue's criterion by gait name, with the number of legs it is stated for (the benchmark checks the paper's
#: gait of every condition with it).
CRITERIA: dict[str, tuple[int, Callable[[GaitReport], bool]]] = {
    "trot": (4, is_trot),
    "pace": (4, is_pace),
    "pronk": (4, is_pronk),
    "alternating": (2, alternates),
}
