"""Training, evaluation and plotting end to end on tiny budgets."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from _helpers import TINY_TRAINING, curve_run, set_args
from typer.testing import CliRunner

from uavsim.cli.main import app
from uavsim.runner.run_folder import CURVE_COLUMNS

TINY = ["--preset", "smoke", *set_args(TINY_TRAINING)]
runner = CliRunner()


def invoke(*args: str):
    return runner.invoke(app, list(args), catch_exceptions=False)


@pytest.fixture(scope="module")
def trained(tmp_path_factory) -> dict[str, Path]:
    root = tmp_path_factory.mktemp("runs")
    out = {}
    for scheme in ("proposed", "pure-ppo", "ddpg", "equal-bf", "proposed-sat"):
        run = root / "runs" / f"{scheme}-s0"
        res = invoke("train", "--scheme", scheme, *TINY, "--steps", "80", "--out", str(run))
        assert res.exit_code == 0, res.output
        out[scheme] = run
    return out


@pytest.mark.parametrize("scheme", ["proposed", "pure-ppo", "ddpg", "equal-bf", "proposed-sat"])
def test_training_writes_a_complete_run_folder(trained, scheme) -> None:
    run = trained[scheme]
    manifest = json.loads((run / "manifest.json").read_text())
    assert manifest["scheme"] == scheme and manifest["seed"] == 0
    assert {"numpy", "torch", "stable-baselines3"} <= set(manifest["packages"])
    assert "commit" in manifest["git"]
    curve = pd.read_csv(run / "curve.csv")
    assert list(curve.columns) == CURVE_COLUMNS
    assert curve["env_steps"].is_monotonic_increasing
    assert curve["env_steps"].iloc[-1] == 80  # 4 episodes of 10 slots × 2 envs
    assert curve["mean_satisfaction"].between(0, 1).all()
    assert (run / "model.zip").is_file()
    assert json.loads((run / "checkpoints" / "latest.json").read_text())["steps"] == 80
    from uavsim.runner.learners import load_model
    from uavsim.schemes import get_scheme

    model = load_model(get_scheme(scheme).algo, run / "model.zip")
    assert model.num_timesteps == 80
    metrics = pd.read_csv(run / "eval" / "metrics.csv")
    assert len(metrics) == 2 and metrics["mean_satisfaction"].between(0, 1).all()


def test_resume_continues_the_step_count(tmp_path) -> None:
    run = tmp_path / "run"
    assert (
        invoke(
            "train",
            "--scheme",
            "proposed",
            *TINY,
            "--steps",
            "40",
            "--out",
            str(run),
            "--no-evaluate",
        ).exit_code
        == 0
    )
    again = runner.invoke(
        app, ["train", "--scheme", "proposed", *TINY, "--steps", "40", "--out", str(run)]
    )
    assert again.exit_code == 2 and "--resume" in again.output
    res = invoke(
        "train",
        "--scheme",
        "proposed",
        *TINY,
        "--steps",
        "80",
        "--out",
        str(run),
        "--resume",
        "--no-evaluate",
    )
    assert res.exit_code == 0, res.output
    curve = pd.read_csv(run / "curve.csv")
    assert curve["env_steps"].tolist() == [20, 40, 60, 80]
    assert curve["episode"].tolist() == [1, 2, 3, 4]
    # the manifest says the run was resumed, where and by what (it is not bit-exact)
    (resumed,) = json.loads((run / "manifest.json").read_text())["resumes"]
    assert resumed["from_step"] == 40 and set(resumed) == {"from_step", "command", "git"}


def test_resume_of_a_finished_run_changes_nothing(tmp_path) -> None:
    run = tmp_path / "run"
    args = ("train", "--scheme", "proposed", *TINY, "--out", str(run), "--no-evaluate")
    assert invoke(*args, "--steps", "40").exit_code == 0
    assert json.loads((run / "model.json").read_text()) == {"steps": 40}
    before = {p: p.read_bytes() for p in run.rglob("*") if p.is_file()}
    res = invoke(*args, "--steps", "40", "--resume")
    assert res.exit_code == 0 and "already trained (40 steps); nothing to do" in res.output
    assert {p: p.read_bytes() for p in run.rglob("*") if p.is_file()} == before
    # a larger budget continues from the final state (its checkpoint), not an earlier one
    assert (run / "checkpoints" / "step_000000040.zip").is_file()
    assert invoke(*args, "--steps", "80", "--resume").exit_code == 0
    assert pd.read_csv(run / "curve.csv")["env_steps"].tolist() == [20, 40, 60, 80]
    assert json.loads((run / "model.json").read_text()) == {"steps": 80}
    resumes = json.loads((run / "manifest.json").read_text())["resumes"]
    assert [r["from_step"] for r in resumes] == [40]  # "nothing to do" recorded nothing


def test_evaluating_fixed_twice_gives_identical_csvs(tmp_path) -> None:
    a, b = tmp_path / "a", tmp_path / "b"
    for out in (a, b):
        res = invoke("evaluate", "fixed", *TINY, "--episodes", "3", "--out", str(out))
        assert res.exit_code == 0, res.output
    names = sorted(p.name for p in (a / "eval").iterdir())
    assert {"metrics.csv", "trajectory.csv", "uds.csv", "summary.json"} <= set(names)
    for name in names:  # every file evaluation writes
        assert (a / "eval" / name).read_bytes() == (b / "eval" / name).read_bytes(), name
    m = pd.read_csv(a / "eval" / "metrics.csv")
    assert (m["viol_boundary"] == 0).all() and (m["viol_obstacle"] == 0).all()


def test_plot_commands_draw_from_run_folders(trained, tmp_path) -> None:
    root = trained["proposed"].parents[1]
    for fig in ("fig4a", "fig4b", "fig11"):
        res = invoke("plot", fig, "--results", str(root), "--out", str(tmp_path))
        assert res.exit_code == 0, res.output
        assert (tmp_path / f"{fig}.png").stat().st_size > 10_000
        assert (tmp_path / f"{fig}.pdf").is_file()


def test_plot_before_results_is_a_one_line_error(tmp_path) -> None:
    res = runner.invoke(app, ["plot", "fig4a", "--results", str(tmp_path / "none")])
    assert res.exit_code == 2
    assert "no results" in res.output and "Traceback" not in res.output


def test_unknown_scheme_is_a_one_line_error() -> None:
    res = runner.invoke(app, ["train", "--scheme", "nope"])
    assert res.exit_code == 2 and "unknown scheme 'nope'" in res.output


def test_training_twice_gives_identical_curves_and_evaluations(tmp_path) -> None:
    runs = []
    for name in ("a", "b"):
        out = tmp_path / name
        res = invoke("train", "--scheme", "proposed", *TINY, "--steps", "80", "--out", str(out))
        assert res.exit_code == 0, res.output
        runs.append(out)
    for csv in ("curve.csv", "diagnostics.csv"):  # equal but for their timing column
        a, b = (pd.read_csv(r / csv).drop(columns=["wall_time_s"]) for r in runs)
        pd.testing.assert_frame_equal(a, b)
    for name in sorted(p.name for p in (runs[0] / "eval").iterdir()):
        assert (runs[0] / "eval" / name).read_bytes() == (runs[1] / "eval" / name).read_bytes()


def test_evaluate_a_trained_policy_under_a_changed_config(trained, tmp_path) -> None:
    run = trained["proposed"]
    own = (run / "eval" / "metrics.csv").read_bytes()
    res = runner.invoke(app, ["evaluate", str(run), "--set", "channel.p_max_dbm=35"])
    assert res.exit_code == 2 and "needs --out" in res.output
    out = tmp_path / "p35"
    res = runner.invoke(
        app, ["evaluate", str(run), "--set", "channel.p_max_dbm=35", "--out", str(out)]
    )
    assert res.exit_code == 0, res.output
    assert yaml.safe_load((out / "config.yaml").read_text())["channel"]["p_max_dbm"] == 35
    assert json.loads((out / "manifest.json").read_text())["policy"] == str(run)
    assert (run / "eval" / "metrics.csv").read_bytes() == own  # the run's own eval is kept
    res = runner.invoke(
        app, ["evaluate", str(run), "--set", "users.n_users=9", "--out", str(tmp_path / "k9")]
    )
    assert res.exit_code == 2 and "trained policy takes observations" in res.output
    res = runner.invoke(app, ["evaluate", str(tmp_path / "missing")])
    assert res.exit_code == 2 and "no run folder at" in res.output
    res = runner.invoke(app, ["evaluate", str(run), "--episodes", "0"])
    assert res.exit_code == 2 and "--episodes must be at least 1" in res.output


def test_training_figures_skip_evaluation_only_folders(trained, tmp_path) -> None:
    """`evaluate RUN --set … --out DIR` inside a results folder adds a run folder without
    a curve; Fig. 4 and the claims must not trip over it."""
    root = trained["proposed"].parent.parent
    extra = root / "runs" / "proposed-p35"
    res = runner.invoke(
        app, ["evaluate", str(trained["proposed"]), "--set", "channel.p_max_dbm=35",
              "--episodes", "1", "--out", str(extra)],
    )  # fmt: skip
    assert res.exit_code == 0, res.output
    try:
        for fig in ("fig4a", "fig4b"):
            res = runner.invoke(app, ["plot", fig, "--results", str(root), "--out", str(tmp_path)])
            assert res.exit_code == 0, res.output
    finally:
        import shutil

        shutil.rmtree(extra)  # the fixture is shared by the other tests of this module


@pytest.mark.parametrize("scheme", ["proposed", "ddpg"])
def test_multi_tensor_optimiser_steps_change_no_number(scheme, tmp_path, monkeypatch) -> None:
    """torch's foreach Adam (uavsim's default, for speed) trains to the same bits as the
    per-tensor loop it replaces: curves and SB3's losses equal, wall time aside."""
    from uavsim.runner import learners, training
    from uavsim.runner.learners import load_model
    from uavsim.schemes import get_scheme

    s = get_scheme(scheme)
    cfg = s.load_config(
        preset="smoke", overrides=[*set_args(TINY_TRAINING)[1::2], "training.total_steps=200"]
    )
    built, build = [], training.build_model
    with monkeypatch.context() as m:  # keep the model that train() itself builds
        m.setattr(
            training, "build_model", lambda *a, **k: built.append(build(*a, **k)) or built[-1]
        )
        training.train(s, cfg, tmp_path / "foreach")
    loaded = load_model(s.algo, tmp_path / "foreach" / "model.zip")
    for model in (*built, loaded):  # the trained model and the one loaded to resume
        modules = (model.policy, getattr(model, "actor", None), getattr(model, "critic", None))
        optimizers = [m.optimizer for m in modules if hasattr(m, "optimizer")]
        groups = [g for o in optimizers for g in o.param_groups]
        assert groups and all(g["foreach"] for g in groups)
    assert len(built) == 1
    monkeypatch.setattr(learners, "multi_tensor_updates", lambda model: model)
    training.train(s, cfg, tmp_path / "loop")
    for name in ("curve.csv", "diagnostics.csv"):
        a, b = (
            pd.read_csv(tmp_path / d / name).drop(columns="wall_time_s")
            for d in ("foreach", "loop")
        )
        assert len(a) > 1 and a.equals(b), name


