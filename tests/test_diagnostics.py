"""SB3's training metrics in RUN/diagnostics.csv and their plot."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
import torch
from _helpers import TINY_TRAINING, set_args
from typer.testing import CliRunner

from uavsim.cli.main import app

TINY = ["--preset", "smoke", *set_args(TINY_TRAINING), "--no-evaluate"]
# TINY_TRAINING: 2 envs × 20-step rollouts = one PPO update per 40 env steps; the smoke
# preset runs 2 epochs per update; one episode = 10 slots × 2 envs = 20 env steps
PPO_COLUMNS = [
    "env_steps", "n_updates", "explained_variance", "entropy_loss", "approx_kl",
    "clip_fraction", "value_loss", "policy_gradient_loss", "loss", "learning_rate", "std",
    "clip_range", "wall_time_s",
]  # fmt: skip
DDPG_COLUMNS = ["env_steps", "n_updates", "actor_loss", "critic_loss", "learning_rate",
                "wall_time_s"]  # fmt: skip
runner = CliRunner()


def train(run, scheme: str, steps: int, *extra: str) -> pd.DataFrame:
    res = runner.invoke(
        app, ["train", "--scheme", scheme, *TINY, "--steps", str(steps), "--out", str(run), *extra]
    )
    assert res.exit_code == 0, res.output
    return pd.read_csv(run / "diagnostics.csv")


def test_ppo_writes_one_row_per_update_with_sb3s_metrics(tmp_path) -> None:
    diag = train(tmp_path / "run", "proposed", 120)
    assert list(diag.columns) == PPO_COLUMNS
    assert diag["env_steps"].tolist() == [40, 80, 120]
    assert diag["n_updates"].tolist() == [2, 4, 6]  # SB3 counts epochs
    assert np.isfinite(diag.drop(columns="wall_time_s").to_numpy()).all()
    # the default linear schedule: 5e-4 × the share of the 120 steps still to come
    np.testing.assert_allclose(diag["learning_rate"], 5e-4 * (1 - diag["env_steps"] / 120))
    assert (diag["clip_range"] == 0.2).all()
    assert diag["clip_fraction"].between(0, 1).all() and (diag["approx_kl"] >= 0).all()
    assert (diag["value_loss"] > 0).all() and (diag["entropy_loss"] < 0).all()
    # std is the Gaussian's mean exp(log std) after the update: the final row is the model's
    from uavsim.runner.learners import load_model

    log_std = load_model("ppo", tmp_path / "run" / "model.zip").policy.log_std
    assert diag["std"].iloc[-1] == pytest.approx(torch.exp(log_std).mean().item(), rel=1e-9)
    assert diag["std"].iloc[0] != diag["std"].iloc[-1]  # it follows training


def test_ddpg_writes_one_row_per_episode(tmp_path) -> None:
    diag = train(tmp_path / "run", "ddpg", 80)
    assert list(diag.columns) == DDPG_COLUMNS
    assert diag["env_steps"].tolist() == [20, 40, 60, 80]  # learning starts at 10
    assert diag["n_updates"].is_monotonic_increasing and diag["n_updates"].is_unique
    assert np.isfinite(diag.drop(columns="wall_time_s").to_numpy()).all()
    assert (diag["critic_loss"] >= 0).all()


def test_diagnostics_are_deterministic_apart_from_wall_time(tmp_path) -> None:
    a, b = (train(tmp_path / n, "proposed", 80).drop(columns="wall_time_s") for n in "ab")
    pd.testing.assert_frame_equal(a, b)


def test_resume_appends_each_update_once(tmp_path) -> None:
    whole = train(tmp_path / "whole", "proposed", 160)
    run = tmp_path / "run"
    train(run, "proposed", 80)
    resumed = train(run, "proposed", 160, "--resume")  # from the final state at 80
    assert resumed["env_steps"].tolist() == [40, 80, 120, 160]
    assert resumed["n_updates"].tolist() == whole["n_updates"].tolist() == [2, 4, 6, 8]
    cols = ["env_steps", "n_updates", "clip_range"]
    pd.testing.assert_frame_equal(resumed[cols], whole[cols])
    # the linear schedule decays over each learn() call's total: the first 80 steps to 0,
    # then from the step the larger budget continues at (SB3's progress_remaining)
    np.testing.assert_allclose(resumed["learning_rate"], 5e-4 * np.array([0.5, 0, 0.25, 0]))
    np.testing.assert_allclose(whole["learning_rate"], 5e-4 * np.array([0.75, 0.5, 0.25, 0]))


def test_resume_from_a_checkpoint_before_an_update_drops_that_update(tmp_path) -> None:
    """The checkpoint at 40 env steps is saved at the episode end, before the update of the
    rollout that ends there: resuming from it redoes the training from 40 on, so the rows
    of the updates after it (at 40 and 80) go and each update is in the file once."""
    run = tmp_path / "run"
    assert train(run, "proposed", 80)["env_steps"].tolist() == [40, 80]
    for path in [run / "model.zip", run / "model.json", *run.glob("checkpoints/step_000000080*")]:
        path.unlink()
    resumed = train(run, "proposed", 120, "--resume")
    assert resumed["env_steps"].tolist() == [80, 120]
    assert resumed["n_updates"].tolist() == [2, 4]


# ------------------------------------------------------------------ plot, from files only
def fake_run(path, rows: int, columns: list[str], seed: int):
    path.mkdir(parents=True)
    rng = np.random.default_rng(seed)
    df = pd.DataFrame(rng.normal(size=(rows, len(columns))), columns=columns)
    df["env_steps"] = 1000 * np.arange(1, rows + 1)
    df["n_updates"] = 10 * np.arange(1, rows + 1)
    df.to_csv(path / "diagnostics.csv", index=False)
    return path, df


def test_diagnostics_figure_has_a_panel_per_metric_and_a_line_per_run(tmp_path) -> None:
    from uavsim.plotting.diagnostics import diagnostics_figure

    (a, da), (b, db) = (
        fake_run(tmp_path / "a", 7, PPO_COLUMNS, 0),
        fake_run(tmp_path / "b", 5, DDPG_COLUMNS, 1),
    )
    fig = diagnostics_figure([a, b])
    panels = [ax for ax in fig.axes if ax.get_visible()]
    # every metric of either run (learning_rate is shared), never the counters or timing
    assert len(panels) == len(PPO_COLUMNS) - 3 + 2
    titles = {ax.get_title(): ax for ax in panels}
    lr = titles["learning rate"].get_lines()
    assert len(lr) == 2
    np.testing.assert_allclose(lr[0].get_xdata(), da["env_steps"] / 1e3)
    np.testing.assert_allclose(lr[1].get_ydata(), db["learning_rate"])
    assert len(titles["approx. KL per update"].get_lines()) == 1  # PPO only
    assert len(titles["critic loss"].get_lines()) == 1  # DDPG only


def test_plot_diagnostics_command(tmp_path) -> None:
    a, _ = fake_run(tmp_path / "a", 4, PPO_COLUMNS, 0)
    b, _ = fake_run(tmp_path / "b", 4, PPO_COLUMNS, 1)
    res = runner.invoke(app, ["plot", "diagnostics", str(a)])
    assert res.exit_code == 0, res.output
    assert (a / "diagnostics.png").stat().st_size > 10_000 and (a / "diagnostics.pdf").is_file()
    out = tmp_path / "figs" / "both.png"
    res = runner.invoke(app, ["plot", "diagnostics", str(a), str(b), "--out", str(out)])
    assert res.exit_code == 0 and out.stat().st_size > 10_000
    for args, says in (
        ([str(a), str(b)], "--out"),  # several runs need a destination
        ([str(tmp_path)], "diagnostics.csv"),  # not a run folder
        ([], "at least one run"),
    ):
        res = runner.invoke(app, ["plot", "diagnostics", *args])
        assert res.exit_code == 2 and says in res.output and "Traceback" not in res.output
    res = runner.invoke(app, ["plot", "fig4a", str(a)])
    assert res.exit_code == 2 and "only `plot diagnostics`" in res.output


def test_plot_diagnostics_of_a_run_that_did_not_train_says_why(tmp_path) -> None:
    """Told by the run's manifest: a scheme that does not learn has no diagnostics (no
    `--resume` advice); an evaluation of a trained policy points to the trained run; a
    trained run without the file still gets the advice to resume or retrain."""
    heuristic = tmp_path / "runs" / "heuristic-s0"
    fast = ["--episodes", "1", "--set", "scene.duration=5", "--out"]
    assert runner.invoke(app, ["evaluate", "heuristic", *fast, str(heuristic)]).exit_code == 0
    trained = tmp_path / "runs" / "proposed-s0"
    train(trained, "proposed", 40)
    other = tmp_path / "runs" / "proposed-s0-p35"
    res = runner.invoke(app, ["evaluate", str(trained), "--set", "channel.p_max_dbm=35", *fast,
                              str(other)])  # fmt: skip
    assert res.exit_code == 0, res.output
    (gone := tmp_path / "gone").mkdir()
    for name in ("manifest.json", "config.yaml"):
        (gone / name).write_bytes((trained / name).read_bytes())
    for run, says in [
        (heuristic, "heuristic does not learn: it has no training diagnostics"),
        (other, f"evaluates the policy of {trained}, which holds its training diagnostics"),
        (gone, f"uavsim train --resume --out {gone}"),
    ]:
        before = sorted(run.rglob("*"))
        res = runner.invoke(app, ["plot", "diagnostics", str(run)])
        text = res.output.strip()
        assert res.exit_code == 2 and len(text.splitlines()) == 1 and says in text, text
        assert (run is gone) == ("--resume" in text)
        assert sorted(run.rglob("*")) == before
