"""Fig. 4 (learning curves) and Fig. 11 (trajectories), drawn from run folders only."""

from __future__ import annotations

import itertools
import sys
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from uavsim.errors import UserError
from uavsim.plotting.registry import FigureSpec
from uavsim.plotting.style import COLUMN_WIDTH_IN, URGENCY_COLORS, apply_style, scheme_style
from uavsim.result_files import (
    RunFolder,
    RunRecord,
    SeedGroup,
    find_training_runs,
    read_curve,
    read_layout,
    read_result_csv,
    seed_groups,
)

FIG4A_SCHEMES = ("proposed", "pure-ppo", "ddpg")
MARKS_PER_CURVE = 6  # the scheme's marker on a learning curve, this many times


def _smoothed(curve: pd.DataFrame, window: int) -> pd.DataFrame:
    out = curve[["env_steps"]].copy()
    out["sat"] = curve["mean_satisfaction"].rolling(window, min_periods=1).mean()
    return out


def _on_grid(curves: list[pd.DataFrame]) -> tuple[np.ndarray, np.ndarray]:
    """Interpolate smoothed curves of several seeds onto their common step range."""
    end = min(c["env_steps"].iloc[-1] for c in curves)
    start = max(c["env_steps"].iloc[0] for c in curves)
    grid = np.linspace(start, end, 200) if end > start else np.array([end])
    return grid, np.stack([np.interp(grid, c["env_steps"], c["sat"]) for c in curves])


def _folders(group: SeedGroup) -> str:
    """A short name for a group of run folders: the first one's, … if there are more."""
    return group.runs[0].path.name + ("…" if group.n_seeds > 1 else "")


def _steps(n: float) -> str:
    """E.g. 320, 3k, 1M: a step budget in a legend."""
    from matplotlib.ticker import EngFormatter

    return EngFormatter(sep="")(n)


def _steps_axis(ax, max_steps: float) -> None:
    """Training steps in plain numbers, with k / M suffixes where they are large."""
    from matplotlib.ticker import EngFormatter

    ax.xaxis.set_major_formatter(EngFormatter(sep=""))
    ax.set_xlabel("training env steps")
    ax.set_xlim(0, max_steps)


def training_groups(
    root: Path, schemes: tuple[str, ...], figure: str
) -> dict[str, list[SeedGroup]]:
    """Each scheme's finished training experiments under ``root/runs``, largest first
    (:func:`~uavsim.result_files.seed_groups`); prints one line naming the runs left
    out and why. Schemes without a finished run are absent."""
    runs_root = root / "runs"
    runs = find_training_runs(runs_root, schemes)
    out, left = {}, []
    for scheme in schemes:
        groups, why = seed_groups([r for r in runs if r.scheme == scheme], runs_root.parent)
        left += why
        if groups:
            out[scheme] = groups
    if left:
        print(f"{figure}: left out {len(left)} run(s): {'; '.join(left)}", file=sys.stderr)
    return out


def _group_label(scheme: str, group: SeedGroup, several: bool) -> str:
    """E.g. "proposed (3 seeds)", "proposed, my-run… (1 seed)", and the budget when the
    experiment has runs at other budgets too: "proposed (1 seed, 3k steps; not 320)"."""
    name = f"{scheme}, {_folders(group)}" if several else scheme
    seeds = f"{group.n_seeds} seed{'s' * (group.n_seeds > 1)}"
    if group.other_budgets:
        others = ", ".join(_steps(b) for b in group.other_budgets)
        seeds += f", {_steps(group.budget)} steps; not {others}"
    return f"{name} ({seeds})"


