"""``bioloco bench sweep``: a gait map, the emerging gait over a grid of one or two parameters.

The figure the CPG literature draws to show where a gait lives in parameter space (which gait appears as the tonic
drive, a feedback gain, a coupling weight or the belt speed changes): every other parameter stays at the paper's preset
(:func:`bioloco_gym.hand_tuned` with the swept values as overrides), every grid point runs for each seed, and the
gait of each run is measured as the gait-emergence benchmark measures it (:func:`bioloco_gym.bench.gaits.run_task`:
the same rollout, gait label, criteria, cycle and speed). Writes ``sweep.md`` (one row per grid point), ``sweep.json``
and ``sweep.csv`` (one row per run) and ``gait_map.png`` into the output folder.

An axis is ``name=v1,v2,...`` or ``name=start:stop:count`` (``count`` values evenly spaced, both ends included): a
controller parameter in its physical units, or a numeric ``gym.make`` keyword (``belt_speed``, ``payload_kg``, ...),
with the names ``bioloco info <id>`` lists.
"""

from __future__ import annotations

import csv
import json
import statistics
from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from itertools import product
from pathlib import Path
from typing import Any

import numpy as np

from bioloco_gym.bench.gaits import BACKENDS, Task, format_number, run_tasks
from bioloco_gym.validation import require_choice

#: A swept controller parameter or ``gym.make`` keyword and its values (physical units).
Axis = tuple[str, tuple[float, ...]]


def parse_axis(spec: str) -> Axis:
    """``"name=0,0.1,0.2"`` or ``"name=0:0.2:3"`` as (name, values).

    Raises:
        ValueError: for a spec without ``=``, values that are not finite numbers or not distinct (a grid point
            twice would be two cells of one map square), or a range without three parts or with fewer than two values.
    """
    name, sep, values = spec.partition("=")
    name = name.strip()
    if not sep or not name or not values.strip():
        raise ValueError(f"a swept parameter is 'name=v1,v2,...' or 'name=start:stop:count', got {spec!r}")
    try:
        if ":" in values:
            parts = values.split(":")
            if len(parts) != 3 or int(parts[2]) < 2:
                raise ValueError
            # Rounded to 12 digits so that 1.7:2.1:3 gives the preset's 1.9, not 1.9000000000000001.
            grid = tuple(float(f"{x:.12g}") for x in np.linspace(float(parts[0]), float(parts[1]), int(parts[2])))
        else:
            grid = tuple(float(x) for x in values.split(","))
    except ValueError:
        raise ValueError(
            f"{spec!r}: values must be numbers, 'v1,v2,...', or a range 'start:stop:count' with count >= 2"
        ) from None
    if not all(np.isfinite(grid)):
        raise ValueError(f"{spec!r}: values must be finite")
    if len(set(grid)) != len(grid):
        raise ValueError(f"{spec!r}: each value once")
    return name, grid


def point_name(values: Mapping[str, float]) -> str:
    """A grid point as ``"feedback_gain=0.03,drive=1.9"`` (the condition column of the results)."""
    return ",".join(f"{name}={value:g}" for name, value in values.items())


