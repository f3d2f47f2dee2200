"""Evaluate a controller over M episodes whose seeds are disjoint from every training seed.

Two splits of evaluation episodes: episode j of split s uses stream
``SeedSequence(SPLIT_ENTROPY[s] + j)``. ``test`` (the default: every table, figure and
claim) starts at 2**40, ``validation`` (every tuning and study decision) at 2**41, and a
split holds at most ``SPLIT_EPISODES`` = 2**40 episodes, so the two never meet. Training
streams are ``SeedSequence(seed, spawn_key=(i,))`` with seeds below 2**32 (config) and a
spawn key, so they meet neither. Every scheme sees the same UAV starts, fading and
urgency changes in an episode of a split (common random numbers).
"""

from __future__ import annotations

import json
import math
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from uavsim.config.models import Config
from uavsim.errors import UserError
from uavsim.physics.geometry import cylinder_signed_distance, rect_signed_distance
from uavsim.result_files import SPLITS
from uavsim.schemes.base import Controller
from uavsim.sim.layout import seeded_layout
from uavsim.sim.simulator import VIOLATION_KINDS, SimState, Simulator, new_stream

SPLIT_ENTROPY = {"test": 2**40, "validation": 2**41}
SPLIT_EPISODES = 2**40  # episodes a split holds: test's end is validation's start
EVAL_ENTROPY = SPLIT_ENTROPY["test"]
# uds.csv, one row per (recorded episode, slot, UD): what `uavsim animate` draws
UD_COLUMNS = ["episode", "slot", "ud", "x", "y", "indoor", "urgency", "serving", "satisfaction"]


def eval_streams(n: int, first: int = 0, split: str = "test") -> list[np.random.Generator]:
    """The streams of episodes ``first … first+n−1`` of evaluation ``split``."""
    if split not in SPLIT_ENTROPY:
        raise UserError(f"unknown split {split!r}; known: {', '.join(SPLITS)}")
    if first < 0 or first + n > SPLIT_EPISODES:
        raise UserError(f"evaluation episodes {first}…{first + n - 1} are outside a split")
    base = SPLIT_ENTROPY[split]
    return [new_stream(np.random.SeedSequence(base + first + j)) for j in range(n)]


@dataclass
class EvalResult:
    metrics: pd.DataFrame  # one row per episode
    trajectory: pd.DataFrame  # one row per (episode, slot, UAV) for the recorded episodes
    uds: pd.DataFrame = field(default_factory=lambda: pd.DataFrame(columns=UD_COLUMNS))

    def summary(self) -> dict[str, float]:
        num = self.metrics.select_dtypes("number").drop(columns=["episode"], errors="ignore")
        out = {f"{c}": float(num[c].mean()) for c in num.columns}
        out["mean_satisfaction_std"] = float(self.metrics["mean_satisfaction"].std(ddof=0))
        return out


def evaluate_controller(
    cfg: Config,
    controller: Controller,
    episodes: int,
    trajectory_episodes: int = 2,
    first_episode: int = 0,
    progress: Callable[[int, int], None] | None = None,
    streams: list[np.random.Generator] | None = None,
    split: str = "test",
) -> EvalResult:
    """Run ``episodes`` evaluation episodes of ``split`` at once (one batched simulator);
    ``progress(slots_done, slots)`` is called after every slot. ``streams`` (one per
    episode) replaces the evaluation streams, e.g. by training episodes. The first
    ``trajectory_episodes`` episodes are recorded slot by slot (UAVs and UDs)."""
    sim = Simulator(cfg, streams or eval_streams(episodes, first_episode, split))
    obs = sim.reset()
    controller.reset(sim.view)
    tally = _EpisodeTally(sim.B, len(sim.lam))
    traj: list[dict] = []
    ud_rows: list[dict[str, np.ndarray]] = []
    recorded = range(first_episode, first_episode + min(trajectory_episodes, sim.B))
    for t in range(sim.n_slots):
        obs, reward, _, info = sim.step(controller.act(obs, sim.view))
        if progress:
            progress(t + 1, sim.n_slots)
        tally.add(t, sim, reward, info)
        for b, episode in enumerate(recorded):
            traj.extend(_uav_records(episode, t + 1, sim.state, info, b))
            ud_rows.append(_ud_record(episode, t + 1, sim.state, info, b))
    uds = pd.DataFrame(
        {c: np.concatenate([r[c] for r in ud_rows]) if ud_rows else [] for c in UD_COLUMNS}
    )
    metrics = pd.DataFrame(tally.rows(cfg, sim, first_episode))
    return EvalResult(metrics, pd.DataFrame(traj), uds)


