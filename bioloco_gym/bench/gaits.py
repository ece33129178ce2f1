"""``bioloco bench gaits``: the gait-emergence benchmark across envs, conditions and seeds.

For every (env, condition, seed) it runs the hand-tuned policy, measures the gait with
:mod:`bioloco_gym.analysis`, and writes ``results.json``, ``results.csv``, ``report.md`` and one gait diagram
per env and condition (first seed) into the output folder.
"""

from __future__ import annotations

import csv
import json
import math
import multiprocessing
import statistics
from collections.abc import Iterable
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from bioloco_gym.validation import require_choice

BACKENDS = ("process", "ray")


@dataclass(frozen=True)
class Task:
    """One rollout of the benchmark.

    ``overrides``: (parameter, physical value) pairs that replace the preset's (``hand_tuned(env, overrides)``; the
    gait map of :mod:`bioloco_gym.bench.sweep`); empty, the preset as published.
    """

    env_id: str
    condition: str
    kwargs: dict[str, Any]
    seed: int
    seconds: float
    plot_dir: str | None
    overrides: tuple[tuple[str, float], ...] = ()


def figure_stem(env_id: str, condition: str) -> str:
    """File-name stem of an env and condition's figures (``<stem>.png``, ``_phases.png``, ``_cpg.png``)."""
    return f"{env_id.split('/')[-1]}_{condition.replace('/', '_')}"


def run_task(task: Task) -> dict[str, Any]:
    """Run one rollout and return its metrics (a plain dict, JSON-ready)."""
    import gymnasium as gym

    import bioloco_gym
    from bioloco_gym.analysis.criteria import CRITERIA
    from bioloco_gym.analysis.energy import mean_speed, specific_resistance
    from bioloco_gym.analysis.gait import gait_report
    from bioloco_gym.bench.rollout import rollout

    env = gym.make(task.env_id, **task.kwargs)
    try:
        policy = bioloco_gym.hand_tuned(env, dict(task.overrides))
        run = rollout(env, policy, task.seconds, seed=task.seed, record=("reward_forward_velocity",))
        stance = env.get_wrapper_attr("neural_stance")(run.cpg) if run.cpg.size else None
    finally:
        env.close()
    report, legs = run.gait(), run.leg_names
    # The CPGs' own gait, where the controller defines a neural stance (sampled at the env step).
    neural = None if stance is None else gait_report(stance, run.step_dt, window_s=run.gait_window_s)
    if task.plot_dir is not None:
        from bioloco_gym.analysis.gait import debounce, stride_phases, touchdowns
        from bioloco_gym.analysis.plots import oscillator_outputs, phase_convergence

        stem = Path(task.plot_dir) / figure_stem(task.env_id, task.condition)
        title = f"{task.env_id} {task.condition} (seed {task.seed})"
        run.gait_diagram(f"{stem}.png", title=title)
        times, phases = stride_phases(touchdowns(debounce(run.contacts, run.sample_dt, *run.debounce)), run.sample_dt)
        phase_convergence(times, phases, legs, f"{stem}_phases.png", title=title)
        if run.cpg.size:
            oscillator_outputs(run.cpg, run.step_dt, legs, f"{stem}_cpg.png", title=title)

    def clean(x: Any) -> Any:
        if isinstance(x, float) and not math.isfinite(x):
            return None
        return x

    return {
        "env_id": task.env_id,
        "condition": task.condition,
        "seed": task.seed,
        "seconds": task.seconds,
        "window_s": run.gait_window_s,
        "label": report.label,
        # The issues' pass/fail criteria (leg-pair phase relations of the mean pattern, analysis.criteria) for every
        # gait stated for this many legs: a pattern can hold on average while its strides spread (label irregular).
        "criteria": {gait: check(report) for gait, (n_legs, check) in CRITERIA.items() if n_legs == len(legs)},
        "period": clean(report.period),
        "duty_factor": [clean(x) for x in report.duty_factor],
        "relative_phase": [clean(round(x, 4)) if isinstance(x, float) else x for x in report.relative_phase],
        # Stride-to-stride circular spread of each leg's phase: a mean phase pattern with a large spread is a
        # pattern the strides do not hold (the label then reads "irregular").
        "phase_spread": [clean(round(x, 4)) if isinstance(x, float) else x for x in report.phase_spread],
        "converged_at": report.converged_at,
        "cpg_label": None if neural is None else neural.label,
        "cpg_relative_phase": None if neural is None else [clean(round(x, 4)) for x in neural.relative_phase],
        "speed": clean(mean_speed(run.x_velocity)),
        # The speed the reward credits: the same as "speed" except on a frame-held robot (DACBOT), where it is the
        # speed at which the stance feet carry it over the belt.
        "walking_speed": clean(mean_speed(run.infos["reward_forward_velocity"])),
        "specific_resistance": clean(specific_resistance(run.power, run.step_dt, run.distance, run.weight)),
        "fallen": run.fallen,
        "leg_names": list(legs),
    }


