"""Seeded scenario layouts (SPEC §1): obstacles, UD positions, urgency, UAV starts.

Pure numpy; every draw comes from the explicit ``np.random.Generator`` passed in.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from uavsim.config.models import Config
from uavsim.physics.geometry import (
    cylinder_signed_distance,
    footprints_overlap,
    rect_signed_distance,
)

_MAX_TRIES = 20_000


class LayoutError(ValueError):
    """The configuration admits no layout (obstacles or UAVs cannot be placed)."""


@dataclass(frozen=True)
class Layout:
    cylinders: np.ndarray  # (I, 3) cx, cy, R in m
    rects: np.ndarray  # (J, 4) cx, cy, half-width, half-height in m
    ud_xy: np.ndarray  # (K, 2) m
    ud_obstacle: np.ndarray  # (K,) index of the obstacle holding the UD (cylinders first), −1
    urgency: np.ndarray  # (K,) initial urgency class index

    @property
    def indoor(self) -> np.ndarray:
        return self.ud_obstacle >= 0


def _place_obstacles(cfg: Config, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    o, s = cfg.obstacles, cfg.scene
    for _ in range(50):
        placed: list[tuple[str, np.ndarray]] = []
        ok = True
        for kind, count in (("cyl", o.n_cylinders), ("rect", o.n_rectangles)):
            for _ in range(count):
                for _ in range(_MAX_TRIES):
                    if kind == "cyl":
                        r = rng.uniform(*o.cylinder_radius)
                        half = np.array([r, r])
                        shape = np.array([0.0, 0.0, r])
                    else:
                        half = rng.uniform(*o.rect_half_side, size=2)
                        shape = np.array([0.0, 0.0, *half])
                    shape[0] = rng.uniform(half[0], s.x_max - half[0])
                    shape[1] = rng.uniform(half[1], s.y_max - half[1])
                    if not any(footprints_overlap(kind, shape, k2, sh2) for k2, sh2 in placed):
                        placed.append((kind, shape))
                        break
                else:
                    ok = False
                    break
            if not ok:
                break
        if ok:
            cyl = np.array([sh for k, sh in placed if k == "cyl"]).reshape(-1, 3)
            rect = np.array([sh for k, sh in placed if k == "rect"]).reshape(-1, 4)
            return cyl, rect
    raise LayoutError(
        "obstacles cannot be placed without overlapping: use fewer or smaller obstacles"
    )


def inside_any_obstacle(xy: np.ndarray, cylinders: np.ndarray, rects: np.ndarray) -> np.ndarray:
    """(P, 2) points → (P,) bool, strictly inside some footprint."""
    inside = np.zeros(xy.shape[0], dtype=bool)
    if len(cylinders):
        inside |= np.any(cylinder_signed_distance(xy, cylinders) < 0, axis=-1)
    if len(rects):
        inside |= np.any(rect_signed_distance(xy, rects) < 0, axis=-1)
    return inside


def _uniform_in_footprint(rng: np.random.Generator, kind: str, shape: np.ndarray) -> np.ndarray:
    if kind == "cyl":
        r = shape[2] * np.sqrt(rng.uniform(0.0, 0.98))
        phi = rng.uniform(0.0, 2 * np.pi)
        return shape[:2] + r * np.array([np.cos(phi), np.sin(phi)])
    return shape[:2] + rng.uniform(-0.99, 0.99, size=2) * shape[2:4]


def urgency_from_uniform(u: np.ndarray, probs: np.ndarray) -> np.ndarray:
    """Urgency class indices for uniform draws ``u`` (any shape) in [0, 1): class c where
    u falls in the c-th interval of the cumulative ``probs`` (C,). Returns u's shape."""
    return np.searchsorted(np.cumsum(probs), u, side="right").clip(0, len(probs) - 1)


def draw_urgency(rng: np.random.Generator, probs: np.ndarray, size: int) -> np.ndarray:
    """Urgency class indices drawn from ``probs`` (C,), shape (size,)."""
    return urgency_from_uniform(rng.uniform(size=size), probs)


def sample_layout(cfg: Config, rng: np.random.Generator) -> Layout:
    """Obstacles (non-overlapping, inside the area), K UDs of which round(fraction·K)
    inside obstacles (obstacle chosen by footprint area), and initial urgency classes."""
    s, u = cfg.scene, cfg.users
    cyl, rect = _place_obstacles(cfg, rng)
    shapes = [("cyl", c) for c in cyl] + [("rect", r) for r in rect]
    areas = np.array([np.pi * sh[2] ** 2 if k == "cyl" else 4 * sh[2] * sh[3] for k, sh in shapes])
    ud = np.zeros((u.n_users, 2))
    holder = -np.ones(u.n_users, dtype=int)
    n_in = u.n_indoor
    if n_in:
        picks = rng.choice(len(shapes), size=n_in, p=areas / areas.sum())
        for i, j in enumerate(picks):
            ud[i] = _uniform_in_footprint(rng, *shapes[j])
            holder[i] = j
    for i in range(n_in, u.n_users):
        for _ in range(_MAX_TRIES):
            p = rng.uniform([0.0, 0.0], [s.x_max, s.y_max])
            if not inside_any_obstacle(p[None], cyl, rect)[0]:
                ud[i] = p
                break
        else:
            raise LayoutError("no room for outdoor UDs: obstacles cover the area")
    probs = np.array([c.prob for c in u.classes])
    urgency = draw_urgency(rng, probs, u.n_users)
    return Layout(cyl, rect, ud, holder, urgency)


def seeded_layout(cfg: Config) -> Layout:
    """The layout drawn from ``users.layout_seed``: the scenario's fixed layout."""
    return sample_layout(cfg, np.random.default_rng(cfg.users.layout_seed))


def sample_uav_starts(cfg: Config, layout: Layout, rng: np.random.Generator) -> np.ndarray:
    """(N, 3) start positions: uniform in the area, altitude U[H_min, H_max], not inside an
    obstacle volume, pairwise ≥ d_min apart (SPEC §1)."""
    s, d_min = cfg.scene, cfg.kinematics.d_min
    out = np.zeros((s.n_uavs, 3))
    for n in range(s.n_uavs):
        for _ in range(_MAX_TRIES):
            p = rng.uniform([0.0, 0.0, s.h_min], [s.x_max, s.y_max, s.h_max])
            blocked = (
                p[2] <= cfg.obstacles.h_obs
                and inside_any_obstacle(p[None, :2], layout.cylinders, layout.rects)[0]
            )
            if blocked or (n and np.min(np.linalg.norm(out[:n] - p, axis=-1)) < d_min):
                continue
            out[n] = p
            break
        else:
            raise LayoutError("UAV starts cannot be placed: fewer UAVs or smaller d_min")
    return out