def test_fig4a_and_fig4b_draw_the_smoothed_curves_of_the_files(tmp_path) -> None:
    """Two proposed seeds at 0.2 and 0.4 give a mean line at 0.3 with a 0.2–0.4 band;
    one pure-ppo seed rising 0, 1, …, 19 (/100) ends at its 10-episode mean, 0.145."""
    from uavsim.plotting.registry import get_figure
    from uavsim.plotting.training_figures import fig4a, fig4b

    runs = tmp_path / "runs"
    curve_run(runs / "proposed-s0", "proposed", 0, np.full(20, 0.2))
    curve_run(runs / "proposed-s1", "proposed", 1, np.full(20, 0.4))
    curve_run(runs / "pure-ppo-s0", "pure-ppo", 0, np.arange(20) / 100)
    ax = fig4a(tmp_path, get_figure("fig4a")).axes[0]
    lines = {ln.get_label(): ln for ln in ax.get_lines()}
    assert set(lines) == {"proposed (2 seeds)", "pure-ppo (1 seed)"}
    np.testing.assert_allclose(lines["proposed (2 seeds)"].get_ydata(), 0.3)
    (band,) = ax.collections  # the min–max band of the two proposed seeds
    ys = band.get_paths()[0].vertices[:, 1]
    assert ys.min() == pytest.approx(0.2) and ys.max() == pytest.approx(0.4)
    pure = lines["pure-ppo (1 seed)"]
    assert pure.get_xdata()[-1] == 2000 and pure.get_ydata()[-1] == pytest.approx(0.145)
    assert pure.get_ydata()[0] == pytest.approx(0.0)
    ax = fig4b(tmp_path, get_figure("fig4b")).axes[0]
    assert [ln.get_label() for ln in ax.get_lines()] == ["seed 0", "seed 1"]
    np.testing.assert_allclose(ax.get_lines()[1].get_ydata(), 0.4)


