"""Figures as in the seed papers: gait diagram, phase convergence, oscillator outputs, cycle-averaged signals, gait map.

Output files are deterministic (fixed DPI and metadata) so that reports can be diffed.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
matplotlib.rcParams["svg.hashsalt"] = "bioloco_gym"  # fixed SVG element ids: identical data, identical file
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from bioloco_gym.analysis.gait import debounce  # noqa: E402
from bioloco_gym.analysis.oscillators import true_runs  # noqa: E402

_METADATA = {"png": {"Software": None}, "svg": {"Date": None, "Creator": None}}


def _save(fig: plt.Figure, path: str | Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110, metadata=_METADATA.get(path.suffix.lstrip("."), None))
    plt.close(fig)
    return path


def _finish_time_plot(fig: plt.Figure, ax: plt.Axes, ylabel: str, title: str, path: str | Path) -> Path:
    ax.set_xlabel("time (s)")
    ax.set_ylabel(ylabel)
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title(title)
    fig.tight_layout()
    return _save(fig, path)


def gait_diagram(
    contacts: np.ndarray,
    dt: float,
    leg_names: Sequence[str],
    path: str | Path,
    *,
    title: str = "",
    t_range: tuple[float, float] | None = None,
    debounce_s: tuple[float, float] = (0.06, 0.04),
    zoom_s: float | None = None,
) -> Path:
    """Stance phases as black bars per leg over time (the papers' Fig. 9 style).

    ``debounce_s``: (longest swing gap filled, shortest stance kept), as in the gait analysis. ``zoom_s``: add a
    second panel with the last ``zoom_s`` seconds, where a few strides show the phase relations the way the papers'
    diagrams do (over a whole run of short strides the bars merge).
    """
    c = debounce(contacts, dt, *debounce_s)
    t = np.arange(len(c)) * dt
    panels = 2 if zoom_s else 1
    fig, axes = plt.subplots(panels, 1, figsize=(8, panels * (0.45 * len(leg_names) + 1.0)), squeeze=False)
    for ax in axes[:, 0]:
        for row, _name in enumerate(leg_names):
            bars = [(t[s], (e - s) * dt) for s, e in true_runs(c[:, row], whole_only=False)]
            ax.broken_barh(bars, (row - 0.4, 0.8), facecolors="black")
        ax.set_yticks(range(len(leg_names)), list(leg_names))
        ax.invert_yaxis()
        ax.set_xlabel("time (s)")
    if t_range:
        axes[0, 0].set_xlim(*t_range)
    axes[0, 0].set_title(title or "gait diagram (black: stance)")
    if zoom_s:
        end = len(c) * dt
        axes[1, 0].set_xlim(max(0.0, end - zoom_s), end)
        axes[1, 0].set_title(f"the last {zoom_s:.1f} s", fontsize=9)
    fig.tight_layout()
    return _save(fig, path)


def phase_convergence(
    times: np.ndarray, phases: np.ndarray, leg_names: Sequence[str], path: str | Path, *, title: str = ""
) -> Path:
    """Per-stride relative phase of each leg to the first one, over time."""
    fig, ax = plt.subplots(figsize=(8, 3))
    for leg in range(1, phases.shape[1]):
        ax.plot(times, phases[:, leg], "o-", ms=3, label=f"{leg_names[leg]} - {leg_names[0]}")
    ax.set_ylim(0, 1)
    return _finish_time_plot(fig, ax, "relative phase (cycles)", title or "phase convergence", path)


def oscillator_outputs(
    outputs: np.ndarray, dt: float, leg_names: Sequence[str], path: str | Path, *, title: str = ""
) -> Path:
    """First output of each oscillator over time."""
    outputs = np.asarray(outputs)
    t = np.arange(len(outputs)) * dt
    fig, ax = plt.subplots(figsize=(8, 3))
    for leg, name in enumerate(leg_names):
        ax.plot(t, outputs[:, leg, 0], lw=1, label=name)
    return _finish_time_plot(fig, ax, "CPG output o1", title or "oscillator outputs", path)


def cycle_profiles(
    panels: dict[str, dict[str, np.ndarray]],
    path: str | Path,
    *,
    ylabel: str,
    shade_until: float | None = None,
    shade_label: str = "",
    title: str = "",
) -> Path:
    """Signals averaged over the oscillator cycle (:func:`~bioloco_gym.analysis.oscillators.cycle_averages`).

    One panel per entry of ``panels``, one line per ``(label, (bins,) profile)`` in it; the x axis is the phase of the
    cycle (0-1). ``shade_until`` shades the start of the cycle up to that phase (e.g. the extensor phase).
    """
    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.8), sharey=True, squeeze=False)
    for ax, (panel, lines) in zip(axes[0], panels.items(), strict=True):
        if shade_until is not None:
            ax.axvspan(0.0, shade_until, color="0.9", label=shade_label or None)
        for label, profile in lines.items():
            bins = len(profile)
            ax.step((np.arange(bins) + 0.5) / bins, profile, where="mid", label=label)
        ax.set_xlim(0, 1)
        ax.set_xlabel("phase of the cycle")
        ax.set_title(panel, fontsize=10)
    axes[0, 0].set_ylabel(ylabel)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=min(3, len(labels)), fontsize=7, frameon=False)
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout(rect=(0.0, 0.06 + 0.04 * ((len(labels) - 1) // 3), 1.0, 1.0))  # room for the legend below
    return _save(fig, path)


def time_series_panels(
    panels: dict[str, dict[str, np.ndarray]],
    dt: float,
    path: str | Path,
    *,
    ylabel: str,
    title: str = "",
) -> Path:
    """Signals over time, one panel per entry of ``panels`` and one line per ``(label, (T,) series)`` in it.

    Panels share both axes, so that e.g. one body signal under several conditions reads at one scale.
    """
    fig, axes = plt.subplots(
        len(panels), 1, figsize=(8, 2.3 * len(panels) + 0.6), sharex=True, sharey=True, squeeze=False
    )
    for ax, (panel, lines) in zip(axes[:, 0], panels.items(), strict=True):
        for label, series in lines.items():
            ax.plot(np.arange(len(series)) * dt, series, lw=0.9, label=label)
        ax.set_ylabel(ylabel)
        ax.set_title(panel, fontsize=10)
        ax.legend(loc="upper left", fontsize=8)
    axes[-1, 0].set_xlabel("time (s)")
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return _save(fig, path)


def gait_map(
    labels: Sequence[Sequence[str]],
    notes: Sequence[Sequence[str]],
    x: tuple[str, Sequence[float]],
    y: tuple[str, Sequence[float]] | None,
    path: str | Path,
    *,
    title: str = "",
) -> Path:
    """A gait map: one cell per grid point coloured by its gait, with a note under the gait's name.

    ``labels[i][j]`` and ``notes[i][j]`` belong to ``x``'s j-th and ``y``'s i-th value (``y`` None: one row over
    ``x``). Colours are categorical, one per gait name in sorted order.
    """
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    x_name, x_values = x
    y_name, y_values = y if y is not None else ("", [0.0])
    gaits = sorted({g for row in labels for g in row})
    colours = [plt.get_cmap("tab10")(k % 10) for k in range(len(gaits))]
    grid = np.array([[gaits.index(g) for g in row] for row in labels], dtype=float)
    fig, ax = plt.subplots(figsize=(2.2 + 1.1 * len(x_values), 1.3 + 0.9 * len(y_values)))
    ax.imshow(
        grid, cmap=ListedColormap(colours), vmin=-0.5, vmax=len(gaits) - 0.5, origin="lower", aspect="auto", alpha=0.55
    )
    for i, row in enumerate(labels):
        for j, gait in enumerate(row):
            ax.text(j, i, f"{gait}\n{notes[i][j]}", ha="center", va="center", fontsize=7)
    ax.set_xticks(range(len(x_values)), [f"{v:g}" for v in x_values])
    ax.set_xlabel(x_name)
    if y is not None:
        ax.set_yticks(range(len(y_values)), [f"{v:g}" for v in y_values])
        ax.set_ylabel(y_name)
    else:
        ax.set_yticks([])
    handles = [Patch(color=c, alpha=0.55, label=g) for c, g in zip(colours, gaits, strict=True)]
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    return _save(fig, path)