class _EpisodeTally:
    """Per-episode sums over the slots of a batch of B episodes, and the metrics row of
    each episode at the end (:meth:`rows`). C urgency classes."""

    def __init__(self, B: int, n_cls: int) -> None:
        self.eye = np.eye(n_cls)
        self.sat_sum, self.served, self.blocked = np.zeros(B), np.zeros(B), np.zeros(B)
        self.cls_sum, self.cls_cnt = np.zeros((B, n_cls)), np.zeros((B, n_cls))
        self.ret, self.reassoc = np.zeros(B), np.zeros(B)
        self.viol = {k: np.zeros(B) for k in VIOLATION_KINDS}
        self.first_fail = np.full(B, np.nan)
        self.gap_start, self.gap_late = np.full(B, np.nan), []

    def add(self, t: int, sim: Simulator, reward: np.ndarray, info: dict) -> None:
        """Slot t (0-based) of every episode: its info and reward (B,)."""
        sat = info["satisfaction"]
        self.sat_sum += sat.sum(-1)
        onehot = self.eye[info["urgency"]]  # (B, K, C)
        self.cls_sum += np.einsum("bk,bkc->bc", sat, onehot)
        self.cls_cnt += onehot.sum(1)
        self.served += (info["serving"] >= 0).sum(-1)
        self.blocked += info["blocked_served"]
        self.ret += reward
        for k in self.viol:
            self.viol[k] += info["violations"][k]
        self.reassoc += info["reassociations"]
        any_fail = info["failed"].any(-1)
        self.first_fail = np.where(np.isnan(self.first_fail) & any_fail, t + 1, self.first_fail)
        if t == 0:
            self.gap_start = holder_gap(sim.state)
        elif t + 1 > sim.n_slots / 2:
            self.gap_late.append(holder_gap(sim.state))

    def rows(self, cfg: Config, sim: Simulator, first_episode: int) -> dict[str, np.ndarray]:
        """The metrics columns, one entry per episode (metrics.csv)."""
        B, K, T, st = sim.B, sim.K, sim.n_slots, sim.state
        with np.errstate(invalid="ignore", divide="ignore"):
            per_class = np.where(
                self.cls_cnt > 0, self.cls_sum / np.maximum(self.cls_cnt, 1), np.nan
            )
        return {
            "episode": np.arange(first_episode, first_episode + B),
            "mean_satisfaction": self.sat_sum / (K * T),
            "s_total": self.sat_sum,
            "return": self.ret,
            **{f"sat_{c.name}": per_class[:, i] for i, c in enumerate(cfg.users.classes)},
            "served_fraction": self.served / (K * T),
            "blocked_fraction": self.blocked / np.maximum(self.served, 1),
            **{f"viol_{k}": self.viol[k] for k in VIOLATION_KINDS},
            "energy_used_j": (cfg.energy.battery_j - st.energy).sum(-1),
            "uav_failures": st.failed.sum(-1),
            "first_failure_slot": self.first_fail,
            "reassociations": self.reassoc,
            **approach_columns(self.gap_start, np.array(self.gap_late).reshape(-1, B).T),
        }


def _uav_records(episode: int, slot: int, st: SimState, info: dict, b: int) -> list[dict]:
    """trajectory.csv rows of scenario b's UAVs at the end of ``slot`` (1-based)."""
    return [
        {
            "episode": episode,
            "slot": slot,
            "uav": n,
            "x": st.q[b, n, 0],
            "y": st.q[b, n, 1],
            "z": st.q[b, n, 2],
            "speed": info["speed"][b, n],
            "energy_j": info["energy_j"][b, n],
            "failed": bool(info["failed"][b, n]),
            "served_uds": int((info["serving"][b] == n).sum()),
        }
        for n in range(st.q.shape[1])
    ]


