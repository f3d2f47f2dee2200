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
from uavsim.result_files import RunFolder, atomic_write, read_result_csv, read_result_json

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
    folder = RunFolder(run_dir)
    ev = folder.eval()
    traj = read_result_csv(
        ev.trajectory, ["episode", "slot", "uav", "x", "y", "z", "energy_j", "failed"], fix
    )
    uds = read_result_csv(
        ev.uds,
        ["episode", "slot", "ud", "x", "y", "indoor", "urgency", "serving", "satisfaction"],
        f"it is written by `uavsim evaluate` since `animate` exists; {fix}",
    )
    recorded = sorted(set(traj["episode"]) & set(uds["episode"]))
    if episode not in recorded:
        raise UserError(
            f"episode {episode} is not recorded in {ev.path} (recorded: "
            f"{', '.join(map(str, recorded)) or 'none'}); pass one of them with --episode"
        )
    try:
        cfg = build_config(yaml.safe_load(folder.config.read_text()))
    except (OSError, yaml.YAMLError, ConfigError) as exc:
        raise UserError(f"cannot read {folder.config} ({exc}); {fix}") from None
    manifest = read_result_json(folder.manifest, fix)
    traj = traj[traj["episode"] == episode].sort_values(["slot", "uav"])
    uds = uds[uds["episode"] == episode].sort_values(["slot", "ud"])
    slots = np.unique(traj["slot"].to_numpy())
    T, N, K = len(slots), traj["uav"].nunique(), uds["ud"].nunique()
    if len(traj) != T * N or len(uds) != T * K:
        raise UserError(f"{ev.path} has missing rows for episode {episode}; {fix}")

    def grid(df: pd.DataFrame, col: str, n: int) -> np.ndarray:
        return df[col].to_numpy().reshape(T, n)

    first = uds[uds["slot"] == slots[0]]
    return Episode(
        scheme=str(manifest.get("scheme", run_dir.name)),
        episode=episode,
        cfg=cfg,
        layout=read_result_json(ev.layout, fix),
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


def frame_title(ep: Episode, i: int) -> str:
    """The title of frame ``i`` (slot ``ep.slots[i]``): the UDs' mean satisfaction in
    this slot and its running mean over the episode's slots so far (the episode's
    mean satisfaction at the last slot), and the failed UAVs."""
    per_slot = ep.satisfaction.mean(axis=1)
    slot, running = ep.slots[i], per_slot[: i + 1].mean()
    return (
        f"{ep.scheme}, evaluation episode {ep.episode}: slot {slot}/{ep.slots[-1]} "
        f"({slot * ep.cfg.scene.dt:.0f} s), {int(ep.failed[i].sum())} of "
        f"{ep.q.shape[1]} UAVs failed\nUD satisfaction in this slot {per_slot[i]:.2f} "
        f"(mean over UDs); running mean over slots {ep.slots[0]}–{slot} {running:.2f}"
    )


def episode_animation(
    ep: Episode, fps: int = 8, every: int = 1
) -> tuple[plt.Figure, animation.FuncAnimation]:
    """Top view (UAVs with trails, UDs by urgency, serving links coloured by the UD's
    satisfaction), the batteries and an altitude strip; one frame per ``every`` slots
    (the last slot always gets one)."""
    apply_style()
    N = ep.q.shape[1]
    fig = plt.figure(figsize=(7.0, 6.2), dpi=DPI)
    gs = fig.add_gridspec(2, 2, width_ratios=[2.3, 1], height_ratios=[3, 1.1])
    right = gs[0, 1].subgridspec(2, 1, height_ratios=[max(N, 2), 5])
    top, alt = fig.add_subplot(gs[0, 0]), fig.add_subplot(gs[1, :])
    bat, key = fig.add_subplot(right[0]), fig.add_subplot(right[1])
    palette = np.array(
        [URGENCY_COLORS[i % len(URGENCY_COLORS)] for i in range(len(ep.cfg.users.classes))]
    )
    panels = [_TopView(fig, top, ep, palette), _Batteries(bat, ep)]
    _draw_key(key, ep, palette)
    panels.append(_AltitudeStrip(alt, ep))
    title = fig.suptitle("")

    def draw(i: int) -> list:
        title.set_text(frame_title(ep, i))
        return [artist for panel in panels for artist in panel.update(i)]

    fig.subplots_adjust(left=0.08, right=0.97, top=0.89, bottom=0.08, wspace=0.35, hspace=0.35)
    T = len(ep.slots)
    frames = sorted({*range(0, T, every), T - 1})
    anim = animation.FuncAnimation(fig, draw, frames=frames, interval=1000 / fps, blit=False)
    return fig, anim


class _TopView:
    """The area from above: obstacles, UDs recoloured by urgency each slot, serving links
    coloured by the served UD's satisfaction, and each UAV with its trail."""

    def __init__(self, fig: plt.Figure, ax: plt.Axes, ep: Episode, palette: np.ndarray) -> None:
        s, N = ep.cfg.scene, ep.q.shape[1]
        self.ep, self.palette = ep, palette
        if ep.layout.get("cylinders") is not None:
            _draw_obstacles_2d(ax, ep.layout)
        ax.add_patch(plt.Rectangle((0, 0), s.x_max, s.y_max, fill=False, ec="k", lw=0.6, ls="--"))
        ax.set(xlim=(0, s.x_max), ylim=(0, s.y_max), aspect="equal", xlabel="x (m)", ylabel="y (m)")
        self.outdoor = ax.scatter(*ep.ud_xy[~ep.indoor].T, s=14, zorder=3, ec="none")
        self.indoor = ax.scatter(*ep.ud_xy[ep.indoor].T, s=16, marker="s", ec="k", lw=0.4, zorder=3)
        self.norm, self.cmap = Normalize(0.0, 1.0), plt.get_cmap(SATISFACTION_CMAP)
        self.links = LineCollection([], lw=0.8, zorder=2)
        ax.add_collection(self.links)
        fig.colorbar(
            plt.cm.ScalarMappable(norm=self.norm, cmap=self.cmap), ax=ax, fraction=0.04, pad=0.02,
            label="satisfaction of the served UD in this slot (link colour)",
        )  # fmt: skip
        self.uavs = [
            ax.plot([], [], marker="^", ms=9, mec="w", mew=0.6, color=UAV_COLORS(n), zorder=5)[0]
            for n in range(N)
        ]
        self.names = [ax.text(0, 0, f" {n}", fontsize=7, weight="bold", zorder=6) for n in range(N)]
        self.trails = [ax.plot([], [], lw=1.0, color=UAV_COLORS(n), alpha=0.8)[0] for n in range(N)]

    def update(self, i: int) -> list:
        ep, q, failed = self.ep, self.ep.q[i], self.ep.failed[i]
        for n, (uav, name, trail) in enumerate(
            zip(self.uavs, self.names, self.trails, strict=True)
        ):
            uav.set_data([q[n, 0]], [q[n, 1]])
            name.set_position((q[n, 0], q[n, 1]))
            uav.set_marker("x" if failed[n] else "^")
            uav.set_color("0.3" if failed[n] else UAV_COLORS(n))
            uav.set_markeredgecolor("0.3" if failed[n] else "w")
            uav.set_markeredgewidth(2.0 if failed[n] else 0.6)
            lo = max(0, i - TRAIL_SLOTS)
            trail.set_data(ep.q[lo : i + 1, n, 0], ep.q[lo : i + 1, n, 1])
        colours = self.palette[ep.urgency[i]]
        self.outdoor.set_facecolor(colours[~ep.indoor])
        self.indoor.set_facecolor(colours[ep.indoor])
        served = np.flatnonzero(ep.serving[i] >= 0)
        self.links.set_segments([np.stack([ep.ud_xy[k], q[ep.serving[i, k], :2]]) for k in served])
        self.links.set_color(self.cmap(self.norm(ep.satisfaction[i, served])))
        return [*self.uavs, *self.names, *self.trails, self.outdoor, self.indoor, self.links]


class _Batteries:
    """One bar per UAV: the share of its battery left, or "failed"."""

    def __init__(self, ax: plt.Axes, ep: Episode) -> None:
        N = ep.q.shape[1]
        self.ep = ep
        self.bars = ax.barh(np.arange(N), np.zeros(N), color=[UAV_COLORS(n) for n in range(N)])
        self.labels = [ax.text(0.02, n, "", va="center", fontsize=7) for n in range(N)]
        ax.set(xlim=(0, 1), ylim=(N - 0.5, -0.5), yticks=np.arange(N), title="battery left")
        ax.set_yticklabels([f"UAV {n}" for n in range(N)])

    def update(self, i: int) -> list:
        battery, failed = self.ep.cfg.energy.battery_j, self.ep.failed[i]
        for n, (bar, label) in enumerate(zip(self.bars, self.labels, strict=True)):
            frac = float(np.clip(self.ep.energy[i, n] / battery, 0.0, 1.0))
            bar.set_width(frac)
            bar.set_color("0.6" if failed[n] else UAV_COLORS(n))
            label.set_text("failed" if failed[n] else f"{100 * frac:.0f} %")
            inside = frac > 0.75  # a long bar holds its label, in white; else beside it
            label.set_position((frac - 0.02 if inside else frac + 0.02, n))
            label.set_horizontalalignment("right" if inside else "left")
            label.set_color("w" if inside else "k")
            label.set_path_effects(OUTLINE if inside else [])
        return [*self.bars, *self.labels]


def _draw_key(ax: plt.Axes, ep: Episode, palette: np.ndarray) -> None:
    """The legend panel: UD urgency colours, indoor UDs, UAVs and failed UAVs."""
    ax.axis("off")
    classes = [c.name for c in ep.cfg.users.classes]
    handles = [
        Line2D([], [], ls="", marker="o", color=palette[i], label=f"UD, {name} urgency")
        for i, name in enumerate(classes)
    ]
    handles += [
        Line2D([], [], ls="", marker="s", mfc="w", mec="k", label="UD indoors"),
        Line2D([], [], ls="", marker="^", mfc="w", mec="k", label="UAV"),
        Line2D([], [], ls="", marker="x", color="0.3", mew=2.0, label="failed UAV"),
    ]
    ax.legend(handles=handles, loc="center", frameon=False)


class _AltitudeStrip:
    """Every UAV's altitude over the episode so far, the obstacle tops and a time cursor."""

    def __init__(self, ax: plt.Axes, ep: Episode) -> None:
        s, h_obs = ep.cfg.scene, ep.cfg.obstacles.h_obs
        self.ep = ep
        ax.axhline(h_obs, color="0.5", ls="--", lw=0.8)
        ax.text(ep.slots[0], h_obs, " obstacle tops", va="bottom", fontsize=7)
        ax.set(xlim=(0, ep.slots[-1]), ylim=(s.h_min, s.h_max), xlabel="slot", ylabel="z (m)")
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        self.heights = [
            ax.plot([], [], color=UAV_COLORS(n), lw=1.0)[0] for n in range(ep.q.shape[1])
        ]
        self.now = ax.axvline(ep.slots[0], color="k", lw=0.6)

    def update(self, i: int) -> list:
        for n, line in enumerate(self.heights):
            line.set_data(self.ep.slots[: i + 1], self.ep.q[: i + 1, n, 2])
        self.now.set_xdata([self.ep.slots[i], self.ep.slots[i]])
        return [*self.heights, self.now]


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