def _keyword_axes(env_id: str, axes: Sequence[Axis], env_kwargs: Mapping[str, Any]) -> set[str]:
    """The names of ``axes`` that are ``gym.make`` keywords (the others are controller parameters).

    Raises:
        ValueError: for a sweep the env cannot run: more than two axes, a name twice or also in ``env_kwargs``, a
            name that is neither a parameter nor a keyword (the message lists both), a value out of its range.
    """
    import gymnasium as gym

    import bioloco_gym
    from bioloco_gym.controllers.base import controller_of
    from bioloco_gym.envs.base import body_of, keyword_names

    names = [name for name, _ in axes]
    if not 1 <= len(axes) <= 2:
        raise ValueError(f"a gait map sweeps one or two parameters, got {len(axes)}")
    if len(set(names)) != len(names) or set(names) & set(env_kwargs):
        raise ValueError(f"each name is swept once and not also given as a keyword, got {names} and {dict(env_kwargs)}")
    env = gym.make(env_id, **env_kwargs)
    try:
        controller = controller_of(env)
        if controller is None:
            raise ValueError(f"{env_id} is a body env: a gait map runs a controller env's preset")
        params = controller.param_names
        keywords = keyword_names(type(body_of(env))) | keyword_names(type(controller), "env")
        for name, values in axes:
            if name not in params and name not in keywords:
                raise ValueError(
                    f"{name!r} is neither a parameter of {env_id} ({', '.join(params)}) nor a gym.make keyword "
                    f"({', '.join(sorted(keywords))})"
                )
            for value in values:
                if name in params:
                    bioloco_gym.hand_tuned(env, {name: value})  # raises for a value outside the range
                else:
                    gym.make(env_id, **{**env_kwargs, name: value}).close()  # raises for a value it refuses
    finally:
        env.close()
    return {name for name in names if name not in params}


def bench_sweep(
    env_id: str,
    axes: Sequence[Axis],
    out: str | Path,
    *,
    env_kwargs: Mapping[str, Any] | None = None,
    seeds: Iterable[int] = (0,),
    seconds: float = 20.0,
    workers: int = 2,
    backend: str = "process",
    progress: bool = True,
) -> list[dict[str, Any]]:
    """Run every grid point of ``axes`` for every seed on ``env_id`` and write the gait map into ``out``.

    Returns the runs' results (:func:`bioloco_gym.bench.gaits.run_task`'s dicts, with ``"values"``: the grid point).

    Raises:
        ValueError: for an unknown backend, no seed, more than two axes, a name that is neither a parameter nor a
            keyword of the env (the message lists both) or a value outside its range.
    """
    require_choice("backend", backend, BACKENDS)
    seeds = list(seeds)
    if not seeds:
        raise ValueError("a gait map needs at least one seed")
    kwargs = dict(env_kwargs or {})
    keyword_axes = _keyword_axes(env_id, axes, kwargs)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    points = [dict(zip([n for n, _ in axes], combo, strict=True)) for combo in product(*(v for _, v in axes))]
    runs = [(p, seed) for p in points for seed in seeds]
    tasks = [
        Task(
            env_id,
            point_name(p),
            {**kwargs, **{k: v for k, v in p.items() if k in keyword_axes}},
            seed,
            seconds,
            None,
            overrides=tuple((k, v) for k, v in p.items() if k not in keyword_axes),
        )
        for p, seed in runs
    ]
    results = run_tasks(tasks, workers, backend, progress, desc="bench sweep")
    for (point, _), result in zip(runs, results, strict=True):
        result["values"] = point
    (out / "sweep.json").write_text(json.dumps(results, indent=1, sort_keys=True))
    _write_csv(out / "sweep.csv", results, [n for n, _ in axes])
    summary = summarise(results, points)
    (out / "sweep.md").write_text(_report(env_id, axes, kwargs, seeds, seconds, summary))
    title = " ".join([env_id, *(f"{key}={value}" for key, value in kwargs.items())])
    _map(summary, axes, out / "gait_map.png", title)
    return results


def summarise(results: Sequence[Mapping[str, Any]], points: Sequence[Mapping[str, float]]) -> list[dict[str, Any]]:
    """One entry per grid point: its gait labels over the seeds, the most common one, the median cycle, falls."""
    rows = []
    for point in points:
        runs = [r for r in results if r["values"] == dict(point)]
        labels = Counter(r["label"] for r in runs)
        periods = [r["period"] for r in runs if r["period"] is not None]
        speeds = [r["speed"] for r in runs if r["speed"] is not None]
        cpg = Counter(r["cpg_label"] for r in runs if r["cpg_label"] is not None)
        # The issues' criteria (the mean pattern's leg-pair phases, analysis.criteria) that any run meets.
        criteria = Counter(gait for r in runs for gait, met in r["criteria"].items() if met)
        rows.append(
            {
                "values": dict(point),
                "runs": len(runs),
                "labels": dict(labels),
                # The gait of most seeds (ties: the alphabetically first, so the map is reproducible).
                "gait": min(labels, key=lambda g: (-labels[g], g)),
                "cpg_labels": dict(cpg),
                "criteria": dict(criteria),
                "period": statistics.median(periods) if periods else None,
                "speed": statistics.fmean(speeds) if speeds else None,
                "falls": sum(bool(r["fallen"]) for r in runs),
            }
        )
    return rows


