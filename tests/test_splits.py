"""Training, validation and test episodes never overlap (uavsim.runner.evaluation).

Every scenario stream is ``new_stream(SeedSequence(...))``: training env i of seed s is
``SeedSequence(s, spawn_key=(i,))`` (also plan-search's fitting episodes), with s below
2**32 (the config rejects more); evaluation episode j of a split is
``SeedSequence(SPLIT_ENTROPY[split] + j)`` with no spawn key, j below SPLIT_EPISODES. The
inputs of the three never coincide, which the first tests prove from the functions
themselves; the next check the streams they give, draw by draw.
"""

from __future__ import annotations

import contextlib
import itertools
import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from typer.testing import CliRunner

from uavsim.cli.main import app
from uavsim.config import ConfigError, load_config
from uavsim.errors import UserError
from uavsim.result_files import SPLITS
from uavsim.runner.evaluation import (
    SPLIT_ENTROPY,
    SPLIT_EPISODES,
    eval_streams,
    evaluate_controller,
)
from uavsim.schemes import get_scheme
from uavsim.sim.simulator import make_streams


def run_cli(*args: str, cwd: Path, check: bool = True):
    """``uavsim ARGS`` in folder ``cwd``, in this process; exit code 0 unless not ``check``."""
    with contextlib.chdir(cwd):
        res = CliRunner().invoke(app, list(args))
    if check:
        assert res.exit_code == 0, res.output
    return res


def test_the_splits_seed_ranges_are_disjoint_and_above_every_training_seed() -> None:
    ranges = sorted((SPLIT_ENTROPY[s], SPLIT_ENTROPY[s] + SPLIT_EPISODES) for s in SPLITS)
    assert ranges[0][0] >= 2**32  # above every training seed
    assert all(a_end <= b_start for (_, a_end), (b_start, _) in itertools.pairwise(ranges))
    with pytest.raises(ConfigError):
        load_config([], [f"seed={2**32}"])
    for split in SPLITS:
        with pytest.raises(UserError, match="outside a split"):
            eval_streams(1, SPLIT_EPISODES, split)
    with pytest.raises(UserError, match="unknown split"):
        eval_streams(1, 0, "train")


def _seed_sequences(streams: list[np.random.Generator]) -> set[tuple]:
    """(entropy, spawn key) of each stream's SeedSequence."""
    seqs = [g.bit_generator.seed_seq for g in streams]
    return {(s.entropy, tuple(s.spawn_key)) for s in seqs}


def _first_draws(streams: list[np.random.Generator]) -> set[tuple[int, ...]]:
    return {tuple(g.integers(0, 2**63, 4).tolist()) for g in streams}


def test_training_validation_and_test_streams_never_meet() -> None:
    training = [g for seed in (0, 1, 2, 2**32 - 1) for g in make_streams(seed, 64)]
    test, validation = eval_streams(200, 0, "test"), eval_streams(200, 0, "validation")
    groups = [_seed_sequences(s) for s in (training, test, validation)]
    assert sum(map(len, groups)) == len(set().union(*groups)) == len(training) + 400
    draws = [_first_draws(s) for s in (training, test, validation)]
    assert sum(map(len, draws)) == len(set().union(*draws)) == len(training) + 400
    # the test split is today's evaluation episodes, so every committed number stands
    assert _seed_sequences(eval_streams(3)) == {(2**40 + j, ()) for j in range(3)}


def test_a_controller_scores_differently_on_the_validation_episodes() -> None:
    cfg = load_config(preset="smoke")
    heuristic = get_scheme("heuristic")
    runs = {s: evaluate_controller(cfg, heuristic.controller(cfg), 2, split=s) for s in SPLITS}
    test = runs["test"].metrics["mean_satisfaction"].to_numpy()
    assert not np.array_equal(test, runs["validation"].metrics["mean_satisfaction"].to_numpy())
    default = evaluate_controller(cfg, heuristic.controller(cfg), 2).metrics
    assert np.array_equal(default["mean_satisfaction"].to_numpy(), test)


