"""The budget note of sweep figures (uavsim.analysis.budgets) on known curves and on the
committed quick sweeps."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from uavsim.analysis.budgets import PLATEAU, budget_note, learned_runs, plateau_rise
from uavsim.result_files import read_result_csv

REPO = Path(__file__).resolve().parents[1]


def test_plateau_rise_of_a_flat_and_of_a_rising_curve() -> None:
    steps = np.arange(1, 11) * 1000
    flat = pd.DataFrame({"env_steps": steps, "mean_satisfaction": np.full(10, 0.5)})
    rising = flat.assign(mean_satisfaction=steps / 10_000)  # 0.1 … 1.0
    assert plateau_rise(flat) == 0.0
    # last 20 %: steps 9000, 10000 (0.95); preceding 20 %: 7000, 8000 (0.75)
    assert abs(plateau_rise(rising) - 0.2) < 1e-12 and plateau_rise(rising) >= PLATEAU


def test_budget_note_counts_the_runs_that_had_not_plateaued() -> None:
    runs = pd.DataFrame(
        {
            "scheme": ["proposed"] * 3 + ["ddpg"],
            "x": [1, 2, 3, 1],
            "seed": [0, 0, 0, 0],
            "budget": [150_000] * 4,
            "utd_ratio": [np.nan] * 3 + [0.05],
            "plateau_rise": [0.02, 0.0, 0.011, -0.01],
        }
    )
    note = budget_note(runs)
    assert "at 150 K env steps (DDPG 0.05 updates per env step)" in note
    assert "proposed 2/3" in note and "ddpg 0/1" in note
    assert budget_note(runs.iloc[:0]) == ""


def test_the_committed_uav_count_sweep_states_its_budget() -> None:
    """The audit of the protocol issue counted 23 of 90 proposed sweep runs that fail the
    plateau test; uav-count holds 3 of its 15."""
    csv = REPO / "results" / "quick" / "sweeps" / "uav-count.csv"
    df = read_result_csv(csv, ["x", "scheme", "seed", "run_dir"], "")
    runs = learned_runs(csv, df)
    assert set(runs["scheme"]) == {"proposed", "plan-search", "pure-ppo", "ddpg", "equal-bf"}
    assert set(runs["budget"]) == {150_000}
    assert set(runs["utd_ratio"].dropna()) == {0.05}
    assert "proposed 3/15" in budget_note(runs)
