"""One evaluation episode as a GIF or MP4 (``uavsim animate``), drawn from a run's result
files only: ``eval/trajectory.csv`` (UAV positions, energy, failures), ``eval/uds.csv``
(each UD's urgency, serving UAV and satisfaction per slot), ``eval/layout.json``
(obstacles of a fixed layout) and ``config.yaml`` (area, altitudes, battery)."""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import yaml
from matplotlib import animation, patheffects
from matplotlib.collections import LineCollection
from matplotlib.colors import Normalize
from matplotlib.lines import Line2D
from matplotlib.ticker import MaxNLocator

from uavsim.config.loader import ConfigError, build_config
from uavsim.config.models import Config
from uavsim.errors import UserError
from uavsim.plotting.style import URGENCY_COLORS, apply_style
from uavsim.plotting.training_figures import _draw_obstacles_2d
from uavsim.result_files import atomic_write, read_result_csv, read_result_json

TRAIL_SLOTS = 20  # slots of trail behind each UAV
DPI = 100  # 700 × 620 px frames
SATISFACTION_CMAP = "RdYlGn"
# UAVs in colours that the urgency palette (blue, orange, red, …) does not use
UAV_PALETTE = ("#000000", "#7d3c98", "#8c564b", "#e377c2", "#17becf", "#6b8e23", "#5f6b7a")


OUTLINE = [patheffects.withStroke(linewidth=1.5, foreground="k")]  # white text on any bar


def UAV_COLORS(n: int) -> str:  # noqa: N802 (used like a colormap)
    return UAV_PALETTE[n % len(UAV_PALETTE)]


@dataclass
class Episode:
    """The files of one recorded evaluation episode, as arrays over slots."""

    scheme: str
    episode: int
    cfg: Config
    layout: dict  # layout.json: obstacles of a fixed layout ({} for per-episode layouts)
    slots: np.ndarray  # (T,) slot numbers 1…T
    q: np.ndarray  # (T, N, 3) m, UAV positions after each slot
    energy: np.ndarray  # (T, N) J left
    failed: np.ndarray  # (T, N) bool
    ud_xy: np.ndarray  # (K, 2) m
    indoor: np.ndarray  # (K,) bool
    urgency: np.ndarray  # (T, K) int
    serving: np.ndarray  # (T, K) int, −1 = not served
    satisfaction: np.ndarray  # (T, K)


def load_episode(run_dir: Path, episode: int) -> Episode:
    """Episode ``episode`` of ``run_dir``'s evaluation, or a UserError saying what to do."""
    run_dir = Path(run_dir)
    fix = f"evaluate the run again: uavsim evaluate {run_dir}"
    ev = run_dir / "eval"
    traj = read_result_csv(
        ev / "trajectory.csv", ["episode", "slot", "uav", "x", "y", "z", "energy_j", "failed"], fix
    )
    uds = read_result_csv(
        ev / "uds.csv",
        ["episode", "slot", "ud", "x", "y", "indoor", "urgency", "serving", "satisfaction"],
        f"it is written by `uavsim evaluate` since `animate` exists; {fix}",
    )
    recorded = sorted(set(traj["episode"]) & set(uds["episode"]))
    if episode not in recorded:
        raise UserError(
            f"episode {episode} is not recorded in {ev} (recorded: "
            f"{', '.join(map(str, recorded)) or 'none'}); pass one of them with --episode"
        )
    try:
        cfg = build_config(yaml.safe_load((run_dir / "config.yaml").read_text()))
    except (OSError, yaml.YAMLError, ConfigError) as exc:
        raise UserError(f"cannot read {run_dir / 'config.yaml'} ({exc}); {fix}") from None
    manifest = read_result_json(run_dir / "manifest.json", fix)
    traj = traj[traj["episode"] == episode].sort_values(["slot", "uav"])
    uds = uds[uds["episode"] == episode].sort_values(["slot", "ud"])
    slots = np.unique(traj["slot"].to_numpy())
    T, N, K = len(slots), traj["uav"].nunique(), uds["ud"].nunique()
    if len(traj) != T * N or len(uds) != T * K:
        raise UserError(f"{ev} has missing rows for episode {episode}; {fix}")

    def grid(df: pd.DataFrame, col: str, n: int) -> np.ndarray:
        return df[col].to_numpy().reshape(T, n)

    first = uds[uds["slot"] == slots[0]]
    return Episode(
        scheme=str(manifest.get("scheme", run_dir.name)),
        episode=episode,
        cfg=cfg,
        layout=read_result_json(ev / "layout.json", fix),
        slots=slots,
        q=traj[["x", "y", "z"]].to_numpy().reshape(T, N, 3),
        energy=grid(traj, "energy_j", N),
        failed=grid(traj, "failed", N).astype(bool),
        ud_xy=first[["x", "y"]].to_numpy(),
        indoor=first["indoor"].to_numpy().astype(bool),
        urgency=grid(uds, "urgency", K).astype(int),
        serving=grid(uds, "serving", K).astype(int),
        satisfaction=grid(uds, "satisfaction", K),
    )