def test_learning_curves_of_another_config_are_another_line_not_another_seed(tmp_path) -> None:
    """A run with its own --config (runs/my-run, seed 0 too) is not a third seed of the
    main experiment: Fig. 4a draws it as its own line and Fig. 4b names its folder."""
    from uavsim.plotting.registry import get_figure
    from uavsim.plotting.training_figures import fig4a, fig4b

    runs = tmp_path / "runs"
    curve_run(runs / "proposed-s0", "proposed", 0, np.full(20, 0.2))
    curve_run(runs / "proposed-s1", "proposed", 1, np.full(20, 0.4))
    curve_run(runs / "my-run", "proposed", 0, np.full(20, 0.9), p_max=35)
    lines = {ln.get_label(): ln for ln in fig4a(tmp_path, get_figure("fig4a")).axes[0].get_lines()}
    assert set(lines) == {"proposed, proposed-s0… (2 seeds)", "proposed, my-run (1 seed)"}
    np.testing.assert_allclose(lines["proposed, proposed-s0… (2 seeds)"].get_ydata(), 0.3)
    np.testing.assert_allclose(lines["proposed, my-run (1 seed)"].get_ydata(), 0.9)
    labels = [ln.get_label() for ln in fig4b(tmp_path, get_figure("fig4b")).axes[0].get_lines()]
    assert labels == ["seed 0 (my-run)", "seed 0 (proposed-s0)", "seed 1 (proposed-s1)"]


