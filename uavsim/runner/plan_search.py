"""Training of ``plan-search``: CMA-ES (the ``cma`` package) over heuristic-sat's orbit
centre offsets, scored by the simulator on fitting episodes (schemes/plan_search.py).

Each generation scores its ``popsize`` candidates in one batched simulator of
popsize × episodes scenarios: candidate p on fitting episode e is scenario
p·episodes + e, and every candidate sees the same episodes (the training seed's first
``episodes`` scenario streams), so the score is a deterministic function of the offsets.
The run folder holds the same files as an SB3 run, with ``plan.json`` (the offsets) in
place of ``model.zip``, ``search.csv`` (CMA-ES's own diagnostics) in place of SB3's, and
a pickled search state after every generation in ``checkpoints/``.
"""

from __future__ import annotations

import json
import pickle
import time
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
import pandas as pd

from uavsim.config.models import Config
from uavsim.errors import UserError
from uavsim.result_files import RunFolder, read_result_json
from uavsim.runner.checkpoints import TrainingInterrupted
from uavsim.runner.evaluation import evaluate_controller
from uavsim.runner.run_folder import (
    CURVE_COLUMNS,
    announce_start,
    atomic_write_csv,
    atomic_write_text,
    check_training_folder,
    record_resume,
    write_manifest,
)
from uavsim.schemes.base import Scheme
from uavsim.schemes.plan_search import PlannedController
from uavsim.sim.simulator import new_stream

PLAN_FILE = RunFolder.PLAN
CHECKPOINT = RunFolder.SEARCH_STATE
SEARCH_COLUMNS = [
    "generation", "env_steps", "sigma_m", "best_score", "mean_score", "centre_shift_m"
]  # fmt: skip


class Normals:
    """CMA-ES's sampler ``randn(*shape)`` from a numpy Generator: picklable with the
    search state, so a resumed search draws what the uninterrupted one would have."""

    def __init__(self, rng: np.random.Generator):
        self.rng = rng

    def __call__(self, *shape: int) -> np.ndarray:
        return self.rng.standard_normal(shape)


class Scores(NamedTuple):
    """Per candidate (P,): mean satisfaction, violating UAV-slots and failed UAVs per
    episode, and the search's score (satisfaction less their costs)."""

    satisfaction: np.ndarray
    violations: np.ndarray
    failures: np.ndarray
    score: np.ndarray


def generation_steps(cfg: Config) -> int:
    """Env steps (scenario-slots) one generation simulates."""
    ps = cfg.training.plan_search
    return ps.popsize * ps.episodes * cfg.scene.n_slots


