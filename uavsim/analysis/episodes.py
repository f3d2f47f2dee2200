"""Per-episode tables from result files, and their seed-level summaries.

Every finished run folder holds ``eval/metrics.csv`` (one row per evaluation episode) and
``manifest.json`` (its config hash). The claims, the evaluation table and the sweep
summaries read those episodes, not the per-run means, so that their intervals see both
the training seeds and the evaluation episodes (:mod:`uavsim.analysis.stats`).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path

import numpy as np
import pandas as pd

from uavsim.analysis.stats import MIN_SEEDS, mean_interval, metric_range, score_matrix
from uavsim.result_files import RunFolder, find_runs, read_result_csv, read_result_json

SUMMARY_COLUMNS = ["n_seeds", "episodes", "mean", "ci_low", "ci_high"]


def run_episodes(run_dir: Path, split: str = "test") -> pd.DataFrame:
    """The run's ``metrics.csv`` of its evaluation on ``split`` (``eval/`` for test) with
    the run's seed, manifest config hash and whether it learns (:func:`manifest_learns`)."""
    folder = RunFolder(run_dir)
    fix = f"rerun `uavsim evaluate {run_dir}" + ("`" if split == "test" else f" --split {split}`")
    m = read_result_csv(folder.metrics(split), ["episode"], fix)
    manifest = read_result_json(folder.manifest, fix)
    m.insert(1, "seed", int(manifest.get("seed", 0)))
    m.insert(2, "config_hash", manifest.get("config_hash"))
    m.insert(3, "learns", manifest_learns(manifest))
    return m


def manifest_learns(manifest: dict) -> bool:
    """Whether a run's scheme learns: its manifest's ``algo`` (``ppo``, ``ddpg``, ``cma``;
    null for a controller). A manifest without the key counts as learned (the cautious
    side: its verdicts then need MIN_SEEDS seeds)."""
    return manifest.get("algo", "unknown") is not None


def table_split(csv: Path) -> str:
    """The evaluation split of a sweep table: ``NAME.validation.csv`` (and its
    ``.summary.csv``, ``.paired.csv``) holds validation episodes, ``NAME.csv`` test ones."""
    return "validation" if ".validation." in Path(csv).name else "test"


def sweep_episodes(csv: Path) -> pd.DataFrame:
    """Every evaluation episode of the runs listed in a sweep CSV (columns x, scheme,
    seed, config_hash, episode and every metric of ``metrics.csv``)."""
    csv = Path(csv)
    table = read_result_csv(csv, ["x", "scheme", "seed", "run_dir"])
    split = table_split(csv)
    frames = []
    for row in table.itertuples(index=False):
        ep = run_episodes(csv.parent / row.run_dir, split).drop(columns=["scheme", "seed"])
        frames.append(ep.assign(x=row.x, scheme=row.scheme, seed=row.seed))
    return _concat(frames, ["x", "scheme", "seed"])


def default_episodes(runs_root: Path) -> pd.DataFrame:
    """Every evaluation episode of the evaluated runs below ``runs_root`` (the default
    scenario of ``reproduce``). Left out: runs without an evaluation yet, and folders of
    a policy evaluated under another config (``evaluate RUN --out DIR``)."""
    frames = []
    if Path(runs_root).is_dir():
        for run in find_runs(runs_root):
            folder = RunFolder(run.path)
            manifest = read_result_json(folder.manifest)
            if "policy" in manifest or not folder.metrics().is_file():
                continue
            frames.append(run_episodes(run.path))
    return _concat(frames, [])


def _concat(frames: list[pd.DataFrame], front: list[str]) -> pd.DataFrame:
    if not frames:
        return pd.DataFrame(columns=[*front, "scheme", "seed", "config_hash", "episode"])
    df = pd.concat(frames, ignore_index=True)
    return df[[*front, *[c for c in df.columns if c not in front]]]


def common_episodes(df: pd.DataFrame) -> pd.DataFrame:
    """Only the episodes that every run in ``df`` played (paired comparisons need them)."""
    per_run = df.groupby(["scheme", "seed", "config_hash"], dropna=False)["episode"]
    shared = set.intersection(*(set(v) for _, v in per_run)) if len(df) else set()
    return df[df["episode"].isin(shared)]


def cells(df: pd.DataFrame, metric: str, by: Sequence[str]) -> dict[tuple, np.ndarray]:
    """(seeds × episodes) matrices of ``metric`` per group of ``by`` columns."""
    return {
        (key if isinstance(key, tuple) else (key,)): score_matrix(g, metric)
        for key, g in df.groupby(list(by), sort=True)
    }


def summarize(df: pd.DataFrame, by: Sequence[str], metric: str = "mean_satisfaction"):
    """Per group: seeds, episodes per seed, mean over seeds and its 95 % interval (inside
    the metric's range)."""
    rows = []
    for key, m in cells(df, metric, by).items():
        e = mean_interval(m, bounds=metric_range(metric))
        rows.append([*key, e.n_seeds, e.n_episodes, e.value, e.low, e.high])
    return pd.DataFrame(rows, columns=[*by, *SUMMARY_COLUMNS])


def learned(df: pd.DataFrame) -> dict[str, bool]:
    """Per scheme of an episode table, whether it learns (its ``learns`` column, from the
    runs' manifests); {} for a table without that column."""
    if "learns" not in df.columns:
        return {}
    return {k: bool(v) for k, v in df.groupby("scheme")["learns"].any().items()}


def too_few_seeds(
    counts: Iterable[tuple[str, int]], learns: Mapping[str, bool] | None = None
) -> list[str]:
    """The learned schemes among (scheme, seeds) with fewer than MIN_SEEDS seeds.
    ``learns``: whether each scheme learns (:func:`learned`); a scheme it does not name
    counts as learned."""
    learns = learns or {}
    out = []
    for scheme, n in counts:
        if learns.get(scheme, True) and n < MIN_SEEDS and scheme not in out:
            out.append(scheme)
    return out
