"""Bad input anywhere gives one line on stderr naming the problem, exit code 2, no
traceback, and leaves existing results untouched."""

from __future__ import annotations

from pathlib import Path

import pytest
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
    ("chanel.p_max_dbm=30", "chanel"),
    ("channel.p_max=30", "channel.p_max"),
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
        (("evaluate", "proposed"), "must be trained first"),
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
    for fig in ("fig4a", "fig5", "fig11"):
        assert_one_line_error(run("plot", fig, "--results", str(tmp_path / "none")), "")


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