def n_generations(cfg: Config) -> int:
    return max(1, cfg.training.total_steps // generation_steps(cfg))


def score_candidates(cfg: Config, controller: PlannedController, offsets: np.ndarray) -> Scores:
    """Score offsets (P, N, 3) m on the fitting episodes (see module), with the
    evaluation's own metrics."""
    ps = cfg.training.plan_search
    P, E = len(offsets), ps.episodes
    streams = [
        new_stream(np.random.SeedSequence(cfg.seed, spawn_key=(e,)))
        for _ in range(P)
        for e in range(E)
    ]
    controller.offsets = np.repeat(offsets, E, axis=0)
    m = evaluate_controller(cfg, controller, P * E, trajectory_episodes=0, streams=streams).metrics
    viol = m[["viol_boundary", "viol_obstacle", "viol_collision"]].sum(axis=1)
    per = lambda x: np.asarray(x, dtype=float).reshape(P, E).mean(1)  # noqa: E731
    s, v, f = per(m["mean_satisfaction"]), per(viol), per(m["uav_failures"])
    return Scores(s, v, f, s - ps.violation_cost * v - ps.failure_cost * f)


def new_search(cfg: Config, n_uavs: int):
    import cma

    ps = cfg.training.plan_search
    options = {
        "popsize": ps.popsize,
        "seed": cfg.seed + 1,  # cma reads 0 as "seed from the clock"
        "randn": Normals(np.random.Generator(np.random.SFC64(cfg.seed))),
        "verbose": -9,
    }
    return cma.CMAEvolutionStrategy(np.zeros(3 * n_uavs), ps.sigma_m, options)


def train_plan_search(
    scheme: Scheme,
    cfg: Config,
    run_dir: Path,
    *,
    resume: bool,
    progress,
    stop,
    extra_manifest: dict[str, Any] | None = None,
) -> Path:
    """Search ``cfg``'s plan offsets into ``run_dir`` (see module); ``stop`` is the
    trainer's :class:`~uavsim.runner.training.StopOnSignal`, checked after every
    generation. Returns ``run_dir``."""
    folder = RunFolder(run_dir)
    ckpt = folder.search_state
    interrupted = f"search state in {ckpt.relative_to(run_dir)}" if ckpt.is_file() else None
    if check_training_folder(
        run_dir, cfg, resume=resume, model_file=PLAN_FILE, interrupted=interrupted,
        target_steps=n_generations(cfg) * generation_steps(cfg),
    ):  # fmt: skip
        return run_dir  # finished: the plan and the search state stay as they are
    N = cfg.scene.n_uavs
    rows: list[dict] = []
    diag: list[dict] = []
    found = resume and ckpt.is_file()
    from_step = None
    if found:
        es, rows, diag = pickle.loads(ckpt.read_bytes())
        from_step = es.countiter * generation_steps(cfg)
        record_resume(run_dir, from_step)
    announce_start(run_dir, resume, from_step, bit_exact=True)
    if not found:
        run_dir.mkdir(parents=True, exist_ok=True)
        write_manifest(run_dir, cfg, scheme.name, {"algo": "cma", **(extra_manifest or {})})
        es = new_search(cfg, N)
    controller = PlannedController(cfg)
    per_gen, total_gen = generation_steps(cfg), n_generations(cfg)
    t0, wall0 = time.perf_counter(), rows[-1]["wall_time_s"] if rows else 0.0
    with stop.installed():
        while es.countiter < total_gen:
            centre = np.array(es.mean)
            X = np.array(es.ask())
            sc = score_candidates(cfg, controller, X.reshape(len(X), N, 3))
            es.tell(list(X), (-sc.score).tolist())  # cma minimises
            g = es.countiter
            rows.append(
                {
                    "env_steps": g * per_gen,
                    "episode": g * len(X) * cfg.training.plan_search.episodes,
                    "mean_satisfaction": float(sc.satisfaction.mean()),
                    "std_satisfaction": float(sc.satisfaction.std()),
                    "mean_return": float(sc.score.mean()),
                    "violations_per_episode": float(sc.violations.mean()),
                    "uav_failures": float(sc.failures.mean()),
                    "wall_time_s": round(wall0 + time.perf_counter() - t0, 3),
                }
            )
            diag.append(
                {
                    "generation": g,
                    "env_steps": g * per_gen,
                    "sigma_m": float(es.sigma),
                    "best_score": float(sc.score.max()),
                    "mean_score": float(sc.score.mean()),
                    "centre_shift_m": float(np.linalg.norm(np.array(es.mean) - centre)),
                }
            )
            _write_progress(run_dir, es, rows, diag)
            progress(g * per_gen, rows[-1]["mean_satisfaction"])
            if stop.signum is not None and es.countiter < total_gen:
                raise TrainingInterrupted(run_dir, g * per_gen, stop.signum)
    offsets = np.asarray(es.result.xfavorite).reshape(N, 3)
    plan = {"offsets_m": offsets.round(6).tolist(), "generations": int(es.countiter)}
    atomic_write_text(folder.plan, json.dumps(plan, indent=1))
    atomic_write_text(folder.model_info, json.dumps({"steps": int(es.countiter * per_gen)}))
    return run_dir


def _write_progress(run_dir: Path, es, rows: list[dict], diag: list[dict]) -> None:
    folder = RunFolder(run_dir)
    atomic_write_csv(pd.DataFrame(rows, columns=CURVE_COLUMNS), folder.curve)
    atomic_write_csv(pd.DataFrame(diag, columns=SEARCH_COLUMNS), folder.search)
    folder.checkpoints.mkdir(exist_ok=True)
    tmp = folder.checkpoints / f".{CHECKPOINT}.tmp"
    tmp.write_bytes(pickle.dumps((es, rows, diag)))
    tmp.replace(folder.search_state)


def load_plan(run_dir: Path) -> np.ndarray:
    """The offsets (N, 3) m of a finished ``plan-search`` run."""
    path = RunFolder(run_dir).plan
    if not path.is_file():
        raise UserError(f"{run_dir} has no {PLAN_FILE}; finish it with `uavsim train --resume`")
    info = read_result_json(path, "retrain the run or restore the file")
    try:
        return np.asarray(info["offsets_m"], dtype=float).reshape(-1, 3)
    except (KeyError, TypeError, ValueError):
        raise UserError(f"{path} is corrupted; retrain the run or restore the file") from None
