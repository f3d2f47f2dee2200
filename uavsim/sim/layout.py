"""Seeded scenario layouts (docs/model.md §8.1): obstacles, UD positions, urgency, UAV starts.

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


# One stream per kind of object, derived from the layout seed (spawn keys), so that
# changing one count never shifts the draws of another kind, and the first n objects
# of a kind are the same at every count ≥ n (layouts nest across K and J).
STREAM_KEYS = {
    "cylinders": 0,
    "rectangles": 1,
    "indoor UDs": 2,
    "outdoor UDs": 3,
    "urgency of indoor UDs": 4,
    "urgency of outdoor UDs": 5,
}


def layout_streams(seed: int) -> dict[str, np.random.Generator]:
    """The generators of every kind of layout object for layout seed ``seed``."""
    return {
        kind: np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(key,)))
        for kind, key in STREAM_KEYS.items()
    }


def _place_obstacles(
    cfg: Config, cyl_rng: np.random.Generator, rect_rng: np.random.Generator
) -> tuple[np.ndarray, np.ndarray]:
    """Cylinders from their stream, then rectangles from theirs; each object is drawn
    until it overlaps none placed before it (up to _MAX_TRIES draws)."""
    o, s = cfg.obstacles, cfg.scene
    placed: list[tuple[str, np.ndarray]] = []
    for kind, count, rng in (("cyl", o.n_cylinders, cyl_rng), ("rect", o.n_rectangles, rect_rng)):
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
                raise LayoutError(
                    "obstacles cannot be placed without overlapping: use fewer or smaller obstacles"
                )
    cyl = np.array([sh for k, sh in placed if k == "cyl"]).reshape(-1, 3)
    rect = np.array([sh for k, sh in placed if k == "rect"]).reshape(-1, 4)
    return cyl, rect


def inside_any_obstacle(xy: np.ndarray, cylinders: np.ndarray, rects: np.ndarray) -> np.ndarray:
    """(P, 2) points → (P,) bool, strictly inside some footprint."""
    inside = np.zeros(xy.shape[0], dtype=bool)
    if len(cylinders):
        inside |= np.any(cylinder_signed_distance(xy, cylinders) < 0, axis=-1)
    if len(rects):
        inside |= np.any(rect_signed_distance(xy, rects) < 0, axis=-1)
    return inside


def _in_footprint(kind: str, shape: np.ndarray, u: np.ndarray) -> np.ndarray:
    """The point of a footprint that two uniforms u (2,) in [0, 1) map to: uniform by
    area, strictly inside (radius ≤ 0.99 R, half-sides ≤ 0.99)."""
    if kind == "cyl":
        r = shape[2] * np.sqrt(0.98 * u[0])
        phi = 2 * np.pi * u[1]
        return shape[:2] + r * np.array([np.cos(phi), np.sin(phi)])
    return shape[:2] + (2.0 * u - 1.0) * 0.99 * shape[2:4]


def holding_obstacle(xy: np.ndarray, cylinders: np.ndarray, rects: np.ndarray) -> np.ndarray:
    """(P, 2) points → (P,) index of the footprint each lies strictly inside (cylinders
    first, then rectangles), −1 outside all. Footprints never overlap."""
    inside = np.zeros((xy.shape[0], 0), dtype=bool)
    if len(cylinders):
        inside = np.concatenate([inside, cylinder_signed_distance(xy, cylinders) < 0], -1)
    if len(rects):
        inside = np.concatenate([inside, rect_signed_distance(xy, rects) < 0], -1)
    if inside.shape[-1] == 0:
        return -np.ones(xy.shape[0], dtype=int)
    return np.where(np.any(inside, -1), np.argmax(inside, -1), -1)


def urgency_from_uniform(u: np.ndarray, probs: np.ndarray) -> np.ndarray:
    """Urgency class indices for uniform draws ``u`` (any shape) in [0, 1): class c where
    u falls in the c-th interval of the cumulative ``probs`` (C,). Returns u's shape."""
    return np.searchsorted(np.cumsum(probs), u, side="right").clip(0, len(probs) - 1)