def test_figures_redraw_byte_identical(tmp_path) -> None:
    """The same result files draw the same PNG and PDF bytes (no timestamps, no
    randomness), so a redraw of the committed figures shows as no change in git."""
    from uavsim.plotting.registry import get_figure
    from uavsim.plotting.style import save_figure
    from uavsim.plotting.training_figures import fig4a, fig4b

    runs = tmp_path / "runs"
    curve_run(runs / "proposed-s0", "proposed", 0, np.linspace(0.1, 0.5, 30))
    curve_run(runs / "proposed-s1", "proposed", 1, np.linspace(0.2, 0.4, 30))
    for name, draw in (("fig4a", fig4a), ("fig4b", fig4b)):
        paths = [save_figure(draw(tmp_path, get_figure(name)), tmp_path / d / f"{name}.png")
                 for d in ("a", "b")]  # fmt: skip
        assert [p.suffix for p in paths[0]] == [".png", ".pdf"]
        for a, b in zip(*paths, strict=True):
            assert a.read_bytes() == b.read_bytes(), a.name


def test_runs_of_one_seed_at_several_budgets_are_never_called_seeds(tmp_path, capsys) -> None:
    """Five proposed runs of seed 0 (twice 320 steps, twice 3,000, one
    unfinished 200 K) are not "5 seeds": Fig. 4a draws one seed at the larger of the two
    budgets with the most seeds, over its whole range, and says which budget it left
    out; Fig. 4b draws one curve; one printed line names every run left out and why."""
    from uavsim.plotting.registry import get_figure
    from uavsim.plotting.training_figures import fig4a, fig4b

    runs = tmp_path / "runs"
    for name in ("p320a", "p320b"):  # curve rows at 100, 200, 300: one episode short
        curve_run(runs / name, "proposed", 0, np.full(3, 0.1), budget=320)
    for name in ("p3000a", "p3000b"):
        curve_run(runs / name, "proposed", 0, np.full(30, 0.5))
    curve_run(runs / "p200k", "proposed", 0, np.full(12, 0.3), budget=200_000, model=False)
    ax = fig4a(tmp_path, get_figure("fig4a")).axes[0]
    (line,) = ax.get_lines()
    assert line.get_label() == "proposed (1 seed, 3k steps; not 320)"
    np.testing.assert_allclose(line.get_ydata(), 0.5)
    assert line.get_xdata()[-1] == 3000 and ax.get_xlim() == (0, 3000)
    assert not ax.collections  # one seed: no band
    err = capsys.readouterr().err.splitlines()  # (a warning may go to stderr too)
    (said,) = [line for line in err if line.startswith("fig4a:")]
    assert said.startswith("fig4a: left out 4 run(s): ")
    assert "runs/p200k (unfinished: no final model)" in said
    assert "runs/p3000b (seed 0 at 3,000 steps again, as runs/p3000a)" in said
    assert "runs/p320a (a 320-step run; drawn: the 3,000-step runs, 1 seed)" in said
    assert "runs/p320b (seed 0 at 320 steps again, as runs/p320a)" in said
    ax = fig4b(tmp_path, get_figure("fig4b")).axes[0]
    assert [ln.get_label() for ln in ax.get_lines()] == ["seed 0"]
    assert "3k-step runs" in ax.get_title()


