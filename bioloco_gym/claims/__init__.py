"""How each paper's headline claims are measured: the runs, the quantities and the values they are checked against.

The claims tests (``tests/test_*_claims.py``), ``bioloco claims`` (:mod:`~bioloco_gym.claims.reports`, which prints
every number of the README's claim sections), the research scripts (``scripts/``: diagnoses and body searches) and a
user who extends a claim share these definitions, so a number in the README, its test and its report come from one
function.

- :mod:`~bioloco_gym.claims.runs`: rollouts of a controller env under its preset (some values replaced), cached.
- :mod:`~bioloco_gym.claims.lilibot`: seed 004 (Lilibot).
- :mod:`~bioloco_gym.claims.dacbot`: seed 002 (DACBOT).
- :mod:`~bioloco_gym.claims.pneumatic`: seed 000 (the pneumatic quadruped), with the robot.
- :mod:`~bioloco_gym.claims.two_level_cpg`: seed 000's neural model alone (Appendix A), without a body.
- :mod:`~bioloco_gym.claims.reports`: the README's numbers, per system, as lines of text.

The gait criteria themselves (trot, pace, pronk, alternation) live in :mod:`bioloco_gym.analysis.criteria`.
"""