def _ud_record(episode: int, slot: int, st: SimState, info: dict, b: int) -> dict[str, np.ndarray]:
    """uds.csv columns of scenario b's K UDs at the end of ``slot`` (1-based)."""
    K = st.ud.shape[1]
    return {
        "episode": np.full(K, episode),
        "slot": np.full(K, slot),
        "ud": np.arange(K),
        "x": st.ud[b, :, 0].round(2),
        "y": st.ud[b, :, 1].round(2),
        "indoor": st.ud_obstacle[b] >= 0,
        "urgency": info["urgency"][b],
        "serving": info["serving"][b],  # −1: not served
        "satisfaction": info["satisfaction"][b].round(4),
    }


def holder_gap(st: SimState) -> np.ndarray:
    """(B,) mean over the obstacles that hold a UD of the horizontal distance (m) from the
    nearest live UAV to the obstacle's footprint (0 inside it); NaN without such an
    obstacle or without a live UAV."""
    q = st.q[..., :2]
    gap = np.concatenate(
        [cylinder_signed_distance(q, st.cylinders), rect_signed_distance(q, st.rects)], -1
    )  # (B, N, obstacles)
    gap = np.where(st.failed[..., None], np.inf, np.maximum(gap, 0.0)).min(1)
    B, n_obs = gap.shape
    holds = np.zeros((B, n_obs), dtype=bool)
    b_i, k_i = np.nonzero(st.ud_obstacle >= 0)
    holds[b_i, st.ud_obstacle[b_i, k_i]] = True
    gap = np.where(holds & np.isfinite(gap), gap, np.nan)
    with np.errstate(invalid="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN rows are NaN
        return np.nanmean(gap, axis=1) if n_obs else np.full(B, np.nan)


def approach_columns(start: np.ndarray, late: np.ndarray) -> dict[str, np.ndarray]:
    """Per episode (claim C10): the UD-holding obstacles' distance to the nearest live UAV
    after the first slot and its mean over the last half, and their ratio (late /
    max(start, 1 m)): below 1, the UAVs approached the obstacles that hold UDs."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # an episode without holders: NaN
        late_mean = np.nanmean(late, axis=1) if late.shape[1] else np.full(len(start), np.nan)
    return {
        "approach_start_m": start,
        "approach_late_m": late_mean,
        "approach_ratio": late_mean / np.maximum(start, 1.0),
    }


def layout_record(cfg: Config) -> dict:
    """The fixed layout of ``cfg`` as plain lists (for figures drawn from files only)."""
    if cfg.users.layout != "fixed":
        return {}
    lay = seeded_layout(cfg)
    return {
        "cylinders": lay.cylinders.tolist(),
        "rects": lay.rects.tolist(),
        "ud_xy": lay.ud_xy.tolist(),
        "ud_obstacle": lay.ud_obstacle.tolist(),
        "urgency": lay.urgency.tolist(),
        "h_obs": cfg.obstacles.h_obs,
        "area": [cfg.scene.x_max, cfg.scene.y_max],
        "altitude": [cfg.scene.h_min, cfg.scene.h_max],
    }


def summary_json(summary: dict) -> str:
    """``summary.json``'s text: standard JSON, so a metric that does not apply to any
    episode (NaN, e.g. ``first_failure_slot`` without failures) is ``null``."""
    clean = {k: None if isinstance(v, float) and math.isnan(v) else v for k, v in summary.items()}
    return json.dumps(clean, indent=2, sort_keys=True, allow_nan=False)


def write_evaluation(result: EvalResult, cfg: Config, out_dir: Path, scheme: str) -> Path:
    """``out_dir``/metrics.csv, trajectory.csv, uds.csv, layout.json and summary.json
    (atomic)."""
    from uavsim.result_files import EvalFolder
    from uavsim.runner.run_folder import atomic_write_csv, atomic_write_text

    out = EvalFolder(out_dir)
    out.path.mkdir(parents=True, exist_ok=True)
    metrics = result.metrics.copy()
    metrics.insert(0, "scheme", scheme)
    atomic_write_csv(metrics, out.metrics)
    atomic_write_csv(result.trajectory, out.trajectory)
    atomic_write_csv(result.uds, out.uds)
    atomic_write_text(out.layout, json.dumps(layout_record(cfg)))
    summary = {"scheme": scheme, "episodes": len(metrics), **result.summary()}
    atomic_write_text(out.summary, summary_json(summary))  # last: the evaluation is complete
    return out_dir