def episode_animation(
    ep: Episode, fps: int = 8, every: int = 1
) -> tuple[plt.Figure, animation.FuncAnimation]:
    """Top view (UAVs with trails, UDs by urgency, serving links coloured by the UD's
    satisfaction), the batteries and an altitude strip; one frame per ``every`` slots
    (the last slot always gets one)."""
    apply_style()
    s, T, N = ep.cfg.scene, len(ep.slots), ep.q.shape[1]
    classes = [c.name for c in ep.cfg.users.classes]
    fig = plt.figure(figsize=(7.0, 6.2), dpi=DPI)
    gs = fig.add_gridspec(2, 2, width_ratios=[2.3, 1], height_ratios=[3, 1.1])
    right = gs[0, 1].subgridspec(2, 1, height_ratios=[max(N, 2), 5])
    top, alt = fig.add_subplot(gs[0, 0]), fig.add_subplot(gs[1, :])
    bat, key = fig.add_subplot(right[0]), fig.add_subplot(right[1])
    key.axis("off")

    # top view: static obstacles and area, UDs recoloured by urgency each slot
    if ep.layout.get("cylinders") is not None:
        _draw_obstacles_2d(top, ep.layout)
    top.add_patch(plt.Rectangle((0, 0), s.x_max, s.y_max, fill=False, ec="k", lw=0.6, ls="--"))
    top.set(xlim=(0, s.x_max), ylim=(0, s.y_max), aspect="equal", xlabel="x (m)", ylabel="y (m)")
    palette = np.array([URGENCY_COLORS[i % len(URGENCY_COLORS)] for i in range(len(classes))])
    outdoor = top.scatter(*ep.ud_xy[~ep.indoor].T, s=14, zorder=3, ec="none")
    indoor = top.scatter(*ep.ud_xy[ep.indoor].T, s=16, marker="s", ec="k", lw=0.4, zorder=3)
    norm, cmap = Normalize(0.0, 1.0), plt.get_cmap(SATISFACTION_CMAP)
    links = LineCollection([], lw=0.8, zorder=2)
    top.add_collection(links)
    fig.colorbar(
        plt.cm.ScalarMappable(norm=norm, cmap=cmap), ax=top, fraction=0.04, pad=0.02,
        label="satisfaction of the served UD (link colour)",
    )  # fmt: skip
    uavs = [
        top.plot([], [], marker="^", ms=9, mec="w", mew=0.6, color=UAV_COLORS(n), zorder=5)[0]
        for n in range(N)
    ]
    names = [top.text(0, 0, f" {n}", fontsize=7, weight="bold", zorder=6) for n in range(N)]
    trails = [top.plot([], [], lw=1.0, color=UAV_COLORS(n), alpha=0.8)[0] for n in range(N)]

    # batteries: one bar per UAV, the share of the battery left
    battery = ep.cfg.energy.battery_j
    bars = bat.barh(np.arange(N), np.zeros(N), color=[UAV_COLORS(n) for n in range(N)])
    labels = [bat.text(0.02, n, "", va="center", fontsize=7) for n in range(N)]
    bat.set(xlim=(0, 1), ylim=(N - 0.5, -0.5), yticks=np.arange(N), title="battery left")
    bat.set_yticklabels([f"UAV {n}" for n in range(N)])
    handles = [
        Line2D([], [], ls="", marker="o", color=palette[i], label=f"UD, {name} urgency")
        for i, name in enumerate(classes)
    ]
    handles += [
        Line2D([], [], ls="", marker="s", mfc="w", mec="k", label="UD indoors"),
        Line2D([], [], ls="", marker="^", mfc="w", mec="k", label="UAV"),
        Line2D([], [], ls="", marker="x", color="0.3", mew=2.0, label="failed UAV"),
    ]
    key.legend(handles=handles, loc="center", frameon=False)

    # altitude strip over the whole episode
    alt.axhline(ep.cfg.obstacles.h_obs, color="0.5", ls="--", lw=0.8)
    alt.text(ep.slots[0], ep.cfg.obstacles.h_obs, " obstacle tops", va="bottom", fontsize=7)
    alt.set(xlim=(0, ep.slots[-1]), ylim=(s.h_min, s.h_max), xlabel="slot", ylabel="z (m)")
    alt.xaxis.set_major_locator(MaxNLocator(integer=True))
    heights = [alt.plot([], [], color=UAV_COLORS(n), lw=1.0)[0] for n in range(N)]
    now = alt.axvline(ep.slots[0], color="k", lw=0.6)
    title = fig.suptitle("")

    def draw(i: int) -> list:
        q, failed = ep.q[i], ep.failed[i]
        for n in range(N):
            uavs[n].set_data([q[n, 0]], [q[n, 1]])
            names[n].set_position((q[n, 0], q[n, 1]))
            uavs[n].set_marker("x" if failed[n] else "^")
            uavs[n].set_color("0.3" if failed[n] else UAV_COLORS(n))
            uavs[n].set_markeredgecolor("0.3" if failed[n] else "w")
            uavs[n].set_markeredgewidth(2.0 if failed[n] else 0.6)
            lo = max(0, i - TRAIL_SLOTS)
            trails[n].set_data(ep.q[lo : i + 1, n, 0], ep.q[lo : i + 1, n, 1])
            heights[n].set_data(ep.slots[: i + 1], ep.q[: i + 1, n, 2])
            frac = float(np.clip(ep.energy[i, n] / battery, 0.0, 1.0))
            bars[n].set_width(frac)
            bars[n].set_color("0.6" if failed[n] else UAV_COLORS(n))
            labels[n].set_text("failed" if failed[n] else f"{100 * frac:.0f} %")
            inside = frac > 0.75  # a long bar holds its label, in white; else beside it
            labels[n].set_position((frac - 0.02 if inside else frac + 0.02, n))
            labels[n].set_horizontalalignment("right" if inside else "left")
            labels[n].set_color("w" if inside else "k")
            labels[n].set_path_effects(OUTLINE if inside else [])
        colours = palette[ep.urgency[i]]
        outdoor.set_facecolor(colours[~ep.indoor])
        indoor.set_facecolor(colours[ep.indoor])
        served = np.flatnonzero(ep.serving[i] >= 0)
        links.set_segments([np.stack([ep.ud_xy[k], q[ep.serving[i, k], :2]]) for k in served])
        links.set_color(cmap(norm(ep.satisfaction[i, served])))
        now.set_xdata([ep.slots[i], ep.slots[i]])
        title.set_text(
            f"{ep.scheme}, evaluation episode {ep.episode}: slot {ep.slots[i]}/{ep.slots[-1]} "
            f"({ep.slots[i] * s.dt:.0f} s), mean satisfaction {ep.satisfaction[i].mean():.2f}, "
            f"{int(failed.sum())} of {N} UAVs failed"
        )
        return [*uavs, *names, *trails, *heights, *bars, *labels, outdoor, indoor, links, now]

    fig.subplots_adjust(left=0.08, right=0.97, top=0.93, bottom=0.08, wspace=0.35, hspace=0.35)
    frames = sorted({*range(0, T, every), T - 1})
    anim = animation.FuncAnimation(fig, draw, frames=frames, interval=1000 / fps, blit=False)
    return fig, anim