def fig4a(root: Path, spec: FigureSpec, window: int = 10) -> plt.Figure:
    """Mean episode satisfaction vs training steps for proposed, pure-ppo and ddpg:
    smoothed per seed, mean line and min–max band over seeds.

    Only finished runs are drawn, one per seed. Of runs of one experiment (the same
    config but for seed and budget) at several step budgets, the budget with the most
    seeds is drawn (ties: the largest) and its legend entry names the budgets left out;
    another config is a line of its own, named by its folder. The runs left out are
    named on stderr (:func:`training_groups`)."""
    found = training_groups(root, FIG4A_SCHEMES, spec.name)
    if not found:
        raise UserError(
            f"no finished proposed/pure-ppo/ddpg runs under {root / 'runs'}; train them first"
        )
    apply_style()
    fig, ax = plt.subplots(figsize=(COLUMN_WIDTH_IN, 2.6))
    end = 0.0
    banded = False
    labels = []
    for scheme, groups in found.items():
        color, marker = scheme_style(scheme, groups[0].runs[0].path)  # as its manifest says
        for group, ls in zip(groups, itertools.cycle(("-", "--", ":", "-.")), strict=False):
            grid, ys = _on_grid([_smoothed(read_curve(r), window) for r in group.runs])
            end = max(end, float(grid[-1]))
            labels.append(_group_label(scheme, group, len(groups) > 1))
            ax.plot(grid, ys.mean(0), ls=ls, color=color, marker=marker, ms=3.5,
                    markevery=max(len(grid) // MARKS_PER_CURVE, 1), label=labels[-1])  # fmt: skip
            if group.n_seeds > 1:
                ax.fill_between(grid, ys.min(0), ys.max(0), color=color, alpha=0.2, lw=0)
                banded = True
    _steps_axis(ax, end)
    ax.set_ylabel("mean user satisfaction")
    how = "line: mean over seeds, band: min–max over seeds" if banded else "one seed each"
    ax.set_title(f"{spec.title}\n{how}; {window}-episode moving mean", fontsize=7)
    ax.grid(alpha=0.3)
    ncol = 3 if max(map(len, labels)) <= 22 else 1
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.22), ncol=ncol, frameon=False)
    return fig


def fig4b(root: Path, spec: FigureSpec, scheme: str = "proposed", window: int = 10) -> plt.Figure:
    """One smoothed learning curve per training seed of ``scheme``: the seeds of each
    experiment that :func:`fig4a` draws (finished runs, one per seed, one budget), each
    curve named by its folder when there are several experiments."""
    found = training_groups(root, (scheme,), spec.name)
    if not found:
        raise UserError(f"no finished {scheme} runs under {root / 'runs'}; train some seeds first")
    groups = found[scheme]
    runs = [r for g in groups for r in g.runs]
    apply_style()
    fig, ax = plt.subplots(figsize=(COLUMN_WIDTH_IN, 2.6))
    cmap = plt.get_cmap("viridis")
    end = 0.0
    for i, r in enumerate(sorted(runs, key=lambda r: (r.seed, str(r.path)))):
        c = _smoothed(read_curve(r), window)
        end = max(end, float(c["env_steps"].iloc[-1]))
        label = f"seed {r.seed}" + (f" ({r.path.name})" if len(groups) > 1 else "")
        ax.plot(c["env_steps"], c["sat"], color=cmap(i / max(len(runs) - 1, 1)), label=label)
    _steps_axis(ax, end)
    ax.set_ylabel("mean user satisfaction")
    budgets = ", ".join(sorted({_steps(g.budget) for g in groups}))
    ax.set_title(f"{spec.title}\n{budgets}-step runs; {window}-episode moving mean", fontsize=7)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.22), ncol=4, frameon=False)
    return fig


def _box_faces(cx: float, cy: float, w: float, h: float, top: float) -> list[list[tuple]]:
    x0, x1, y0, y1 = cx - w, cx + w, cy - h, cy + h
    b = [(x0, y0, 0), (x1, y0, 0), (x1, y1, 0), (x0, y1, 0)]
    t = [(x, y, top) for x, y, _ in b]
    sides = [[b[i], b[(i + 1) % 4], t[(i + 1) % 4], t[i]] for i in range(4)]
    return [t, *sides]


def _draw_obstacles_3d(ax, layout: dict) -> None:
    top = layout["h_obs"]
    for cx, cy, r in layout["cylinders"]:
        th = np.linspace(0, 2 * np.pi, 40)
        zz = np.array([0.0, top])
        TH, ZZ = np.meshgrid(th, zz)
        ax.plot_surface(
            cx + r * np.cos(TH), cy + r * np.sin(TH), ZZ, color="#9a9a9a", alpha=0.35, lw=0
        )
    for cx, cy, w, h in layout["rects"]:
        ax.add_collection3d(
            Poly3DCollection(
                _box_faces(cx, cy, w, h, top), fc="#c8b89a", ec="#5a4a30", lw=0.3, alpha=0.35
            )
        )


