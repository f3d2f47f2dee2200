"""kill -9 in the middle of training leaves a resumable run folder."""

from __future__ import annotations

import contextlib
import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
from _helpers import TINY_SWEEP, TINY_TRAINING, set_args

ARGS = [
    "train",
    "--scheme",
    "proposed",
    "--preset",
    "smoke",
    *set_args(TINY_TRAINING),
    "--no-evaluate",
]


def uavsim(*args: str) -> list[str]:
    return [sys.executable, "-m", "uavsim.cli.main", *args]


def test_kill_9_during_training_then_resume(tmp_path: Path) -> None:
    run = tmp_path / "run"
    proc = subprocess.Popen(
        uavsim(*ARGS, "--steps", "100000", "--out", str(run)),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    latest = run / "checkpoints" / "latest.json"
    deadline = time.time() + 120
    while time.time() < deadline and not (
        latest.is_file() and json.loads(latest.read_text())["steps"] >= 80
    ):
        time.sleep(0.2)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    steps = json.loads(latest.read_text())["steps"]
    assert steps >= 80
    curve = pd.read_csv(run / "curve.csv")  # readable, never half-written
    assert curve["env_steps"].is_monotonic_increasing
    res = subprocess.run(
        uavsim(*ARGS, "--steps", str(steps + 40), "--out", str(run), "--resume"),
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert res.returncode == 0, res.stderr
    curve = pd.read_csv(run / "curve.csv")
    assert curve["env_steps"].iloc[-1] == steps + 40
    assert curve["episode"].tolist() == list(range(1, len(curve) + 1))
    assert (run / "model.zip").is_file()


def sweep_cmd(tmp_path: Path, results: str) -> list[str]:
    sweep = tmp_path / "uav-count.yaml"
    sweep.write_text(TINY_SWEEP)
    return uavsim(
        "sweep", str(sweep), "--preset", "smoke", "--workers", "1", "--results",
        str(tmp_path / results), *set_args({**TINY_TRAINING, "training.total_steps": 400}),
    )  # fmt: skip


def test_kill_9_during_sweep_keeps_finished_runs_and_rerun_completes(tmp_path: Path) -> None:
    csv = tmp_path / "res" / "sweeps" / "uav-count.csv"
    proc = subprocess.Popen(
        sweep_cmd(tmp_path, "res"),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,  # its own process group: the kill takes the workers too
    )
    deadline = time.time() + 180
    while time.time() < deadline and not (csv.is_file() and len(pd.read_csv(csv)) >= 2):
        time.sleep(0.1)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    before = pd.read_csv(csv)  # readable: rewritten atomically after each finished run
    assert 2 <= len(before) < 4, "kill -9 should land while proposed is still training"
    res = subprocess.run(sweep_cmd(tmp_path, "res"), capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    # every run in the CSV is kept; a run that finished just before the kill, when its
    # folder was complete but the CSV not yet rewritten, counts as done too
    done = int(re.search(r"(\d+) already done", res.stdout + res.stderr).group(1))
    assert len(before) <= done <= len(before) + 1
    after = pd.read_csv(csv)
    assert len(after) == 4 and not after.duplicated(["x", "scheme", "seed"]).any()
    kept = before.merge(after, on=["x", "scheme", "seed"], suffixes=("_old", ""))
    assert len(kept) == len(before)
    assert (kept["mean_satisfaction_old"] == kept["mean_satisfaction"]).all()


def test_restart_unfinished_trains_an_interrupted_run_again_in_one_go(tmp_path: Path) -> None:
    """A sweep killed while a run trains leaves its checkpoints (a plain rerun would
    resume from them, statistically alike only); rerun with --restart-unfinished, the run
    trains from step 0, records no resume, and the sweep gives the uninterrupted sweep's
    numbers bit for bit."""
    cmd = [*sweep_cmd(tmp_path, "res"), "--set", "training.total_steps=2000"]
    proc = subprocess.Popen(
        cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True
    )
    runs = tmp_path / "res" / "sweeps" / "uav-count" / "proposed"
    deadline = time.time() + 180
    while time.time() < deadline and not list(runs.glob("*/checkpoints/latest.json")):
        time.sleep(0.1)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    (cut,) = [p.parents[1] for p in runs.glob("*/checkpoints/latest.json")]
    assert not (cut / "model.zip").exists()
    res = subprocess.run([*cmd, "--restart-unfinished"], capture_output=True, text=True,
                         timeout=300)  # fmt: skip
    assert res.returncode == 0, res.stderr
    assert f"restarting 1 unfinished run(s) from step 0: {cut}" in res.stdout
    assert "resumes" not in json.loads((cut / "manifest.json").read_text())
    clean = [*sweep_cmd(tmp_path, "clean"), "--set", "training.total_steps=2000"]
    assert subprocess.run(clean, capture_output=True, timeout=300).returncode == 0
    a = pd.read_csv(tmp_path / "res" / "sweeps" / "uav-count.csv")
    b = pd.read_csv(tmp_path / "clean" / "sweeps" / "uav-count.csv")
    key = ["x", "scheme", "seed"]
    both = a.merge(b, on=key, suffixes=("", "_clean"))
    assert len(both) == 4 and (both["mean_satisfaction"] == both["mean_satisfaction_clean"]).all()


def _pool_workers(parent: int) -> list[int]:
    """The live (not zombie) process-pool workers whose parent is ``parent`` (Linux /proc)."""
    out = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
            cmd = (stat.parent / "cmdline").read_bytes()
        except OSError:
            continue  # gone meanwhile
        if int(fields[1]) == parent and fields[0] != "Z" and b"spawn_main" in cmd:
            out.append(int(stat.parent.name))
    return out


def _alive(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def test_a_killed_sweeps_workers_stop_instead_of_training_on(tmp_path: Path) -> None:
    """SIGKILL of the sweep process alone (not its group, as a `kill PID` or a dying
    terminal can do) leaves no pool worker training into the run folders."""
    if not Path("/proc/self/stat").is_file():
        pytest.skip("needs Linux /proc")
    cmd = sweep_cmd(tmp_path, "res")
    cmd[cmd.index("--workers") + 1] = "2"
    cmd += ["--set", "training.total_steps=1000000"]  # the workers are busy when it dies
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)  # fmt: skip
    try:
        deadline = time.time() + 120
        while time.time() < deadline and len(workers := _pool_workers(proc.pid)) < 2:
            time.sleep(0.2)
        assert len(workers) == 2, "the sweep never started its two workers"
        time.sleep(1.0)  # into their runs
        proc.kill()
        proc.wait()
        deadline = time.time() + 20
        while time.time() < deadline and any(_alive(w) for w in workers):
            time.sleep(0.2)
        assert not any(_alive(w) for w in workers), "workers outlived their sweep"
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGKILL)


def test_kill_9_during_plot_never_leaves_a_broken_figure(tmp_path: Path) -> None:
    """Kill `plot` while it writes fig5.png: the file on disk is always the complete
    figure (drawn to a temporary file and renamed), and a rerun completes."""
    sweeps = tmp_path / "res" / "sweeps"
    sweeps.mkdir(parents=True)
    rows = [
        {"sweep": "uav-count", "x": n, "scheme": s, "seed": 0, "mean_satisfaction": v * n / 4,
         "episodes": 20}
        for n in (1, 2, 3, 4) for s, v in (("proposed", 0.8), ("fixed", 0.5))
    ]  # fmt: skip
    pd.DataFrame(rows).to_csv(sweeps / "uav-count.csv", index=False)
    csv_bytes = (sweeps / "uav-count.csv").read_bytes()
    out = tmp_path / "fig"
    cmd = uavsim("plot", "fig5", "--results", str(tmp_path / "res"), "--out", str(out))
    subprocess.run(cmd, check=True, capture_output=True, timeout=120)
    good = (out / "fig5.png").read_bytes()
    good_pdf = (out / "fig5.pdf").read_bytes()
    killed_mid_write = 0
    for _ in range(4):
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        while proc.poll() is None and not any(out.glob(".fig5.*.tmp")):
            time.sleep(0.002)
        if proc.poll() is None:
            os.kill(proc.pid, signal.SIGKILL)
            killed_mid_write += 1
        proc.wait()
        assert (out / "fig5.png").read_bytes() == good  # never truncated, never a mix
        assert (sweeps / "uav-count.csv").read_bytes() == csv_bytes
    assert killed_mid_write >= 1
    subprocess.run(cmd, check=True, capture_output=True, timeout=120)
    assert (out / "fig5.png").read_bytes() == good
    assert (out / "fig5.pdf").read_bytes() == good_pdf  # no creation date: same bytes


def test_atomic_files_get_the_mode_of_a_plain_open(tmp_path: Path) -> None:
    """Temporary files are 0600; renamed results must be readable like any other file
    (shared storage for Ray clusters)."""
    from uavsim.result_files import atomic_write_text

    (tmp_path / "plain.txt").write_text("x")
    atomic_write_text(tmp_path / "atomic.txt", "x")
    mode = (tmp_path / "plain.txt").stat().st_mode & 0o777
    assert (tmp_path / "atomic.txt").stat().st_mode & 0o777 == mode
    assert not list(tmp_path.glob(".*.tmp"))
