"""The battery curriculum: its schedule, and that it reaches the training episodes only."""

from __future__ import annotations

import json

import pandas as pd
from _helpers import TINY_TRAINING, set_args
from typer.testing import CliRunner

from uavsim.cli.main import app
from uavsim.config import load_config
from uavsim.envs import UAVNetworkVecEnv
from uavsim.runner.curriculum import battery_factor, curriculum_callbacks


def test_battery_factor_moves_linearly_from_its_start_to_one() -> None:
    cfg = load_config(
        overrides=[
            "training.total_steps=1000",
            "training.curriculum.battery_start=2.0",
            "training.curriculum.until=0.5",
        ]
    )
    assert [battery_factor(cfg, s) for s in (0, 250, 500, 900)] == [2.0, 1.5, 1.0, 1.0]
    assert curriculum_callbacks(cfg) and not curriculum_callbacks(load_config())


def test_the_episode_battery_sets_the_start_energy_and_the_observed_fraction() -> None:
    cfg = load_config(overrides=["users.n_users=4"])
    venv = UAVNetworkVecEnv(cfg, n_envs=2, seed=0)
    sim = venv.sim
    sim.battery_j = 0.5 * cfg.energy.battery_j
    obs = venv.reset()
    assert (sim.state.energy == 0.5 * cfg.energy.battery_j).all()
    lay = sim.obs_layout
    # the observed residual energy (UAV feature 6, after position and velocity) is a
    # fraction of the episode's battery: 1 at the start, not 0.5
    uav = obs[:, 1 : 1 + lay.n_uavs * lay.uav_features].reshape(2, lay.n_uavs, -1)
    assert (uav[..., 6] == 1.0).all()


def test_a_tiny_training_battery_fails_the_uavs_in_training_but_not_in_evaluation(tmp_path):
    run = tmp_path / "run"
    res = CliRunner().invoke(
        app,
        [
            "train", "--scheme", "proposed", "--preset", "smoke", "--steps", "80",
            *set_args(TINY_TRAINING),
            "--set", "training.curriculum.battery_start=0.01",  # 600 J: empty within slots
            "--set", "training.curriculum.until=1.0",
            "--out", str(run),
        ],
        catch_exceptions=False,
    )  # fmt: skip
    assert res.exit_code == 0, res.output
    curve = pd.read_csv(run / "curve.csv")
    assert curve["uav_failures"].iloc[0] == load_config().scene.n_uavs  # every UAV, in training
    metrics = pd.read_csv(run / "eval" / "metrics.csv")
    assert (metrics["uav_failures"] == 0).all()  # evaluation: the full battery
    assert json.loads((run / "manifest.json").read_text())["scheme"] == "proposed"
