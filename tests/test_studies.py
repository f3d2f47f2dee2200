"""The study scripts of ``studies/`` keep running: each one's ``main(argv)`` at a tiny size."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pandas as pd

STUDIES = Path(__file__).resolve().parents[1] / "studies"
RUNS = Path(__file__).resolve().parents[1] / "results" / "quick" / "runs"


def load_study(name: str):
    spec = importlib.util.spec_from_file_location(f"study_{name}", STUDIES / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_eval_modes_scores_both_modes_on_both_splits(tmp_path: Path) -> None:
    args = ["--runs", str(RUNS), "--only", "proposed-s0", "--only", "ddpg-s0"]
    table = load_study("eval_modes").main([*args, "--episodes", "2", "--out", str(tmp_path)])
    episodes = pd.read_csv(tmp_path / "episodes.csv")
    assert set(episodes["scheme"]) == {"proposed"}  # ddpg's actor has no Gaussian
    assert len(episodes) == 2 * 2 * 2  # splits × modes × episodes
    assert set(table["split"]) == {"validation", "test"}
    assert set(table["chosen_on_validation"]) <= {"mean", "sample"}
    valid = episodes[(episodes["split"] == "validation")].pivot(
        index="episode", columns="mode", values="mean_satisfaction"
    )
    assert (valid["mean"] != valid["sample"]).all()


def test_eval_modes_chooses_sampling_only_over_enough_seeds(tmp_path: Path) -> None:
    """A clear gain of sampling is adopted over 3 seeds, never over 1 (the committed
    summary is what its episodes give under this rule)."""
    study = load_study("eval_modes")
    rows = []
    for seed in range(3):
        for episode in range(4):
            for mode, value in (("mean", 0.5), ("sample", 0.6)):
                noise = 0.01 * ((seed * 7 + episode * 3) % 5)
                rows.append({"scheme": "a", "seed": seed, "split": "validation", "mode": mode,
                             "episode": episode, "mean_satisfaction": value + noise,
                             "uav_failures": 0})  # fmt: skip
    three = pd.DataFrame(rows)
    assert study.summary(three)["chosen_on_validation"].tolist() == ["sample"]
    one = three[three["seed"] == 0]
    assert study.summary(one)["chosen_on_validation"].tolist() == ["mean"]
    committed = RUNS.parent / "studies" / "eval-modes"
    (tmp_path / "episodes.csv").write_bytes((committed / "episodes.csv").read_bytes())
    table = study.main(["--out", str(tmp_path), "--summary-only"])
    kept = pd.read_csv(committed / "summary.csv")
    assert table["chosen_on_validation"].tolist() == kept["chosen_on_validation"].tolist()


def test_plan_search_budget_compares_both_budgets_with_their_base(tmp_path: Path) -> None:
    results = RUNS.parent
    table = load_study("plan_search_budget").main(
        ["--results", str(results), "--episodes", "2", "--seeds", "1", "--out", str(tmp_path)]
    )
    assert len(table) == 3 and table["n_seeds"].tolist() == [1, 1, 1]
    base = table[table["budget"].str.startswith("heuristic-sat")].iloc[0]
    assert base["minus_heuristic_sat"] == 0.0
    episodes = pd.read_csv(tmp_path / "episodes.csv")
    assert set(episodes["episode"]) == {0, 1} and episodes["mean_satisfaction"].between(0, 1).all()