def test_evaluate_split_validation_writes_beside_the_test_evaluation(tmp_path: Path) -> None:
    base = ["evaluate", "fixed", "--preset", "smoke", "--episodes", "2"]
    run_cli(*base, cwd=tmp_path)
    test = (tmp_path / "runs/fixed-s0/eval/metrics.csv").read_bytes()
    res = run_cli(*base, "--split", "validation", cwd=tmp_path)
    assert "validation episodes" in res.stdout + res.stderr
    assert (tmp_path / "runs/fixed-s0/eval/metrics.csv").read_bytes() == test
    valid = pd.read_csv(tmp_path / "runs/fixed-s0/eval-validation/metrics.csv")
    assert len(valid) == 2 and not np.array_equal(
        valid["mean_satisfaction"],
        pd.read_csv(tmp_path / "runs/fixed-s0/eval/metrics.csv")["mean_satisfaction"],
    )
    bad = run_cli(*base, "--split", "valid", cwd=tmp_path, check=False)
    assert bad.exit_code == 2 and "did you mean 'validation'" in bad.stderr
    assert len(bad.stderr.strip().splitlines()) == 1


def _study(tmp_path: Path, **extra) -> Path:
    path = tmp_path / "study.yaml"
    study = {
        "label": "battery (kJ)",
        "points": [{"x": 1, "set": {}}, {"x": 2, "set": {"energy.battery_j": 30000}}],
        "schemes": ["fixed"],
        "seeds": [0],
        **extra,
    }
    path.write_text(yaml.safe_dump(study))
    return path


def test_a_study_with_split_validation_writes_validation_tables(tmp_path: Path) -> None:
    study = _study(tmp_path, split="validation")
    run_cli("sweep", str(study), "--preset", "smoke", "--results", "res", cwd=tmp_path)
    sweeps = tmp_path / "res" / "sweeps"
    names = sorted(p.name for p in sweeps.iterdir() if p.is_file())
    parts = ("csv", "json", "paired.csv", "points.csv", "summary.csv")
    assert names == [f"study.validation.{s}" for s in parts]
    points = pd.read_csv(sweeps / "study.validation.points.csv")
    sat = points[points["metric"] == "mean_satisfaction"].iloc[0]
    assert (sat["x"], sat["reference"], sat["seeds"]) == (2, 1, 1)
    valid = pd.read_csv(sweeps / "study.validation.csv").set_index("x")["mean_satisfaction"]
    assert sat["diff"] == pytest.approx(valid[2] - valid[1])  # 30 kJ against 20 kJ
    assert json.loads((sweeps / "study.validation.json").read_text())["split"] == "validation"
    run = sweeps / "study" / "fixed" / "x1-s0"
    assert (run / "eval-validation" / "summary.json").is_file() and not (run / "eval").exists()
    # --split test on the same study scores the same runs on the test episodes
    run_cli("sweep", str(study), "--preset", "smoke", "--results", "res", "--split", "test",
            cwd=tmp_path)  # fmt: skip
    a = pd.read_csv(sweeps / "study.csv")["mean_satisfaction"].to_numpy()
    b = pd.read_csv(sweeps / "study.validation.csv")["mean_satisfaction"].to_numpy()
    assert (run / "eval" / "summary.json").is_file() and len(a) == len(b) == 2
    assert not np.array_equal(a, b)


def test_a_validation_study_never_retrains_over_a_run_without_its_model(tmp_path: Path) -> None:
    """A committed sweep folder keeps no model: scoring it on the validation episodes
    would mean training it again over its committed files, which is refused."""
    study = _study(tmp_path, schemes=["proposed"], points=[{"x": 1, "set": {}}])
    res = tmp_path / "res"
    run_cli("sweep", str(study), "--preset", "smoke", "--results", str(res), cwd=tmp_path)
    run = res / "sweeps" / "study" / "proposed" / "x1-s0"
    (run / "model.zip").unlink()
    before = {p: p.read_bytes() for p in run.rglob("*") if p.is_file()}
    bad = run_cli("sweep", str(study), "--preset", "smoke", "--results", str(res),
                  "--split", "validation", cwd=tmp_path, check=False)  # fmt: skip
    assert bad.exit_code == 2 and "keeps no model" in bad.stderr
    assert {p: p.read_bytes() for p in run.rglob("*") if p.is_file()} == before