def run_tasks(
    tasks: list[Task], workers: int, backend: str, progress: bool, desc: str = "bench gaits"
) -> list[dict[str, Any]]:
    """:func:`run_task` of every task, in order: in this process, a process pool of ``workers``, or Ray."""
    from tqdm import tqdm

    if backend == "ray":
        try:
            import ray
        except ImportError as err:  # pragma: no cover - depends on the optional extra
            raise ValueError("backend 'ray' needs the optional extra: pip install 'bioloco_gym[ray]'") from err
        started = not ray.is_initialized()
        if started:
            ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False)
        remote = ray.remote(run_task)
        refs = [remote.remote(t) for t in tasks]
        results = [ray.get(r) for r in tqdm(refs, desc=f"{desc} (ray)", disable=not progress)]
        if started:
            ray.shutdown()
        return results
    if workers <= 1:
        return [run_task(t) for t in tqdm(tasks, desc=desc, disable=not progress)]
    # Workers start from a fresh interpreter (forkserver; spawn where there is none, on Windows), not a fork of this
    # one: a caller that has loaded torch, numba or Ray runs threads, and a fork of a threaded process can deadlock
    # (Python 3.12 warns of it; forkserver is 3.14's default on Linux).
    method = "forkserver" if "forkserver" in multiprocessing.get_all_start_methods() else "spawn"
    with ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context(method)) as pool:
        return list(tqdm(pool.map(run_task, tasks), total=len(tasks), desc=desc, disable=not progress))


def bench_gaits(
    out: str | Path,
    *,
    env_ids: Iterable[str] | None = None,
    seeds: Iterable[int] = (0,),
    seconds: float = 20.0,
    workers: int = 2,
    backend: str = "process",
    progress: bool = True,
) -> list[dict[str, Any]]:
    """Run the benchmark and write its report files into ``out``.

    Raises:
        ValueError: on an unknown backend or an env without conditions.
    """
    from bioloco_gym.bench.conditions import conditions_for
    from bioloco_gym.registration import CONTROLLER_ENVS

    require_choice("backend", backend, BACKENDS)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    env_ids = list(env_ids) if env_ids else list(CONTROLLER_ENVS)
    seeds = list(seeds)
    tasks = [
        Task(
            env_id,
            c.name,
            c.kwargs,
            seed,
            max(seconds, c.min_seconds),
            str(out) if seed == seeds[0] else None,
            c.overrides,
        )
        for env_id in env_ids
        for c in conditions_for(env_id)
        for seed in seeds
    ]
    results = run_tasks(tasks, workers, backend, progress)
    papers = {(e, c.name): c.paper for e in env_ids for c in conditions_for(e)}
    for r in results:
        r["paper"] = papers[(r["env_id"], r["condition"])]
    (out / "results.json").write_text(json.dumps(results, indent=1, sort_keys=True))
    _write_csv(out / "results.csv", results)
    (out / "report.md").write_text(_report(results, seconds, seeds))
    return results


def _write_csv(path: Path, results: list[dict[str, Any]]) -> None:
    columns = [
        "env_id",
        "condition",
        "seed",
        "seconds",
        "label",
        "period",
        "converged_at",
        "speed",
        "walking_speed",
        "specific_resistance",
        "fallen",
        "duty_factor",
        "relative_phase",
        "phase_spread",
        "cpg_label",
        "cpg_relative_phase",
        "criteria",
    ]
    with path.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(columns)
        for r in results:
            writer.writerow([json.dumps(r[c]) if isinstance(r[c], list | dict) else r[c] for c in columns])


def format_number(x: Any, digits: int = 2) -> str:
    """A report cell: a float to ``digits`` decimals, None as "-", anything else as it prints."""
    if x is None:
        return "-"
    if isinstance(x, float):
        return f"{x:.{digits}f}"
    return str(x)


def _run_order(result: dict[str, Any]) -> tuple[str, str, int]:
    """Sort key of the report's rows: env, condition, seed."""
    return result["env_id"], result["condition"], result["seed"]


def _label_counts(runs: list[dict[str, Any]], key: str) -> str:
    """``"pace 2/3, irregular 1/3"``: how many of ``runs`` have each value of ``key`` ("-" if none has one)."""
    labels = [r.get(key) for r in runs]
    if all(label is None for label in labels):
        return "-"
    return ", ".join(f"{label} {labels.count(label)}/{len(runs)}" for label in sorted(set(map(str, labels))))


def _same_run(runs: list[dict[str, Any]]) -> bool:
    """Whether several seeds gave the same run, metric for metric.

    So it is where nothing the seed draws reaches the robot (DACBOT from its exact start: it has no sensor noise;
    Lilibot without feedback, whose foot-sensor noise has no path to its CPGs): a count over such seeds is one run,
    not a sign of robustness, and the summary says so.
    """

    def metrics(r: dict[str, Any]) -> dict[str, Any]:
        return {k: v for k, v in r.items() if k != "seed"}

    return len(runs) > 1 and all(metrics(r) == metrics(runs[0]) for r in runs[1:])