def movie_writer(out: Path, fps: int) -> animation.AbstractMovieWriter:
    """Pillow for .gif; ffmpeg for .mp4 if it is installed (else a one-line error)."""
    suffix = Path(out).suffix.lower()
    if suffix == ".gif":
        return animation.PillowWriter(fps=fps)
    if suffix == ".mp4":
        if not animation.writers.is_available("ffmpeg"):
            raise UserError("writing .mp4 needs ffmpeg on the PATH; install it or use --out X.gif")
        return animation.FFMpegWriter(fps=fps)
    raise UserError(f"--out must end in .gif or .mp4 (got {Path(out).name!r})")


def animate_run(run_dir: Path, out: Path, episode: int = 0, fps: int = 8, every: int = 1) -> Path:
    """``run_dir``'s evaluation episode ``episode`` → ``out`` (GIF or MP4), atomically;
    one frame per ``every`` slots."""
    if fps < 1:
        raise UserError(f"--fps must be at least 1 (got {fps})")
    if every < 1:
        raise UserError(f"--every must be at least 1 (got {every})")
    writer = movie_writer(out, fps)
    fig, anim = episode_animation(load_episode(run_dir, episode), fps, every)

    def write(tmp: str) -> None:
        staged = f"{tmp}{Path(out).suffix.lower()}"  # the writers go by the file's suffix
        try:
            anim.save(staged, writer=writer, dpi=DPI)
            os.replace(staged, tmp)
        finally:
            Path(staged).unlink(missing_ok=True)

    try:
        atomic_write(Path(out), write)
    finally:
        plt.close(fig)
    return Path(out)