def draw_urgency(rng: np.random.Generator, probs: np.ndarray, size: int) -> np.ndarray:
    """Urgency class indices drawn from ``probs`` (C,), shape (size,)."""
    return urgency_from_uniform(rng.uniform(size=size), probs)


def layout_from_seed(cfg: Config, seed: int) -> Layout:
    """The scenario layout of layout seed ``seed`` (docs/model.md §8.1), nested across counts.

    Each kind of object has its own stream (:data:`STREAM_KEYS`):

    - cylinders, then rectangles, each drawn until it overlaps no earlier obstacle;
    - round(fraction·K) **indoor** UDs: each takes three uniforms from its stream, one to
      pick an obstacle with probability ∝ footprint area, two for its point inside;
    - K − round(fraction·K) **outdoor** UDs: uniform over the area, two uniforms each,
      not redrawn when an obstacle covers them — such a UD is indoor by geometry
      (``ud_obstacle`` is the footprint it stands in), so adding a rectangle turns the
      UDs it covers indoor instead of moving them;
    - the initial urgency class of each indoor and each outdoor UD, from two streams.

    So the first n indoor (outdoor) UDs are the same at every K with ≥ n of them, the
    first J rectangles are the same at every J' ≥ J, and the UD draws never depend on
    the obstacle counts (only which obstacle an indoor UD picks does). UDs are ordered
    indoor first.
    """
    u, s = cfg.users, cfg.scene
    rngs = layout_streams(seed)
    cyl, rect = _place_obstacles(cfg, rngs["cylinders"], rngs["rectangles"])
    shapes = [("cyl", c) for c in cyl] + [("rect", r) for r in rect]
    n_in, n_out = u.n_indoor, u.n_users - u.n_indoor
    indoor = np.zeros((n_in, 2))
    holder_in = np.zeros(n_in, dtype=int)
    if n_in:
        areas = np.array(
            [np.pi * sh[2] ** 2 if k == "cyl" else 4 * sh[2] * sh[3] for k, sh in shapes]
        )
        draws = rngs["indoor UDs"].random((n_in, 3))
        cdf = np.cumsum(areas / areas.sum())
        holder_in = np.searchsorted(cdf, draws[:, 0], side="right").clip(0, len(shapes) - 1)
        for i, j in enumerate(holder_in):
            indoor[i] = _in_footprint(*shapes[j], draws[i, 1:])
    outdoor = rngs["outdoor UDs"].random((n_out, 2)) * [s.x_max, s.y_max]
    probs = np.array([c.prob for c in u.classes])
    urgency = np.concatenate(
        [
            draw_urgency(rngs["urgency of indoor UDs"], probs, n_in),
            draw_urgency(rngs["urgency of outdoor UDs"], probs, n_out),
        ]
    )
    holder = np.concatenate([holder_in, holding_obstacle(outdoor, cyl, rect)])
    return Layout(cyl, rect, np.concatenate([indoor, outdoor]), holder, urgency)


def sample_layout(cfg: Config, rng: np.random.Generator) -> Layout:
    """A layout whose seed is drawn from ``rng`` (``users.layout: per-episode``)."""
    return layout_from_seed(cfg, int(rng.integers(2**63)))


def seeded_layout(cfg: Config) -> Layout:
    """The layout drawn from ``users.layout_seed``: the scenario's fixed layout."""
    return layout_from_seed(cfg, cfg.users.layout_seed)


def sample_uav_starts(cfg: Config, layout: Layout, rng: np.random.Generator) -> np.ndarray:
    """(N, 3) start positions: uniform in the area, altitude U[H_min, H_max], not inside an
    obstacle volume, pairwise ≥ d_min apart (docs/model.md §8.1)."""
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