def _draw_obstacles_2d(ax, layout: dict) -> None:
    from matplotlib.patches import Circle, Rectangle

    for cx, cy, r in layout["cylinders"]:
        ax.add_patch(Circle((cx, cy), r, fc="#b0b0b0", ec="#404040", lw=0.6, alpha=0.7))
    for cx, cy, w, h in layout["rects"]:
        ax.add_patch(
            Rectangle((cx - w, cy - h), 2 * w, 2 * h, fc="#c8b89a", ec="#5a4a30", lw=0.6, alpha=0.7)
        )


def _urgency_names(run_dir: Path, n: int) -> list[str]:
    """The urgency class names of a run's config (``class i`` if it cannot be read)."""
    import yaml

    try:
        classes = yaml.safe_load(RunFolder(run_dir).config.read_text())["users"]["classes"]
        return [str(c["name"]) for c in classes]
    except (OSError, KeyError, TypeError, yaml.YAMLError):
        return [f"class {i}" for i in range(n)]


def fig11(
    root: Path,
    spec: FigureSpec,
    schemes: tuple[str, ...] = ("proposed", "pure-ppo"),
    episode: int = 0,
    optional: tuple[str, ...] = ("plan-search",),
) -> plt.Figure:
    """3-D trajectories (top) and top views (bottom) of one evaluation episode of each
    scheme's first training seed: obstacles as solids, UDs coloured by urgency (squares
    indoors), start ○, and at the end ● for a UAV still flying or ✖ where a UAV failed
    (its path stops there). The ``optional`` schemes (the best learned scheme
    beyond the paper) get a column of their own when their runs exist."""
    runs = _first_seed_runs(root, schemes, optional, spec.name)
    schemes = (*schemes, *(s for s in optional if s in runs))
    cols = len(schemes)
    apply_style()
    fig = plt.figure(figsize=(cols * COLUMN_WIDTH_IN, 2 * COLUMN_WIDTH_IN * 1.0))
    names: list[str] = []
    for col, scheme in enumerate(schemes):
        ax3 = fig.add_subplot(2, cols, col + 1, projection="3d")
        ax2 = fig.add_subplot(2, cols, col + 1 + cols)
        classes = _trajectory_column(ax3, ax2, scheme, runs[scheme], episode)
        names = names or classes
    fig.legend(handles=_fig11_keys(names), loc="lower center", ncol=3, frameon=False, fontsize=6)
    fig.suptitle(
        f"{spec.title} (episode {episode}; the UAV starts are drawn anew for each episode)",
        fontsize=8,
    )
    fig.subplots_adjust(bottom=0.1, top=0.93, hspace=0.12)
    return fig


def _first_seed_runs(
    root: Path, schemes: tuple[str, ...], optional: tuple[str, ...], figure: str
) -> dict[str, RunRecord]:
    """The first training seed's run of each scheme's main experiment (its largest
    group of finished runs; not an evaluation under another config); each of
    ``schemes`` must have one."""
    found = training_groups(root, (*schemes, *optional), figure)
    runs = {s: groups[0].runs[0] for s, groups in found.items()}
    missing = [s for s in schemes if s not in runs]
    if missing:
        raise UserError(
            f"no finished, evaluated run of {missing} under {root / 'runs'}; "
            "train and evaluate first"
        )
    return runs