def _criterion_count(runs: list[dict[str, Any]]) -> str:
    """``"pronk 3/3"``: how many runs meet the issue's criterion for the paper's gait.

    "-" where the paper names no gait or no criterion is stated for it.
    """
    gait = runs[0]["paper"].get("label")
    if gait not in runs[0].get("criteria", {}):
        return "-"
    return f"{gait} {sum(bool(r['criteria'][gait]) for r in runs)}/{len(runs)}"


def _summary(results: list[dict[str, Any]]) -> list[str]:
    """One row per env and condition: how many seeds gave each gait, the median cycle and the falls."""
    lines = [
        "| env | condition | gait in how many seeds [paper] | the issue's criterion for the paper's gait | CPG gait "
        "[paper] | cycle (s), median over seeds [paper] | falls |",
        "|---|---|---|---|---|---|---|",
    ]
    groups: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for r in sorted(results, key=_run_order):
        groups.setdefault((r["env_id"], r["condition"]), []).append(r)
    for (env_id, condition), runs in groups.items():
        counts, cpg_counts = _label_counts(runs, "label"), _label_counts(runs, "cpg_label")
        if _same_run(runs):
            counts += " (every seed the same run)"
        periods = sorted(r["period"] for r in runs if r["period"] is not None)
        cycle = format_number(statistics.median(periods)) if periods else "-"
        paper = runs[0]["paper"]
        paper_label = f" [{paper['label']}]" if "label" in paper else ""
        paper_cpg = f" [{paper['cpg_label']}]" if "cpg_label" in paper else ""
        paper_cycle = f" [{format_number(paper['period'])}]" if "period" in paper else ""
        falls = sum(bool(r["fallen"]) for r in runs)
        lines.append(
            f"| {env_id} | {condition} | {counts}{paper_label} | {_criterion_count(runs)} | {cpg_counts}{paper_cpg} "
            f"| {cycle}{paper_cycle} | {falls}/{len(runs)} |"
        )
    return lines


def _report(results: list[dict[str, Any]], seconds: float, seeds: list[int]) -> str:
    lines = [
        "# Gait-emergence benchmark",
        "",
        f"Hand-tuned parameters, {seconds:g} s per run (longer where a condition needs it: the seconds column of "
        f"results.csv), seeds {seeds}; metrics over each condition's analysis window at the end of the run "
        "(the body's `gait_window_s`: 5 s for Lilibot, 20 s for DACBOT's 2.2 s stride; convergence over the "
        "whole run). Paper values in brackets where the paper gives one. A gait is named only if the strides hold "
        "it (every leg's per-stride phase within 0.125 cycles of the pattern); otherwise it reads irregular. The "
        "CPG gait, where the controller defines one, is the same analysis of the CPGs' own stance (pneumatic "
        "quadruped: each RG extensor leading its flexor), as the papers read it off their CPG outputs.",
        "",
        "## Summary",
        "",
        *_summary(results),
        "",
        "## Every run",
        "",
        "| env | condition | seed | gait [paper] | phases after the first leg (largest stride spread) | period (s) "
        "| duty factors | converged at (s) [paper] | speed (m/s) | walking speed (m/s) | specific resistance [paper] "
        "| CPG gait [paper] | fell |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in sorted(results, key=_run_order):

        def paper(key: str, p: dict[str, Any] = r["paper"]) -> str:
            return f" [{format_number(p[key])}]" if key in p else ""

        duty = " ".join(format_number(x) for x in r["duty_factor"])
        phases = " ".join(format_number(x) for x in r["relative_phase"][1:])
        spreads = [x for x in r["phase_spread"][1:] if x is not None]
        spread = f" ({format_number(abs(max(spreads)))})" if spreads else ""  # abs: a spread of -0.0 from rounding
        lines.append(
            f"| {r['env_id']} | {r['condition']} | {r['seed']} | {r['label']}{paper('label')} | {phases}{spread} "
            f"| {format_number(r['period'])} | {duty} | {format_number(r['converged_at'], 1)}{paper('converged_at')} "
            f"| {format_number(r['speed'], 3)} | {format_number(r['walking_speed'], 3)} "
            f"| {format_number(r['specific_resistance'])}{paper('specific_resistance')} "
            f"| {format_number(r.get('cpg_label'))}{paper('cpg_label')} | {'yes' if r['fallen'] else 'no'} |"
        )
    lines += [
        "",
        "## Gait diagrams (first seed)",
        "",
        "Stance bars per leg; beside each, the per-stride phase of every leg after the first "
        "(`_phases.png`) and the CPG outputs (`_cpg.png`).",
        "",
    ]
    for r in results:
        if r["seed"] == seeds[0]:
            stem = figure_stem(r["env_id"], r["condition"])
            lines.append(
                f"### {r['env_id']} {r['condition']}\n\n![gait diagram]({stem}.png)\n\n"
                f"[phase convergence]({stem}_phases.png) · [CPG outputs]({stem}_cpg.png)\n"
            )
    return "\n".join(lines) + "\n"
