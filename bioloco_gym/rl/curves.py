"""Learning curves from TensorBoard event files (``bioloco plot-curves``)."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def read_scalar(run_dir: str | Path, tag: str) -> tuple[np.ndarray, np.ndarray]:
    """(steps, values) of a scalar tag over every event file under ``run_dir``.

    Raises:
        ValueError: if no event file under ``run_dir`` holds ``tag``.
    """
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    steps: list[float] = []
    values: list[float] = []
    for events in sorted(Path(run_dir).rglob("events.out.tfevents.*")):
        acc = EventAccumulator(str(events), size_guidance={"scalars": 0})
        acc.Reload()
        if tag in acc.Tags().get("scalars", []):
            for e in acc.Scalars(tag):
                steps.append(e.step)
                values.append(e.value)
    if not steps:
        raise ValueError(f"no scalar {tag!r} in the event files under {run_dir}")
    order = np.argsort(steps)
    return np.asarray(steps)[order], np.asarray(values)[order]


def first_step_reaching(steps: np.ndarray, values: np.ndarray, threshold: float) -> int | None:
    """First logged step at which ``values`` reach ``threshold`` (None if never)."""
    hit = np.flatnonzero(values >= threshold)
    return int(steps[hit[0]]) if hit.size else None


def plot_curves(
    runs: dict[str, str | Path],
    out: str | Path,
    *,
    tag: str = "gait/speed",
    reference: float | None = None,
    reference_label: str = "hand-tuned",
) -> Path:
    """Plot ``tag`` against env steps for named runs, with an optional horizontal reference line."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    for name, run_dir in runs.items():
        steps, values = read_scalar(run_dir, tag)
        ax.plot(steps, values, "o-", ms=3, label=name)
    if reference is not None:
        ax.axhline(reference, color="k", ls="--", lw=1, label=reference_label)
    ax.set_xlabel("env steps")
    ax.set_ylabel(tag)
    ax.set_xscale("log")
    ax.legend()
    fig.tight_layout()
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110, metadata={"Software": None})
    plt.close(fig)
    return out