def _write_csv(path: Path, results: Sequence[Mapping[str, Any]], names: Sequence[str]) -> None:
    columns = ["seed", "label", "period", "speed", "specific_resistance", "fallen", "relative_phase", "cpg_label"]
    with path.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow([*names, *columns])
        for r in results:
            cells = [json.dumps(r[c]) if isinstance(r[c], list) else r[c] for c in columns]
            writer.writerow([r["values"][n] for n in names] + cells)


def _counts(labels: Mapping[str, int], runs: int) -> str:
    return ", ".join(f"{label} {labels[label]}/{runs}" for label in sorted(labels)) or "-"


def _report(
    env_id: str,
    axes: Sequence[Axis],
    env_kwargs: Mapping[str, Any],
    seeds: Sequence[int],
    seconds: float,
    summary: Sequence[Mapping[str, Any]],
) -> str:
    names = [n for n, _ in axes]
    lines = [
        f"# Gait map: {env_id}",
        "",
        f"Swept {', '.join(names)}; every other controller parameter at the paper's preset (`bioloco info {env_id}`). "
        f"`gym.make` keywords: {json.dumps(dict(env_kwargs)) if env_kwargs else 'none'}. {seconds:g} s per run, "
        f"seeds {list(seeds)}; the gait of each run over the body's analysis window at the end, as in "
        "`bioloco bench gaits` (a gait is named only if its strides hold it; otherwise it reads irregular; the "
        "criteria column counts the runs whose mean pattern meets the issues' leg-pair criterion for a gait, "
        "`bioloco_gym.analysis.criteria`).",
        "",
        "![gait map](gait_map.png)",
        "",
        f"| {' | '.join(names)} | gait in how many seeds | mean pattern meets the criterion for | CPG gait "
        "| cycle (s), median | speed (m/s), mean | falls |",
        "|" + "---|" * (len(names) + 6),
    ]
    for row in summary:
        values = " | ".join(f"{row['values'][n]:g}" for n in names)
        lines.append(
            f"| {values} | {_counts(row['labels'], row['runs'])} | {_counts(row['criteria'], row['runs'])} "
            f"| {_counts(row['cpg_labels'], row['runs'])} "
            f"| {format_number(row['period'], 3)} | {format_number(row['speed'], 3)} | {row['falls']}/{row['runs']} |"
        )
    return "\n".join(lines) + "\n"


def _map(summary: Sequence[Mapping[str, Any]], axes: Sequence[Axis], path: Path, title: str) -> Path:
    """:func:`~bioloco_gym.analysis.plots.gait_map` of the summary: each cell's gait, seed count, cycle, falls."""
    from bioloco_gym.analysis.plots import gait_map

    x_name, x_values = axes[0]
    y_name, y_values = axes[1] if len(axes) > 1 else ("", (0.0,))
    labels = [["" for _ in x_values] for _ in y_values]
    notes = [["" for _ in x_values] for _ in y_values]
    for row in summary:
        i = y_values.index(row["values"][y_name]) if y_name else 0
        j = x_values.index(row["values"][x_name])
        labels[i][j] = row["gait"]
        cycle = "" if row["period"] is None else f"\n{row['period']:.2f} s"
        falls = f"\n{row['falls']} fell" if row["falls"] else ""
        notes[i][j] = f"{row['labels'][row['gait']]}/{row['runs']}{cycle}{falls}"
    return gait_map(labels, notes, (x_name, x_values), (y_name, y_values) if y_name else None, path, title=title)