def _trajectory_column(ax3, ax2, scheme: str, run: RunRecord, episode: int) -> list[str]:
    """Fig. 11's column of one scheme: the 3-D trajectories over the obstacle solids (ax3)
    and the top view (ax2) of evaluation episode ``episode``. Returns the run's urgency
    class names."""
    from matplotlib.patches import Rectangle

    layout = read_layout(run)
    path = RunFolder(run.path).eval().trajectory
    traj = read_result_csv(path, ["episode", "slot", "uav", "x", "y", "z", "failed"])
    traj = traj[traj["episode"] == episode]
    if traj.empty:
        raise UserError(f"{path} has no episode {episode}")
    ud = np.array(layout["ud_xy"])
    indoor = np.array(layout["ud_obstacle"]) >= 0
    urgency = np.array(layout["urgency"])
    colors = np.array([URGENCY_COLORS[u % len(URGENCY_COLORS)] for u in urgency])
    xmax, ymax = layout["area"]
    pad = 0.04 * max(xmax, ymax)  # trajectories and end marks on the box stay visible
    _draw_obstacles_3d(ax3, layout)
    ax3.scatter(ud[:, 0], ud[:, 1], 0, c=colors, s=6, depthshade=False)
    _draw_obstacles_2d(ax2, layout)
    ax2.add_patch(Rectangle((0, 0), xmax, ymax, fill=False, ec="k", lw=0.6, ls="--"))
    ax2.scatter(ud[~indoor, 0], ud[~indoor, 1], c=colors[~indoor], s=8, zorder=3)
    ax2.scatter(
        ud[indoor, 0], ud[indoor, 1], c=colors[indoor], s=12, marker="s", ec="k", lw=0.4,
        zorder=3,
    )  # fmt: skip
    for n, g in traj.groupby("uav"):
        _draw_uav(ax3, ax2, int(n), g.sort_values("slot"))
    ax3.set_xlim(-pad, xmax + pad)
    ax3.set_ylim(-pad, ymax + pad)
    ax3.set_zlim(0, layout["altitude"][1] * 1.05)
    ax3.set_xlabel("x (m)", labelpad=-6)
    ax3.set_ylabel("y (m)", labelpad=-6)
    ax3.set_zlabel("z (m)", labelpad=-6)
    ax3.tick_params(pad=-3)
    ax3.set_title(f"{scheme}: 3-D trajectories")
    ax3.legend(loc="upper left", fontsize=6)
    ax2.set_xlim(-pad, xmax + pad)
    ax2.set_ylim(-pad, ymax + pad)
    ax2.set_aspect("equal")
    ax2.set_xlabel("x (m)")
    ax2.set_ylabel("y (m)")
    ax2.set_title(f"{scheme}: top view (dashed: the flight area)")
    return _urgency_names(run.path, int(urgency.max()) + 1)


START = {"marker": "o", "s": 16, "facecolors": "white", "lw": 0.9}  # hollow ○
END = {"marker": "o", "s": 16}  # filled ●: the UAV flew to the episode's end
FAILED = {"marker": "X", "s": 30, "ec": "k", "lw": 0.4}  # where its battery ran out


def _draw_uav(ax3, ax2, n: int, g: pd.DataFrame) -> None:
    """One UAV's path in Fig. 11's 3-D and top views, up to the slot it failed (it
    hovers there for the rest of the episode): start ○, end ● or failure ✖."""
    failed = g["failed"].astype(bool).to_numpy()
    stop = int(np.argmax(failed)) if failed.any() else len(g) - 1
    g = g.iloc[: stop + 1]
    color = plt.get_cmap("tab10")(n)
    x, y, z = g["x"].to_numpy(), g["y"].to_numpy(), g["z"].to_numpy()
    end = FAILED if failed.any() else END
    ax3.plot(x, y, z, color=color, lw=1.0, label=f"UAV {n}")
    ax2.plot(x, y, color=color, lw=1.0, clip_on=False)
    ax3.scatter(x[0], y[0], z[0], edgecolors=color, depthshade=False, **START)
    ax2.scatter(x[0], y[0], edgecolors=color, zorder=4, clip_on=False, **START)
    ax3.scatter(x[-1], y[-1], z[-1], color=color, depthshade=False, **end)
    ax2.scatter(x[-1], y[-1], color=color, zorder=5, clip_on=False, **end)


def _fig11_keys(names: list[str]) -> list:
    """Fig. 11's shared legend: UD urgency colours, indoor squares, UAV start and end."""
    from matplotlib.lines import Line2D

    return [
        Line2D([], [], ls="", marker="o", ms=4, color=URGENCY_COLORS[i % len(URGENCY_COLORS)],
               label=f"UD, {name} urgency (at the start)")
        for i, name in enumerate(names)
    ] + [
        Line2D([], [], ls="", marker="s", ms=4, mfc="w", mec="k", label="indoor UD (square)"),
        Line2D([], [], ls="", marker="o", ms=4, mfc="w", mec="k", label="UAV start"),
        Line2D([], [], ls="", marker="o", ms=4, color="k", label="UAV end (flying to the end)"),
        Line2D([], [], ls="", marker="X", ms=5, color="k", mec="k", mew=0.4,
               label="UAV failed here (battery empty)"),
    ]  # fmt: skip
