"""SB3's training metrics of a run, one CSV row per update: ``RUN/diagnostics.csv``.

The values are the ``train/…`` entries SB3's own logger records in ``train()``
(``model.logger.name_to_value``: explained variance, entropy loss, approx KL, clip
fraction, value and policy-gradient loss, learning rate, the Gaussian's mean std
exp(log_std) for PPO; actor and critic loss for DDPG); nothing is recomputed. SB3 clears
them at each log dump, so they are read right after each ``train()`` call: when the next
rollout starts, and when training ends.

* on-policy (PPO): one row per update, at the env steps of its rollout;
* off-policy (DDPG, one short update per slot): one row per training episode of all
  envs, the mean of the updates since the previous row.

``n_updates`` is SB3's update counter, which checkpoints keep: a resumed run keeps the
rows of the updates its checkpoint had made and drops the later ones, so the file never
holds an update twice. ``wall_time_s`` is the only timing column.
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping
from pathlib import Path

import pandas as pd

from uavsim.result_files import RunFolder, atomic_write_text, read_result_csv

DIAGNOSTICS_FILE = RunFolder.DIAGNOSTICS
FLOAT_FORMAT = "%.10g"  # as every CSV of a run folder
# SB3's names (train/NAME), in the order of the file; other train/ entries SB3 may log
# follow them in the order it records them
KNOWN_METRICS = (
    "explained_variance",
    "entropy_loss",
    "approx_kl",
    "clip_fraction",
    "value_loss",
    "policy_gradient_loss",
    "loss",
    "actor_loss",
    "critic_loss",
    "learning_rate",
    "std",
    "clip_range",
)


class TrainingDiagnostics:
    """Collects SB3's ``train/`` metrics after each update and writes them to the run."""

    def __init__(self, run_dir: Path):
        self.path = RunFolder(run_dir).diagnostics
        self.rows: list[dict] = []
        self.columns: list[str] = []
        self.text = ""  # the file's contents; a new row formats one line, not all rows
        self.pending: list[dict[str, float]] = []  # updates not yet written
        self.last_update: float | None = None
        self.t0 = time.perf_counter()
        self.wall_offset = 0.0

    def start(self, n_updates: int) -> None:
        """Begin (or resume) with a model that has made ``n_updates`` updates."""
        if self.path.is_file():
            old = read_result_csv(self.path, ["env_steps", "n_updates"], "retrain the run")
            self.rows = [r for r in old.to_dict("records") if r["n_updates"] <= n_updates]
            self.columns = ordered(old.columns)
            self.text = csv_text(self.rows, self.columns, header=True)
        self.last_update = n_updates
        self.pending = []
        self.wall_offset = self.rows[-1].get("wall_time_s", 0.0) if self.rows else 0.0
        self.t0 = time.perf_counter()

    def collect(self, logged: Mapping[str, float]) -> None:
        """Take the metrics of the latest ``train()`` call from SB3's logger, once."""
        n = logged.get("train/n_updates")
        if n is None or n == self.last_update:
            return
        self.last_update = n
        self.pending.append(
            {
                k.removeprefix("train/"): float(v)
                for k, v in logged.items()
                if k.startswith("train/")
            }
        )

    def write(self, env_steps: int) -> None:
        """One row for the updates collected since the last row. Nothing without new
        updates, or with a row at these env steps already (DDPG's update after the last
        episode end is not written)."""
        if not self.pending or (self.rows and self.rows[-1]["env_steps"] >= env_steps):
            return
        updates = pd.DataFrame(self.pending)
        row: dict[str, float] = {"env_steps": env_steps}
        row["n_updates"] = int(updates["n_updates"].iloc[-1])
        for name, value in updates.drop(columns="n_updates").mean().items():
            row[str(name)] = float(value)
        row["wall_time_s"] = round(self.wall_offset + time.perf_counter() - self.t0, 3)
        self.rows.append(row)
        self.pending = []
        columns = ordered([*self.columns, *row])
        if columns != self.columns:  # the first row, or SB3 logged a new metric
            self.columns = columns
            self.text = csv_text(self.rows, columns, header=True)
        else:
            self.text += csv_text([row], columns, header=False)
        atomic_write_text(self.path, self.text)


def ordered(names) -> list[str]:
    """env_steps, n_updates, the metrics (KNOWN_METRICS first), wall_time_s."""
    metrics = [
        k for k in dict.fromkeys(names) if k not in ("env_steps", "n_updates", "wall_time_s")
    ]
    metrics.sort(key=lambda k: KNOWN_METRICS.index(k) if k in KNOWN_METRICS else math.inf)
    return ["env_steps", "n_updates", *metrics, "wall_time_s"]


def csv_text(rows: list[dict], columns: list[str], header: bool) -> str:
    df = pd.DataFrame(rows, columns=columns)
    return df.to_csv(index=False, header=header, float_format=FLOAT_FORMAT)
