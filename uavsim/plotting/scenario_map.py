"""The scenario map a user looks at first: obstacles with height, UDs by urgency class,
indoor UDs marked, UAV starts."""

from __future__ import annotations

import hashlib

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Circle, Rectangle

from uavsim.config.models import Config
from uavsim.plotting.style import COLUMN_WIDTH_IN, URGENCY_COLORS, apply_style
from uavsim.sim.layout import Layout


def scenario_fingerprint(cfg: Config, layout: Layout, uav_starts: np.ndarray) -> str:
    """What a scenario map shows, as a short hash: the area, the obstacles and their
    height, each UD's position, class and indoor flag, and the UAV starts (positions
    rounded to 1 mm). Two maps with one fingerprint show the same scenario."""
    parts = [
        [cfg.scene.x_max, cfg.scene.y_max, cfg.obstacles.h_obs],
        layout.cylinders, layout.rects, layout.ud_xy, layout.urgency, layout.indoor, uav_starts,
    ]  # fmt: skip
    digest = hashlib.sha256()
    for a in parts:  # mm as little-endian int64, with each array's shape
        mm = np.rint(np.asarray(a, float) * 1000).astype("<i8")
        digest.update(repr(mm.shape).encode() + mm.tobytes())
    return digest.hexdigest()[:16]


def scenario_description(cfg: Config, layout: Layout, uav_starts: np.ndarray) -> str:
    """The text a scenario map's PNG and PDF carry (see :func:`save_figure`)."""
    return (
        f"uavsim scenario show: layout seed {cfg.users.layout_seed}, "
        f"fingerprint {scenario_fingerprint(cfg, layout, uav_starts)}"
    )


def draw_scenario(cfg: Config, layout: Layout, uav_starts: np.ndarray) -> plt.Figure:
    """Top view of one scenario; positions in m."""
    apply_style()
    fig, ax = plt.subplots(figsize=(COLUMN_WIDTH_IN * 1.4, COLUMN_WIDTH_IN * 1.3))
    h = cfg.obstacles.h_obs
    for cx, cy, r in layout.cylinders:
        ax.add_patch(Circle((cx, cy), r, fc="#b0b0b0", ec="#404040", lw=0.8, alpha=0.8))
    for cx, cy, w, hh in layout.rects:
        ax.add_patch(
            Rectangle(
                (cx - w, cy - hh), 2 * w, 2 * hh, fc="#c8b89a", ec="#5a4a30", lw=0.8, alpha=0.8
            )
        )
    for c, cls in enumerate(cfg.users.classes):
        sel = layout.urgency == c
        out = sel & ~layout.indoor
        ins = sel & layout.indoor
        color = URGENCY_COLORS[c % len(URGENCY_COLORS)]
        label = f"UD {cls.name} (λ={cls.lam:g}, {cls.target_mbps:g} Mbit/s)"
        ax.scatter(*layout.ud_xy[out].T, s=14, c=color, marker="o", label=label, zorder=3)
        ax.scatter(*layout.ud_xy[ins].T, s=22, c=color, marker="s", ec="k", lw=0.6, zorder=3)
    ax.scatter([], [], s=22, c="w", marker="s", ec="k", lw=0.6, label="indoor UD (square)")
    ax.scatter(*uav_starts[:, :2].T, s=60, marker="^", c="k", label="UAV start", zorder=4)
    for n, (x, y, z) in enumerate(uav_starts):
        right = x > 0.8 * cfg.scene.x_max  # near the right edge the label goes to the left
        ax.annotate(
            f"U{n} {z:.0f} m",
            (x, y),
            xytext=(-4 if right else 4, 4),
            textcoords="offset points",
            ha="right" if right else "left",
            fontsize=6,
            zorder=5,
            bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.8},
        )
    ax.set_xlim(0, cfg.scene.x_max)
    ax.set_ylim(0, cfg.scene.y_max)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(
        f"N={cfg.scene.n_uavs} UAVs, K={cfg.users.n_users} UDs, "
        f"layout seed {cfg.users.layout_seed}, every obstacle {h:g} m tall"
    )
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2, frameon=False)
    return fig