def test_the_budget_with_the_most_seeds_is_drawn(tmp_path, capsys) -> None:
    """Three seeds at 1,000 steps outweigh one seed at 3,000: Fig. 4a draws the three
    (mean line, band) and names the budget it did not draw."""
    from uavsim.plotting.registry import get_figure
    from uavsim.plotting.training_figures import fig4a

    runs = tmp_path / "runs"
    for seed in range(3):
        curve_run(runs / f"proposed-s{seed}", "proposed", seed, np.full(10, 0.2 + 0.1 * seed))
    curve_run(runs / "long", "proposed", 0, np.full(30, 0.9))
    ax = fig4a(tmp_path, get_figure("fig4a")).axes[0]
    (line,) = ax.get_lines()
    assert line.get_label() == "proposed (3 seeds, 1k steps; not 3k)"
    np.testing.assert_allclose(line.get_ydata(), 0.3)
    assert "runs/long (a 3,000-step run; drawn: the 1,000-step runs, 3 seeds)" in (
        capsys.readouterr().err
    )


@pytest.mark.parametrize(
    ("kwargs", "why"),
    [
        ({"model": False}, "no final model"),
        ({"budget": 1000, "model_steps": 600}, "model at 600 of 1,000 steps"),
        ({"budget": 1000}, "curve ends at 500 of 1,000 steps"),
        ({"evaluated": False}, "not evaluated (no eval/summary.json)"),
    ],
)
def test_unfinished_runs_are_left_out_with_the_reason(tmp_path, capsys, kwargs, why) -> None:
    """A run with no final model, a model or curve short of its budget, or no finished
    evaluation is not drawn; alone, it is the figure's one-line error."""
    from uavsim.plotting.registry import get_figure
    from uavsim.plotting.training_figures import fig4a

    runs = tmp_path / "runs"
    curve_run(runs / "proposed-s0", "proposed", 0, np.full(5, 0.4))
    curve_run(runs / "proposed-s1", "proposed", 1, np.full(5, 0.6), **kwargs)
    (line,) = fig4a(tmp_path, get_figure("fig4a")).axes[0].get_lines()
    assert line.get_label() == "proposed (1 seed)"
    np.testing.assert_allclose(line.get_ydata(), 0.4)
    assert capsys.readouterr().err.strip() == (
        f"fig4a: left out 1 run(s): runs/proposed-s1 (unfinished: {why})"
    )
    import shutil

    shutil.rmtree(runs / "proposed-s0")
    res = runner.invoke(app, ["plot", "fig4a", "--results", str(tmp_path), "--out", str(tmp_path)])
    assert res.exit_code == 2 and "no finished proposed/pure-ppo/ddpg runs under" in res.output
    assert "Traceback" not in res.output


