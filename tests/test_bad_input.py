"""Bad input anywhere gives one line on stderr naming the problem, exit code 2, no
traceback, and leaves existing results untouched."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pytest
from _helpers import TINY_TRAINING, set_args
from typer.testing import CliRunner

from uavsim.cli.main import app

runner = CliRunner()


def run(*args: str):
    return runner.invoke(app, list(args))


def assert_one_line_error(res, needle: str) -> None:
    assert res.exit_code == 2, res.output
    text = res.output.strip()
    assert "Traceback" not in text
    assert len(text.splitlines()) == 1, text
    assert needle in text, text


CONFIG_CASES = [
    ("chanel.p_max_dbm=30", "chanel: unknown key (did you mean 'channel'?)"),
    ("channel.p_max=30", "channel.p_max: unknown key (did you mean 'p_max_dbm'?)"),
    ("scene.n_uavs=three", "scene.n_uavs"),
    ("scene.n_uavs=0", "scene.n_uavs"),
    ("users.n_users=0", "users.n_users"),
    ("scene.n_uavs=2.5", "scene.n_uavs"),
    ("channel.p_max_dbm=.nan", "channel.p_max_dbm"),
    ("channel.p_max_dbm=.inf", "channel.p_max_dbm"),
    ("scene.x_max=-500", "scene.x_max"),
    ("energy.battery_j=-1", "energy.battery_j"),
    ("channel.bandwidth_hz=0", "channel.bandwidth_hz"),
    ("obstacles.h_obs=150", "obstacles.h_obs"),
    ("obstacles.h_obs=90", "obstacles.h_obs"),
    ("beamforming.capacity=17", "beamforming.capacity"),
    ("obstacles.cylinder_radius=[300, 300]", "obstacles.cylinder_radius"),
    ("obstacles.n_rectangles=40", "obstacles.n_rectangles"),
    ("obstacles.rect_half_side=[60, 20]", "obstacles.rect_half_side"),
    ("users.classes=[]", "users.classes"),
    ("action.motion=maybe", "action.motion"),
    ("channel.spectrum=wifi", "channel.spectrum"),
    ("beamforming.method=mmse", "beamforming.method"),
    ("scene", "KEY.PATH=VALUE"),
    # unknown keys at every level: top, section, subsection, list item
    ("training.ppo.lr=1e-3", "training.ppo.lr: unknown key"),
    (
        "users.classes=[{name: a, lam: 1, target_mbps: 1, prob: 1, colour: red}]",
        "users.classes.0.colour: unknown key",
    ),
    # derived values are computed, never set
    ("channel.n_antennas=8", "set channel.antennas_x and channel.antennas_y"),
    ("scene.n_slots=100", "set scene.duration and scene.dt"),
    ("channel.p_max_w=1", "set channel.p_max_dbm"),
    # wrong types and impossible values
    ("training.ppo.net_arch=big", "training.ppo.net_arch"),
    ("action.motion=3", "action.motion"),
    ("kinematics.v_max=-1", "kinematics.v_max"),
    ("seed=-1", "seed"),
    ("scene.dt=3", "not a whole number"),
    ("users.classes=[{name: a, lam: 1, target_mbps: 1, prob: 0.5}]", "sum to 1"),
    ("scene.h_min=160", "scene.h_min must be below scene.h_max"),
]


@pytest.mark.parametrize(("override", "needle"), CONFIG_CASES)
def test_bad_overrides(override: str, needle: str, tmp_path) -> None:
    assert_one_line_error(
        run("scenario", "show", "--set", override, "--out", str(tmp_path / "m.png")), needle
    )


def test_indoor_users_without_obstacles(tmp_path) -> None:
    res = run(
        "scenario",
        "show",
        "--set",
        "obstacles.n_cylinders=0",
        "--set",
        "obstacles.n_rectangles=0",
        "--out",
        str(tmp_path / "m.png"),
    )
    assert_one_line_error(res, "users.indoor_fraction")


def test_too_many_uavs_for_d_min(tmp_path) -> None:
    res = run(
        "scenario",
        "show",
        "--set",
        "scene.n_uavs=64",
        "--set",
        "kinematics.d_min=20",
        "--out",
        str(tmp_path / "m.png"),
    )
    assert_one_line_error(res, "scene.n_uavs")


def test_unknown_key_in_a_config_file(tmp_path) -> None:
    cfg = tmp_path / "c.yaml"
    cfg.write_text("scene:\n  n_uavs: 2\ntrainig:\n  n_envs: 4\n")
    assert_one_line_error(run("scenario", "show", "--config", str(cfg)), "trainig: unknown key")


def test_malformed_and_missing_yaml(tmp_path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("scene: {n_uavs: [\n")
    assert_one_line_error(run("scenario", "show", "--config", str(bad)), "malformed YAML")
    assert_one_line_error(
        run("scenario", "show", "--config", str(tmp_path / "no.yaml")), "not found"
    )
    lst = tmp_path / "list.yaml"
    lst.write_text("- 1\n- 2\n")
    assert_one_line_error(run("scenario", "show", "--config", str(lst)), "mapping")


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (("train", "--scheme", "nope"), "unknown scheme 'nope'"),
        (("train", "--scheme", "fixed"), "does not learn"),
        (("evaluate", "proposed", "--set", "seed=987654"), "must be trained first"),  # no such run
        (("evaluate", "nope"), "unknown scheme"),
        (("sweep", "nope"), "unknown sweep"),
        (("plot", "fig99"), "unknown figure"),
        (("reproduce", "--preset", "huge", "--dry-run"), "unknown preset"),
        (("reproduce", "--part", "half", "--dry-run"), "--part"),
        (("train", "--scheme", "proposed", "--preset", "nope"), "unknown preset"),
    ],
)
def test_bad_names(args, needle) -> None:
    assert_one_line_error(run(*args), needle)


def test_plot_before_any_results(tmp_path) -> None:
    none = tmp_path / "none"
    for fig, needle in [
        ("fig4a", f"no results at {none / 'runs'}; train or evaluate first"),
        ("fig5", f"missing {none / 'sweeps' / 'uav-count.csv'}; run `uavsim sweep uav-count"),
        ("fig11", f"no results at {none / 'runs'}"),
        ("all", f"no figure could be drawn from {none}"),
    ]:
        assert_one_line_error(run("plot", fig, "--results", str(none)), needle)


def test_truncated_results_csv_and_corrupted_checkpoint(tmp_path) -> None:
    sweeps = tmp_path / "res" / "sweeps"
    sweeps.mkdir(parents=True)
    (sweeps / "uav-count.csv").write_bytes(b'sweep,x,scheme,seed,mean_sat\n"uav-count,1,fix')
    before = (sweeps / "uav-count.csv").read_bytes()
    assert_one_line_error(
        run("plot", "fig5", "--results", str(tmp_path / "res"), "--out", str(tmp_path / "fig")),
        "uav-count.csv",
    )
    assert (sweeps / "uav-count.csv").read_bytes() == before  # never overwritten
    run_dir = tmp_path / "run"
    res = run(
        "train",
        "--scheme",
        "proposed",
        "--preset",
        "smoke",
        "--steps",
        "40",
        "--set",
        "scene.duration=10",
        "--set",
        "training.ppo.n_steps=20",
        "--set",
        "training.ppo.batch_size=20",
        "--out",
        str(run_dir),
        "--no-evaluate",
    )
    assert res.exit_code == 0, res.output
    (run_dir / "model.zip").write_bytes(b"not a zip")
    assert_one_line_error(run("evaluate", str(run_dir)), "cannot load model")
    (run_dir / "manifest.json").write_text("{not json")
    assert_one_line_error(run("evaluate", str(run_dir)), "corrupted")


def test_existing_run_is_never_overwritten(tmp_path) -> None:
    run_dir = tmp_path / "run"
    run_dir.mkdir()
    (run_dir / "keep.txt").write_text("precious")
    res = run("train", "--scheme", "proposed", "--preset", "smoke", "--out", str(run_dir))
    assert_one_line_error(res, "not empty")
    assert (run_dir / "keep.txt").read_text() == "precious"
    assert sorted(p.name for p in Path(run_dir).iterdir()) == ["keep.txt"]


def tiny_train(run_dir: Path, steps: int, *extra: str):
    return run(
        "train", "--scheme", "proposed", "--preset", "smoke", "--steps", str(steps),
        *set_args({**TINY_TRAINING, "training.checkpoint_every": 20}),
        "--out", str(run_dir), "--no-evaluate", *extra,
    )  # fmt: skip


def test_only_the_newest_three_checkpoints_are_kept(tmp_path) -> None:
    run_dir = tmp_path / "run"
    assert tiny_train(run_dir, 100).exit_code == 0  # checkpoints every 20 steps
    last = json.loads((run_dir / "model.json").read_text())["steps"]  # whole rollouts: 120
    names = sorted(p.name for p in (run_dir / "checkpoints").iterdir())
    newest = (last - 40, last - 20, last)
    assert last >= 100 and names == [
        "latest.json",
        *(f"step_{s:09d}.{ext}" for s in newest for ext in ("vecnormalize.pkl", "zip")),
    ]


def test_resume_takes_the_newest_of_several_readable_checkpoints(tmp_path) -> None:
    run_dir = tmp_path / "run"
    assert tiny_train(run_dir, 80).exit_code == 0  # checkpoints at 40, 60 and 80
    assert len(list((run_dir / "checkpoints").glob("step_*.zip"))) == 3
    (run_dir / "model.zip").unlink()  # as if killed after the last checkpoint
    res = tiny_train(run_dir, 120, "--resume")
    assert res.exit_code == 0, res.output
    assert f"resuming {run_dir} from step 80" in " ".join(res.output.split())
    assert pd.read_csv(run_dir / "curve.csv")["env_steps"].tolist() == [20, 40, 60, 80, 100, 120]


def test_corrupted_newest_checkpoint_resumes_from_the_one_before(tmp_path) -> None:
    run_dir = tmp_path / "run"
    assert tiny_train(run_dir, 40).exit_code == 0
    (run_dir / "model.zip").unlink()  # as if killed after the second checkpoint
    newest = run_dir / "checkpoints" / "step_000000040.zip"
    newest.write_bytes(b"garbage")
    (run_dir / "checkpoints" / "latest.json").write_text("{not json")
    res = tiny_train(run_dir, 60, "--resume")
    assert res.exit_code == 0, res.output
    assert "skipping unreadable checkpoint step_000000040.zip" in res.output
    curve = pd.read_csv(run_dir / "curve.csv")
    assert curve["env_steps"].tolist() == [20, 40, 60]  # steps 21–40 were redone once


def test_all_checkpoints_corrupted_is_a_one_line_error(tmp_path) -> None:
    run_dir = tmp_path / "run"
    assert tiny_train(run_dir, 40).exit_code == 0
    (run_dir / "model.zip").unlink()
    for ckpt in (run_dir / "checkpoints").glob("*.zip"):
        ckpt.write_bytes(b"garbage")
    before = {p: p.read_bytes() for p in run_dir.rglob("*") if p.is_file()}
    res = tiny_train(run_dir, 60, "--resume")
    assert res.exit_code == 2 and "Traceback" not in res.output
    assert res.output.strip().splitlines()[-1].startswith("error: no checkpoint in")
    assert {p: p.read_bytes() for p in run_dir.rglob("*") if p.is_file()} == before


def test_truncated_learning_curve_is_a_one_line_error(tmp_path) -> None:
    run_dir = tmp_path / "res" / "runs" / "proposed-s0"
    assert tiny_train(run_dir, 40).exit_code == 0
    curve = run_dir / "curve.csv"
    cut = curve.read_bytes()[:-25]  # the last row cut mid-number, as by a full disk
    curve.write_bytes(cut)
    res = run("plot", "fig4a", "--results", str(tmp_path / "res"), "--out", str(tmp_path / "f"))
    assert_one_line_error(res, "curve.csv is truncated or corrupted")
    assert curve.read_bytes() == cut
    assert not (tmp_path / "f").exists()


def test_truncated_evaluation_stops_claims(tmp_path) -> None:
    res_dir = tmp_path / "res"
    run_dir = res_dir / "runs" / "fixed-s0"
    (run_dir / "eval").mkdir(parents=True)
    (run_dir / "manifest.json").write_text('{"scheme": "fixed", "seed": 0}')
    (run_dir / "eval" / "metrics.csv").write_bytes(b"scheme,episode,mean_satisfaction\nfixed,0,0.4")
    assert_one_line_error(run("claims", "--results", str(res_dir)), "metrics.csv is truncated")
    assert not (res_dir / "claims.md").exists()


def test_evaluating_another_config_into_an_existing_folder_is_refused(tmp_path) -> None:
    out = tmp_path / "fixed"
    base = ("evaluate", "fixed", "--episodes", "1", "--set", "scene.duration=5", "--out", str(out))
    assert run(*base).exit_code == 0
    before = {p: p.read_bytes() for p in out.rglob("*") if p.is_file()}
    res = run(*base, "--set", "channel.p_max_dbm=40")
    assert_one_line_error(res, "holds an evaluation of another config")
    assert {p: p.read_bytes() for p in out.rglob("*") if p.is_file()} == before
    assert run(*base).exit_code == 0  # the same config re-evaluates (same numbers)
    assert (out / "eval" / "metrics.csv").read_bytes() == before[out / "eval" / "metrics.csv"]


def test_plot_fig4a_with_a_corrupted_run_config_is_a_one_line_error(tmp_path) -> None:
    run_dir = tmp_path / "res" / "runs" / "proposed-s0"
    run_dir.mkdir(parents=True)
    (run_dir / "manifest.json").write_text('{"scheme": "proposed", "seed": 0}')
    (run_dir / "curve.csv").write_text("env_steps,mean_satisfaction\n100,0.5\n")
    (run_dir / "config.yaml").write_text("channel: [unclosed\n")
    res = run("plot", "fig4a", "--results", str(tmp_path / "res"), "--out", str(tmp_path / "f"))
    assert_one_line_error(res, f"{run_dir / 'config.yaml'} is corrupted (not YAML)")


def _leaf_commands() -> list[tuple[list[str], object]]:
    """(words, command) of every command that runs (``scenario show``, not ``scenario``)."""
    import typer.main

    todo = [([], typer.main.get_command(app))]
    leaves = []
    while todo:
        words, cmd = todo.pop()
        subs = getattr(cmd, "commands", None)
        if subs:
            todo += [([*words, name], sub) for name, sub in subs.items()]
        else:
            leaves.append((words, cmd))
    return sorted(leaves, key=lambda wc: wc[0])


def _number_options() -> list[tuple[list[str], str, type]]:
    """(command words, option, int or float) for every integer or float option of every
    command, found from the commands themselves: a new option is covered by itself."""
    import typer

    from uavsim.cli.common import Command, number_kind

    found = []
    for words, cmd in _leaf_commands():
        assert isinstance(cmd, Command), f"`uavsim {' '.join(words)}` needs cls=Command"
        ctx = typer.Context(cmd, info_name=words[-1])
        for param in cmd.get_params(ctx):
            if param.param_type_name == "option" and (kind := number_kind(param)):
                found.append((words, param.opts[0], kind))
    return found


NUMBER_OPTIONS = _number_options()
BAD_NUMBERS = {int: ("1e5", "abc", "2.5"), float: ("abc", "1,5")}


def test_the_number_options_are_found() -> None:
    found = {(" ".join(w), opt, kind) for w, opt, kind in NUMBER_OPTIONS}
    assert {
        ("train", "--steps", int),
        ("evaluate", "--episodes", int),
        ("sweep", "--workers", int),
        ("scenario show", "--episode-seed", int),
    } <= found


@pytest.mark.parametrize(
    ("words", "option", "kind"),
    NUMBER_OPTIONS,
    ids=[f"{' '.join(w)} {o}" for w, o, _ in NUMBER_OPTIONS],
)
def test_a_value_that_is_not_a_number_is_one_line_naming_the_option(words, option, kind):
    want = {int: "a whole number", float: "a number"}[kind]
    for bad in BAD_NUMBERS[kind]:
        assert_one_line_error(
            run(*words, option, bad), f"error: {option} expects {want}, got {bad!r}"
        )
    assert_one_line_error(run(*words, f"{option}=abc"), f"{option} expects {want}, got 'abc'")


def test_a_whole_number_written_as_a_float_says_how_to_write_it() -> None:
    res = run("train", "--scheme", "proposed", "--steps", "1e5")
    assert_one_line_error(res, "error: --steps expects a whole number, got '1e5' (write 100000)")
    assert res.stderr.strip() == res.output.strip()  # on stderr


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (("train",), "Missing option '--scheme'; see `uavsim train --help`"),
        (("train", "--stpes", "4"), "No such option: --stpes"),
        (("sweep", "power", "--backend", "rai"), "'--backend'"),
    ],
)
def test_other_usage_errors_are_one_line_too(args, needle) -> None:
    assert_one_line_error(run(*args), needle)


def test_a_float_option_of_a_command_says_it_expects_a_number() -> None:
    """No uavsim command has a float option yet; the first one gets the same line."""
    import typer

    from uavsim.cli.common import Command

    demo = typer.Typer()

    @demo.command(cls=Command)
    def go(rate: float = 1.0, n: list[int] | None = None) -> None:
        """Demo."""

    for args, needle in [
        (["--rate", "fast"], "error: --rate expects a number, got 'fast'"),
        (["--n", "1", "--n", "two"], "error: --n expects a whole number, got 'two'"),
    ]:
        assert_one_line_error(runner.invoke(demo, args), needle)
    assert runner.invoke(demo, ["--rate", "1e-3", "--n", "2"]).exit_code == 0
