"""``uavsim animate`` draws an evaluation episode from a run's files; ``evaluate`` writes
what it needs (``eval/uds.csv``: each UD's urgency, serving UAV and satisfaction)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from PIL import Image
from typer.testing import CliRunner

from uavsim.cli.main import app

runner = CliRunner()
SLOTS, N, K = 3, 2, 6


@pytest.fixture(scope="module")
def run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("anim") / "fixed"
    res = runner.invoke(app, [
        "evaluate", "fixed", "--preset", "smoke", "--episodes", "2", "--out", str(out),
        "--set", f"scene.duration={SLOTS}", "--set", f"scene.n_uavs={N}",
        "--set", f"users.n_users={K}",
    ])  # fmt: skip
    assert res.exit_code == 0, res.output
    return out


def test_uds_csv_holds_every_ud_and_slot_and_agrees_with_metrics(run: Path) -> None:
    uds = pd.read_csv(run / "eval" / "uds.csv")
    assert len(uds) == 2 * SLOTS * K  # the two recorded episodes
    assert uds["serving"].between(-1, N - 1).all() and uds["satisfaction"].between(0, 1).all()
    metrics = pd.read_csv(run / "eval" / "metrics.csv")
    per_episode = uds.groupby("episode")["satisfaction"].mean()
    np.testing.assert_allclose(per_episode, metrics["mean_satisfaction"][:2], atol=1e-4)
    traj = pd.read_csv(run / "eval" / "trajectory.csv")
    served = uds[uds["serving"] >= 0].groupby(["episode", "slot", "serving"]).size()
    counted = traj.set_index(["episode", "slot", "uav"])["served_uds"]
    assert served.reindex(counted.index, fill_value=0).tolist() == counted.tolist()


def test_animate_writes_one_gif_frame_per_slot(run: Path, tmp_path: Path) -> None:
    out = tmp_path / "episode.gif"
    res = runner.invoke(app, ["animate", str(run), "--episode", "1", "--out", str(out)])
    assert res.exit_code == 0, res.output
    with Image.open(out) as gif:
        assert gif.n_frames == SLOTS
        frames = []
        for i in (0, SLOTS - 1):
            gif.seek(i)
            frames.append(np.asarray(gif.convert("RGB")))
    assert (frames[0] != frames[1]).any()  # the slot counter and the strip move on
    assert [p.name for p in tmp_path.iterdir()] == ["episode.gif"]  # no temporary left


def test_animate_every_n_slots_keeps_the_last_slot(run: Path, tmp_path: Path) -> None:
    out = tmp_path / "sparse.gif"
    res = runner.invoke(app, ["animate", str(run), "--every", "4", "--out", str(out)])
    assert res.exit_code == 0, res.output
    with Image.open(out) as gif:  # slots 0, 4, 8, … and the last one
        assert gif.n_frames == len({*range(0, SLOTS, 4), SLOTS - 1})


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["--episode", "5"], "episode 5 is not recorded in"),
        (["--out", "x.png"], "--out must end in .gif or .mp4"),
        (["--fps", "0"], "--fps must be at least 1"),
        (["--every", "0"], "--every must be at least 1"),
    ],
)
def test_animate_bad_input_is_one_line(run: Path, tmp_path: Path, args, needle) -> None:
    res = runner.invoke(app, ["animate", str(run), *args], catch_exceptions=False)
    assert res.exit_code == 2 and len(res.output.strip().splitlines()) == 1, res.output
    assert needle in res.output


def test_animate_needs_uds_csv_and_ffmpeg_for_mp4(run: Path, tmp_path: Path) -> None:
    from matplotlib import animation

    if not animation.writers.is_available("ffmpeg"):
        res = runner.invoke(app, ["animate", str(run), "--out", str(tmp_path / "e.mp4")])
        assert res.exit_code == 2 and "needs ffmpeg" in res.output
    old = tmp_path / "old"
    (old / "eval").mkdir(parents=True)
    for name in ("config.yaml", "manifest.json", "eval/trajectory.csv", "eval/layout.json"):
        (old / name).write_bytes((run / name).read_bytes())  # a folder from before uds.csv
    res = runner.invoke(app, ["animate", str(old), "--out", str(tmp_path / "e.gif")])
    assert res.exit_code == 2 and "uds.csv" in res.output and "uavsim evaluate" in res.output


def test_animation_title_says_per_slot_and_running_satisfaction(run: Path) -> None:
    """The title gives the UDs' mean satisfaction in the frame's slot and, named as
    such, its running mean over the slots so far (at the last slot: the episode's mean
    satisfaction of metrics.csv)."""
    from uavsim.plotting.animation import frame_title, load_episode

    ep = load_episode(run, 1)
    uds = pd.read_csv(run / "eval" / "uds.csv")
    per_slot = uds[uds["episode"] == 1].groupby("slot")["satisfaction"].mean()
    for i in range(SLOTS):
        title = frame_title(ep, i)
        assert f"UD satisfaction in this slot {per_slot.iloc[i]:.2f} (mean over UDs)" in title
        running = per_slot.iloc[: i + 1].mean()
        assert f"running mean over slots 1–{i + 1} {running:.2f}" in title
    episode_mean = pd.read_csv(run / "eval" / "metrics.csv")["mean_satisfaction"][1]
    assert title.endswith(f"{episode_mean:.2f}")