def _trajectory(run: Path, failed_at: dict[int, int], slots: int = 6) -> None:
    """eval/trajectory.csv and layout.json of episode 0: UAV n flies along y = 100 n,
    x = 10 × slot, and hovers from slot ``failed_at[n]`` on (failed)."""
    rows = []
    for n in range(2):
        stop = failed_at.get(n, slots + 1)
        for t in range(1, slots + 1):
            x = 10.0 * min(t, stop)
            rows.append({"episode": 0, "slot": t, "uav": n, "x": x, "y": 100.0 * n + 50,
                         "z": 120.0, "failed": t >= stop})  # fmt: skip
    pd.DataFrame(rows).to_csv(run / "eval" / "trajectory.csv", index=False)
    layout = {"cylinders": [], "rects": [], "ud_xy": [[10.0, 10.0]], "ud_obstacle": [-1]}
    layout |= {"urgency": [0], "h_obs": 110.0, "area": [500, 500], "altitude": [100, 150]}
    (run / "eval" / "layout.json").write_text(json.dumps(layout))


def test_fig11_marks_where_a_uav_failed_apart_from_a_survivors_end(tmp_path) -> None:
    """A failed UAV's path stops at the slot it failed, marked ✖; a survivor's ends in a
    filled circle; the starts are hollow circles; the legend names all three."""
    from uavsim.plotting.registry import get_figure
    from uavsim.plotting.training_figures import fig11

    runs = tmp_path / "runs"
    for scheme in ("proposed", "pure-ppo"):
        curve_run(runs / f"{scheme}-s0", scheme, 0, np.full(5, 0.5))
        _trajectory(runs / f"{scheme}-s0", {1: 4})  # UAV 1 fails in slot 4, at x = 40
    fig = fig11(tmp_path, get_figure("fig11"))
    top = fig.axes[1]  # proposed's top view
    marks = {}
    for c in top.collections:
        if len(c.get_offsets()) != 1:
            continue  # the (empty) indoor UDs
        (xy,) = c.get_offsets()
        marks.setdefault(tuple(np.round(xy, 6)), []).append(c)
    start0, start1 = marks[(10.0, 50.0)], marks[(10.0, 150.0)]
    (end0,), (fail1,) = marks[(60.0, 50.0)], marks[(40.0, 150.0)]
    hollow = [c for c in (*start0, *start1) if (c.get_facecolors()[0] == 1).all()]
    assert len(hollow) == 2  # white-filled starts
    shapes = [c.get_paths()[0].vertices for c in (fail1, end0)]
    assert shapes[0].shape != shapes[1].shape or not np.allclose(*shapes)  # another marker
    assert (end0.get_facecolors()[0][:3] != 1).any()  # the survivor's end is filled
    (line0, line1) = top.get_lines()
    assert line1.get_xdata()[-1] == 40.0 and len(line1.get_xdata()) == 4  # stops at failure
    assert line0.get_xdata()[-1] == 60.0
    labels = [t.get_text() for t in fig.legends[0].get_texts()]
    assert {"UAV start", "UAV end (flying to the end)", "UAV failed here (battery empty)"} <= set(
        labels
    )
